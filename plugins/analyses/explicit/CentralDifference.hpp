#pragma once
// Central-difference time integration with lumped mass (the explicit scheme of LS-DYNA-type
// codes): a_n = M^-1 (f_ext - f_int), v_(n+1/2) = v_(n-1/2) + dt a_n (with mass-proportional
// damping applied implicitly in v), x_(n+1) = x_n + dt v_(n+1/2). The stable time step is the
// smallest element time step times the safety factor, recomputed every step as the mesh
// deforms. Energies (kinetic, internal, hourglass, damping, external work) are integrated
// with the trapezoidal rule and their balance is reported.
#include "ExplicitModel.hpp"
#include "ModalExtraction.hpp"

#include "tyrelab/Log.hpp"

#include <functional>
#include <iosfwd>
#include <vector>

namespace tyrelab::fe {

struct Energies {
    double kinetic = 0.0, internal = 0.0, hourglass = 0.0, damping = 0.0, external = 0.0;
    double initialKinetic = 0.0;
    // Energy the contact interfaces took in (stored in their penalty springs and dissipated),
    // and the dissipated part of it (friction and contact damping).
    double contact = 0.0, contactDissipation = 0.0;
    // (kinetic + internal + damping + contact - external - initial kinetic) / largest of the terms.
    double balanceError() const;
};

struct SolverState {
    double time = 0.0;
    long long step = 0;
    double dt = 0.0;
    // 3 per node (mass: 1 per node). A node the mesh ties to masters has neither mass nor force
    // (its masters carry them) and its masters' weighted velocity.
    std::vector<double> x, v, u, fInt, fExt, reaction, mass;
    std::vector<fe::ElementBlockState> blocks;                 // per part
    std::vector<RigidBodyState> rigid;                         // per rigid body
    std::vector<double> fContact;                              // contact forces (part of fExt), 3 per node
    // Rotational degrees of freedom of shell nodes (all empty when the model has none): angular
    // velocity at mid-steps, internal and external moments and reaction moments, 3 per node;
    // lumped rotary inertia, 1 per node (0 at nodes without rotations).
    // rotation: the time integral of the angular velocity (the rotation vector for rotations
    // about a fixed axis, and for small ones).
    std::vector<double> omega, rotation, mInt, mExt, momentReaction, inertia;
    std::vector<fe::ContactState> contacts;                    // per contact
    Energies energy;
};

// Mass added by selective mass scaling to a part's elements.
struct PartMassScaling {
    std::string part;
    double physicalMass = 0.0, addedMass = 0.0;
    long long scaledElements = 0;
};

class CentralDifference {
public:
    using Observer = std::function<void(const SolverState&)>;
    struct Observers {
        Observer history;     // every history interval, at the start and at the end of every step
        Observer fields;      // every field interval (and at the start and the end)
        Observer checkpoint;  // every checkpoint interval, and when the step limit stops the run
        std::function<void(const SolverState&, const Step&)> stepEnd;
        // An eigen extraction is due (a frequency step, or an instant of a dynamic step): the
        // state, the step whose constraints hold, the follower pressures acting, the request.
        std::function<void(const SolverState&, const Step&, const std::vector<ActivePressure>&, const ExtractionRequest&)>
            modes;
    };

    CentralDifference(ExplicitModel& model, const Log& log);
    // Runs the steps in turn to the end (checkpoint interval 0: at the step limit only). Throws
    // NumericalError on an inverted element, a non-finite state, a static step that does not
    // converge, or the step limit, after calling `fields` once more with the last state.
    void run(const Observers& observers, double checkpointInterval);
    const SolverState& state() const { return s_; }
    const std::vector<PartMassScaling>& massScaling() const { return massScaling_; }

    // The complete integrator state (nodal arrays, element states, energies, step clock), so a
    // run continued with load() continues bit for bit as if it had not stopped.
    void save(std::ostream& out) const;
    void load(std::istream& in);

private:
    template <class Self, class Archive>
    static void visitState(Self& self, Archive& ar);
    void computeInternalForces(double dt);
    // Loads at step time stepTime, plus the contact forces of the current state.
    void computeExternalForces(const Step& step, double stepTime);
    // Contact forces at the current state (x_(n+1), v_(n+1/2)); their time step limit enters
    // stableDt_, their interface work contactWork_.
    void computeContactForces(double timeIncrement, double dt);
    // Prescribed velocities at mid-step (step time tMid); displacements reach their values
    // at step time tEnd.
    void applyConstraints(const Step& step, double tMid, double tEnd, double dt);
    // The angular velocity update of the rotational dofs, I w' = m_ext - m_int with the damping
    // alpha, and the prescribed rotations of the step (rigid bodies' nodes follow their body).
    void advanceRotations(const Step& step, double tMid, double dtMid, double alpha);
    void moveRigidBodies(const Step& step, double tNow, double tMid, double tEnd, double dtMid, double dt, double alpha);
    // Tied nodes' velocities (and angular velocities) from their masters', after every update
    // that sets velocities.
    void followTies();
    // The static step's convergence measures: relative residual and relative distance to
    // equilibrium (velocity / estimated lowest frequency).
    // Moments enter the residual as forces at the lever arm `length` (the model's size).
    std::pair<double, double> equilibriumError(const std::vector<char>& constrained,
                                               const std::vector<char>& constrainedRotation, double length) const;

    ExplicitModel& m_;
    const Log& log_;
    SolverState s_;
    // Step clock beyond the state: the step that led to it (velocities are at mid-steps),
    // the next output times, and whether the initial forces have been computed.
    double dtPrev_ = 0.0, nextHistory_ = 0.0, nextField_ = 0.0, nextCheckpoint_ = 0.0;
    bool started_ = false;
    // Where the run is among the steps: current step, its start time, time steps taken in it.
    std::uint64_t stepIndex_ = 0;
    double stepStart_ = 0.0;
    long long stepIteration_ = 0;
    // Static steps (adaptive dynamic relaxation, Underwood): displacement and internal force at
    // the step's start, and the current estimate of the lowest frequency [rad/s].
    std::vector<double> uStepStart_, fIntStepStart_;
    std::vector<double> rotationStepStart_, mIntStepStart_;  // the same for the rotations
    double omegaEstimate_ = 0.0;
    std::vector<std::vector<double>> elementForces_;  // per part
    std::vector<std::vector<double>> elementMoments_;  // per part with rotations (empty for the others)
    std::vector<double> netForce_;
    std::vector<std::vector<double>> timeStepFactors_;  // per part: mass scaling's sqrt(scaled / physical mass)
    std::vector<PartMassScaling> massScaling_;                     // f_ext - f_int at rigid bodies' nodes
    double stableDt_ = 0.0;
    double hourglassStep_ = 0.0;
    double contactWork_ = 0.0;  // interface work of the contacts in the last step
    // The mesh's ties of nodes with rotations (shell nodes), whose moments, rotary inertia and
    // angular velocity are tied too.
    std::vector<NodeTie> rotationalTies_;
};

}  // namespace tyrelab::fe
