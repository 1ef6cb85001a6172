#include "SphModel.hpp"

#include "ConfigVectors.hpp"

#include "NeighbourList.hpp"
#include "Region.hpp"

#include "tyrelab/Format.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tyrelab::sph {

namespace {

// What walls and rigid bodies share: the contact law.
void addContactParams(ParamSet& p)
{
    p.string("formulation", "normal force: penalty (linear in the overlap) or repulsive (power law, unbounded)")
        .oneOf({"penalty", "repulsive"})
        .withDefault("penalty");
    p.number("penalty_scale", "contact stiffness k = penalty_scale rho0 c^2 spacing").positive().withDefault(1.0);
    p.number("damping", "viscous normal damping, fraction of critical").min(0.0).withDefault(0.1);
    p.number("friction", "Coulomb friction coefficient (0: frictionless)").min(0.0).withDefault(0.0);
}

void readContact(ContactSurface& s, const ConfigNode& n)
{
    s.name = n.string("name");
    s.formulation = n.string("formulation") == "repulsive" ? ContactSurface::Formulation::Repulsive
                                                           : ContactSurface::Formulation::Penalty;
    s.penaltyScale = n.number("penalty_scale");
    s.damping = n.number("damping");
    s.friction = n.number("friction");
}

// A piecewise linear curve [[t0, s0], [t1, s1], ...], refused at its path when malformed.
fe::LoadCurve readCurve(const ConfigNode& c)
{
    std::vector<std::pair<double, double>> points;
    for (std::size_t q = 0; q < c.value().size(); ++q) {
        const auto& pt = c[q].value();
        if (!pt.is_array() || pt.size() != 2 || !pt[0].is_number() || !pt[1].is_number()) throw c[q].error("a point [t, scale]");
        points.emplace_back(pt[0].get<double>(), pt[1].get<double>());
    }
    try {
        return fe::LoadCurve(c.path(), std::move(points));
    } catch (const InputError& e) {
        throw c.fail(e.what());
    }
}

// Prescribed velocity and the load-controlled components of a rigid body.
RigidMotion readMotion(const ConfigNode& rn)
{
    RigidMotion m;
    m.velocity = vec(rn, "velocity");
    if (rn.has("curve")) m.curve = readCurve(rn["curve"]);
    const ConfigNode free = rn["free"];
    for (std::size_t q = 0; q < free.value().size(); ++q) {
        const std::size_t k = std::size_t(free[q].value().get<std::string>()[0] - 'x');
        if (m.free[k]) throw free[q].fail("expected each component once");
        m.free[k] = true;
    }
    if (m.anyFree()) {
        if (!rn.has("mass"))
            throw InputError::at(rn.source(), rn.path() + "/mass", "a mass > 0 [kg] for the free components", "none");
        m.mass = rn.number("mass");
    }
    m.force = vec(rn, "force");
    if (rn.has("force_curve")) m.forceCurve = readCurve(rn["force_curve"]);
    m.gravity = rn.boolean("gravity");
    return m;
}

// The object an optional settings group stands for when it is left out: its own defaults.
json defaultsOf(const ParamSet& fields)
{
    return fields.validate(ConfigNode(std::make_shared<const json>(json::object()), "defaults"));
}

}  // namespace

ParamSet SphModel::params()
{
    ParamSet body;
    body.string("name", "body name").required();
    body.object("region", "the closed region the particles fill: exactly one of box, cylinder, sphere", Region::params())
        .required();
    body.number("spacing", "lattice spacing of the particles (mass = density x spacing^3)").inUnit("m").positive().required();
    body.add("material", ParamType::Object, "material: {\"type\": ..., parameters}").required();
    body.add("initial_velocity", ParamType::Array, "initial velocity [vx, vy, vz]").inUnit("m/s").withDefault({0.0, 0.0, 0.0});

    ParamSet smoothing;
    smoothing.number("cslh", "CSLH: kernel smoothing length H = CSLH h(t), h(0) = h0 = the spacing").positive().withDefault(1.2);
    smoothing.number("hmin", "HMIN: H >= HMIN h0").positive().withDefault(0.2);
    smoothing.number("hmax", "HMAX: H <= HMAX h0").positive().withDefault(2.0);
    smoothing.boolean("gradient_correction", "corrected kernel gradient in the velocity gradient (Randles-Libersky)")
        .withDefault(false);


    ParamSet viscosity;
    viscosity.number("alpha", "linear coefficient (Monaghan alpha)").min(0.0).withDefault(1.0);
    viscosity.number("beta", "quadratic coefficient (Monaghan beta)").min(0.0).withDefault(2.0);

    ParamSet artificialStress;
    artificialStress.number("epsilon", "factor on the tensile principal stresses").positive().withDefault(0.3);
    artificialStress.number("exponent", "exponent n of W(r)/W(spacing)").positive().withDefault(4.0);

    ParamSet damping;
    damping.number("alpha", "mass-weighted damping coefficient").inUnit("1/s").min(0.0);
    damping.number("fraction", "fraction of critical damping zeta at frequency_hz: alpha = 4 pi zeta f").min(0.0);
    damping.number("frequency_hz", "the frequency f of fraction (soil.md: the soil block's fundamental frequency)")
        .inUnit("Hz")
        .positive();
    damping.number("until", "damping ends at this time (default: never)").inUnit("s").positive();

    ParamSet plane;
    plane.add("point", ParamType::Array, "a point of the plane").inUnit("m").required();
    plane.add("normal", ParamType::Array, "normal pointing into the particles").required();

    ParamSet wall;
    wall.string("name", "wall name (history columns)").required();
    wall.add("point", ParamType::Array, "a point of the wall plane").inUnit("m").required();
    wall.add("normal", ParamType::Array, "normal pointing into the particles").required();
    addContactParams(wall);

    ParamSet rigid;
    rigid.string("name", "rigid body name (history columns)").required();
    rigid.object("shape", "exactly one of plane, box, disc", RigidShape::params()).required();
    rigid.add("velocity", ParamType::Array, "prescribed velocity [vx, vy, vz], scaled by the curve")
        .inUnit("m/s")
        .withDefault({0.0, 0.0, 0.0});
    rigid.add("curve", ParamType::Array, "velocity scale over time [[t0, s0], [t1, s1], ...] (default: 1)");
    rigid.add("free", ParamType::Array, "components that move under the forces instead of the prescribed velocity")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("component", ParamType::String, "a component").oneOf({"x", "y", "z"}));
    rigid.number("mass", "mass of the body (required when free is not empty)").inUnit("kg").positive();
    rigid.add("force", ParamType::Array, "applied force [fx, fy, fz] on the free components, scaled by force_curve")
        .inUnit("N")
        .withDefault({0.0, 0.0, 0.0});
    rigid.add("force_curve", ParamType::Array, "applied force scale over time [[t0, s0], [t1, s1], ...] (default: 1)");
    rigid.boolean("gravity", "the analysis gravity acts on the mass (free components)").withDefault(false);
    addContactParams(rigid);

    ParamSet search;
    search.number("skin", "neighbour-list skin in units of the smallest spacing; lists are rebuilt when a particle "
                          "moved half of it")
        .positive()
        .withDefault(0.3);
    search.number("support_margin", "margin of the lists compacted to the kernel supports, in units of the smallest "
                                    "spacing; they are compacted anew when particles moved half of it")
        .min(0.0)
        .withDefault(0.03);

    ParamSet time;
    time.number("end", "end time").inUnit("s").positive().required();
    time.number("cfl", "time step = cfl x min over particles of H / (c + |v|)").positive().max(1.0).withDefault(0.3);
    time.integer("max_steps", "stop with a numerical failure after this many steps (0 = no limit)").min(0).withDefault(0);

    ParamSet output;
    output.number("history_interval", "time between rows of history.csv").inUnit("s").positive().required();
    output.number("field_interval", "time between particle outputs (absent: first and last state only)")
        .inUnit("s")
        .positive();
    output.boolean("fields", "write the particle series particles.pvd").withDefault(true);
    output.boolean("particles_csv", "write particles.csv: the final state of every particle (position, initial "
                                    "position, velocity, pressure, density, von Mises)")
        .withDefault(false);

    ParamSet p;
    p.add("bodies", ParamType::Array, "bodies of particles")
        .required()
        .eachItem(ParamSpec::of("body", ParamType::Object, "a body").withFields(body));
    p.string("kernel", "smoothing kernel").oneOf({"cubic_spline", "wendland_c2"}).withDefault("cubic_spline");
    p.object("smoothing", "smoothing length and its adaptation", smoothing).withDefault(defaultsOf(smoothing));
    p.object("artificial_viscosity", "Monaghan artificial viscosity", viscosity).withDefault(defaultsOf(viscosity));
    p.number("density_diffusion", "delta of the density diffusion term (delta-SPH, Molteni & Colagrossi "
                                 "2009; ~0.1 for fluids, 0 = off): removes the odd-even pressure modes of "
                                 "the continuity equation")
        .min(0.0)
        .withDefault(0.0);
    p.object("artificial_stress", "present: Monaghan artificial stress against the tensile instability", artificialStress);
    p.add("gravity", ParamType::Array, "body force per unit mass [gx, gy, gz]").inUnit("m/s^2").withDefault({0.0, 0.0, 0.0});
    p.number("gravity_ramp", "gravity grows linearly from zero over this time: a sudden load leaves lattice "
                             "pressure modes that no damping removes (docs/sph.md)")
        .inUnit("s")
        .min(0.0)
        .withDefault(0.0);
    p.object("damping", "mass-weighted (global) damping: alpha, or fraction and frequency_hz", damping);
    p.add("symmetry_planes", ParamType::Array, "symmetry planes (ghost particles)")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("plane", ParamType::Object, "a plane").withFields(plane));
    p.add("walls", ParamType::Array, "fixed rigid walls (planes)")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("wall", ParamType::Object, "a wall").withFields(wall));
    p.add("rigid_bodies", ParamType::Array, "analytic rigid bodies, prescribed or load-controlled in each component")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("rigid body", ParamType::Object, "a rigid body").withFields(rigid));
    p.object("neighbour_search", "neighbour lists", search).withDefault(defaultsOf(search));
    p.object("time", "time span and step", time).required();
    p.object("output", "output intervals", output).required();
    return p;
}

SphModel SphModel::build(const ConfigNode& a, const Registry& registry)
{
    SphModel m;
    SphSettings& s = m.settings;
    s.kernel = kernelFromName(a.string("kernel"));
    const ConfigNode sm = a["smoothing"];
    s.cslh = sm.number("cslh");
    s.hmin = sm.number("hmin");
    s.hmax = sm.number("hmax");
    if (!(s.hmin < s.cslh && s.cslh < s.hmax))
        throw sm.fail("expected HMIN < CSLH < HMAX (the bounds HMIN h0 < CSLH h < HMAX h0 must hold at the start), found " +
                      formatNumber(s.hmin) + ", " + formatNumber(s.cslh) + ", " + formatNumber(s.hmax));
    s.gradientCorrection = sm.boolean("gradient_correction");
    s.densityDiffusion = a.number("density_diffusion");
    s.viscosityAlpha = a["artificial_viscosity"].number("alpha");
    s.viscosityBeta = a["artificial_viscosity"].number("beta");
    if (a.has("artificial_stress")) {
        s.artificialStress = true;
        s.artificialStressEpsilon = a["artificial_stress"].number("epsilon");
        s.artificialStressExponent = a["artificial_stress"].number("exponent");
    }
    s.gravity = vec(a, "gravity");
    s.gravityRamp = a.number("gravity_ramp");
    if (a.has("damping")) {
        const ConfigNode d = a["damping"];
        if (d.has("alpha") == (d.has("fraction") || d.has("frequency_hz")))
            throw d.fail("expected either \"alpha\" or \"fraction\" with \"frequency_hz\"");
        if (d.has("alpha"))
            s.dampingAlpha = d.number("alpha");
        else {
            if (!d.has("fraction") || !d.has("frequency_hz"))
                throw d.fail("expected both \"fraction\" and \"frequency_hz\" (alpha = 4 pi fraction frequency_hz)");
            s.dampingAlpha = 4.0 * std::numbers::pi * d.number("fraction") * d.number("frequency_hz");
        }
        if (d.has("until")) s.dampingUntil = d.number("until");
    }
    s.cfl = a["time"].number("cfl");
    s.endTime = a["time"].number("end");
    s.maxSteps = a["time"].integer("max_steps");
    s.historyInterval = a["output"].number("history_interval");
    s.fieldInterval = a["output"].has("field_interval") ? a["output"].number("field_interval") : 0.0;
    s.fields = a["output"].boolean("fields");
    s.finalParticlesCsv = a["output"].boolean("particles_csv");

    // Bodies: lattice, material, and the particles in cell order within each body.
    ParticleSet& p = m.particles;
    Vec3 domainLo = Vec3::Constant(std::numeric_limits<double>::infinity()), domainHi = -domainLo;
    double smallestSpacing = std::numeric_limits<double>::infinity();
    const ConfigNode bodies = a["bodies"];
    for (std::size_t b = 0; b < bodies.value().size(); ++b) {
        const ConfigNode bn = bodies[b];
        Body body;
        body.name = bn.string("name");
        for (const Body& other : m.bodies)
            if (other.name == body.name) throw bn["name"].fail("expected a unique body name, found '" + body.name + "' twice");
        const Region region(bn["region"]);
        body.spacing = bn.number("spacing");
        if (body.spacing > region.smallestExtent())
            throw bn["spacing"].fail("expected a spacing no larger than the body (its smallest extent is " +
                                     formatNumber(region.smallestExtent()) + " m), found " + formatNumber(body.spacing) + " m");
        body.material = registry.create<Material>(ComponentKind::Material, bn["material"]);
        body.density = body.material->density();
        std::vector<Vec3> points = region.lattice(body.spacing);
        if (points.empty())
            throw bn["spacing"].fail("expected a spacing that puts at least one particle in the region, found " +
                                     formatNumber(body.spacing) + " m");
        const auto order = cellOrder(points, 2.0 * s.cslh * body.spacing);
        const Vec3 v0 = vec(bn, "initial_velocity");
        body.begin = p.x0.size();
        for (std::size_t k : order) {
            p.x0.push_back(points[k]);
            p.v.push_back(v0);
            p.rho0.push_back(body.density);
            p.spacing.push_back(body.spacing);
            p.mass.push_back(body.density * body.spacing * body.spacing * body.spacing);
            p.body.push_back(std::int32_t(m.bodies.size()));
            p.id.push_back(std::int32_t(p.id.size()));
        }
        body.end = p.x0.size();
        body.historySize = body.material->historySize();
        body.history.assign(body.historySize * (body.end - body.begin), 0.0);
        body.material->initialiseHistory(body.history);
        domainLo = domainLo.cwiseMin(region.lower());
        domainHi = domainHi.cwiseMax(region.upper());
        smallestSpacing = std::min(smallestSpacing, body.spacing);
        m.bodies.push_back(std::move(body));
    }
    const std::size_t n = p.x0.size();
    p.real = n;
    p.x = p.x0;
    p.v.resize(n);
    p.resizeAll(n, s.artificialStress);
    p.a.assign(n, Vec3::Zero());
    p.energy.assign(n, 0.0);
    p.viscousHeat.assign(n, 0.0);
    p.viscousPower.assign(n, 0.0);
    p.F.assign(n, Mat3::Identity());
    p.L.assign(n, Mat3::Zero());
    p.densityDiffusion.assign(n, 0.0);
    p.neighbours.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        p.rho[i] = p.rho0[i];
        p.h[i] = s.cslh * p.spacing[i];
        p.stress[i].setZero();
    }
    s.skin = a["neighbour_search"].number("skin") * smallestSpacing;
    s.supportMargin = a["neighbour_search"].number("support_margin") * smallestSpacing;

    const ConfigNode planes = a["symmetry_planes"];
    for (std::size_t k = 0; k < planes.value().size(); ++k)
        m.symmetry.push_back({vec(planes[k], "point"), unit(planes[k], "normal")});
    // The domain with its mirror images: what a rigid plate may cover.
    for (const SymmetryPlane& plane : m.symmetry)
        for (int k = 0; k < 3; ++k)
            if (std::abs(std::abs(plane.normal[k]) - 1.0) < 1e-12) {
                const double c = plane.point[k];
                domainLo[k] = std::min(domainLo[k], 2.0 * c - domainHi[k]);
                domainHi[k] = std::max(domainHi[k], 2.0 * c - domainLo[k]);
            }

    const ConfigNode walls = a["walls"];
    for (std::size_t k = 0; k < walls.value().size(); ++k) {
        ContactSurface w{.name = {}, .shape = RigidShape::plane(vec(walls[k], "point"), unit(walls[k], "normal"))};
        readContact(w, walls[k]);
        m.surfaces.push_back(std::move(w));
    }
    m.walls = m.surfaces.size();
    const ConfigNode rigid = a["rigid_bodies"];
    for (std::size_t k = 0; k < rigid.value().size(); ++k) {
        const ConfigNode rn = rigid[k];
        ContactSurface r{.name = {}, .shape = RigidShape(rn["shape"])};
        readContact(r, rn);
        r.motion = readMotion(rn);
        if (r.shape.kind() == RigidShape::Kind::Disc) {
            // The plate must fit on the particles across its faces (with the mirror images of
            // the symmetry planes): a plate wider than the box pushes on nothing at its rim.
            const Vec3& axis = r.shape.axis();
            for (int q = 0; q < 3; ++q) {
                if (std::abs(axis[q]) > 0.5) continue;
                const double reach = r.shape.radius() * std::sqrt(std::max(0.0, 1.0 - axis[q] * axis[q]));
                const double c = r.shape.reference()[q];
                if (c - reach < domainLo[q] - 1e-12 || c + reach > domainHi[q] + 1e-12)
                    throw rn["shape"]["disc"]["radius"].fail(
                        "expected a plate inside the particle domain across its faces (" + std::string(1, char('x' + q)) +
                        " from " + formatNumber(domainLo[q]) + " to " + formatNumber(domainHi[q]) +
                        " m with the symmetry images), found radius " + formatNumber(r.shape.radius()) + " m reaching " +
                        formatNumber(c - reach) + " to " + formatNumber(c + reach) + " m");
            }
        }
        m.surfaces.push_back(std::move(r));
    }
    // Names head history columns: one name, one thing.
    for (std::size_t k = 0; k < m.surfaces.size(); ++k) {
        const ConfigNode where = k < m.walls ? walls[k]["name"] : rigid[k - m.walls]["name"];
        for (std::size_t q = 0; q < k; ++q)
            if (m.surfaces[q].name == m.surfaces[k].name)
                throw where.fail("expected a name no other wall or rigid body has, found '" + m.surfaces[k].name + "'");
        for (const Body& b : m.bodies)
            if (b.name == m.surfaces[k].name)
                throw where.fail("expected a name no body has, found '" + b.name + "'");
    }
    return m;
}

}  // namespace tyrelab::sph
