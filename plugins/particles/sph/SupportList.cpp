#include "SupportList.hpp"

#include <algorithm>
#include <cmath>

namespace tyrelab::sph {

namespace {

// One particle's entries within reach: writes the kept entries to `out` in their order and
// returns how many. Branch-free: every entry is written, the count advances for those kept
// (an AVX-512 version with a compress in a register measured no faster: the loop is bound by
// its four loads per entry, ~1 ns; docs/sph.md, "Performance").
std::size_t compactList(std::span<const std::int32_t> l, std::size_t i, PairPoints at, double halfSupport, double margin,
                        std::int32_t* __restrict out)
{
    const double xi = at.x[i], yi = at.y[i], zi = at.z[i], hi = at.h[i];
    std::size_t kept = 0;
    for (const std::int32_t j : l) {
        const double dx = xi - at.x[j], dy = yi - at.y[j], dz = zi - at.z[j];
        const double reach = halfSupport * (hi + at.h[j]) + margin;
        out[kept] = j;
        kept += dx * dx + dy * dy + dz * dz < reach * reach ? 1 : 0;
    }
    return kept;
}

}  // namespace

bool SupportList::holds(PairPoints at, std::size_t real) const
{
    if (!compacted_) return false;
    // Ghosts move with their sources (a reflection keeps distances) and carry their H: the
    // particles alone bound every entry's displacement and growth.
    double move2 = 0.0, grow = 0.0;
#pragma omp parallel for schedule(static) reduction(max : move2, grow)
    for (std::size_t i = 0; i < real; ++i) {
        const double dx = at.x[i] - x_[i], dy = at.y[i] - y_[i], dz = at.z[i] - z_[i];
        move2 = std::max(move2, dx * dx + dy * dy + dz * dz);
        grow = std::max(grow, at.h[i] - h_[i]);
    }
    return 2.0 * std::sqrt(move2) + 2.0 * grow <= margin_;
}

bool SupportList::refresh(const NeighbourList& list, PairPoints at, std::size_t real, double support, double margin)
{
    if (margin == margin_ && holds(at, real)) return false;
    margin_ = margin;
    start_.resize(real);
    count_.resize(real);
    items_.resize(list.pairs());
    x_.resize(real), y_.resize(real), z_.resize(real), h_.resize(real);
    const double halfSupport = 0.5 * support;
    const std::int32_t padding = list.padding();
    const std::size_t lanes = list.lanes();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < real; ++i) {
        const auto l = list.of(i);
        start_[i] = list.offset(i);
        std::int32_t* out = items_.data() + start_[i];
        std::size_t kept = compactList(l, i, at, halfSupport, margin, out);
        // The neighbour list is padded to whole vectors: so is any subset of it, in its place.
        for (; kept % lanes != 0; ++kept) out[kept] = padding;
        count_[i] = std::int32_t(kept);
        x_[i] = at.x[i], y_[i] = at.y[i], z_[i] = at.z[i], h_[i] = at.h[i];
    }
    compacted_ = true;
    return true;
}

}  // namespace tyrelab::sph
