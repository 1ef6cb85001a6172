#pragma once
// The meridian of the carcass/belt stack's mid-surface (the layered model's shell surface),
// right half, from the crown centre to the bead, in the (y, r) plane (y lateral, r radial from
// the axle). Three pieces, tangent-continuous:
//   crown   a circular arc of the crown radius, apex at r_c = R_o - tread - half the crown stack;
//   upper   a cubic Hermite curve from the crown edge to the maximum width point, where the
//           tangent is radial (y_m = W/2 - half the sidewall stack, r_m at max_width_height);
//   lower   a cubic Hermite curve from there to the bead point (rim width / 2 - inset,
//           R_rim + bead height), arriving at the bead angle.
// The Hermite tangents are the chord times the sidewall curvature. The meridian is divided at
// the 15 stations q = 0 (centre) ... 14 (bead) that bound the regions 14 ... 1: five crown
// regions over the arc (grooves have the groove width, the others share the rest), the shoulder
// region 9, regions 8 ... 2 in equal lengths, and region 1 of the bead-filler height.
#include "TyreShape.hpp"
#include "TyreSize.hpp"

#include <array>

namespace tyrelab::tyre {

struct MeridianPoint {
    double y = 0.0, r = 0.0;    // position [m]
    double ny = 0.0, nr = 0.0;  // unit normal, away from the cavity
};

constexpr int kRegions = 14;  // per side: sidewall 1-9, crown 10-14

class TyreContour {
public:
    // Throws std::invalid_argument when the parameters give no valid contour.
    TyreContour(const TyreSize& size, const TyreShape& shape);
    // Station q bounds region 14 - q (inside) and 15 - q (outside); q = 0 the centre, 14 the bead.
    const std::array<MeridianPoint, kRegions + 1>& stations() const { return stations_; }
    double length() const { return length_; }  // meridian length, centre to bead

private:
    std::array<MeridianPoint, kRegions + 1> stations_{};
    double length_ = 0.0;
};

}  // namespace tyrelab::tyre
