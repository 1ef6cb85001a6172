#pragma once
// The named shape parameters of the generated tyre: rim, bead, sidewall contour, crown, tread
// and grooves, bead filler, the carcass/belt stack's layer thicknesses. Every length is in m;
// parameters a size code fixes (rim width, bead height, crown width) default to fractions of
// the size's dimensions (docs/tyre.md lists them all with their defaults).
#include "TyreSize.hpp"

#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Parameters.hpp"

#include <vector>

namespace tyrelab::tyre {

struct TyreShape {
    double rimWidth = 0.0;          // between the rim flanges
    double beadHeight = 0.0;        // radial height of the carcass's end above the rim seat
    double beadInset = 0.0;         // lateral inset of the carcass's end from the flange
    double beadAngleDeg = 0.0;      // the carcass's lean at the bead from radial, inwards
    double maxWidthHeight = 0.0;    // height of the maximum section width, fraction of the section height
    double sidewallCurvature = 0.0; // tangent length of the sidewall curves, fraction of their chord
    double crownRadius = 0.0;       // transverse radius of the crown's mid-surface
    double crownWidth = 0.0;        // lateral width of the crown (belt) regions 10-14
    double shoulderLength = 0.0;    // meridional length of the shoulder region 9
    double treadDepth = 0.0;        // tread cap thickness (the groove depth)
    double treadBase = 0.0;         // tread base thickness (composite model; the layered model's is thicker
                                    // by the stack's outer half, so that both have the same outer surface)
    double shoulderTread = 0.0;     // tread thickness at the shoulder's outer end, fraction of the full tread
    std::vector<int> grooves;       // crown regions (9-14) whose cap is cut through, on each side
    double grooveWidth = 0.0;       // meridional width of a groove
    double beadFillerHeight = 0.0;  // meridional length of region 1, which carries the filler
    double beadFillerThickness = 0.0;
    // Carcass/belt stack: rubber layer thicknesses and cord ply thicknesses.
    double sidewallRubber = 0.0, crownCarcassRubber = 0.0, crownBeltRubber = 0.0;
    double sidewallCord = 0.0, crownCord = 0.0, beltCord = 0.0;
    double beltAngleDeg = 0.0;  // the belt plies' cord angle from the circumferential line (+ on top, - under)

    double sidewallStack() const { return 2.0 * sidewallRubber + 3.0 * sidewallCord; }
    double crownStack() const { return crownCarcassRubber + crownBeltRubber + crownCord + 2.0 * beltCord; }

    static ParamSet params();
    // From the validated "shape" object; InputError at the key of an impossible value.
    static TyreShape from(const ConfigNode& shape, const TyreSize& size);
};

}  // namespace tyrelab::tyre
