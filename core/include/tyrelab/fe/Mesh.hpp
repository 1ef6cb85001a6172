#pragma once
// The mesh of a model: reference node coordinates, element blocks (one topology each,
// contiguous connectivity, so kernels loop over homogeneous groups) and named node, element
// and face sets. Indices are zero-based and internal; the ids a user or a deck gave are kept
// beside them for messages and output.
#include "tyrelab/fe/CellTopology.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace tyrelab::fe {

struct ElementBlock {
    std::string name;
    CellTopology topology = CellTopology::Hex8;
    std::vector<std::int32_t> connectivity;  // nodesPerCell(topology) node indices per element
    std::vector<std::int64_t> ids;           // user element ids

    std::size_t size() const { return ids.size(); }
    int nodesPerElement() const { return nodesPerCell(topology); }
    std::span<const std::int32_t> nodes(std::size_t e) const
    {
        const auto n = static_cast<std::size_t>(nodesPerElement());
        return {connectivity.data() + e * n, n};
    }
};

struct ElementRef {
    std::int32_t block;
    std::int32_t element;
};

struct FaceRef {
    std::int32_t block;
    std::int32_t element;
    std::int32_t face;  // local face index of cellFaces(topology)
};

// A node tied to others: its motion is the weighted sum of theirs, x = sum_i w_i x_i (a
// multi-point constraint, LS-DYNA's *CONSTRAINED_..., Abaqus' *EQUATION). A refined mesh's
// edge node in the middle of a coarse edge is tied to the edge's two ends at 1/2 each, which
// closes the seam between a coarse and a refined region. Weights are positive and sum to 1;
// a master is never itself tied.
struct NodeTie {
    std::int32_t node = -1;
    std::array<std::int32_t, 4> masters{-1, -1, -1, -1};
    std::array<double, 4> weights{};
    int count = 0;  // masters used
};

class Mesh {
public:
    std::vector<double> coordinates;  // reference coordinates, x y z per node
    std::vector<std::int64_t> nodeIds;
    std::vector<ElementBlock> blocks;
    std::map<std::string, std::vector<std::int32_t>> nodeSets;
    std::map<std::string, std::vector<ElementRef>> elementSets;
    std::map<std::string, std::vector<FaceRef>> faceSets;
    std::vector<NodeTie> ties;

    std::size_t nodeCount() const { return nodeIds.size(); }
    std::size_t elementCount() const;

    // Appends a node; returns its index.
    std::int32_t addNode(std::int64_t id, double x, double y, double z);
    // Index of a user node id; -1 if there is none.
    std::int32_t nodeIndex(std::int64_t id) const;

    // Checks connectivity indices, duplicate ids, set members and face indices; throws
    // InputError naming `source` and the first problem.
    void validate(const std::string& source) const;

private:
    std::unordered_map<std::int64_t, std::int32_t> index_;
};

}  // namespace tyrelab::fe
