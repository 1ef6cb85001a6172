#pragma once
// What the rigid-road tests of the tyre share (docs/tyre.md): the keys "tyre", "pressure",
// "road", "mass_scaling_time_step", "tolerance", and the explicit.dynamics config they compose:
// the tyre's mesh, parts and rim, the road plane under it with Coulomb friction decaying from
// static to dynamic, and the inflation as a static step (dynamic relaxation) with the rim held.
// The tests run it through the registry (tyrelab::EngineRun) and read its history back.
#include "TyreMeshSource.hpp"

#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Parameters.hpp"

#include <string>
#include <vector>

namespace tyrelab::tyre {

// Adds the shared keys to a test's parameters.
void addTyreTestParams(ParamSet& p);

// Friction of a named road surface or of {"static", "dynamic", "decay"} (the contact's "friction").
json roadFriction(const ConfigNode& road);

// Clearance between the unloaded tread and the road plane of a test that only inflates [m]:
// inflation grows the tyre by millimetres, so the road waits below it.
constexpr double kRoadClearance = 0.015;

struct TyreTestConfig {
    json analysis;                     // the explicit.dynamics "analysis" object, steps to be added after "inflate"
    std::vector<std::string> plugins;  // what it needs
};

// The engine config of a test on `source`, the road plane `roadDepth` below the axle: its
// first step inflates.
TyreTestConfig tyreTestConfig(const TyreMeshSource& source, const json& tyreKeys, const ConfigNode& test,
                              double roadDepth);

// The inflation pressure load of the steps after inflation (constant).
json inflationLoad(double pressure);

}  // namespace tyrelab::tyre
