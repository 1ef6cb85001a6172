#pragma once
// The tyre's cross-section revolved about the axle (y; x forward, z up, the contact centre at
// theta = 0 under the axle) into a finite-element mesh, for the two models of docs/tyre.md:
//
//   comprehensive  three node surfaces through the carcass/belt stack: two layers
//                  of rubber-matrix hexahedra between them and a cord shell on each surface
//                  (sidewall: radial cords on all three; crown: radial under, -22 deg in the
//                  middle, +22 deg on top), sharing nodes;
//   simplified     one layered composite shell per region on the stack's mid-surface;
//
// and, in both, the tread (base and cap, the cap cut by the grooves) over regions 9-14, the bead
// filler over region 1 (two layers), and the rim's steel barrel (a rigid part).
//
// Regions 1-8 are revolved in `sectors` equal increments, regions 9-14 and the tread in
// `refined` (a multiple of sectors). On the ring between regions 8 and 9 the refined nodes
// between two coarse ones are tied to them (fe::NodeTie, linear weights) and placed on the
// chord between them, so no gap opens. Thin solids have nodes 1-4 on the inner face and 5-8 on
// the outer (thick-shell order); shells have node 1 -> 2 along the circumference (material x,
// so cord angles are measured from the circumferential line) and their normal into the cavity.
//
// Sets: element sets per part (the names of the model's parts) and per region (region_01 ...
// region_14: the stack elements of that region, both sides); node set "rim" (the rim barrel and
// the tyre's bead nodes, which move with it); face sets "inner_surface" (the cavity wall, for the
// inflation pressure) and "tread" (the tread's outer faces and the groove bottoms, for contact);
// single-node probes "probe_crown_bottom" / "probe_crown_top" (tread centre at theta = 0 and
// 180 deg) and "probe_side_left" / "probe_side_right" (outermost sidewall node at the widest
// station, theta = 90 deg).
#include "TyreContour.hpp"
#include "TyreShape.hpp"
#include "TyreSize.hpp"

#include "tyrelab/fe/Mesh.hpp"

#include <string>
#include <vector>

namespace tyrelab::tyre {

enum class TyreModel { Comprehensive, Simplified };

struct TyreMeshOptions {
    TyreModel model = TyreModel::Simplified;
    int sectors = 96;
    int refinedSectors = 192;
    double rimMass = 32.0;        // [kg]
    double rimDensity = 7860.0;   // [kg/m^3]
};

// The element set of a region 1-14: "region_01" ... "region_14".
std::string regionSetName(int region);

// The block of the rim's own elements; every other block is the tyre's.
inline constexpr const char* kRimPart = "rim";
// Per node: 1 if an element of the tyre (not of the rim) uses it.
std::vector<char> tyreNodeMask(const fe::Mesh& mesh);

// Whether the tread of a region (9-14) has its cap (no groove cuts it).
bool hasCap(const TyreShape& shape, int region);

// Distance from the outermost sidewall nodes to the sidewall's outer face: half the layered
// shell's stack, or half the outer cord shell.
double sidewallFaceOffset(TyreModel model, const TyreShape& shape);

fe::Mesh buildTyreMesh(const TyreSize& size, const TyreShape& shape, const TyreContour& contour,
                       const TyreMeshOptions& options);

// The rim barrel's radial thickness that gives its mass (NaN when the mass does not fit inside
// the rim radius).
double rimThickness(const TyreSize& size, const TyreShape& shape, const TyreMeshOptions& options);

}  // namespace tyrelab::tyre
