#include "tyrelab/fe/Mesh.hpp"

#include "tyrelab/Errors.hpp"

#include <cmath>
#include <unordered_set>

namespace tyrelab::fe {

std::size_t Mesh::elementCount() const
{
    std::size_t n = 0;
    for (const auto& b : blocks) n += b.size();
    return n;
}

std::int32_t Mesh::addNode(std::int64_t id, double x, double y, double z)
{
    const auto index = static_cast<std::int32_t>(nodeIds.size());
    if (!index_.emplace(id, index).second) throw InputError("node " + std::to_string(id) + " is defined twice");
    nodeIds.push_back(id);
    coordinates.insert(coordinates.end(), {x, y, z});
    return index;
}

std::int32_t Mesh::nodeIndex(std::int64_t id) const
{
    const auto it = index_.find(id);
    return it == index_.end() ? -1 : it->second;
}

void Mesh::validate(const std::string& source) const
{
    const auto nodes = static_cast<std::int64_t>(nodeCount());
    if (coordinates.size() != nodeIds.size() * 3) throw InputError(source + ": node coordinates and ids disagree");
    std::unordered_set<std::int64_t> elementIds;
    for (const auto& b : blocks) {
        if (b.connectivity.size() != b.size() * static_cast<std::size_t>(b.nodesPerElement()))
            throw InputError(source + ": element block '" + b.name + "': connectivity does not match its " +
                             std::to_string(b.size()) + " elements");
        for (std::size_t e = 0; e < b.size(); ++e) {
            if (!elementIds.insert(b.ids[e]).second)
                throw InputError(source + ": element " + std::to_string(b.ids[e]) + " is defined twice");
            for (std::int32_t n : b.nodes(e))
                if (n < 0 || n >= nodes)
                    throw InputError(source + ": element " + std::to_string(b.ids[e]) + " refers to a missing node");
        }
    }
    for (const auto& [name, set] : nodeSets)
        for (std::int32_t n : set)
            if (n < 0 || n >= nodes) throw InputError(source + ": node set '" + name + "' holds a missing node");
    auto checkElement = [&](const std::string& name, std::int32_t block, std::int32_t element) {
        if (block < 0 || block >= static_cast<std::int32_t>(blocks.size()) || element < 0 ||
            element >= static_cast<std::int32_t>(blocks[block].size()))
            throw InputError(source + ": set '" + name + "' holds a missing element");
    };
    for (const auto& [name, set] : elementSets)
        for (const auto& r : set) checkElement(name, r.block, r.element);
    for (const auto& [name, set] : faceSets)
        for (const auto& f : set) {
            checkElement(name, f.block, f.element);
            if (f.face < 0 || f.face >= static_cast<std::int32_t>(cellFaces(blocks[f.block].topology).size()))
                throw InputError(source + ": face set '" + name + "' holds a face the element does not have");
        }
    std::vector<char> tied(nodeCount(), 0);
    for (const auto& t : ties) {
        if (t.node < 0 || t.node >= nodes) throw InputError(source + ": a tie holds a missing node");
        if (tied[t.node]) throw InputError(source + ": node " + std::to_string(nodeIds[t.node]) + " is tied twice");
        tied[t.node] = 1;
    }
    for (const auto& t : ties) {
        const std::string who = source + ": the tie of node " + std::to_string(nodeIds[t.node]);
        if (t.count < 1 || t.count > 4) throw InputError(who + " has no masters (1 to 4)");
        double sum = 0.0;
        for (int i = 0; i < t.count; ++i) {
            const std::int32_t m = t.masters[i];
            if (m < 0 || m >= nodes) throw InputError(who + " refers to a missing node");
            if (tied[m]) throw InputError(who + ": its master " + std::to_string(nodeIds[m]) + " is tied itself");
            if (!(t.weights[i] > 0.0)) throw InputError(who + ": weights must be positive");
            sum += t.weights[i];
        }
        if (std::abs(sum - 1.0) > 1e-12) throw InputError(who + ": weights sum to " + std::to_string(sum) + ", not 1");
    }
}

}  // namespace tyrelab::fe
