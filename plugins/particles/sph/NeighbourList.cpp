#include "NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tyrelab::sph {

CellGrid::CellGrid(std::span<const Vec3> points, double cellSize)
{
    Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
    if (!points.empty()) {
        lo = hi = points[0];
        for (const Vec3& p : points) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    }
    origin_ = lo;
    size_ = cellSize;
    // A splash can spread a few particles far: cap the grid at ~8 cells per point.
    const double limit = 8.0 * double(points.size()) + 64.0;
    for (;;) {
        for (int k = 0; k < 3; ++k) dims_[k] = std::int64_t(std::floor((hi[k] - lo[k]) / size_)) + 1;
        if (double(dims_[0]) * double(dims_[1]) * double(dims_[2]) <= limit) break;
        size_ *= 1.5;
    }
}

std::array<std::int64_t, 3> CellGrid::coordinates(const Vec3& x) const
{
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[k] = std::clamp<std::int64_t>(std::int64_t(std::floor((x[k] - origin_[k]) / size_)), 0, dims_[k] - 1);
    return c;
}

std::int64_t CellGrid::cellOf(const Vec3& x) const
{
    const auto c = coordinates(x);
    return index(c[0], c[1], c[2]);
}

namespace {

// Stable counting sort of keys in [0, count): returns the start of each key's run
// (count + 1 entries) and fills `order` with the indices grouped by key.
template <class Index>
std::vector<std::int64_t> countingSort(const std::vector<std::int64_t>& keys, std::int64_t count, std::vector<Index>& order)
{
    std::vector<std::int64_t> start(std::size_t(count) + 1, 0);
    for (std::int64_t k : keys) ++start[std::size_t(k) + 1];
    for (std::int64_t c = 0; c < count; ++c) start[std::size_t(c) + 1] += start[std::size_t(c)];
    std::vector<std::int64_t> next(start.begin(), start.end() - 1);
    order.resize(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) order[std::size_t(next[std::size_t(keys[i])]++)] = Index(i);
    return start;
}

}  // namespace

std::vector<std::size_t> cellOrder(std::span<const Vec3> points, double cellSize)
{
    const CellGrid grid(points, cellSize);
    std::vector<std::int64_t> keys(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) keys[i] = grid.cellOf(points[i]);
    std::vector<std::size_t> order;
    countingSort(keys, grid.cells(), order);
    return order;
}

void NeighbourList::build(std::span<const Vec3> points, std::size_t real, double cutoff, std::size_t pad)
{
    if (points.size() >= std::size_t(INT32_MAX)) throw std::length_error("more than 2^31 SPH particles");
    cutoff_ = cutoff;
    pad_ = pad;
    padding_ = std::int32_t(points.size());
    const CellGrid grid(points, cutoff);
    std::vector<std::int64_t> keys(points.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < points.size(); ++i) keys[i] = grid.cellOf(points[i]);
    cellStart_ = countingSort(keys, grid.cells(), cellItems_);

    const double cutoff2 = cutoff * cutoff;
    const auto& dims = grid.dims();
    // Visits the entries j > i of the 27 cells around particle i closer than the cutoff.
    auto visit = [&](std::size_t i, auto&& take) {
        const auto c = grid.coordinates(points[i]);
        for (std::int64_t k = std::max<std::int64_t>(c[2] - 1, 0); k <= std::min(c[2] + 1, dims[2] - 1); ++k)
            for (std::int64_t j = std::max<std::int64_t>(c[1] - 1, 0); j <= std::min(c[1] + 1, dims[1] - 1); ++j) {
                const std::int64_t row = grid.index(0, j, k);
                const std::int64_t i0 = std::max<std::int64_t>(c[0] - 1, 0), i1 = std::min(c[0] + 1, dims[0] - 1);
                // Cells i0..i1 of a row are contiguous in the sorted items.
                for (std::int64_t e = cellStart_[std::size_t(row + i0)]; e < cellStart_[std::size_t(row + i1 + 1)]; ++e) {
                    const std::int32_t n = cellItems_[std::size_t(e)];
                    if (std::size_t(n) > i && (points[std::size_t(n)] - points[i]).squaredNorm() < cutoff2) take(n);
                }
            }
    };
    offsets_.assign(real + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < real; ++i) {
        std::int64_t count = 0;
        visit(i, [&](std::int32_t) { ++count; });
        offsets_[i + 1] = (count + std::int64_t(pad) - 1) / std::int64_t(pad) * std::int64_t(pad);
    }
    for (std::size_t i = 0; i < real; ++i) offsets_[i + 1] += offsets_[i];
    items_.resize(std::size_t(offsets_[real]));
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < real; ++i) {
        std::int64_t at = offsets_[i];
        visit(i, [&](std::int32_t n) { items_[std::size_t(at++)] = n; });
        std::fill(items_.begin() + at, items_.begin() + offsets_[i + 1], padding_);
    }
}

}  // namespace tyrelab::sph
