#include "TyreInspection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace tyrelab::tyre {

namespace {

using Edge = std::pair<std::int32_t, std::int32_t>;
Edge edge(std::int32_t a, std::int32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

bool isRim(const fe::Mesh& mesh, std::size_t block) { return mesh.blocks[block].name == kRimPart; }

std::array<double, 3> at(const fe::Mesh& m, std::int32_t n)
{
    return {m.coordinates[3 * n], m.coordinates[3 * n + 1], m.coordinates[3 * n + 2]};
}
std::array<double, 3> minus(std::array<double, 3> a, std::array<double, 3> b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
std::array<double, 3> cross(std::array<double, 3> a, std::array<double, 3> b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(std::array<double, 3> a, std::array<double, 3> b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(std::array<double, 3> a) { return std::sqrt(dot(a, a)); }

}  // namespace

long long countFreeEdges(const fe::Mesh& mesh)
{
    // The surface: every shell, and every hexahedron face not shared by two hexahedra; a shell
    // lying on a solid's face is one face.
    std::map<std::array<std::int32_t, 4>, std::array<std::int32_t, 4>> faces;  // sorted nodes -> ordered nodes
    std::map<std::array<std::int32_t, 4>, int> hexFaceUse;
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
        const auto& blk = mesh.blocks[b];
        if (isRim(mesh, b) || blk.topology != fe::CellTopology::Hex8) continue;
        for (std::size_t e = 0; e < blk.size(); ++e)
            for (const auto& f : fe::cellFaces(blk.topology)) {
                const auto nodes = blk.nodes(e);
                std::array<std::int32_t, 4> key{nodes[f[0]], nodes[f[1]], nodes[f[2]], nodes[f[3]]};
                std::sort(key.begin(), key.end());
                ++hexFaceUse[key];
            }
    }
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
        const auto& blk = mesh.blocks[b];
        if (isRim(mesh, b)) continue;
        for (std::size_t e = 0; e < blk.size(); ++e) {
            const auto nodes = blk.nodes(e);
            for (const auto& f : fe::cellFaces(blk.topology)) {
                const std::array<std::int32_t, 4> ordered{nodes[f[0]], nodes[f[1]], nodes[f[2]], nodes[f[3]]};
                auto key = ordered;
                std::sort(key.begin(), key.end());
                if (blk.topology == fe::CellTopology::Hex8 && hexFaceUse[key] != 1) continue;
                faces.emplace(key, ordered);
            }
        }
    }
    std::map<Edge, int> use;
    for (const auto& [key, f] : faces)
        for (int k = 0; k < 4; ++k) ++use[edge(f[k], f[(k + 1) % 4])];
    // Seams: a coarse edge a-b and the chain a-h1-...-b of the nodes tied to exactly a and b.
    std::map<Edge, std::vector<std::pair<double, std::int32_t>>> tiedOn;
    for (const auto& t : mesh.ties)
        if (t.count == 2) {
            const double w = t.masters[0] < t.masters[1] ? t.weights[1] : t.weights[0];
            tiedOn[edge(t.masters[0], t.masters[1])].emplace_back(w, t.node);
        }
    // A seam glues the coarse edge to the chain of fine edges: each is matched by the other.
    for (auto& [coarse, chain] : tiedOn) {
        std::sort(chain.begin(), chain.end());
        std::vector<Edge> fine;
        std::int32_t from = coarse.first;
        for (const auto& [w, n] : chain) {
            fine.push_back(edge(from, n));
            from = n;
        }
        fine.push_back(edge(from, coarse.second));
        bool complete = use.count(coarse) != 0;
        for (const Edge& e : fine) complete = complete && use.count(e) != 0;
        if (!complete) continue;
        ++use[coarse];
        for (const Edge& e : fine) ++use[e];
    }
    const auto& rim = mesh.nodeSets.at("rim");
    auto onRim = [&](std::int32_t n) { return std::binary_search(rim.begin(), rim.end(), n); };
    long long free = 0;
    for (const auto& [e, count] : use)
        if (count == 1 && !(onRim(e.first) && onRim(e.second))) ++free;
    return free;
}

ElementQuality inspectElements(const fe::Mesh& mesh)
{
    ElementQuality q;
    // Corner k of a hexahedron and its three neighbours along the edges, in right-handed order.
    static constexpr int corner[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                         {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
    for (const auto& blk : mesh.blocks) {
        const bool thin = blk.name == "carcass_rubber" || blk.name == "belt_rubber";
        for (std::size_t e = 0; e < blk.size(); ++e) {
            const auto n = blk.nodes(e);
            if (blk.topology == fe::CellTopology::Hex8) {
                bool bad = false;
                for (int k = 0; k < 8; ++k) {
                    const auto x = at(mesh, n[k]);
                    const auto a = minus(at(mesh, n[corner[k][0]]), x), b = minus(at(mesh, n[corner[k][1]]), x),
                               c = minus(at(mesh, n[corner[k][2]]), x);
                    const double j = dot(cross(a, b), c);
                    bad = bad || !(j > 0.0);
                    q.minScaledJacobian = std::min(q.minScaledJacobian, j / (norm(a) * norm(b) * norm(c)));
                }
                q.inverted += bad ? 1 : 0;
                if (thin) {
                    const double t = norm(minus(at(mesh, n[4]), at(mesh, n[0])));
                    if (!(t < norm(minus(at(mesh, n[1]), at(mesh, n[0]))) && t < norm(minus(at(mesh, n[3]), at(mesh, n[0])))))
                        ++q.thinLayerMisordered;
                }
            } else {
                // A quad folds when a corner's normal turns against the element's.
                const auto normal = cross(minus(at(mesh, n[2]), at(mesh, n[0])), minus(at(mesh, n[3]), at(mesh, n[1])));
                bool bad = false;
                for (int k = 0; k < 4; ++k) {
                    const auto x = at(mesh, n[k]);
                    const auto c = cross(minus(at(mesh, n[(k + 1) % 4]), x), minus(at(mesh, n[(k + 3) % 4]), x));
                    bad = bad || !(dot(c, normal) > 0.0);
                }
                q.inverted += bad ? 1 : 0;
            }
        }
    }
    return q;
}

TyreDimensions unloadedDimensions(const fe::Mesh& mesh, TyreModel model, const TyreShape& shape)
{
    std::vector<char> tread(mesh.nodeCount(), 0);
    for (const auto& f : mesh.faceSets.at("tread")) {
        const auto& blk = mesh.blocks[f.block];
        for (int k : fe::cellFaces(blk.topology)[f.face]) tread[blk.nodes(f.element)[k]] = 1;
    }
    const std::vector<char> tyre = tyreNodeMask(mesh);
    const auto& x = mesh.coordinates;
    TyreDimensions d;
    double half = 0.0;
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
        if (tyre[n]) half = std::max(half, std::abs(x[3 * n + 1]));
        if (tread[n]) d.outerRadius = std::max(d.outerRadius, std::hypot(x[3 * n], x[3 * n + 2]));
    }
    d.sectionWidth = 2.0 * (half + sidewallFaceOffset(model, shape));
    return d;
}

}  // namespace tyrelab::tyre
