#include "ExplicitModel.hpp"

#include "tyrelab/fe/NamedSet.hpp"
#include "tyrelab/Errors.hpp"
#include "tyrelab/Format.hpp"
#include "tyrelab/fe/MeshSource.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace tyrelab::fe {

namespace {


const LoadCurve* curveOf(const ExplicitModel& m, const ConfigNode& item)
{
    if (!item.has("curve")) return nullptr;
    const ConfigNode c = item["curve"];
    const auto it = m.curves.find(c.value().get<std::string>());
    if (it == m.curves.end()) throw c.fail("no curve '" + c.value().get<std::string>() + "' in \"curves\"");
    return &it->second;
}

// Components of a node set's condition: x, y, z and, on nodes with rotational degrees of
// freedom, rx, ry, rz. Without "components": all translations, and for "fixed" the rotations
// too (clamped, Abaqus' ENCASTRE).
std::array<bool, 6> componentsOf(const ConfigNode& item, bool fixed)
{
    if (!item.has("components")) return {true, true, true, fixed, fixed, fixed};
    std::array<bool, 6> on{};
    const ConfigNode c = item["components"];
    const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
    for (std::size_t i = 0; i < c.value().size(); ++i) {
        const std::string s = c.value()[i].get<std::string>();
        int k = -1;
        for (int j = 0; j < 6; ++j)
            if (s == names[j]) k = j;
        if (k < 0) throw c[i].error("one of \"x\", \"y\", \"z\", \"rx\", \"ry\", \"rz\"");
        on[k] = true;
    }
    return on;
}

// The nodes of a set that have rotational degrees of freedom; an error naming `where` if none has.
void requireRotations(const ExplicitModel& m, const std::vector<std::int32_t>& nodes, const ConfigNode& where,
                      const std::string& what)
{
    for (std::int32_t n : nodes)
        if (m.hasRotations() && m.rotationalNodes[n]) return;
    throw where.fail(what + ": no node of the set has rotational degrees of freedom (they belong to no shell part)");
}

// Components of a rigid body's motion: x, y, z (reference point), rx, ry, rz (rotation about
// the global axes) or, for a body with a rotation axis, spin.
std::array<bool, 6> rigidComponentsOf(const ConfigNode& item, const RigidBody& body)
{
    if (!item.has("components")) {
        if (body.rotationAxis) return {true, true, true, true, false, false};
        return {true, true, true, true, true, true};
    }
    std::array<bool, 6> on{};
    const ConfigNode c = item["components"];
    const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
    for (std::size_t i = 0; i < c.value().size(); ++i) {
        const std::string s = c.value()[i].get<std::string>();
        int k = -1;
        for (int j = 0; j < 6; ++j)
            if (s == names[j]) k = j;
        if (body.rotationAxis) {
            if (k >= 3) throw c[i].fail("rigid body '" + body.name + "' rotates about its rotation_axis only: use \"spin\"");
            if (s == "spin") k = 3;
        } else if (s == "spin") {
            throw c[i].fail("\"spin\" needs a rotation_axis on rigid body '" + body.name + "'");
        }
        if (k < 0) throw c[i].error(body.rotationAxis ? "one of \"x\", \"y\", \"z\", \"spin\""
                                                      : "one of \"x\", \"y\", \"z\", \"rx\", \"ry\", \"rz\"");
        on[k] = true;
    }
    return on;
}

std::int32_t rigidBodyIndex(const ExplicitModel& m, const ConfigNode& node)
{
    const std::string name = node.value().get<std::string>();
    std::vector<std::string> names;
    for (std::size_t b = 0; b < m.rigidBodies.size(); ++b) {
        if (m.rigidBodies[b].name == name) return static_cast<std::int32_t>(b);
        names.push_back(m.rigidBodies[b].name);
    }
    std::string msg = "no rigid body '" + name + "' in \"rigid_bodies\"";
    const auto near = closestNames(name, names);
    if (!near.empty()) msg += " (did you mean '" + near.front() + "'?)";
    throw node.fail(msg);
}

std::optional<Vec3> optionalVector(const ConfigNode& node, const std::string& key)
{
    if (!node.has(key)) return std::nullopt;
    return node.vector3(key);
}

// Rigid bodies (none without `bodies`): their rigid parts' nodes and attached nodes; every rigid
// part in one body, no node in two, no tied node (its motion follows its masters').
void buildRigidBodies(ExplicitModel& m, const std::optional<ConfigNode>& bodies, const ConfigNode& analysis)
{
    std::vector<int> nodeOwner(m.mesh.nodeCount(), -1);
    std::vector<int> partOwner(m.parts.size(), -1);
    for (std::size_t b = 0; bodies && b < bodies->value().size(); ++b) {
        const ConfigNode bn = (*bodies)[b];
        RigidBody body;
        body.name = bn.string("name");
        for (const auto& other : m.rigidBodies)
            if (other.name == body.name) throw bn["name"].fail("a second rigid body named '" + body.name + "'");
        std::vector<std::int32_t> nodes;
        const ConfigNode parts = bn["parts"];
        for (std::size_t i = 0; i < parts.value().size(); ++i) {
            const std::string name = parts.value()[i].get<std::string>();
            const auto it = std::find_if(m.parts.begin(), m.parts.end(), [&](const Part& p) { return p.name == name; });
            if (it == m.parts.end()) throw parts[i].fail("no part '" + name + "'");
            if (!it->rigid) throw parts[i].fail("part '" + name + "' is not rigid (give it \"rigid\": true)");
            const auto p = static_cast<std::size_t>(it - m.parts.begin());
            if (partOwner[p] >= 0)
                throw parts[i].fail("part '" + name + "' is already in rigid body '" + m.rigidBodies[partOwner[p]].name + "'");
            partOwner[p] = static_cast<int>(b);
            nodes.insert(nodes.end(), it->block.connectivity.begin(), it->block.connectivity.end());
        }
        if (bn.has("nodes")) {
            const auto& set = namedSet(m.mesh.nodeSets, bn["nodes"], "node set");
            nodes.insert(nodes.end(), set.begin(), set.end());
        }
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        if (nodes.empty()) throw bn.fail("a rigid body needs \"parts\" (rigid parts) or \"nodes\" (a node set)");
        for (std::int32_t i : nodes) {
            if (nodeOwner[i] >= 0)
                throw bn.fail("node " + std::to_string(m.mesh.nodeIds[i]) + " is also in rigid body '" +
                              m.rigidBodies[nodeOwner[i]].name + "'");
            if (m.isTied(i))
                throw bn.fail("node " + std::to_string(m.mesh.nodeIds[i]) + " of rigid body '" + body.name +
                              "' is tied to master nodes by the mesh: it cannot be in a rigid body (its masters can)");
            nodeOwner[i] = static_cast<int>(b);
        }
        body.nodes = std::move(nodes);
        body.referencePoint = optionalVector(bn, "reference_point");
        body.rotationAxis = optionalVector(bn, "rotation_axis");
        if (body.rotationAxis) {
            auto& a = *body.rotationAxis;
            const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
            if (!(norm > 0.0)) throw bn["rotation_axis"].error("a non-zero direction");
            for (double& v : a) v /= norm;
        }
        body.initialVelocity = bn.vector3("initial_velocity");
        body.initialAngularVelocity = bn.vector3("initial_angular_velocity");
        m.rigidBodies.push_back(std::move(body));
    }
    for (std::size_t p = 0; p < m.parts.size(); ++p)
        if (m.parts[p].rigid && partOwner[p] < 0)
            throw (bodies ? *bodies : analysis).fail("rigid part '" + m.parts[p].name + "' belongs to no rigid body");
}

void buildParts(ExplicitModel& m, const ConfigNode& partsNode, const Registry& registry)
{
    std::vector<std::vector<int>> owner(m.mesh.blocks.size());
    for (std::size_t b = 0; b < m.mesh.blocks.size(); ++b) owner[b].assign(m.mesh.blocks[b].size(), -1);
    for (std::size_t p = 0; p < partsNode.value().size(); ++p) {
        const ConfigNode pn = partsNode[p];
        Part part;
        part.name = pn.string("name");
        const auto& elements = namedSet(m.mesh.elementSets, pn["elements"], "element set");
        part.material = registry.create<Material>(ComponentKind::Material, pn["material"]);
        part.formulation = registry.create<ElementFormulation>(ComponentKind::Element, pn["element"]);
        if (const std::string variant = part.formulation->fullyIntegratedVariant(); !variant.empty())
            part.eigenFormulation = registry.create<ElementFormulation>(
                ComponentKind::Element,
                ConfigNode(std::make_shared<const json>(json{{"type", variant}}),
                           pn.source() + ": " + pn["element"].path() + " (its fully integrated variant " + variant + ")"));
        part.block.name = part.name;
        part.rigid = pn.boolean("rigid");
        part.block.topology = part.formulation->topology();
        for (const auto& ref : elements) {
            const ElementBlock& src = m.mesh.blocks[ref.block];
            if (src.topology != part.block.topology)
                throw pn["element"].fail("element '" + pn["element"].string("type") + "' is for " +
                                         std::string(topologyName(part.block.topology)) + " cells, but set '" +
                                         pn.string("elements") + "' holds " + std::string(topologyName(src.topology)));
            int& o = owner[ref.block][ref.element];
            if (o >= 0)
                throw pn["elements"].fail("element " + std::to_string(src.ids[ref.element]) +
                                          " is already in part '" + m.parts[o].name + "'");
            o = static_cast<int>(p);
            const auto nodes = src.nodes(ref.element);
            part.block.connectivity.insert(part.block.connectivity.end(), nodes.begin(), nodes.end());
            part.block.ids.push_back(src.ids[ref.element]);
        }
        if (part.block.size() == 0) throw pn["elements"].fail("the set is empty");
        m.parts.push_back(std::move(part));
    }
    for (std::size_t b = 0; b < owner.size(); ++b)
        for (std::size_t e = 0; e < owner[b].size(); ++e)
            if (owner[b][e] < 0)
                throw partsNode.fail("element " + std::to_string(m.mesh.blocks[b].ids[e]) +
                                     " belongs to no part (every element needs a material and a formulation)");
    for (auto& part : m.parts) {
        part.assembly.emplace(part.block, m.mesh.nodeCount());
        if (part.formulation->dofsPerNode() != 6) continue;
        m.rotationalNodes.resize(m.mesh.nodeCount(), 0);
        for (std::int32_t n : part.assembly->nodes()) m.rotationalNodes[n] = 1;
    }
}

// Node sets the config defines by region, beside the mesh's own: the nodes inside a box, or
// the node nearest a point (a point support, a load point, a probe).
void addRegionSets(Mesh& mesh, const ConfigNode& sets)
{
    for (const auto& [name, spec] : sets.value().items()) {
        const ConfigNode s = sets[name];
        if (mesh.nodeSets.count(name)) throw s.fail("the mesh already has a node set named '" + name + "'");
        if (!spec.is_object() || s.has("nearest") == (s.has("box_min") || s.has("box_max")))
            throw s.fail("{\"nearest\": [x, y, z]} or {\"box_min\": [x, y, z], \"box_max\": [x, y, z]}");
        std::vector<std::int32_t> nodes;
        const auto& xyz = mesh.coordinates;
        if (s.has("nearest")) {
            const Vec3 p = s.vector3("nearest");
            double best = std::numeric_limits<double>::infinity();
            std::int32_t at = 0;
            for (std::size_t i = 0; i < mesh.nodeCount(); ++i) {
                const double d = std::hypot(xyz[3 * i] - p[0], xyz[3 * i + 1] - p[1], xyz[3 * i + 2] - p[2]);
                if (d < best) best = d, at = static_cast<std::int32_t>(i);
            }
            nodes.push_back(at);
        } else {
            if (!s.has("box_min") || !s.has("box_max")) throw s.fail("give both \"box_min\" and \"box_max\"");
            const Vec3 lo = s.vector3("box_min"), hi = s.vector3("box_max");
            for (std::size_t i = 0; i < mesh.nodeCount(); ++i) {
                bool inside = true;
                for (int k = 0; k < 3; ++k) inside = inside && xyz[3 * i + k] >= lo[k] && xyz[3 * i + k] <= hi[k];
                if (inside) nodes.push_back(static_cast<std::int32_t>(i));
            }
            if (nodes.empty()) throw s.fail("no node of the mesh lies in this box");
        }
        mesh.nodeSets.emplace(name, std::move(nodes));
    }
}

// An eigen extraction's options (a step's "frequency", an entry of its "extract_modes").
ExtractionRequest extractionOf(const ExplicitModel& m, const ConfigNode& q, const std::string& name)
{
    ExtractionRequest r;
    r.name = name;
    r.modes = static_cast<int>(q.integer("modes"));
    if (q.has("shift_hz")) r.shiftHz = q.number("shift_hz");
    r.lumpedMass = q.string("mass") == "lumped";
    r.geometricStiffness = q.boolean("geometric_stiffness");
    r.loadStiffness = q.string("load_stiffness") == "off" ? PressureStiffness::Off : PressureStiffness::Symmetric;
    r.fullyIntegrated = q.boolean("fully_integrated");
    r.contactConstraints = q.boolean("contact_constraints");
    r.sturmCheck = q.boolean("sturm_check");
    if (q.has("label_nodes")) {
        r.labels.set = q.string("label_nodes");
        r.labels.nodes = namedSet(m.mesh.nodeSets, q["label_nodes"], "node set");
    }
    if (q.has("ring_axis")) {
        const Vec3 axis = q.vector3("ring_axis");
        const double norm = std::hypot(axis[0], axis[1], axis[2]);
        if (!(norm > 0.0)) throw q["ring_axis"].fail("a non-zero axis [ax, ay, az]");
        r.labels.ringAxis = Vec3{axis[0] / norm, axis[1] / norm, axis[2] / norm};
    }
    if (q.has("ring_center")) {
        if (!r.labels.ringAxis) throw q["ring_center"].fail("\"ring_center\" goes with \"ring_axis\"");
        r.labels.ringCenter = q.vector3("ring_center");
    }
    r.labels.maxWaveNumber = static_cast<int>(q.integer("max_wave_number"));
    r.labels.pairTolerance = q.number("pair_tolerance");
    return r;
}

void checkExtractionTimes(const Step& step, const ConfigNode& node)
{
    for (const auto& r : step.extractions)
        if (r.at > step.duration)
            throw node["extract_modes"].fail("extraction '" + r.name + "' at step time " + formatNumber(r.at) +
                                             " s is past the step's duration " + formatNumber(step.duration) + " s");
}

// The constraints, loads and damping of one step, from `node` (a step, or the analysis
// itself for a config without steps).
void buildStep(const ExplicitModel& m, const ConfigNode& node, Step& step)
{
    const ConfigNode bcs = node["boundary"];
    for (std::size_t i = 0; i < bcs.value().size(); ++i) {
        const ConfigNode b = bcs[i];
        if (b.has("nodes") == b.has("rigid_body")) throw b.fail("give \"nodes\" (a node set) or \"rigid_body\"");
        const std::string kind = b.string("type");
        if (b.has("rigid_body")) {
            RigidConstraint c;
            c.body = rigidBodyIndex(m, b["rigid_body"]);
            c.components = rigidComponentsOf(b, m.rigidBodies[c.body]);
            c.kind = kind == "fixed" ? RigidConstraint::Kind::Fixed
                     : kind == "velocity" ? RigidConstraint::Kind::Velocity
                                          : RigidConstraint::Kind::Displacement;
            if (c.kind == RigidConstraint::Kind::Displacement && (c.components[3] || c.components[4] || c.components[5]))
                throw b.fail("rotations of a rigid body are prescribed as \"fixed\" or \"velocity\" [rad/s]");
            c.value = b.number("value");
            c.curve = curveOf(m, b);
            step.rigidConstraints.push_back(c);
            continue;
        }
        Constraint c;
        c.set = b.string("nodes");
        c.nodes = namedSet(m.mesh.nodeSets, b["nodes"], "node set");
        c.components = componentsOf(b, kind == "fixed");
        if (b.has("components") && (c.components[3] || c.components[4] || c.components[5])) {
            requireRotations(m, c.nodes, b["components"], "rotations rx, ry, rz");
            if (kind == "displacement")
                throw b["components"].fail("rotations of nodes are prescribed as \"fixed\" or \"velocity\" [rad/s]");
        }
        for (std::int32_t n : c.nodes) {
            for (const auto& body : m.rigidBodies)
                if (std::binary_search(body.nodes.begin(), body.nodes.end(), n))
                    throw b["nodes"].fail("node " + std::to_string(m.mesh.nodeIds[n]) + " of set '" + c.set +
                                          "' moves with rigid body '" + body.name + "': constrain the body instead");
            if (m.isTied(n))
                throw b["nodes"].fail("node " + std::to_string(m.mesh.nodeIds[n]) + " of set '" + c.set +
                                      "' is tied to master nodes by the mesh (its motion follows theirs): "
                                      "constrain its masters instead");
        }
        c.kind = kind == "fixed" ? Constraint::Kind::Fixed
                 : kind == "velocity" ? Constraint::Kind::Velocity
                                      : Constraint::Kind::Displacement;
        c.value = b.number("value");
        c.curve = curveOf(m, b);
        step.constraints.push_back(std::move(c));
    }

    const ConfigNode loads = node["loads"];
    for (std::size_t i = 0; i < loads.value().size(); ++i) {
        const ConfigNode l = loads[i];
        const std::string type = l.string("type");
        if (type == "nodal_force") {
            if (!l.has("nodes") || !l.has("force")) throw l.fail("a nodal_force needs \"nodes\" and \"force\"");
            step.nodalForces.push_back({namedSet(m.mesh.nodeSets, l["nodes"], "node set"), l.vector3("force"), curveOf(m, l)});
        } else if (type == "nodal_moment") {
            if (!l.has("nodes") || !l.has("moment")) throw l.fail("a nodal_moment needs \"nodes\" and \"moment\"");
            const auto& nodes = namedSet(m.mesh.nodeSets, l["nodes"], "node set");
            requireRotations(m, nodes, l["nodes"], "a nodal_moment");
            step.nodalMoments.push_back({nodes, l.vector3("moment"), curveOf(m, l)});
        } else if (type == "pressure") {
            if (!l.has("faces") || !l.has("value")) throw l.fail("a pressure needs \"faces\" and \"value\"");
            PressureLoad p;
            for (const auto& f : namedSet(m.mesh.faceSets, l["faces"], "face set")) {
                const ElementBlock& blk = m.mesh.blocks[f.block];
                const auto nodes = blk.nodes(f.element);
                const auto& local = cellFaces(blk.topology)[f.face];
                p.faces.push_back({nodes[local[0]], nodes[local[1]], nodes[local[2]], nodes[local[3]]});
            }
            p.value = l.number("value");
            p.curve = curveOf(m, l);
            step.pressures.push_back(std::move(p));
        } else if (type == "rigid_body_force") {
            if (!l.has("rigid_body")) throw l.fail("a rigid_body_force needs \"rigid_body\"");
            RigidLoad r;
            r.body = rigidBodyIndex(m, l["rigid_body"]);
            if (l.has("force")) r.force = l.vector3("force");
            if (l.has("moment")) r.moment = l.vector3("moment");
            r.curve = curveOf(m, l);
            step.rigidLoads.push_back(r);
        } else {
            if (!l.has("acceleration")) throw l.fail("gravity needs \"acceleration\": [ax, ay, az]");
            step.gravity.push_back({l.vector3("acceleration"), curveOf(m, l)});
        }
    }

    const ConfigNode damping = node["damping"];
    double previous = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < damping.value().size(); ++i) {
        const ConfigNode d = damping[i];
        const double until = d.has("until") ? d.number("until") : std::numeric_limits<double>::infinity();
        if (!(until > previous)) throw d.fail("damping stages must have increasing \"until\" times");
        const bool byAlpha = d.has("alpha"), byFraction = d.has("fraction") || d.has("frequency_hz");
        const bool relaxing = d.boolean("dynamic_relaxation");
        if (int(byAlpha) + int(byFraction) + int(relaxing) != 1)
            throw d.fail("give one of \"alpha\" [1/s], \"fraction\" of critical with \"frequency_hz\", or "
                         "\"dynamic_relaxation\": true");
        if (byFraction && !(d.has("fraction") && d.has("frequency_hz")))
            throw d.fail("\"fraction\" and \"frequency_hz\" go together");
        // Mass-proportional damping of a mode of frequency f at fraction zeta: alpha = 4 pi zeta f
        // (soil.md, "Global mass-weighted damping").
        const double alpha = relaxing  ? 0.0
                             : byAlpha ? d.number("alpha")
                                       : 4.0 * std::numbers::pi * d.number("fraction") * d.number("frequency_hz");
        step.damping.push_back({until, alpha, relaxing ? d.number("relaxation_factor") : 0.0});
        previous = until;
    }

    if (node.has("static")) {
        const ConfigNode st = node["static"];
        if (!step.damping.empty())
            throw node["damping"].fail("a static step is damped by its dynamic relaxation; give no \"damping\"");
        StaticControl control;
        control.tolerance = st.number("tolerance");
        control.rampIterations = st.integer("ramp_iterations");
        control.maxIterations = st.integer("max_iterations");
        if (st.string("solver") == "newton") {
            control.solver = StaticControl::Solver::Newton;
            if (!m.contacts.empty())
                throw st["solver"].fail("the Newton solver does not take contacts yet; use \"dynamic_relaxation\"");
            // Rigid bodies: only held ones, each component fixed or displaced (a rim held or
            // pushed), whose nodes are then prescribed.
            for (std::size_t b = 0; b < m.rigidBodies.size(); ++b) {
                std::array<bool, 6> held{};
                if (m.rigidBodies[b].rotationAxis) held[4] = held[5] = true;
                for (const auto& c : step.rigidConstraints)
                    if (c.body == static_cast<std::int32_t>(b) && c.kind != RigidConstraint::Kind::Velocity)
                        for (int k = 0; k < 6; ++k) held[k] = held[k] || c.components[k];
                if (std::find(held.begin(), held.end(), false) != held.end())
                    throw st["solver"].fail("the Newton solver takes rigid bodies held in all their components (fixed, "
                                            "or displacements of the reference point); rigid body '" +
                                            m.rigidBodies[b].name + "' is not: use \"dynamic_relaxation\"");
            }
            for (const auto& c : step.constraints)
                if (c.kind == Constraint::Kind::Velocity)
                    throw node["boundary"].fail("a Newton static step prescribes displacements, not velocities (set '" +
                                                c.set + "')");
        }
        control.increments = static_cast<int>(st.integer("increments"));
        control.maxCutbacks = static_cast<int>(st.integer("max_cutbacks"));
        control.newtonIterations = static_cast<int>(st.integer("newton_iterations"));
        step.equilibrium = control;
    }
    if (node.has("max_time_increment")) step.maxTimeIncrement = node.number("max_time_increment");

    // Eigen extractions and Newton steps assemble matrices, which hold neither 6-dof (shell)
    // parts nor node ties yet.
    if ((m.hasRotations() || !m.mesh.ties.empty()) &&
        (node.has("frequency") || !node["extract_modes"].value().empty() ||
         (step.equilibrium && step.equilibrium->solver == StaticControl::Solver::Newton))) {
        const char* key = node.has("frequency") ? "frequency" : node.has("static") ? "static" : "extract_modes";
        const std::string what = m.hasRotations() ? "parts with rotational degrees of freedom (shells) are"
                                                  : "node ties of the mesh (multi-point constraints) are";
        throw node[key].fail(what + " not yet supported by eigen extractions and the Newton solver; use dynamic "
                                    "steps or \"dynamic_relaxation\"");
    }
    if (node.has("frequency")) {
        for (const char* key : {"loads", "damping"})
            if (!node[key].value().empty())
                throw node[key].fail(std::string("a frequency step takes the state of the step before it; give no \"") +
                                     key + "\" (its boundary conditions are the constraints of the modes)");
        for (const char* key : {"static", "max_time_increment"})
            if (node.has(key)) throw node[key].fail("not in a frequency step");
        if (!node["extract_modes"].value().empty()) throw node["extract_modes"].fail("not in a frequency step");
        if (node["frequency"].has("at")) throw node["frequency"]["at"].fail("a frequency step has no time (\"at\" is for extract_modes)");
        step.frequency = extractionOf(m, node["frequency"], step.name);
    }
    const ConfigNode extractions = node["extract_modes"];
    for (std::size_t i = 0; i < extractions.value().size(); ++i) {
        const ConfigNode q = extractions[i];
        if (step.equilibrium) throw q.fail("a static step has no instants: add a frequency step after it");
        if (!q.has("at")) throw q.fail("\"at\" is required: the step time of the extraction [s]");
        ExtractionRequest r =
            extractionOf(m, q, q.has("name") ? q.string("name") : step.name + "-modes-" + std::to_string(i + 1));
        r.at = q.number("at");
        if (!step.extractions.empty() && !(r.at > step.extractions.back().at))
            throw q["at"].fail("extractions in increasing order of \"at\"");
        step.extractions.push_back(std::move(r));
    }
}

// The parts and rigid bodies the mesh source proposes (MeshSource::defaultModel), checked by the
// declarations of a config's own and under a source that names the mesh source, so that an
// error in them says where it comes from.
ConfigNode proposedModel(const ConfigNode& a, const MeshSource& source)
{
    ParamSet declarations;
    ExplicitModel::addPartParams(declarations);
    const ConfigNode raw(std::make_shared<const json>(source.defaultModel()),
                         a.source() + ": " + a["mesh"].path() + " (parts and rigid bodies of the '" +
                             a["mesh"].string("type") + "' mesh source)");
    return ConfigNode(std::make_shared<const json>(declarations.validate(raw)), raw.source());
}

// The mesh's node ties: the per-node mask, and a node with rotations (a shell node) tied to
// masters that all have them too, so that its moments have rotations to go to.
void markTies(ExplicitModel& m, const ConfigNode& mesh)
{
    if (m.mesh.ties.empty()) return;
    m.tiedNodes.assign(m.mesh.nodeCount(), 0);
    for (const auto& t : m.mesh.ties) {
        m.tiedNodes[t.node] = 1;
        if (!m.hasRotations() || !m.rotationalNodes[t.node]) continue;
        for (int i = 0; i < t.count; ++i)
            if (!m.rotationalNodes[t.masters[i]])
                throw mesh.fail("node " + std::to_string(m.mesh.nodeIds[t.node]) +
                                " has rotations (a shell node) but its tie's master " +
                                std::to_string(m.mesh.nodeIds[t.masters[i]]) + " has none");
    }
}

}  // namespace

void ExplicitModel::addPartParams(ParamSet& p)
{
    ParamSet part;
    part.string("name", "part name").required();
    part.string("elements", "element set of the mesh (\"all\" for every element)").required();
    part.add("material", ParamType::Object, "material: {\"type\": ..., parameters}").required();
    part.add("element", ParamType::Object, "element formulation: {\"type\": \"hex8_reduced\", ...}").required();
    part.boolean("rigid", "rigid part: its elements give mass and inertia only; it moves with a rigid body")
        .withDefault(false);

    ParamSet body;
    body.string("name", "rigid body name").required();
    body.add("parts", ParamType::Array, "rigid parts that make up the body")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("part", ParamType::String, "a part name"));
    body.string("nodes", "node set of deformable parts attached to the body (shared nodes, e.g. a bead on its rim)");
    body.add("reference_point", ParamType::Array, "point whose motion the body's constraints prescribe (default: "
                                                  "the centre of mass)")
        .inUnit("m");
    body.add("rotation_axis", ParamType::Array, "present: the body rotates about this axis only (a revolute joint); "
                                                "its rotation is the component spin");
    body.add("initial_velocity", ParamType::Array, "initial velocity of the reference point").inUnit("m/s").withDefault({0.0, 0.0, 0.0});
    body.add("initial_angular_velocity", ParamType::Array, "initial angular velocity").inUnit("rad/s").withDefault({0.0, 0.0, 0.0});

    // No defaults at this level: an absent key is taken from the mesh source.
    p.add("parts", ParamType::Array, "parts: element set + material + element formulation (absent: those the mesh "
                                     "source proposes)")
        .eachItem(ParamSpec::of("part", ParamType::Object, "a part").withFields(part));
    p.add("rigid_bodies", ParamType::Array, "rigid bodies: rigid parts and attached nodes moving as one 6-DOF body "
                                            "(absent: those the mesh source proposes, if any)")
        .eachItem(ParamSpec::of("rigid body", ParamType::Object, "a rigid body").withFields(body));
}

ExplicitModel ExplicitModel::build(const ConfigNode& a, const Registry& registry)
{
    ExplicitModel m;
    auto source = registry.create<MeshSource>(ComponentKind::MeshSource, a["mesh"]);
    m.mesh = source->build();
    m.mesh.validate(a.source() + ": " + a["mesh"].path());
    addRegionSets(m.mesh, a["node_sets"]);

    if (a.has("curves"))
        for (const auto& [name, pts] : a["curves"].value().items()) {
            const ConfigNode cn = a["curves"][name];
            std::vector<std::pair<double, double>> points;
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const json& pt = pts[i];
                if (!pt.is_array() || pt.size() != 2 || !pt[0].is_number() || !pt[1].is_number())
                    throw cn[i].error("a point [t, value]");
                points.emplace_back(pt[0].get<double>(), pt[1].get<double>());
            }
            try {
                m.curves.emplace(name, LoadCurve(name, std::move(points)));
            } catch (const InputError& e) {
                throw cn.fail(e.what());
            }
        }

    // Parts and rigid bodies: the config's, else those the mesh source proposes.
    std::optional<ConfigNode> proposed;
    auto given = [&](const char* key) -> std::optional<ConfigNode> {
        if (a.has(key)) return a[key];
        if (!proposed) proposed = proposedModel(a, *source);
        if (proposed->has(key)) return (*proposed)[key];
        return std::nullopt;
    };
    const auto parts = given("parts");
    if (!parts) throw a.fail("\"parts\" is required (the mesh source defines none)");
    buildParts(m, *parts, registry);
    markTies(m, a["mesh"]);
    buildRigidBodies(m, given("rigid_bodies"), a);

    // Contacts: created by their plugin, their names resolved against the mesh and the curves now.
    const ConfigNode contacts = a["contact"];
    for (std::size_t i = 0; i < contacts.value().size(); ++i) {
        const ConfigNode cn = contacts[i];
        ContactEntry entry;
        entry.name = cn.has("name") ? cn.string("name") : "contact-" + std::to_string(i + 1);
        for (const auto& other : m.contacts)
            if (other.name == entry.name) throw cn.fail("a second contact named '" + entry.name + "'");
        entry.contact = registry.create<Contact>(ComponentKind::Contact, cn);
        entry.contact->bind(ContactBinding{entry.name, m.mesh, m.curves});
        m.contacts.push_back(std::move(entry));
    }

    const ConfigNode iv = a["initial_velocity"];
    for (std::size_t i = 0; i < iv.value().size(); ++i)
        m.initialVelocities.emplace_back(namedSet(m.mesh.nodeSets, iv[i]["nodes"], "node set"),
                                         iv[i].vector3("velocity"));

    const ConfigNode time = a["time"];
    const ConfigNode stepsNode = a["steps"];
    if (stepsNode.value().empty()) {
        Step step;
        step.name = "step-1";
        if (a.has("frequency")) {
            if (time.has("end")) throw time["end"].fail("a run of one frequency step has no end time");
        } else if (!time.has("end")) {
            throw time.fail("\"end\" is required (the end time of a run without \"steps\")");
        } else {
            step.duration = time.number("end");
        }
        buildStep(m, a, step);
        checkExtractionTimes(step, a);
        m.steps.push_back(std::move(step));
    } else {
        for (const char* key : {"boundary", "loads", "damping"})
            if (!a[key].value().empty())
                throw a[key].fail(std::string("with \"steps\", give \"") + key + "\" in each step (the complete set active in it)");
        if (a.has("static") || a.has("max_time_increment") || a.has("frequency") || !a["extract_modes"].value().empty())
            throw a.fail("with \"steps\", give \"static\", \"max_time_increment\", \"frequency\" and "
                         "\"extract_modes\" in the steps");
        if (time.has("end")) throw time["end"].fail("with \"steps\", the end time is the sum of the step durations");
        for (std::size_t i = 0; i < stepsNode.value().size(); ++i) {
            const ConfigNode sn = stepsNode[i];
            Step step;
            step.name = sn.has("name") ? sn.string("name") : "step-" + std::to_string(i + 1);
            for (const auto& other : m.steps)
                if (other.name == step.name) throw sn["name"].fail("a second step named '" + step.name + "'");
            buildStep(m, sn, step);
            if (step.frequency && sn.has("duration"))
                throw sn["duration"].fail("a frequency step takes no time; give no \"duration\"");
            if (!step.frequency && !sn.has("duration")) throw sn.fail("\"duration\" is required (step time) [s]");
            if (!step.frequency) step.duration = sn.number("duration");
            checkExtractionTimes(step, sn);
            m.steps.push_back(std::move(step));
        }
    }
    m.safety = time.number("safety");
    if (a.has("mass_scaling")) m.massScalingTimeStep = a["mass_scaling"].number("time_step");
    m.maxSteps = time.integer("max_steps");

    const ConfigNode out = a["output"];
    m.historyInterval = out.number("history_interval");
    m.fieldInterval = out.has("field_interval") ? out.number("field_interval") : 0.0;
    for (const auto& [name, set] : m.mesh.nodeSets)
        if (name != "all") m.histories.push_back({name, set});
    return m;
}

double ExplicitModel::endTime() const
{
    double t = 0.0;
    for (const auto& step : steps) t += step.duration;
    return t;
}

const DampingStage* Step::stageAt(double stepTime) const
{
    for (const auto& stage : damping)
        if (stepTime < stage.until) return &stage;
    return nullptr;
}

}  // namespace tyrelab::fe
