#include "CentralDifference.hpp"

#include "StaticNewton.hpp"
#include "StepLoads.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/Format.hpp"

#include <algorithm>
#include <chrono>
#include <istream>
#include <ostream>
#include <cmath>
#include <span>
#include <numbers>
#include <cstdio>
#include <unistd.h>

namespace tyrelab::fe {

namespace {

// Node ties (Mesh::ties), u_h = sum_i w_i u_i. What a tied node holds (nodal forces or moments,
// lumped mass or rotary inertia; `stride` values per node) goes to its masters with the weights:
// the transpose of the tie, so the work f_h . du_h = sum_i w_i f_h . du_i stays the same, and for
// the mass the row sums of the tied system's mass T^T M T.
void spreadToMasters(std::span<const NodeTie> ties, std::span<double> a, int stride)
{
    for (const auto& t : ties)
        for (int k = 0; k < stride; ++k) {
            double& own = a[stride * t.node + k];
            for (int i = 0; i < t.count; ++i) a[stride * t.masters[i] + k] += t.weights[i] * own;
            own = 0.0;
        }
}

// The tied nodes' velocities (or angular velocities) from their masters', 3 per node; their
// positions then stay on the tie exactly (x += dt v).
void followMasters(std::span<const NodeTie> ties, std::span<double> v)
{
    for (const auto& t : ties)
        for (int k = 0; k < 3; ++k) {
            double sum = 0.0;
            for (int i = 0; i < t.count; ++i) sum += t.weights[i] * v[3 * t.masters[i] + k];
            v[3 * t.node + k] = sum;
        }
}

}  // namespace

double Energies::balanceError() const
{
    const double scale = std::max({std::abs(kinetic), std::abs(internal), std::abs(external), std::abs(damping),
                                   std::abs(contact), std::abs(initialKinetic), 1e-300});
    return (kinetic + internal + damping + contact - external - initialKinetic) / scale;
}

CentralDifference::CentralDifference(ExplicitModel& model, const Log& log) : m_(model), log_(log)
{
    const std::size_t n = m_.mesh.nodeCount();
    s_.x = m_.mesh.coordinates;
    s_.v.assign(3 * n, 0.0);
    s_.u.assign(3 * n, 0.0);
    s_.fInt.assign(3 * n, 0.0);
    s_.fExt.assign(3 * n, 0.0);
    s_.reaction.assign(3 * n, 0.0);
    s_.mass.assign(n, 0.0);
    uStepStart_.assign(3 * n, 0.0);
    netForce_.assign(3 * n, 0.0);
    fIntStepStart_.assign(3 * n, 0.0);
    s_.blocks.resize(m_.parts.size());
    elementForces_.resize(m_.parts.size());
    elementMoments_.resize(m_.parts.size());
    if (m_.hasRotations()) {
        for (auto* a : {&s_.omega, &s_.rotation, &s_.mInt, &s_.mExt, &s_.momentReaction}) a->assign(3 * n, 0.0);
        s_.inertia.assign(n, 0.0);
        rotationStepStart_.assign(3 * n, 0.0);
        mIntStepStart_.assign(3 * n, 0.0);
    }
    timeStepFactors_.resize(m_.parts.size());
    stableDt_ = std::numeric_limits<double>::infinity();
    std::vector<double> penaltyBasis(m_.contacts.empty() ? 0 : n, 0.0);
    for (std::size_t p = 0; p < m_.parts.size(); ++p) {
        Part& part = m_.parts[p];
        part.formulation->initialise(part.block, m_.mesh.coordinates, *part.material, s_.blocks[p]);
        std::vector<double> elementMass(part.block.connectivity.size(), 0.0);
        part.formulation->lumpedMass(part.block, m_.mesh.coordinates, part.material->density(), elementMass);
        if (!m_.contacts.empty()) {
            // The contacts' nodal penalty-stiffness basis, sum of m_ei / dt_e^2 over the node's
            // elements (physical mass and time step: mass scaling would change both alike);
            // rigid parts too, from their material.
            std::vector<double> steps(part.block.size());
            part.formulation->elementTimeSteps(part.block, m_.mesh.coordinates, *part.material, s_.blocks[p], steps);
            const auto npe = static_cast<std::size_t>(part.block.nodesPerElement());
            std::vector<double> stiffness(elementMass.size());
            for (std::size_t e = 0; e < steps.size(); ++e)
                for (std::size_t a = 0; a < npe; ++a) stiffness[e * npe + a] = elementMass[e * npe + a] / (steps[e] * steps[e]);
            part.assembly->addScalars(stiffness, penaltyBasis);
        }
        elementForces_[p].assign(3 * part.block.connectivity.size(), 0.0);
        const bool rotations = part.formulation->dofsPerNode() == 6;
        std::vector<double> elementInertia(rotations ? part.block.connectivity.size() : 0, 0.0);
        if (rotations) {
            elementMoments_[p].assign(3 * part.block.connectivity.size(), 0.0);
            part.formulation->lumpedRotaryInertia(part.block, m_.mesh.coordinates, part.material->density(),
                                                  elementInertia);
        }
        PartMassScaling scaling{part.name, 0.0, 0.0, 0};
        for (double em : elementMass) scaling.physicalMass += em;
        if (!part.rigid) {
            std::vector<double> steps(part.block.size());
            part.formulation->elementTimeSteps(part.block, m_.mesh.coordinates, *part.material, s_.blocks[p], steps);
            if (m_.massScalingTimeStep > 0.0) {
                // Selective mass scaling (LS-DYNA's DT2MS < 0 idea): an element whose step is
                // below the target gets the density that brings it to the target, dt ~ sqrt(m),
                // fixed at the start; the others keep their physical mass.
                const auto npe = static_cast<std::size_t>(part.block.nodesPerElement());
                std::vector<double>& factor = timeStepFactors_[p];
                factor.assign(part.block.size(), 1.0);
                for (std::size_t e = 0; e < steps.size(); ++e) {
                    const double f = m_.massScalingTimeStep / (m_.safety * steps[e]);
                    if (f <= 1.0) continue;
                    factor[e] = f;
                    steps[e] *= f;
                    ++scaling.scaledElements;
                    for (std::size_t a = 0; a < npe; ++a) {
                        scaling.addedMass += (f * f - 1.0) * elementMass[e * npe + a];
                        elementMass[e * npe + a] *= f * f;
                        if (rotations) elementInertia[e * npe + a] *= f * f;
                    }
                }
            }
            for (double dt : steps) stableDt_ = std::min(stableDt_, dt);
        }
        part.assembly->addScalars(elementMass, s_.mass);
        if (rotations) part.assembly->addScalars(elementInertia, s_.inertia);
        massScaling_.push_back(scaling);
    }
    if (!std::isfinite(stableDt_))
        for (const auto& step : m_.steps)
            if (!std::isfinite(step.maxTimeIncrement))
                throw InputError("step '" + step.name + "': a model of rigid parts only has no stable time step; "
                                 "give the step a \"max_time_increment\"");
    for (std::size_t i = 0; i < n; ++i)
        if (!(s_.mass[i] > 0.0))
            throw InputError("node " + std::to_string(m_.mesh.nodeIds[i]) +
                             " has no mass (it belongs to no element of a part)");
    for (std::size_t i = 0; i < s_.inertia.size(); ++i)
        if (m_.rotationalNodes[i] && !(s_.inertia[i] > 0.0))
            throw InputError("node " + std::to_string(m_.mesh.nodeIds[i]) + " has rotations but no rotary inertia");
    // A tied node moves with its masters: they carry its mass (and a shell node's rotary
    // inertia, to masters with rotations: ExplicitModel checks they have them).
    for (const auto& t : m_.mesh.ties)
        if (m_.hasRotations() && m_.rotationalNodes[t.node]) rotationalTies_.push_back(t);
    spreadToMasters(m_.mesh.ties, s_.mass, 1);
    if (m_.hasRotations()) spreadToMasters(rotationalTies_, s_.inertia, 1);
    for (const auto& [nodes, vel] : m_.initialVelocities)
        for (std::int32_t i : nodes)
            for (int k = 0; k < 3; ++k) s_.v[3 * i + k] = vel[k];
    s_.rigid.resize(m_.rigidBodies.size());
    for (std::size_t b = 0; b < m_.rigidBodies.size(); ++b)
    {
        startRigidBody(m_.rigidBodies[b], s_.mass, s_.x, s_.rigid[b], s_.v);
        if (m_.hasRotations())
            for (std::int32_t i : m_.rigidBodies[b].nodes)
                if (m_.rotationalNodes[i])
                    for (int k = 0; k < 3; ++k) s_.omega[3 * i + k] = s_.rigid[b].angularVelocity[k];
    }
    followTies();

    if (m_.contacts.empty()) return;
    s_.fContact.assign(3 * n, 0.0);
    s_.contacts.resize(m_.contacts.size());
    const double dt0 = std::min(m_.safety * stableDt_, m_.steps.front().maxTimeIncrement);
    // A contact force at a tied node accelerates its masters: the mass it meets there (for the
    // springs' time step and damping) is 1 / sum_i w_i^2 / m_i.
    std::vector<double> contactMass = s_.mass;
    for (const auto& t : m_.mesh.ties) {
        double mobility = 0.0;
        for (int i = 0; i < t.count; ++i) mobility += t.weights[i] * t.weights[i] / s_.mass[t.masters[i]];
        contactMass[t.node] = 1.0 / mobility;
    }
    for (std::size_t c = 0; c < m_.contacts.size(); ++c) {
        const ContactStart start =
            m_.contacts[c].contact->initialise(ContactSetup{contactMass, penaltyBasis, s_.x, dt0}, s_.contacts[c]);
        const std::string who = "contact '" + m_.contacts[c].name + "': ";
        for (const auto& note : start.notes) log_.info(who + note);
        if (start.penetratingNodes > 0)
            log_.warn(who + std::to_string(start.penetratingNodes) + " nodes penetrate at the start, the deepest by " +
                      formatNumber(start.maxPenetration) + " m");
    }
}

void CentralDifference::computeInternalForces(double dt)
{
    std::fill(s_.fInt.begin(), s_.fInt.end(), 0.0);
    std::fill(s_.mInt.begin(), s_.mInt.end(), 0.0);
    stableDt_ = std::numeric_limits<double>::infinity();
    hourglassStep_ = 0.0;
    for (std::size_t p = 0; p < m_.parts.size(); ++p) {
        Part& part = m_.parts[p];
        if (part.rigid) continue;  // no deformation, no stress; its element forces stay zero
        const BlockStepResult r = part.formulation->internalForces(
            BlockStep{part.block, *part.material, m_.mesh.coordinates, s_.x, s_.v, dt, s_.blocks[p], elementForces_[p],
                      timeStepFactors_[p], s_.omega, elementMoments_[p]});
        if (r.invertedElement >= 0)
            throw NumericalError("element " + std::to_string(part.block.ids[r.invertedElement]) + " of part '" +
                                 part.name + "' inverted (non-positive Jacobian) at t = " + formatNumber(s_.time) +
                                 " s, step " + std::to_string(s_.step));
        part.assembly->addTo(elementForces_[p], s_.fInt);
        if (!elementMoments_[p].empty()) part.assembly->addTo(elementMoments_[p], s_.mInt);
        stableDt_ = std::min(stableDt_, r.stableTimeStep);
        hourglassStep_ += r.hourglassWork;
    }
    spreadToMasters(m_.mesh.ties, s_.fInt, 3);
    if (m_.hasRotations()) spreadToMasters(rotationalTies_, s_.mInt, 3);
}

// Every contact adds its forces at the current state; the step limit of their springs combines
// with the elements' as 1/dt^2 = 1/dt_e^2 + 1/dt_c^2 (fe/Contact.hpp).
void CentralDifference::computeContactForces(double timeIncrement, double dt)
{
    if (m_.contacts.empty()) return;
    std::fill(s_.fContact.begin(), s_.fContact.end(), 0.0);
    contactWork_ = 0.0;
    double limit = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < m_.contacts.size(); ++c) {
        const ContactStepResult r = m_.contacts[c].contact->step(
            ContactStep{s_.time, timeIncrement, dt, s_.x, s_.v, s_.fContact}, s_.contacts[c]);
        limit = std::min(limit, r.stableTimeStep);
        contactWork_ += r.interfaceWork;
        s_.energy.contactDissipation += r.dissipation;
    }
    if (std::isfinite(limit)) stableDt_ = 1.0 / std::sqrt(1.0 / (stableDt_ * stableDt_) + 1.0 / (limit * limit));
}

void CentralDifference::computeExternalForces(const Step& step, double t)
{
    std::fill(s_.fExt.begin(), s_.fExt.end(), 0.0);
    // Contact forces act as loads: in the accelerations, the reactions, the rigid bodies' forces.
    for (std::size_t i = 0; i < s_.fContact.size(); ++i) s_.fExt[i] = s_.fContact[i];
    addStepLoads(step, t, s_.x, s_.mass, s_.fExt);
    spreadToMasters(m_.mesh.ties, s_.fExt, 3);
    if (!m_.hasRotations()) return;
    std::fill(s_.mExt.begin(), s_.mExt.end(), 0.0);
    addStepMoments(step, t, s_.mExt);
    spreadToMasters(rotationalTies_, s_.mExt, 3);
}

void CentralDifference::followTies()
{
    followMasters(m_.mesh.ties, s_.v);
    if (m_.hasRotations()) followMasters(rotationalTies_, s_.omega);
}

// Each rigid body's velocity update with the prescribed components of the step: velocities at
// step time tMid, displacements of the reference point reached at tEnd; its loads at tNow.
void CentralDifference::moveRigidBodies(const Step& step, double tNow, double tMid, double tEnd, double dtMid, double dt,
                                        double alpha)
{
    for (std::size_t b = 0; b < m_.rigidBodies.size(); ++b) {
        RigidBodyState& rs = s_.rigid[b];
        std::array<std::optional<double>, 6> prescribed;
        for (const auto& c : step.rigidConstraints) {
            if (c.body != static_cast<std::int32_t>(b)) continue;
            for (int k = 0; k < 6; ++k) {
                if (!c.components[k]) continue;
                switch (c.kind) {
                case RigidConstraint::Kind::Fixed: prescribed[k] = 0.0; break;
                case RigidConstraint::Kind::Velocity: prescribed[k] = c.value * (c.curve ? (*c.curve)(tMid) : 1.0); break;
                case RigidConstraint::Kind::Displacement: {
                    const double target = c.value * (c.curve ? (*c.curve)(tEnd) : 1.0);
                    prescribed[k] = (rs.initialPoint[k] + target - rs.point[k]) / dt;
                    break;
                }
                }
            }
        }
        Vec3 force{}, moment{};
        for (const auto& l : step.rigidLoads) {
            if (l.body != static_cast<std::int32_t>(b)) continue;
            const double scale = l.curve ? (*l.curve)(tNow) : 1.0;
            for (int k = 0; k < 3; ++k) {
                force[k] += scale * l.force[k];
                moment[k] += scale * l.moment[k];
            }
        }
        for (std::int32_t i : m_.rigidBodies[b].nodes)
            for (int k = 0; k < 3; ++k) netForce_[3 * i + k] = s_.fExt[3 * i + k] - s_.fInt[3 * i + k];
        // Moments on the rotations of shell nodes attached to the body act on it (their rotary
        // inertia, a numerical device of the shells, is not added to the body's).
        if (m_.hasRotations())
            for (std::int32_t i : m_.rigidBodies[b].nodes)
                if (m_.rotationalNodes[i])
                    for (int k = 0; k < 3; ++k) moment[k] += s_.mExt[3 * i + k] - s_.mInt[3 * i + k];
        advanceRigidBody(m_.rigidBodies[b], rs, prescribed, force, moment, dtMid, dt, alpha, s_.mass, s_.x, netForce_,
                         s_.v);
        if (m_.hasRotations())
            for (std::int32_t i : m_.rigidBodies[b].nodes)
                if (m_.rotationalNodes[i])
                    for (int k = 0; k < 3; ++k) s_.omega[3 * i + k] = rs.angularVelocity[k];
    }
}

// The displacement form prescribes the velocity that reaches value x curve(tEnd) at the end
// of the time step.
void CentralDifference::advanceRotations(const Step& step, double tMid, double dtMid, double alpha)
{
    const double damp = 0.5 * alpha * dtMid;
    for (std::size_t d = 0; d < s_.omega.size(); ++d) {
        const double inertia = s_.inertia[d / 3];
        if (inertia > 0.0)
            s_.omega[d] = ((1.0 - damp) * s_.omega[d] + dtMid * (s_.mExt[d] - s_.mInt[d]) / inertia) / (1.0 + damp);
    }
    for (const auto& c : step.constraints)
        for (std::int32_t i : c.nodes) {
            if (!m_.rotationalNodes[i]) continue;
            for (int k = 0; k < 3; ++k)
                if (c.components[3 + k])
                    s_.omega[3 * i + k] =
                        c.kind == Constraint::Kind::Velocity ? c.value * (c.curve ? (*c.curve)(tMid) : 1.0) : 0.0;
        }
}

void CentralDifference::applyConstraints(const Step& step, double tMid, double tEnd, double dt)
{
    for (const auto& c : step.constraints) {
        for (std::int32_t i : c.nodes)
            for (int k = 0; k < 3; ++k) {
                if (!c.components[k]) continue;
                double& v = s_.v[3 * i + k];
                switch (c.kind) {
                case Constraint::Kind::Fixed: v = 0.0; break;
                case Constraint::Kind::Velocity: v = c.value * (c.curve ? (*c.curve)(tMid) : 1.0); break;
                case Constraint::Kind::Displacement: {
                    const double target = c.value * (c.curve ? (*c.curve)(tEnd) : 1.0);
                    v = (target - s_.u[3 * i + k]) / dt;
                    break;
                }
                }
            }
    }
}

std::pair<double, double> CentralDifference::equilibriumError(const std::vector<char>& constrained,
                                                              const std::vector<char>& constrainedRotation,
                                                              double length) const
{
    double r2 = 0.0, load2 = 0.0, reaction2 = 0.0, mv2 = 0.0, mu2 = 0.0;
    const double l2 = 1.0 / (length * length);
    for (std::size_t d = 0; d < s_.omega.size(); ++d) {
        if (!(s_.inertia[d / 3] > 0.0)) continue;
        if (!constrainedRotation[d]) {
            const double r = s_.mExt[d] - s_.mInt[d];
            r2 += r * r * l2;
        }
        load2 += s_.mExt[d] * s_.mExt[d] * l2;
        reaction2 += s_.momentReaction[d] * s_.momentReaction[d] * l2;
        const double dTheta = s_.rotation[d] - rotationStepStart_[d];
        mv2 += s_.inertia[d / 3] * s_.omega[d] * s_.omega[d];
        mu2 += s_.inertia[d / 3] * dTheta * dTheta;
    }
    for (std::size_t d = 0; d < s_.v.size(); ++d) {
        const double m = s_.mass[d / 3];
        if (!constrained[d]) {
            const double r = s_.fExt[d] - s_.fInt[d];
            r2 += r * r;
        }
        load2 += s_.fExt[d] * s_.fExt[d];
        reaction2 += s_.reaction[d] * s_.reaction[d];
        const double du = s_.u[d] - uStepStart_[d];
        mv2 += m * s_.v[d] * s_.v[d];
        mu2 += m * du * du;
    }
    const double scale = std::sqrt(std::max(load2, reaction2));
    const double residual = scale > 0.0 ? std::sqrt(r2) / scale : std::sqrt(r2);
    // A mode moving with velocity v at frequency omega is about v / omega from its rest point.
    const double distance = mu2 > 0.0 ? std::sqrt(mv2 / mu2) / std::max(omegaEstimate_, 1e-300) : std::sqrt(mv2);
    return {residual, distance};
}

void CentralDifference::run(const Observers& obs, double checkpointInterval)
{
    const std::size_t n = s_.mass.size();
    const double endTime = m_.endTime();
    // Components whose velocity a constraint of the current step sets.
    std::vector<char> constrained(3 * n, 0), constrainedRotation(s_.omega.size(), 0);
    auto markConstrained = [&](const Step& step) {
        std::fill(constrained.begin(), constrained.end(), 0);
        std::fill(constrainedRotation.begin(), constrainedRotation.end(), 0);
        for (const auto& c : step.constraints)
            for (std::int32_t i : c.nodes)
                for (int k = 0; k < 3; ++k) {
                    constrained[3 * i + k] = constrained[3 * i + k] || c.components[k];
                    if (m_.hasRotations() && m_.rotationalNodes[i])
                        constrainedRotation[3 * i + k] = constrainedRotation[3 * i + k] || c.components[3 + k];
                }
        // A rigid body sets its nodes' velocities (and the angular velocities of shell nodes).
        for (const auto& body : m_.rigidBodies)
            for (std::int32_t i : body.nodes) {
                std::fill_n(constrained.begin() + 3 * i, 3, char(1));
                if (m_.hasRotations()) std::fill_n(constrainedRotation.begin() + 3 * i, 3, char(1));
            }
    };
    // The lever arm that turns moments into forces in the static residual: the model's size.
    double length = 0.0;
    for (int k = 0; k < 3; ++k) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t i = 0; i < n; ++i) {
            lo = std::min(lo, m_.mesh.coordinates[3 * i + k]);
            hi = std::max(hi, m_.mesh.coordinates[3 * i + k]);
        }
        length = std::max(length, hi - lo);
    }
    length = std::max(length, 1e-300);
    // Mass-proportional damping coefficient of the velocity update at step time t spanning dtMid.
    auto dampingCoefficient = [&](const Step& step, double t, double dtMid) {
        // Adaptive dynamic relaxation (Underwood 1983): critical damping of the lowest mode,
        // whose frequency is estimated by the Rayleigh quotient of the displacement since the
        // step began, omega^2 = du.df_int / du.M du.
        if (step.equilibrium) return 2.0 * omegaEstimate_;
        const DampingStage* stage = step.stageAt(t);
        if (!stage) return 0.0;
        // Dynamic relaxation (LS-DYNA's DRFCTR): the velocity is scaled by a factor f every
        // step, i.e. mass-proportional damping with alpha = 2 (1 - f) / (dt (1 + f)) for this
        // step, so its work is booked like any damping. It damps every mode at the same rate
        // per step and needs no frequency.
        if (stage->relaxationFactor > 0)
            return 2.0 * (1.0 - stage->relaxationFactor) / (dtMid * (1.0 + stage->relaxationFactor));
        return stage->alpha;
    };
    // Kinetic energy at the full step t_n, where the internal and external work are known, in
    // the form central differences conserve exactly: 1/2 v_(n-1/2) . M v*_(n+1/2), with v* the
    // undamped update from the forces at t_n (spanning dtMid). Its change from one step to the
    // next is then the trapezoidal work of the forces minus the damping work alpha m v_avg^2
    // dtMid of the update between them, exactly, at every row (with 1/2 v.Mv of either half
    // step the balance would carry an error of order omega dt, and of order (omega dt)^2 with
    // their mean). At the start the scheme takes a half step from the initial velocity v0, as if
    // from v_(-1/2) = v0 - dt/2 a_0; the same product form then holds from the first step on,
    // also under a load applied at t = 0.
    auto kinetic = [&](const Step& step) {
        const double dtNext = std::min(m_.safety * stableDt_, step.maxTimeIncrement);
        const bool start = dtPrev_ == 0.0;
        const double dtMid = start ? 0.5 * dtNext : 0.5 * (dtPrev_ + dtNext);
        double e = 0.0;
        for (std::size_t d = 0; d < 3 * n; ++d) {
            if (m_.isTied(d / 3)) continue;  // its mass is its masters'
            const double m = s_.mass[d / 3];
            if (constrained[d]) {
                e += 0.5 * m * s_.v[d] * s_.v[d];
                continue;
            }
            const double dv = dtMid * (s_.fExt[d] - s_.fInt[d]) / m;
            e += start ? 0.5 * m * (s_.v[d] - dv) * (s_.v[d] + dv) : 0.5 * m * s_.v[d] * (s_.v[d] + dv);
        }
        // The rotations in the same form, with the rotary inertia.
        for (std::size_t d = 0; d < s_.omega.size(); ++d) {
            const double inertia = s_.inertia[d / 3];
            if (!(inertia > 0.0)) continue;
            const double w = s_.omega[d];
            if (constrainedRotation[d]) {
                e += 0.5 * inertia * w * w;
                continue;
            }
            const double dw = dtMid * (s_.mExt[d] - s_.mInt[d]) / inertia;
            e += start ? 0.5 * inertia * (w - dw) * (w + dw) : 0.5 * inertia * w * (w + dw);
        }
        return e;
    };
    std::vector<double> accel(3 * n), vOld(3 * n), fIntOld(3 * n), fExtOld(3 * n);
    const std::size_t nr = s_.omega.size();
    std::vector<double> omegaOld(nr), mIntOld(nr), mExtOld(nr);

    const bool tty = isatty(STDERR_FILENO) && !log_.quiet();
    const auto wallStart = std::chrono::steady_clock::now();
    const long long firstStep = s_.step;
    const double firstTime = s_.time;
    auto lastReport = wallStart;
    const double eps = 1e-12 * endTime;
    auto observe = [&](bool force) {
        if (force || s_.time >= nextHistory_ - eps) {
            obs.history(s_);
            nextHistory_ += m_.historyInterval;
        }
        // Without a field interval, the first and the last state only.
        if (force || (m_.fieldInterval > 0.0 && s_.time >= nextField_ - eps)) {
            obs.fields(s_);
            nextField_ += m_.fieldInterval;
        }
        if (checkpointInterval > 0.0 && s_.time >= nextCheckpoint_ - eps && s_.step > 0) {
            nextCheckpoint_ += checkpointInterval;
            obs.checkpoint(s_);
        }
    };
    // A step's loads and constraints take over at its start. The kinetic energy's product form
    // then holds the next velocity update with the new forces; its change is booked as work of
    // the loads that jump there (the trapezoidal rule with the force after the jump).
    auto beginStep = [&](const Step& step) {
        markConstrained(step);
        computeExternalForces(step, 0.0);
        uStepStart_ = s_.u;
        fIntStepStart_ = s_.fInt;
        rotationStepStart_ = s_.rotation;
        mIntStepStart_ = s_.mInt;
        omegaEstimate_ = 0.0;
        const double k = kinetic(step);
        s_.energy.external += k - s_.energy.kinetic;
        s_.energy.kinetic = k;
    };
    if (!started_) {
        // Forces at t = 0 (zero stress; contact forces of the initial state, no time step yet).
        computeContactForces(0.0, 0.0);
        beginStep(m_.steps.front());
        s_.energy.external = 0.0;
        s_.energy.initialKinetic = s_.energy.kinetic;
        s_.dt = std::min(m_.safety * stableDt_, m_.steps.front().maxTimeIncrement);
        nextCheckpoint_ = checkpointInterval;
        started_ = true;
        observe(true);
    }

    // The follower pressures of a step at step time t, for the load stiffness of an extraction.
    auto pressuresAt = [](const Step& step, double t) {
        std::vector<ActivePressure> active;
        for (const auto& p : step.pressures) active.push_back({&p, p.value * (p.curve ? (*p.curve)(t) : 1.0)});
        return active;
    };
    double& dtPrev = dtPrev_;  // step that led to the current state (0 before the first)
    try {
        for (; stepIndex_ < m_.steps.size(); stepStart_ += m_.steps[stepIndex_].duration, ++stepIndex_) {
            const Step& step = m_.steps[stepIndex_];
            if (step.frequency) {
                // A perturbation step: the state the previous step left, with that step's loads
                // at their end values; nothing advances.
                std::vector<ActivePressure> pressures;
                for (std::size_t j = stepIndex_; j-- > 0;)
                    if (!m_.steps[j].frequency) {
                        pressures = pressuresAt(m_.steps[j], m_.steps[j].duration);
                        break;
                    }
                if (obs.modes) obs.modes(s_, step, pressures, *step.frequency);
                obs.stepEnd(s_, step);
                continue;
            }
            if (stepIteration_ == 0 && stepIndex_ > 0) beginStep(step);
            else markConstrained(step);
            if (step.equilibrium && step.equilibrium->solver == StaticControl::Solver::Newton) {
                // Implicit: increments of Newton iterations, a history row after each; not
                // checkpointed inside (a resumed run repeats the step from its start).
                const StaticNewtonReport report =
                    solveStaticNewton(m_, step, stepStart_, s_, log_, [&] { obs.history(s_); });
                log_.info("step '" + step.name + "': " + std::to_string(report.increments) + " increments, " +
                          std::to_string(report.iterations) + " Newton iterations, " + std::to_string(report.cutbacks) +
                          " cut-backs");
                // The stable step of the deformed mesh for the steps after (no change of state:
                // zero velocity and time step).
                computeInternalForces(0.0);
                s_.energy.kinetic = 0.0;
                nextHistory_ = s_.time + m_.historyInterval;
                if (m_.fieldInterval > 0.0) nextField_ = s_.time + m_.fieldInterval;
                obs.fields(s_);
                obs.stepEnd(s_, step);
                continue;
            }
            // Extractions of this step: those not yet done (a resumed run did the ones up to its
            // checkpoint).
            std::size_t nextExtraction = 0;
            if (stepIteration_ > 0)
                while (nextExtraction < step.extractions.size() &&
                       step.extractions[nextExtraction].at - eps <= s_.time - stepStart_)
                    ++nextExtraction;
            auto extractDue = [&] {
                const double tStep = s_.time - stepStart_;
                for (; nextExtraction < step.extractions.size() && tStep >= step.extractions[nextExtraction].at - eps;
                     ++nextExtraction)
                    if (obs.modes) obs.modes(s_, step, pressuresAt(step, tStep), step.extractions[nextExtraction]);
            };
            extractDue();
            const bool isStatic = step.equilibrium.has_value();
            const double stepEnd = stepStart_ + step.duration;
            std::pair<double, double> error{1.0, 1.0};
            auto done = [&] {
                if (!isStatic) return s_.time >= stepEnd - 1e-12 * endTime;
                if (stepIteration_ < step.equilibrium->rampIterations) return false;
                error = equilibriumError(constrained, constrainedRotation, length);
                return error.first <= step.equilibrium->tolerance && error.second <= step.equilibrium->tolerance;
            };
            for (bool finished = done(); !finished;) {
                if (m_.maxSteps > 0 && s_.step >= m_.maxSteps) {
                    obs.checkpoint(s_);  // a consistent state: the run can be resumed from it
                    throw NumericalError("stopped after the step limit of " + std::to_string(m_.maxSteps) +
                                         " steps at t = " + formatNumber(s_.time) + " s (time step " +
                                         formatNumber(s_.dt) + " s); continue it with --resume");
                }
                if (isStatic && stepIteration_ >= step.equilibrium->maxIterations)
                    throw NumericalError("static step '" + step.name + "' did not reach equilibrium in " +
                                         std::to_string(stepIteration_) + " iterations (relative residual " +
                                         formatNumber(error.first) + ", distance " + formatNumber(error.second) +
                                         ", tolerance " + formatNumber(step.equilibrium->tolerance) + ")");
                // The last time step is not shortened to land on the step's end: a sudden change of
                // the time step would disturb the energy balance (and the solution) for nothing; a
                // step ends at the first time step at or after its end.
                const double dt = std::min(m_.safety * stableDt_, step.maxTimeIncrement);
                // Velocities live at mid-steps: advancing from v_(n-1/2) to v_(n+1/2) spans
                // (dtPrev + dt)/2.
                const double dtMid = 0.5 * (dtPrev + dt);
                // Curve arguments: step time, or in a static step a pseudo time ramping to the
                // duration over the ramp iterations.
                const double tStep = s_.time - stepStart_;
                const double tNext =
                    isStatic ? step.duration * std::min(1.0, double(stepIteration_ + 1) /
                                                                 double(step.equilibrium->rampIterations))
                             : tStep + dt;
                const double alpha = dampingCoefficient(step, tStep, dtMid);
                // Tied nodes have neither mass nor force: their velocity follows the masters' below.
                for (std::size_t i = 0; i < 3 * n; ++i)
                    accel[i] = m_.isTied(i / 3) ? 0.0 : (s_.fExt[i] - s_.fInt[i]) / s_.mass[i / 3];
                vOld = s_.v;
                // Mass-proportional damping, implicit in v (stable for any alpha dt).
                for (std::size_t i = 0; i < 3 * n; ++i)
                    s_.v[i] = ((1.0 - 0.5 * alpha * dtMid) * vOld[i] + dtMid * accel[i]) / (1.0 + 0.5 * alpha * dtMid);
                applyConstraints(step, 0.5 * (tStep + tNext), tNext, dt);
                if (nr > 0) {
                    omegaOld = s_.omega;
                    advanceRotations(step, 0.5 * (tStep + tNext), dtMid, alpha);
                }
                moveRigidBodies(step, tStep, 0.5 * (tStep + tNext), tNext, dtMid, dt, alpha);
                followTies();
                // The damping force alpha m v_avg does work on the free components only: where a
                // constraint sets the velocity, the reaction supplies the whole force.
                double dampingPower = 0.0;
                for (std::size_t i = 0; i < 3 * n; ++i)
                    if (!constrained[i]) {
                        const double vAvg = 0.5 * (vOld[i] + s_.v[i]);
                        dampingPower += alpha * s_.mass[i / 3] * vAvg * vAvg;
                    }
                for (std::size_t d = 0; d < nr; ++d)
                    if (!constrainedRotation[d] && s_.inertia[d / 3] > 0.0) {
                        const double wAvg = 0.5 * (omegaOld[d] + s_.omega[d]);
                        dampingPower += alpha * s_.inertia[d / 3] * wAvg * wAvg;
                    }
                // Reaction at the constrained components: the force the constraint adds, from the
                // acceleration it imposes: R = m (v_new - v_old)/dt - (f_ext - f_int). Its work is
                // booked in the form of the velocity update, R . dtMid v_avg, which is exactly
                // what it adds to 1/2 m v^2 of those components (no drift under prescribed motion).
                std::fill(s_.reaction.begin(), s_.reaction.end(), 0.0);
                double reactionWork = 0.0;
                for (std::size_t d = 0; d < 3 * n; ++d)
                    if (constrained[d]) {
                        s_.reaction[d] = s_.mass[d / 3] * (s_.v[d] - vOld[d]) / dtMid - (s_.fExt[d] - s_.fInt[d]);
                        reactionWork += s_.reaction[d] * dtMid * 0.5 * (vOld[d] + s_.v[d]);
                    }
                std::fill(s_.momentReaction.begin(), s_.momentReaction.end(), 0.0);
                for (std::size_t d = 0; d < nr; ++d)
                    if (constrainedRotation[d] && s_.inertia[d / 3] > 0.0) {
                        s_.momentReaction[d] =
                            s_.inertia[d / 3] * (s_.omega[d] - omegaOld[d]) / dtMid - (s_.mExt[d] - s_.mInt[d]);
                        reactionWork += s_.momentReaction[d] * dtMid * 0.5 * (omegaOld[d] + s_.omega[d]);
                    }
                s_.energy.damping += dampingPower * dtMid;
                s_.energy.external += reactionWork;
                fIntOld = s_.fInt;
                fExtOld = s_.fExt;
                if (nr > 0) {
                    mIntOld = s_.mInt;
                    mExtOld = s_.mExt;
                }
                double du2 = 0.0;
                for (std::size_t i = 0; i < 3 * n; ++i) {
                    const double du = dt * s_.v[i];
                    s_.x[i] += du;
                    s_.u[i] += du;
                    du2 += du * du;
                }
                s_.time = stepStart_ + tNext;
                ++s_.step;
                ++stepIteration_;
                s_.dt = dt;
                computeInternalForces(dt);
                computeContactForces(tNext - tStep, dt);
                computeExternalForces(step, tNext);
                double wInt = 0.0, wExt = 0.0;
                for (std::size_t i = 0; i < 3 * n; ++i) {
                    const double du = dt * s_.v[i];
                    wInt += 0.5 * (fIntOld[i] + s_.fInt[i]) * du;
                    wExt += 0.5 * (fExtOld[i] + s_.fExt[i]) * du;
                }
                for (std::size_t d = 0; d < nr; ++d) {
                    const double dTheta = dt * s_.omega[d];
                    s_.rotation[d] += dTheta;
                    wInt += 0.5 * (mIntOld[d] + s_.mInt[d]) * dTheta;
                    wExt += 0.5 * (mExtOld[d] + s_.mExt[d]) * dTheta;
                }
                s_.energy.internal += wInt;
                // wExt holds the contact forces' work on the nodes; with the interface's own work
                // added, the external work keeps what the loads and the moving contact surfaces put
                // in, and the interface's share is its contact energy.
                s_.energy.external += wExt + contactWork_;
                s_.energy.contact += contactWork_;
                s_.energy.hourglass += hourglassStep_;
                if (!std::isfinite(du2) || !std::isfinite(s_.energy.internal))
                    throw NumericalError("the solution became non-finite at t = " + formatNumber(s_.time) +
                                         " s, step " + std::to_string(s_.step));
                if (isStatic) {
                    double work = 0.0, inertia = 0.0;
                    for (std::size_t d = 0; d < 3 * n; ++d) {
                        const double du = s_.u[d] - uStepStart_[d];
                        work += du * (s_.fInt[d] - fIntStepStart_[d]);
                        inertia += s_.mass[d / 3] * du * du;
                    }
                    for (std::size_t d = 0; d < nr; ++d) {
                        const double dTheta = s_.rotation[d] - rotationStepStart_[d];
                        work += dTheta * (s_.mInt[d] - mIntStepStart_[d]);
                        inertia += s_.inertia[d / 3] * dTheta * dTheta;
                    }
                    if (work > 0.0 && inertia > 0.0) omegaEstimate_ = std::sqrt(work / inertia);
                }
                dtPrev = dt;
                s_.energy.kinetic = kinetic(step);
                finished = done();
                extractDue();
                observe(finished);
                if (tty) {
                    const auto now = std::chrono::steady_clock::now();
                    if (now - lastReport > std::chrono::milliseconds(250)) {
                        lastReport = now;
                        const double wall = std::chrono::duration<double>(now - wallStart).count();
                        const double rate = double(s_.step - firstStep) / wall;
                        if (isStatic)
                            std::fprintf(stderr, "\r  %s (static): iteration %lld  residual %.2e  %.0f steps/s   ",
                                         step.name.c_str(), stepIteration_, error.first, rate);
                        else
                            std::fprintf(stderr,
                                         "\r  %s: t = %.4g / %.4g s  step %lld  dt %.3g s  %.0f steps/s  ETA %.0f s   ",
                                         step.name.c_str(), s_.time, endTime, s_.step, dt, rate,
                                         wall * (endTime - s_.time) / std::max(s_.time - firstTime, 1e-300));
                    }
                }
            }
            obs.stepEnd(s_, step);
            stepIteration_ = 0;
        }
    } catch (const NumericalError&) {
        if (tty) std::fprintf(stderr, "\n");
        obs.fields(s_);
        throw;
    }
    if (tty) std::fprintf(stderr, "\n");
}

namespace {

constexpr std::uint64_t checkpointMagic = 0x33544b4352594554ull;  // "TEYRCKT3"

// The two directions of a checkpoint. Both walk the same field list (visitState), so what is
// written is what is read.
struct CheckpointWriter {
    std::ostream& out;
    template <class T>
    void scalar(const T& v)
    {
        out.write(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    template <class T>
    void vector(const std::vector<T>& v, const char*)
    {
        scalar(static_cast<std::uint64_t>(v.size()));
        out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
    }
};

struct CheckpointReader {
    std::istream& in;
    template <class T>
    void scalar(T& v)
    {
        in.read(reinterpret_cast<char*>(&v), sizeof(T));
        if (!in) throw InputError("checkpoint: the file is truncated");
    }
    // Reads into a vector that already has the size this model needs: a checkpoint of another
    // model is refused instead of silently reshaping the state.
    template <class T>
    void vector(std::vector<T>& v, const char* what)
    {
        std::uint64_t size = 0;
        scalar(size);
        if (size != v.size())
            throw InputError(std::string("checkpoint: ") + what + " has " + std::to_string(size) +
                             " values, this model " + std::to_string(v.size()) + " (was it written by another model?)");
        in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
        if (!in) throw InputError("checkpoint: the file is truncated");
    }
};

}  // namespace

// The complete integrator state, in checkpoint order. `Self` is const for writing.
template <class Self, class Archive>
void CentralDifference::visitState(Self& self, Archive& ar)
{
    auto& s = self.s_;
    ar.scalar(s.time);
    ar.scalar(s.step);
    ar.scalar(s.dt);
    ar.scalar(s.energy);
    ar.scalar(self.dtPrev_);
    ar.scalar(self.nextHistory_);
    ar.scalar(self.nextField_);
    ar.scalar(self.nextCheckpoint_);
    ar.scalar(self.stableDt_);
    ar.scalar(self.stepIndex_);
    ar.scalar(self.stepStart_);
    ar.scalar(self.stepIteration_);
    ar.scalar(self.omegaEstimate_);
    ar.vector(s.x, "x");
    ar.vector(s.v, "v");
    ar.vector(s.u, "u");
    ar.vector(s.fInt, "f_int");
    ar.vector(s.fExt, "f_ext");
    ar.vector(s.reaction, "reaction");
    ar.vector(s.rigid, "rigid bodies");
    ar.vector(s.fContact, "contact forces");
    ar.vector(s.omega, "angular velocity");
    ar.vector(s.rotation, "rotation");
    ar.vector(s.mInt, "internal moments");
    ar.vector(s.mExt, "external moments");
    ar.vector(s.momentReaction, "reaction moments");
    for (auto& c : s.contacts) ar.vector(c.data, "contact state");
    ar.vector(self.uStepStart_, "step start displacement");
    ar.vector(self.fIntStepStart_, "step start internal force");
    ar.vector(self.rotationStepStart_, "step start rotation");
    ar.vector(self.mIntStepStart_, "step start internal moment");
    for (auto& b : s.blocks) {
        ar.vector(b.stress, "stress");
        ar.vector(b.history, "material history");
        ar.vector(b.elementData, "element data");
    }
}

void CentralDifference::save(std::ostream& out) const
{
    CheckpointWriter w{out};
    w.scalar(checkpointMagic);
    visitState(*this, w);
}

void CentralDifference::load(std::istream& in)
{
    CheckpointReader r{in};
    std::uint64_t magic = 0;
    r.scalar(magic);
    if (magic != checkpointMagic) throw InputError("checkpoint: not a tyrelab explicit checkpoint");
    visitState(*this, r);
    started_ = true;
}

}  // namespace tyrelab::fe
