#pragma once
// The model an explicit run integrates, built from the "analysis" object of a config: the
// mesh (from a mesh source), parts (an element set with one material and one element
// formulation each; the engine's blocks), curves, initial velocities, output requests, and
// the steps (as the steps of a CalculiX/Abaqus deck: each a duration with the constraints,
// loads and damping active in it, dynamic or static). A config without "steps" is one step;
// one without "parts" (or "rigid_bodies") takes those its mesh source proposes
// (MeshSource::defaultModel). Everything is checked here, before a time step is taken, with
// messages naming the JSON path.
#include "ExtractionRequest.hpp"
#include "RigidBody.hpp"

#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Material.hpp"
#include "tyrelab/Parameters.hpp"
#include "tyrelab/Registry.hpp"
#include "tyrelab/fe/Contact.hpp"
#include "tyrelab/fe/ElementAssembly.hpp"
#include "tyrelab/fe/ElementFormulation.hpp"
#include "tyrelab/fe/LoadCurve.hpp"
#include "tyrelab/fe/Mesh.hpp"

#include <array>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tyrelab::fe {

struct Part {
    std::string name;
    ElementBlock block;
    std::shared_ptr<const Material> material;
    std::shared_ptr<const ElementFormulation> formulation;
    std::optional<ElementAssembly> assembly;
    // The formulation eigen analyses use for this part (its fully integrated variant; empty:
    // the part's own).
    std::shared_ptr<const ElementFormulation> eigenFormulation;
    bool rigid = false;  // its elements give mass only; its nodes move with a rigid body
};

// Prescribed motion of some components of a node set: fixed, or velocity/displacement scaled
// by a curve (value x curve(t)). Components 0-2 are the translations, 3-5 the rotations about
// x, y, z of nodes with rotational degrees of freedom (shells): fixed or velocity [rad/s] only.
struct Constraint {
    enum class Kind { Fixed, Velocity, Displacement };
    std::string set;
    std::vector<std::int32_t> nodes;
    std::array<bool, 6> components{true, true, true, false, false, false};
    Kind kind = Kind::Fixed;
    double value = 0.0;
    const LoadCurve* curve = nullptr;
};

// A force per node [N] (nodal_force), or a moment per node [N m] (nodal_moment, on nodes
// with rotational degrees of freedom).
struct NodalForce {
    std::vector<std::int32_t> nodes;
    std::array<double, 3> force{};
    const LoadCurve* curve = nullptr;
};

// Follower pressure (positive pushes into the element, i.e. against the outward normal), on
// quadrilateral faces given by their four nodes in outward order.
struct PressureLoad {
    std::vector<std::array<std::int32_t, 4>> faces;
    double value = 0.0;  // [Pa]
    const LoadCurve* curve = nullptr;
};

struct Gravity {
    std::array<double, 3> acceleration{};
    const LoadCurve* curve = nullptr;
};

// Damping until `until` (the last stage has until = +inf): mass-proportional with alpha
// [1/s], or dynamic relaxation: velocities scaled by relaxationFactor (< 1) every step, which
// settles a static state without knowing a frequency (0 = not relaxing).
struct DampingStage {
    double until;
    double alpha;
    double relaxationFactor = 0.0;
};

// A static step: equilibrium at the end of the step, reached by adaptive dynamic relaxation.
// The curves are evaluated at a pseudo step time that ramps from 0 to the duration over
// `rampIterations` time steps; the step ends when the relative residual and the estimated
// distance to equilibrium are both below `tolerance`.
//
// With the Newton solver (StaticNewton.hpp) the step is solved instead by load increments of
// Newton iterations with a line search: `increments` equal increments to start with, each cut
// back by 4 (up to `maxCutbacks` times in a row) when Newton fails and grown by 1.5 after an
// easy one; converged when the residual is below `tolerance` of the loads and reactions.
struct StaticControl {
    enum class Solver { DynamicRelaxation, Newton };
    double tolerance = 1e-6;
    long long rampIterations = 500;
    long long maxIterations = 2000000;
    Solver solver = Solver::DynamicRelaxation;
    int increments = 1;
    int maxCutbacks = 8;
    int newtonIterations = 25;
};

// One step. Curves are evaluated in step time (0 at the step's start); displacement values
// are total displacements from the reference configuration.
struct Step {
    std::string name;
    double duration = 0.0;
    std::vector<Constraint> constraints;
    std::vector<NodalForce> nodalForces;
    std::vector<NodalForce> nodalMoments;
    std::vector<PressureLoad> pressures;
    std::vector<Gravity> gravity;
    std::vector<RigidConstraint> rigidConstraints;
    std::vector<RigidLoad> rigidLoads;
    std::vector<DampingStage> damping;  // "until" in step time
    std::optional<StaticControl> equilibrium;
    double maxTimeIncrement = std::numeric_limits<double>::infinity();
    // A frequency step (duration 0): the modes of the state the previous step left, under this
    // step's constraints; the state is not changed (a perturbation step).
    std::optional<ExtractionRequest> frequency;
    // Eigen extractions at instants of a dynamic step, in order of their step time `at`.
    std::vector<ExtractionRequest> extractions;

    const DampingStage* stageAt(double stepTime) const;
};

// A contact of the model (plugin "contact", docs/contact.md), active through all the steps.
struct ContactEntry {
    std::string name;
    std::shared_ptr<Contact> contact;
};

struct HistoryRequest {
    std::string set;
    std::vector<std::int32_t> nodes;
};

struct ExplicitModel {
    Mesh mesh;
    std::vector<Part> parts;
    std::map<std::string, LoadCurve> curves;
    std::vector<std::pair<std::vector<std::int32_t>, std::array<double, 3>>> initialVelocities;
    std::vector<RigidBody> rigidBodies;
    std::vector<ContactEntry> contacts;
    std::vector<Step> steps;
    double safety = 0.9;
    double massScalingTimeStep = 0.0;  // target time step of selective mass scaling (0: none)
    long long maxSteps = 0;
    double historyInterval = 0.0;
    double fieldInterval = 0.0;
    std::vector<HistoryRequest> histories;  // mean displacement and summed reaction per node set
    // Per node: 1 if it carries rotational degrees of freedom (it belongs to a part whose
    // formulation has 6 dofs per node, a shell); empty when no part has.
    std::vector<char> rotationalNodes;
    bool hasRotations() const { return !rotationalNodes.empty(); }
    // Per node: 1 if the mesh ties it to master nodes (Mesh::ties); empty when it ties none.
    std::vector<char> tiedNodes;
    bool isTied(std::size_t node) const { return !tiedNodes.empty() && tiedNodes[node]; }

    static ExplicitModel build(const ConfigNode& analysis, const Registry& registry);
    // Declarations of "parts" and "rigid_bodies": the analysis' parameters, and the same checks
    // (and defaults) for what a mesh source proposes.
    static void addPartParams(ParamSet& p);
    double endTime() const;  // sum of the step durations
};

}  // namespace tyrelab::fe
