#include "RigidSurfaceContact.hpp"

#include "ContactPatch.hpp"
#include "MeshSurface.hpp"

#include "tyrelab/Format.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tyrelab::contact {

namespace {

// State layout: the contact's values (the history columns, the surface's motion among them),
// then a record per slave node.
enum Global : std::size_t {
    Energy = ContactPatch::columns,  // interface energy: stored + dissipated - put in by the motion [J]
    Friction,                        // dissipated by friction [J]
    Damping,                         // dissipated by the normal dampers [J]
    Elastic,                         // stored in the penalty springs now [J]
    Ux, Uy, Uz,                      // translation of the surface
    Rotation,                        // angle turned about its axis [rad]
    GlobalSize
};
enum PerNode : std::size_t {
    Force = 0,           // 3: contact force on the node in the last step
    Tangential = 3,      // 3: tangential (friction) spring force
    InitialPenetration = 6,
    NormalForce = 7,
    Status = 8,
    Work = 9,            // interface work of the node in the last step
    FrictionWork = 10,
    DampingWork = 11,
    ElasticEnergy = 12,
    Feature = 13,        // SurfaceFeature that holds the node when it penetrates (a disc's face or rim)
    Stride = 14
};

const fe::LoadCurve* curveOf(const fe::ContactBinding& b, const ConfigNode& node, const char* key)
{
    if (!node.has(key)) return nullptr;
    const ConfigNode c = node[key];
    const auto it = b.curves.find(c.value().get<std::string>());
    if (it == b.curves.end()) throw c.fail("no curve '" + c.value().get<std::string>() + "' in \"curves\"");
    return &it->second;
}

Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// Two directions in the plane normal to n: global x projected onto it (y if x is too close to n).
std::array<Vector3d, 2> inPlaneDirections(const Vector3d& n)
{
    Vector3d e1 = Vector3d::UnitX() - n.x() * n;
    if (e1.norm() < 0.1) e1 = Vector3d::UnitY() - n.y() * n;
    e1.normalize();
    return {e1, n.cross(e1)};
}

}  // namespace

ParamSet RigidSurfaceContact::params()
{
    ParamSet motion;
    motion.add("velocity", ParamType::Array, "translation velocity [vx, vy, vz] of the surface, scaled by "
                                             "velocity_curve")
        .inUnit("m/s")
        .withDefault({0.0, 0.0, 0.0});
    motion.string("velocity_curve", "curve scaling the velocity, of the run's total time (default: constant 1)");
    motion.number("angular_velocity", "angular velocity about the surface's axis (cylinder axis; plane or disc "
                                      "normal), right-handed, scaled by angular_velocity_curve")
        .inUnit("rad/s")
        .withDefault(0.0);
    motion.string("angular_velocity_curve", "curve scaling the angular velocity (default: constant 1)");

    ParamSet p;
    p.string("name", "name of the contact in outputs (default contact-N)");
    p.string("nodes", "node set that contacts the surface (or \"faces\")");
    p.string("faces", "face set whose nodes contact the surface; their areas give contact area and pressure");
    p.object("surface", "the rigid analytic surface", AnalyticSurface::params()).required();
    p.object("motion", "prescribed motion of the surface (absent: at rest)", motion);
    p.number("penalty_scale", "penalty stiffness: this times the engine's nodal basis (sum of m / dt_e^2 of the "
                              "node's elements), or with \"soft\" this times m / dt0^2")
        .positive()
        .withDefault(0.1);
    p.boolean("soft", "soft constraint (LS-DYNA SOFT=1): stiffness from the nodal mass and the first time step, "
                      "k = penalty_scale m / dt0^2, for soft bodies on stiff ones")
        .withDefault(false);
    FrictionLaw::addParams(p);
    p.number("penetration_ramp", "time over which penetrations found at the start are pushed out (default: "
                                 "1000 first time steps)")
        .inUnit("s")
        .min(0.0);
    p.add("moment_point", ParamType::Array, "point the moment is reported about (default: the surface's reference "
                                            "point, moving with it)")
        .inUnit("m");
    p.add("patch_directions", ParamType::Array,
          "two directions for the patch length and width (default: plane and disc, x projected on the surface and "
          "normal x that; cylinder, circumferential and axial)");
    return p;
}

RigidSurfaceContact::RigidSurfaceContact(const ConfigNode& node)
    : node_(node),
      surface_(node["surface"]),
      law_(FrictionLaw::fromConfig(node)),
      penaltyScale_(node.number("penalty_scale")),
      soft_(node.boolean("soft"))
{
    if (node.has("motion")) {
        velocity_ = vec(node["motion"].vector3("velocity"));
        angularVelocity_ = node["motion"].number("angular_velocity");
    }
    if (node.has("penetration_ramp")) rampTime_ = node.number("penetration_ramp");
    if (node.has("moment_point")) momentPoint_ = vec(node.vector3("moment_point"));
    if (node.has("patch_directions")) {
        const ConfigNode d = node["patch_directions"];
        if (!d.value().is_array() || d.value().size() != 2) throw d.error("two directions [[x, y, z], [x, y, z]]");
        std::array<Vector3d, 2> e;
        for (std::size_t k = 0; k < 2; ++k) {
            const json& v = d.value()[k];
            if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
                throw d[k].error("a direction [x, y, z]");
            e[k] = Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
            if (!(e[k].norm() > 0.0)) throw d[k].error("a non-zero direction");
            e[k].normalize();
        }
        patchDirections_ = e;
    }
}

void RigidSurfaceContact::bind(const fe::ContactBinding& b)
{
    MeshSurface s = meshSurface(b.mesh, node_, "nodes", "faces");
    nodes_ = std::move(s.nodes);
    area_ = std::move(s.area);
    ids_.clear();
    for (std::int32_t n : nodes_) ids_.push_back(b.mesh.nodeIds[n]);
    if (node_.has("motion")) {
        velocityCurve_ = curveOf(b, node_["motion"], "velocity_curve");
        angularCurve_ = curveOf(b, node_["motion"], "angular_velocity_curve");
    }
}

fe::ContactStart RigidSurfaceContact::initialise(const fe::ContactSetup& setup, fe::ContactState& state)
{
    const std::size_t n = nodes_.size();
    stiffness_.resize(n);
    dampingCoefficient_.resize(n);
    stableDt_ = std::numeric_limits<double>::infinity();
    double kMin = std::numeric_limits<double>::infinity(), kMax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t node = nodes_[i];
        const double m = setup.mass[node];
        const double k = soft_ ? penaltyScale_ * m / (setup.timeStep * setup.timeStep) : penaltyScale_ * setup.penaltyBasis[node];
        if (!(k > 0.0) || !std::isfinite(k))
            throw node_.fail("node " + std::to_string(ids_[i]) + " gets no finite penalty stiffness (" +
                             formatNumber(k) + " N/m)");
        stiffness_[i] = k;
        dampingCoefficient_[i] = 2.0 * law_.damping * std::sqrt(k * m);
        stableDt_ = std::min(stableDt_, springTimeStep(k, m, law_.damping));
        kMin = std::min(kMin, k);
        kMax = std::max(kMax, k);
    }
    ramp_ = rampTime_ ? *rampTime_ : 1000.0 * setup.timeStep;
    state.data.assign(GlobalSize + Stride * n, 0.0);

    fe::ContactStart start;
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t node = nodes_[i];
        const Vector3d x(setup.position[3 * node], setup.position[3 * node + 1], setup.position[3 * node + 2]);
        const SurfaceQuery q = surface_.query(x, Vector3d::Zero(), 0.0);
        if (q.inRange && q.gap < 0.0) {
            state.data[GlobalSize + Stride * i + InitialPenetration] = -q.gap;
            ++start.penetratingNodes;
            start.maxPenetration = std::max(start.maxPenetration, -q.gap);
        }
    }
    start.notes.push_back(std::to_string(n) + " nodes, penalty stiffness " + formatNumber(kMin) + " to " +
                          formatNumber(kMax) + " N/m" + (soft_ ? " (soft)" : "") + ", time step limit " +
                          formatNumber(stableDt_) + " s");
    if (start.penetratingNodes > 0)
        start.notes.push_back("initial penetrations are pushed out over " + formatNumber(ramp_) + " s");
    return start;
}

fe::ContactStepResult RigidSurfaceContact::step(const fe::ContactStep& st, fe::ContactState& state) const
{
    double* g = state.data.data();
    // The surface's motion over the step, at the mid-step time.
    const double tau = st.timeIncrement, tMid = st.time - 0.5 * tau;
    const Vector3d vT = velocity_ * (velocityCurve_ ? (*velocityCurve_)(tMid) : 1.0);
    const double w = angularVelocity_ * (angularCurve_ ? (*angularCurve_)(tMid) : 1.0);
    const Vector3d shiftOld(g[Ux], g[Uy], g[Uz]);
    const Vector3d shift = shiftOld + tau * vT;
    const double angle = g[Rotation] + tau * w;
    for (int k = 0; k < 3; ++k) g[Ux + k] = shift[k];
    g[Rotation] = angle;
    const Vector3d centreMid = surface_.referencePoint() + 0.5 * (shiftOld + shift);
    const Vector3d axis = surface_.axis();
    // Initial penetrations are taken off the penetration, less and less over the ramp, along
    // a smoothstep 1 - (3 r^2 - 2 r^3), r = t / ramp: the nodes leave and arrive without a jump
    // of velocity.
    const double ramped = ramp_ > 0.0 ? std::min(1.0, st.time / ramp_) : 1.0;
    const double offset = 1.0 - ramped * ramped * (3.0 - 2.0 * ramped);

    const auto n = static_cast<std::ptrdiff_t>(nodes_.size());
    const double dt = st.dt;
#pragma omp parallel for schedule(static) if (n > 2048)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::int32_t node = nodes_[i];
        double* s = g + GlobalSize + Stride * static_cast<std::size_t>(i);
        const Vector3d x(st.position[3 * node], st.position[3 * node + 1], st.position[3 * node + 2]);
        const Vector3d dx = dt * Vector3d(st.velocity[3 * node], st.velocity[3 * node + 1], st.velocity[3 * node + 2]);
        // Displacement of the surface's material point at the node over the step.
        const Vector3d dxs = tau * (vT + w * axis.cross(x - 0.5 * dx - centreMid));
        const auto feature = static_cast<SurfaceFeature>(s[Feature]);
        const SurfaceQuery q = surface_.query(x, shift, angle, feature);
        const double p = -q.gap - offset * s[InitialPenetration];
        // The feature for the next step, from where the node is now (AnalyticSurface.hpp): in
        // front of the face, the face; behind its plane outside the rim, the rim; inside the
        // solid, the one it came in by. Initial penetrations came in by the face.
        const SurfaceQuery face = feature == SurfaceFeature::Face ? q : surface_.query(x, shift, angle);
        if (-face.gap - offset * s[InitialPenetration] <= 0.0) s[Feature] = static_cast<double>(SurfaceFeature::Face);
        else if (face.beside) s[Feature] = static_cast<double>(SurfaceFeature::Rim);
        PointForce f;
        Vector3d ft(s[Tangential], s[Tangential + 1], s[Tangential + 2]);
        if (q.inRange && p > 0.0) {
            f = pointForce(law_, p, q.normal, dx - dxs, dt, stiffness_[i], dampingCoefficient_[i], ft);
        } else {
            ft.setZero();
        }
        const Vector3d previous(s[Force], s[Force + 1], s[Force + 2]);
        s[Work] = 0.5 * (previous + f.force).dot(dxs - dx);
        for (int k = 0; k < 3; ++k) {
            s[Force + k] = f.force[k];
            s[Tangential + k] = ft[k];
            st.force[3 * node + k] += f.force[k];
        }
        s[NormalForce] = f.normalForce;
        s[Status] = f.status;
        s[FrictionWork] = f.friction;
        s[DampingWork] = f.damping;
        s[ElasticEnergy] = f.elastic;
    }

    // Sums in node order (the same for any number of threads).
    const Vector3d centre = surface_.referencePoint() + shift;
    std::array<Vector3d, 2> e = patchDirections_ ? *patchDirections_ : inPlaneDirections(axis);
    if (!patchDirections_ && surface_.shape() == AnalyticSurface::Shape::Cylinder) {
        // Along the circumference at the patch (towards its centroid from the axis), and along the axis.
        Vector3d mean = Vector3d::Zero();
        for (std::ptrdiff_t i = 0; i < n; ++i)
            if (g[GlobalSize + Stride * i + Status] != 0.0) {
                const std::int32_t node = nodes_[i];
                mean += Vector3d(st.position[3 * node], st.position[3 * node + 1], st.position[3 * node + 2]) - centre;
            }
        Vector3d radial = mean - mean.dot(axis) * axis;
        if (radial.norm() > 0.0) e = {axis.cross(radial.normalized()), axis};
        else e = {inPlaneDirections(axis)[0], axis};
    }
    ContactPatch patch(momentPoint_ ? *momentPoint_ : centre, e[0], e[1]);
    fe::ContactStepResult r;
    double friction = 0.0, damping = 0.0, elastic = 0.0;
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const double* s = g + GlobalSize + Stride * static_cast<std::size_t>(i);
        r.interfaceWork += s[Work];
        friction += s[FrictionWork];
        damping += s[DampingWork];
        elastic += s[ElasticEnergy];
        if (s[Status] != 0.0) {
            const std::int32_t node = nodes_[i];
            patch.add(Vector3d(st.position[3 * node], st.position[3 * node + 1], st.position[3 * node + 2]),
                      -Vector3d(s[Force], s[Force + 1], s[Force + 2]), area_[i]);
        }
    }
    patch.write(std::span<double>(g, ContactPatch::columns));
    g[Energy] += r.interfaceWork;
    g[Friction] += friction;
    g[Damping] += damping;
    g[Elastic] = elastic;
    r.dissipation = friction + damping;
    r.stableTimeStep = stableDt_;
    return r;
}

std::vector<std::string> RigidSurfaceContact::historyNames() const
{
    auto names = ContactPatch::names();
    for (const char* q : {"energy[J]", "friction[J]", "damping[J]", "elastic[J]", "ux[m]", "uy[m]", "uz[m]", "rotation[rad]"})
        names.push_back(q);
    return names;
}

void RigidSurfaceContact::historyValues(const fe::ContactState& state, std::span<double> values) const
{
    std::copy_n(state.data.begin(), GlobalSize, values.begin());
}

void RigidSurfaceContact::nodeFields(const fe::ContactState& state, std::span<double> pressure,
                                     std::span<std::int32_t> status) const
{
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const double* s = state.data.data() + GlobalSize + Stride * i;
        const std::int32_t node = nodes_[i];
        if (area_[i] > 0.0) pressure[node] += s[NormalForce] / area_[i];
        status[node] = std::max(status[node], static_cast<std::int32_t>(s[Status]));
    }
}

std::vector<fe::ContactConstraint> RigidSurfaceContact::constraints(const fe::ContactState& state,
                                                                    std::span<const double> position) const
{
    const double* g = state.data.data();
    const Vector3d shift(g[Ux], g[Uy], g[Uz]);
    std::vector<fe::ContactConstraint> out;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const double status = g[GlobalSize + Stride * i + Status];
        if (status == 0.0) continue;
        const std::int32_t node = nodes_[i];
        const Vector3d x(position[3 * node], position[3 * node + 1], position[3 * node + 2]);
        const SurfaceQuery q = surface_.query(x, shift, g[Rotation],
                                              static_cast<SurfaceFeature>(g[GlobalSize + Stride * i + Feature]));
        out.push_back({node, {q.normal[0], q.normal[1], q.normal[2]}, status == 1.0});
    }
    return out;
}

}  // namespace tyrelab::contact
