#pragma once
// Neighbour search by cell lists (docs/sph.md, "Neighbour search"). Every entry (particle or
// ghost) is binned in cubic cells at least one cutoff wide; the lists are half lists: particle
// i's list holds the entries j > i of its 27 surrounding cells closer than the cutoff (ghosts
// come after the particles, so every ghost neighbour is in it), in a fixed order (cells in
// order, entries by index within a cell). Each pair of particles is then visited once and
// gives both their contributions (PairSchedule.hpp). Lists are stored compressed (offsets +
// indices) and built in two parallel sweeps (count, then fill): no scatter, no lock. The
// cutoff is the largest kernel support plus a skin; the solver rebuilds when a particle moved
// half a skin.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace tyrelab::sph {

using Vec3 = Eigen::Vector3d;

// The solver's list padding: whole AVX-512 vectors of doubles (PairPasses.cpp).
constexpr std::size_t listLanes = 8;

// The cell grid over a set of points: cells at least `cellSize` wide, fewer than a few per
// point (a widely scattered set gets wider cells; the search stays correct).
class CellGrid {
public:
    CellGrid(std::span<const Vec3> points, double cellSize);
    std::int64_t cellOf(const Vec3& x) const;
    std::array<std::int64_t, 3> coordinates(const Vec3& x) const;
    std::int64_t index(std::int64_t i, std::int64_t j, std::int64_t k) const { return (k * dims_[1] + j) * dims_[0] + i; }
    std::int64_t cells() const { return dims_[0] * dims_[1] * dims_[2]; }
    const std::array<std::int64_t, 3>& dims() const { return dims_; }

private:
    Vec3 origin_;
    double size_;
    std::array<std::int64_t, 3> dims_;
};

// Stable order of points [begin, end) by cell (x fastest, then y, then z): the spatial sort
// that keeps neighbours close in memory.
std::vector<std::size_t> cellOrder(std::span<const Vec3> points, double cellSize);

class NeighbourList {
public:
    // Half lists of the first `real` points against all points of a larger index, within `cutoff`.
    // Each list is padded to a multiple of `pad` entries with the index points.size(), an entry
    // the pair loops keep out of reach (PairRecords.hpp): the vectorised loops then run whole
    // vectors only, with no scalar remainder.
    void build(std::span<const Vec3> points, std::size_t real, double cutoff, std::size_t pad = 1);

    std::span<const std::int32_t> of(std::size_t i) const
    {
        return {items_.data() + offsets_[i], items_.data() + offsets_[i + 1]};
    }
    std::int64_t offset(std::size_t i) const { return offsets_[i]; }  // where of(i) starts in all entries
    double cutoff() const { return cutoff_; }
    std::size_t pairs() const { return items_.size(); }
    std::size_t lanes() const { return pad_; }          // every list's length is a multiple of it
    std::int32_t padding() const { return padding_; }  // the padding entry, points.size()

private:
    double cutoff_ = 0.0;
    std::size_t pad_ = 1;
    std::int32_t padding_ = 0;
    std::vector<std::int64_t> offsets_;
    std::vector<std::int32_t> items_;
    std::vector<std::int64_t> cellStart_;
    std::vector<std::int32_t> cellItems_;
};

}  // namespace tyrelab::sph
