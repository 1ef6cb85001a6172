#pragma once
// The explicit.dynamics parts of a generated tyre (materials, element formulations, sections)
// and its rim as a rigid body, as config JSON — what the "tyre" mesh source proposes to any
// explicit config (fe::MeshSource::defaultModel) and what the tyre.* tests run.
//
// Materials (docs/tyre.md): rubber matrix layers isotropic elastic; cord plies orthotropic from
// their constituents by the composite plugin's micromechanics (never typed-in constants); tread
// and bead fillers Mooney-Rivlin; the rim steel (rigid: mass and inertia only).
#include "TyreMesh.hpp"
#include "TyreShape.hpp"

#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Parameters.hpp"

namespace tyrelab::tyre {

// The "materials" object: every constituent and compound with its published default.
ParamSet tyreMaterialParams();
// The "formulations" object: element formulations of the matrix, cord shells, laminate shells and solids.
ParamSet tyreFormulationParams();

// {"parts": [...], "rigid_bodies": [...]} from the validated "materials" and "formulations" objects.
json tyreParts(TyreModel model, const TyreShape& shape, const json& materials, const json& formulations);

// The plugins the parts' components come from (for configs that run the tyre).
std::vector<std::string> tyrePartPlugins();

}  // namespace tyrelab::tyre
