#pragma once
// The mesh of the test mesh source test.tied_bar (TiedBarPlugin.cpp), which the tests also build
// themselves to know its ties: a bar of hexahedra along x over [0, L] x [0, b] x [0, b]. The half
// x < L/2 has n elements along x and c x c in its cross-section, the half x > L/2 is r = 2 times
// as fine in every direction (conforming: r = 1, the same section). On the interface x = L/2
// the fine nodes that are coarse nodes are shared; the others are tied to the coarse ones, an
// edge midpoint to the edge's two ends at 1/2 each, a face centre to the face's four corners at
// 1/4 each (without ties they hang free: a broken mesh, to see that the tests tell the
// difference). Node sets: xmin ... zmax (the box faces, by position), "all", "tied"; element sets
// "all", "coarse", "fine". Ids from 1 in the order made: coarse nodes (x fastest), then fine.
#include "tyrelab/fe/Mesh.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace tyrelab::test {

struct TiedBar {
    double length = 0.4, width = 0.1;
    int divisions = 4;  // coarse elements along x
    int section = 2;    // coarse elements across (c)
    bool conforming = false, ties = true;
};

inline fe::Mesh tiedBarMesh(const TiedBar& bar)
{
    fe::Mesh mesh;
    const int n = bar.divisions, c = bar.section, r = bar.conforming ? 1 : 2;
    const int nf = r * n, f = r * c;
    const double half = 0.5 * bar.length;
    std::vector<std::int32_t> coarse((n + 1) * (c + 1) * (c + 1)), fine((nf + 1) * (f + 1) * (f + 1));
    auto coarseAt = [&](int i, int j, int k) -> std::int32_t& { return coarse[i + (n + 1) * (j + (c + 1) * k)]; };
    auto fineAt = [&](int i, int j, int k) -> std::int32_t& { return fine[i + (nf + 1) * (j + (f + 1) * k)]; };
    std::int64_t id = 1;
    for (int k = 0; k <= c; ++k)
        for (int j = 0; j <= c; ++j)
            for (int i = 0; i <= n; ++i)
                coarseAt(i, j, k) = mesh.addNode(id++, half * i / n, bar.width * j / c, bar.width * k / c);
    for (int k = 0; k <= f; ++k)
        for (int j = 0; j <= f; ++j)
            for (int i = 0; i <= nf; ++i) {
                if (i == 0 && j % r == 0 && k % r == 0) {
                    fineAt(i, j, k) = coarseAt(n, j / r, k / r);
                    continue;
                }
                const std::int32_t node = fineAt(i, j, k) =
                    mesh.addNode(id++, half + half * i / nf, bar.width * j / f, bar.width * k / f);
                if (i != 0 || !bar.ties) continue;
                // The coarse nodes around (j, k) on the interface: both neighbours along an odd index.
                fe::NodeTie tie;
                tie.node = node;
                const int js[] = {j / r, (j + r - 1) / r}, ks[] = {k / r, (k + r - 1) / r};
                for (int b = 0; b < (ks[0] == ks[1] ? 1 : 2); ++b)
                    for (int a = 0; a < (js[0] == js[1] ? 1 : 2); ++a) tie.masters[tie.count++] = coarseAt(n, js[a], ks[b]);
                for (int m = 0; m < tie.count; ++m) tie.weights[m] = 1.0 / tie.count;
                mesh.ties.push_back(tie);
            }

    fe::ElementBlock block;
    block.name = "bar";
    auto addCells = [&](int ni, int nj, auto&& at, const char* set) {
        for (int k = 0; k < nj; ++k)
            for (int j = 0; j < nj; ++j)
                for (int i = 0; i < ni; ++i) {
                    block.connectivity.insert(block.connectivity.end(),
                                              {at(i, j, k), at(i + 1, j, k), at(i + 1, j + 1, k), at(i, j + 1, k),
                                               at(i, j, k + 1), at(i + 1, j, k + 1), at(i + 1, j + 1, k + 1),
                                               at(i, j + 1, k + 1)});
                    const auto e = static_cast<std::int32_t>(block.ids.size());
                    block.ids.push_back(e + 1);
                    mesh.elementSets[set].push_back({0, e});
                    mesh.elementSets["all"].push_back({0, e});
                }
    };
    addCells(n, c, coarseAt, "coarse");
    addCells(nf, f, fineAt, "fine");
    mesh.blocks.push_back(std::move(block));

    const double tol = 1e-9 * bar.length;
    const double bounds[3][2] = {{0.0, bar.length}, {0.0, bar.width}, {0.0, bar.width}};
    const char* names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
    for (std::size_t i = 0; i < mesh.nodeCount(); ++i) {
        mesh.nodeSets["all"].push_back(static_cast<std::int32_t>(i));
        for (int a = 0; a < 3; ++a)
            for (int s = 0; s < 2; ++s)
                if (std::abs(mesh.coordinates[3 * i + a] - bounds[a][s]) < tol)
                    mesh.nodeSets[names[a][s]].push_back(static_cast<std::int32_t>(i));
    }
    for (const auto& t : mesh.ties) mesh.nodeSets["tied"].push_back(t.node);
    return mesh;
}

}  // namespace tyrelab::test
