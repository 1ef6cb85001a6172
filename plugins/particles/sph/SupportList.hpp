#pragma once
// The pairs within the kernel support, compacted out of the neighbour lists (docs/sph.md,
// "Neighbour search"). The lists hold the pairs within the cutoff 2 max H + skin, of which
// only about 1/1.4 lie inside their own support 2 H_ij; the pair loops run over these compacted
// lists instead, so that their vector lanes go to pairs that contribute. A compaction keeps
// particle i's entries j with |x_i - x_j| < 2 H_ij + margin at the positions and smoothing
// lengths of that moment (a Verlet list inside the cell-built one) and holds every pair of the
// support as long as 2 (largest displacement) + 2 (largest growth of H) <= margin: a pair left
// out was at least 2 H_ij + margin apart. Each list is padded to whole vectors with the
// neighbour list's padding entry and kept in the place of its neighbour list (never longer),
// so that nothing is allocated between rebuilds and every particle is compacted on its own:
// the same lists for any thread count. Compacting costs about a fifth of a pass, hence the
// margin (docs/sph.md, "Performance").
#include "NeighbourList.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace tyrelab::sph {

// Where the pair loops evaluate their pairs: positions and smoothing lengths of the particles
// and ghosts (the pair records of a pass, PairRecords.hpp).
struct PairPoints {
    const double *x, *y, *z, *h;
};

class SupportList {
public:
    // The next refresh compacts (after a rebuild of the neighbour list: new order, new ghosts).
    void invalidate() { compacted_ = false; }
    // Compacts the first `real` lists of `list` at `at` unless the last compaction still holds
    // every pair within `support` H_ij there; returns whether it compacted.
    bool refresh(const NeighbourList& list, PairPoints at, std::size_t real, double support, double margin);

    std::span<const std::int32_t> of(std::size_t i) const
    {
        return {items_.data() + start_[i], std::size_t(count_[i])};
    }

private:
    bool holds(PairPoints at, std::size_t real) const;

    bool compacted_ = false;
    double margin_ = 0.0;
    std::vector<std::int64_t> start_;
    std::vector<std::int32_t> count_, items_;
    std::vector<double> x_, y_, z_, h_;  // the particles at the last compaction
};

}  // namespace tyrelab::sph
