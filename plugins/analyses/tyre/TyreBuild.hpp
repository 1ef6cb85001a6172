#pragma once
// Analysis "tyre.build": generates the tyre and writes it without running anything: tyre.vtu
// (regions, parts and ties as cell and point data), model.json (the explicit.dynamics "mesh",
// "parts" and "rigid_bodies" of the model, a config a user can complete and run) and
// summary.json (counts by element type, part and region, masses of tyre and rim, free edges,
// element checks, outer radius and section width).
#include "TyreMeshSource.hpp"

#include "tyrelab/Analysis.hpp"
#include "tyrelab/Registry.hpp"

namespace tyrelab::tyre {

class TyreBuild : public Analysis {
public:
    TyreBuild(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();

private:
    json tyreConfig_;
    TyreMeshSource source_;
};

// Mass of each part of the model [kg]: density x volume of its solids, and the plies' density x
// thickness x area of its shells, the densities from the materials the registry makes.
json partMasses(const fe::Mesh& mesh, const json& parts, const Registry& registry, const std::string& source);

}  // namespace tyrelab::tyre
