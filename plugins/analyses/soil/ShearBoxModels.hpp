#pragma once
// The engine configs of soil.shear_box (soil.md, virtual test 3): the same half model of the
// split box by FE (explicit.dynamics) and by SPH (sph.dynamics). Both name the lower frame's
// parts alike, so one reader takes the shear force and displacement from either history.
#include "tyrelab/ConfigNode.hpp"

#include <array>
#include <string>
#include <vector>

namespace tyrelab::soiltest {

struct ShearBoxSetup {
    double length, width, height;      // soil block of the half model [m]
    double normalPressure;             // on the top plate [Pa]
    double shearDisplacement;          // travel of the lower frame [m]
    double duration;                   // of each phase, consolidation and shear [s]
    double f1, dampingFraction;        // damping: fraction of critical at f1 [Hz]
    long long points;                  // history rows per phase
    double density;                    // soil reference density (SPH plate mass) [kg/m^3]
    json material;
    bool constantArea = false;         // SPH: lower half longer by the travel, under fixed flanges
};

// The lower frame (end walls below the split and the floor) is moved by "zmin.ux[m]", its travel.
// FE: node sets; SPH: rigid bodies, named alike.
inline constexpr std::array<const char*, 3> lowerFrame = {"lower_xmin", "lower_xmax", "zmin"};
inline constexpr const char* frameTravel = "zmin.ux[m]";

// An engine config of the box and the parts of its fixed half (upper end walls, top plate, SPH
// flanges) whose x forces sum to the shear plane's: the fixed half is at rest, so neither its
// inertia nor the mass-weighted damping enters its x-equilibrium, which both do on the moving
// half (the damping force alpha M v of a lower half moving at v; as a laboratory box weighs
// the shear force on its fixed half).
struct ShearBoxModel {
    json analysis;
    std::vector<std::string> fixedHalf;  // parts whose "<part>.fx[N]" history columns sum to the shear force
};

// FE: one-point hexahedra; the top plate is a rigid body of the top nodes, free only in z.
ShearBoxModel feShearBox(const ShearBoxSetup& box, const std::vector<double>& divisions);

// SPH: a particle lattice of `spacing` between two symmetry planes; frames and plate are rigid bodies.
// With `constantArea` the lower half starts the travel (whole spacings) behind the upper one and
// fixed, frictionless flanges of the upper frame cover its top beyond the upper half, so the
// shear plane keeps the cross-section L x W over the whole travel (a constant-area box).
ShearBoxModel sphShearBox(const ShearBoxSetup& box, double spacing);

}  // namespace tyrelab::soiltest
