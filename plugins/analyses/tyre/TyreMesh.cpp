#include "TyreMesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace tyrelab::tyre {

namespace {

using fe::CellTopology;

constexpr int kStations = 2 * kRegions + 1;  // global stations i = 0 (left bead) ... 28 (right bead)
constexpr int kCentre = kRegions;
// Regions 9-14 (and the tread) are refined: stations 8 ... 20, segments 8 ... 19.
constexpr int kFirstRefined = kCentre - 6, kLastRefined = kCentre + 6;

bool refinedStation(int i) { return i >= kFirstRefined && i <= kLastRefined; }
bool refinedSegment(int i) { return i >= kFirstRefined && i + 1 <= kLastRefined; }
// Region (1-14) of the segment between stations i and i + 1.
int regionOf(int i) { return i < kCentre ? i + 1 : 2 * kRegions - i; }

// Node rows through the thickness, each an offset along the meridian normal.
enum Row { Inner, Middle, Outer, TreadCapBase, TreadTop, FillerMiddle, FillerTop, kRows };

class Builder {
public:
    Builder(fe::Mesh& mesh, int coarse, int refined) : mesh_(mesh), coarse_(coarse), refined_(refined) {}

    int sectorsAt(int i) const { return refinedStation(i) ? refined_ : coarse_; }

    void addRing(int row, int i, const MeridianPoint& p, double offset)
    {
        const int n = sectorsAt(i);
        ring_[{row, i}] = static_cast<std::int32_t>(mesh_.nodeCount());
        const double y = p.y + offset * p.ny, r = p.r + offset * p.nr;
        for (int j = 0; j < n; ++j) {
            const double t = 2.0 * std::numbers::pi * j / n;
            mesh_.addNode(static_cast<std::int64_t>(mesh_.nodeCount()) + 1, r * std::sin(t), y, -r * std::cos(t));
        }
    }
    bool hasRing(int row, int i) const { return ring_.count({row, i}) != 0; }

    // Node of `row` at station i, sector j of a segment that is refined or not.
    std::int32_t node(int row, int i, int j, bool refinedSeg) const
    {
        const int n = sectorsAt(i);
        const int jj = (refinedStation(i) && !refinedSeg) ? j * (refined_ / coarse_) : j;
        return ring_.at({row, i}) + static_cast<std::int32_t>(((jj % n) + n) % n);
    }

    // Elements of `part` (block and element set of that name), also in `region` (0: none).
    fe::ElementRef add(const std::string& part, CellTopology topology, std::initializer_list<std::int32_t> nodes,
                       int region)
    {
        auto it = blocks_.find(part);
        if (it == blocks_.end()) {
            it = blocks_.emplace(part, static_cast<std::int32_t>(mesh_.blocks.size())).first;
            fe::ElementBlock b;
            b.name = part;
            b.topology = topology;
            mesh_.blocks.push_back(std::move(b));
        }
        fe::ElementBlock& b = mesh_.blocks[it->second];
        b.connectivity.insert(b.connectivity.end(), nodes);
        b.ids.push_back(++elements_);
        const fe::ElementRef ref{it->second, static_cast<std::int32_t>(b.size() - 1)};
        mesh_.elementSets[part].push_back(ref);
        if (region > 0) mesh_.elementSets[regionSetName(region)].push_back(ref);
        return ref;
    }

    // Shell at `row` over segment i, sector j: node 1 -> 2 along the circumference, normal into the cavity.
    fe::ElementRef shell(const std::string& part, int row, int i, int j, int region)
    {
        const bool f = refinedSegment(i);
        return add(part, CellTopology::Quad4,
                   {node(row, i, j, f), node(row, i, j + 1, f), node(row, i + 1, j + 1, f), node(row, i + 1, j, f)},
                   region);
    }
    // Hexahedron between rows lo (nodes 1-4) and hi (5-8) over segment i, sector j; positive Jacobian.
    fe::ElementRef hex(const std::string& part, int lo, int hi, int i, int j, int region)
    {
        const bool f = refinedSegment(i);
        return add(part, CellTopology::Hex8,
                   {node(lo, i, j, f), node(lo, i + 1, j, f), node(lo, i + 1, j + 1, f), node(lo, i, j + 1, f),
                    node(hi, i, j, f), node(hi, i + 1, j, f), node(hi, i + 1, j + 1, f), node(hi, i, j + 1, f)},
                   region);
    }

private:
    fe::Mesh& mesh_;
    int coarse_, refined_;
    std::map<std::pair<int, int>, std::int32_t> ring_;
    std::map<std::string, std::int32_t> blocks_;
    std::int64_t elements_ = 0;
};

// Station i of the full section (mirrored from the right half).
MeridianPoint stationAt(const TyreContour& contour, int i)
{
    MeridianPoint p = contour.stations()[std::abs(i - kCentre)];
    if (i < kCentre) {
        p.y = -p.y;
        p.ny = -p.ny;
    }
    return p;
}

}  // namespace

std::string regionSetName(int region) { return std::string("region_") + (region < 10 ? "0" : "") + std::to_string(region); }

std::vector<char> tyreNodeMask(const fe::Mesh& mesh)
{
    std::vector<char> tyre(mesh.nodeCount(), 0);
    for (const auto& blk : mesh.blocks)
        if (blk.name != kRimPart)
            for (std::int32_t n : blk.connectivity) tyre[n] = 1;
    return tyre;
}

bool hasCap(const TyreShape& shape, int region)
{
    return std::find(shape.grooves.begin(), shape.grooves.end(), region) == shape.grooves.end();
}

double sidewallFaceOffset(TyreModel model, const TyreShape& shape)
{
    return model == TyreModel::Simplified ? 0.5 * shape.sidewallStack() : 0.5 * shape.sidewallCord;
}

double rimThickness(const TyreSize& size, const TyreShape& shape, const TyreMeshOptions& o)
{
    const double r = size.rimRadius();
    return r - std::sqrt(r * r - o.rimMass / (o.rimDensity * std::numbers::pi * shape.rimWidth));
}

fe::Mesh buildTyreMesh(const TyreSize& size, const TyreShape& s, const TyreContour& contour, const TyreMeshOptions& o)
{
    fe::Mesh mesh;
    Builder b(mesh, o.sectors, o.refinedSectors);
    const bool full = o.model == TyreModel::Comprehensive;
    auto crownRegion = [](int region) { return region >= 10; };
    // Offsets of the stack's inner and outer node surfaces from the mid-surface at station i: the
    // rubber layers of the regions on either side, averaged where two regions meet.
    auto layer = [&](int i, bool outer) {
        double sum = 0.0;
        int count = 0;
        for (int seg : {i - 1, i}) {
            if (seg < 0 || seg >= kStations - 1) continue;
            const bool crown = crownRegion(regionOf(seg));
            sum += crown ? (outer ? s.crownBeltRubber : s.crownCarcassRubber) : s.sidewallRubber;
            ++count;
        }
        return sum / count;
    };
    const double treadTop = 0.5 * s.crownStack() + s.treadBase + s.treadDepth;
    const double fillerTop = 0.5 * s.sidewallStack() + s.beadFillerThickness;
    const int base = full ? Outer : Inner;  // the row the tread and the fillers stand on
    for (int i = 0; i < kStations; ++i) {
        const MeridianPoint p = stationAt(contour, i);
        const double baseOffset = full ? layer(i, true) : 0.0;  // of the row the tread and fillers stand on
        if (full) {
            b.addRing(Inner, i, p, -layer(i, false));
            b.addRing(Middle, i, p, 0.0);
            b.addRing(Outer, i, p, layer(i, true));
        } else {
            b.addRing(Inner, i, p, 0.0);
        }
        if (refinedStation(i)) {
            // Full over the crown, tapering to shoulder_tread over the shoulder.
            const double f = (i == kFirstRefined || i == kLastRefined) ? s.shoulderTread : 1.0;
            b.addRing(TreadCapBase, i, p, baseOffset + f * (treadTop - s.treadDepth - baseOffset));
            b.addRing(TreadTop, i, p, baseOffset + f * (treadTop - baseOffset));
        }
        if (i <= 1 || i >= kStations - 2) {
            b.addRing(FillerMiddle, i, p, 0.5 * (baseOffset + fillerTop));
            b.addRing(FillerTop, i, p, fillerTop);
        }
    }

    // The refined nodes of the seam rings between two coarse ones: on the chord, tied to them.
    const int ratio = o.refinedSectors / o.sectors;
    if (ratio > 1)
        for (int i : {kFirstRefined, kLastRefined})
            for (int row : {Inner, Middle, Outer}) {
                if (!b.hasRing(row, i)) continue;
                for (int j = 0; j < o.refinedSectors; ++j) {
                    if (j % ratio == 0) continue;
                    const int j0 = j - j % ratio;
                    const double t = double(j % ratio) / ratio;
                    fe::NodeTie tie;
                    tie.node = b.node(row, i, j, true);
                    tie.masters = {b.node(row, i, j0, true), b.node(row, i, j0 + ratio, true), -1, -1};
                    tie.weights = {1.0 - t, t, 0.0, 0.0};
                    tie.count = 2;
                    for (int k = 0; k < 3; ++k)
                        mesh.coordinates[3 * tie.node + k] = (1.0 - t) * mesh.coordinates[3 * tie.masters[0] + k] +
                                                             t * mesh.coordinates[3 * tie.masters[1] + k];
                    mesh.ties.push_back(tie);
                }
            }

    auto& inner = mesh.faceSets["inner_surface"];
    auto& tread = mesh.faceSets["tread"];
    for (int i = 0; i + 1 < kStations; ++i) {
        const int region = regionOf(i);
        const bool crown = crownRegion(region);
        const int n = refinedSegment(i) ? o.refinedSectors : o.sectors;
        for (int j = 0; j < n; ++j) {
            if (full) {
                const auto ref = b.hex("carcass_rubber", Inner, Middle, i, j, region);
                inner.push_back({ref.block, ref.element, 0});
                b.hex(crown ? "belt_rubber" : "carcass_rubber", Middle, Outer, i, j, region);
                b.shell(crown ? "crown_cords" : "sidewall_cords", Inner, i, j, region);
                b.shell(crown ? "belt_minus" : "sidewall_cords", Middle, i, j, region);
                b.shell(crown ? "belt_plus" : "sidewall_cords", Outer, i, j, region);
            } else {
                const auto ref = b.shell(crown ? "crown_laminate" : "sidewall_laminate", Inner, i, j, region);
                inner.push_back({ref.block, ref.element, 0});
            }
            if (region >= 9) {
                const bool shoulder = region == 9;
                const auto baseRef = b.hex(shoulder ? "tread_base_1" : "tread_base", base, TreadCapBase, i, j, 0);
                if (!hasCap(s, region)) {
                    tread.push_back({baseRef.block, baseRef.element, 1});
                } else {
                    const auto cap = b.hex(shoulder ? "tread_cap_1" : "tread_cap", TreadCapBase, TreadTop, i, j, 0);
                    tread.push_back({cap.block, cap.element, 1});
                }
            }
            if (region == 1) {
                b.hex("bead_filler_1", base, FillerMiddle, i, j, 0);
                b.hex("bead_filler", FillerMiddle, FillerTop, i, j, 0);
            }
        }
    }

    // The rim: a steel barrel of the rim width under the beads, thick enough for its mass.
    auto& rim = mesh.nodeSets["rim"];
    for (int i : {0, kStations - 1})
        for (int row = 0; row < kRows; ++row)
            if (b.hasRing(row, i))
                for (int j = 0; j < o.sectors; ++j) rim.push_back(b.node(row, i, j, false));
    const double t = rimThickness(size, s, o);
    constexpr int lateral = 4;
    const std::int32_t first = static_cast<std::int32_t>(mesh.nodeCount());
    auto rimNode = [&](int radial, int l, int j) {
        return first + static_cast<std::int32_t>((radial * (lateral + 1) + l) * o.sectors + ((j % o.sectors) + o.sectors) % o.sectors);
    };
    for (int radial = 0; radial < 2; ++radial)
        for (int l = 0; l <= lateral; ++l)
            for (int j = 0; j < o.sectors; ++j) {
                const double r = size.rimRadius() - t * (1 - radial), y = s.rimWidth * (double(l) / lateral - 0.5);
                const double th = 2.0 * std::numbers::pi * j / o.sectors;
                rim.push_back(mesh.addNode(static_cast<std::int64_t>(mesh.nodeCount()) + 1, r * std::sin(th), y,
                                           -r * std::cos(th)));
            }
    for (int l = 0; l < lateral; ++l)
        for (int j = 0; j < o.sectors; ++j)
            b.add(kRimPart, CellTopology::Hex8,
                  {rimNode(0, l, j), rimNode(0, l + 1, j), rimNode(0, l + 1, j + 1), rimNode(0, l, j + 1),
                   rimNode(1, l, j), rimNode(1, l + 1, j), rimNode(1, l + 1, j + 1), rimNode(1, l, j + 1)},
                  0);
    std::sort(rim.begin(), rim.end());

    // Probes for the tests' histories: the tread's centre line at the contact point (theta = 0)
    // and opposite it, and the sidewall's outermost node at the widest station on either side,
    // ahead of the axle (theta = 90 deg), clear of the footprint.
    const int top = b.hasRing(TreadTop, kCentre) ? TreadTop : base;
    mesh.nodeSets["probe_crown_bottom"] = {b.node(top, kCentre, 0, true)};
    mesh.nodeSets["probe_crown_top"] = {b.node(top, kCentre, o.refinedSectors / 2, true)};
    int widest = kCentre;
    for (int i = kCentre; i < kStations; ++i)
        if (stationAt(contour, i).y > stationAt(contour, widest).y) widest = i;
    const int side = full ? Outer : Inner;
    const int quarter = b.sectorsAt(widest) / 4;
    mesh.nodeSets["probe_side_right"] = {b.node(side, widest, quarter, refinedStation(widest))};
    mesh.nodeSets["probe_side_left"] = {b.node(side, kStations - 1 - widest, quarter, refinedStation(widest))};
    return mesh;
}

}  // namespace tyrelab::tyre
