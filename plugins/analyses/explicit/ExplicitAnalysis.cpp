#include "ExplicitAnalysis.hpp"

#include "CentralDifference.hpp"
#include "FieldOutput.hpp"
#include "FootprintOutput.hpp"
#include "ModeOutput.hpp"

#include "tyrelab/Csv.hpp"
#include "tyrelab/Plot.hpp"
#include "tyrelab/Registry.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

namespace tyrelab::fe {

namespace {

// What a step holds; the analysis itself holds the same for a run without "steps".
void addStepParams(ParamSet& p)
{
    ParamSet bc;
    bc.string("nodes", "node set (or \"rigid_body\")");
    bc.string("rigid_body", "rigid body (or \"nodes\"); components x, y, z of its reference point, rx, ry, rz or spin");
    bc.string("type", "fixed, velocity (value x curve) or displacement (value x curve)")
        .oneOf({"fixed", "velocity", "displacement"})
        .withDefault("fixed");
    bc.add("components", ParamType::Array,
           "constrained components, e.g. [\"x\", \"z\"] (default x, y, z; for fixed also rx, ry, rz of shell nodes)")
        .eachItem(ParamSpec::of("component", ParamType::String,
                                "x, y, z; rx, ry, rz (rotations of shell nodes, or of a rigid body); spin (a rigid body's)"));
    bc.number("value", "prescribed velocity [m/s, rad/s] or displacement [m], scaled by the curve").withDefault(0.0);
    bc.string("curve", "load curve scaling the value (default: constant 1)");

    ParamSet load;
    load.string("type", "nodal_force (per node of a set), nodal_moment (per node of a set with rotations: shells), "
                        "pressure (follower, on a face set), gravity, or rigid_body_force (force at a rigid body's "
                        "reference point and moment)")
        .oneOf({"nodal_force", "nodal_moment", "pressure", "gravity", "rigid_body_force"})
        .required();
    load.string("rigid_body", "rigid body (rigid_body_force)");
    load.add("moment", ParamType::Array, "moment [mx, my, mz] (rigid_body_force; per node: nodal_moment)").inUnit("N m");
    load.string("nodes", "node set (nodal_force, nodal_moment)");
    load.add("force", ParamType::Array, "force per node [fx, fy, fz] (nodal_force), or on the body (rigid_body_force)")
        .inUnit("N");
    load.string("faces", "face set (pressure)");
    load.number("value", "pressure, positive into the solid (pressure)").inUnit("Pa");
    load.add("acceleration", ParamType::Array, "[ax, ay, az] (gravity)").inUnit("m/s^2");
    load.string("curve", "load curve scaling the load (default: constant 1)");

    ParamSet damping;
    damping.number("until", "end of this stage (default: to the end)").inUnit("s");
    damping.number("alpha", "mass-proportional damping coefficient").inUnit("1/s").min(0.0);
    damping.number("fraction", "fraction of critical damping of the mode at frequency_hz").min(0.0);
    damping.number("frequency_hz", "frequency whose mode gets `fraction` of critical damping").inUnit("Hz").positive();
    damping.boolean("dynamic_relaxation", "dynamic relaxation: velocities scaled by relaxation_factor every step")
        .withDefault(false);
    damping.number("relaxation_factor", "velocity factor per step of dynamic relaxation (LS-DYNA DRFCTR)")
        .min(0.0, true)
        .max(1.0, true)
        .withDefault(0.995);

    ParamSet equilibrium;
    equilibrium.number("tolerance", "relative residual and relative distance to equilibrium that end the step")
        .positive()
        .withDefault(1e-6);
    equilibrium.integer("ramp_iterations", "time steps over which the curves ramp from step time 0 to the duration")
        .min(1)
        .withDefault(500);
    equilibrium.integer("max_iterations", "numerical failure if not converged after this many time steps")
        .min(1)
        .withDefault(2000000);
    equilibrium.string("solver", "dynamic_relaxation (explicit steps, damped critically) or newton (load increments "
                                 "of Newton iterations with line search; no rigid bodies or contacts)")
        .oneOf({"dynamic_relaxation", "newton"})
        .withDefault("dynamic_relaxation");
    equilibrium.integer("increments", "newton: number of equal load increments to start with").min(1).withDefault(1);
    equilibrium.integer("max_cutbacks", "newton: successive cut-backs (increment / 4) before the step fails")
        .min(0)
        .withDefault(8);
    equilibrium.integer("newton_iterations", "newton: iterations per increment before it is cut back")
        .min(1)
        .withDefault(25);

    p.add("boundary", ParamType::Array, "prescribed motion on node sets")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("condition", ParamType::Object, "a condition").withFields(bc));
    p.add("loads", ParamType::Array, "loads")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("load", ParamType::Object, "a load").withFields(load));
    p.add("damping", ParamType::Array, "mass-proportional damping stages, in time order")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("stage", ParamType::Object, "a stage").withFields(damping));
    p.object("static", "present: static step, equilibrium by adaptive dynamic relaxation or Newton (curves at a pseudo time)",
             equilibrium);
    p.number("max_time_increment", "upper bound of the time step (default: the stable step only)").inUnit("s").positive();

    // Eigen extractions (spec modal.md; ModalExtraction.hpp).
    ParamSet modes;
    modes.string("name", "name of the extraction: files modes_NAME.csv and modes_NAME.vtu (default STEP-modes-N)");
    modes.number("at", "step time of the extraction (extract_modes)").inUnit("s").min(0.0);
    modes.integer("modes", "number of modes").min(1).withDefault(10);
    modes.number("shift_hz", "present: the modes nearest this frequency (default: the lowest)").inUnit("Hz").min(0.0);
    modes.string("mass", "consistent or lumped mass matrix").oneOf({"consistent", "lumped"}).withDefault("consistent");
    modes.boolean("geometric_stiffness", "include the initial-stress stiffness K_geo of the current stresses")
        .withDefault(true);
    modes.string("load_stiffness", "load stiffness of follower pressures: symmetric (its symmetric part) or off")
        .oneOf({"symmetric", "off"})
        .withDefault("symmetric");
    modes.boolean("fully_integrated", "one-point elements (hex8_reduced) use their fully integrated variant")
        .withDefault(true);
    modes.boolean("contact_constraints", "nodes in contact with rigid surfaces: normal motion held, sticking ones held")
        .withDefault(true);
    modes.boolean("sturm_check",
                  "count the eigenvalues below the highest mode by inertia and recover any missed ones (an extra "
                  "LDLT factorisation, the larger part of the cost on large models: docs/solvers.md)")
        .withDefault(true);
    modes.string("label_nodes", "node set whose motion labels the modes (default: all nodes of deformable parts)");
    modes.add("ring_axis", ParamType::Array, "axis of a ring-like body: labels by circumferential wave number");
    modes.add("ring_center", ParamType::Array, "point on the ring axis (default: centre of mass of the label nodes)")
        .inUnit("m");
    modes.integer("max_wave_number", "highest circumferential wave number of the labels").min(1).withDefault(12);
    modes.number("pair_tolerance", "relative frequency difference below which a pair of modes is degenerate")
        .positive()
        .withDefault(1e-3);
    p.object("frequency", "present: a frequency step, the modes of the state the previous step left under this "
                          "step's boundary conditions (no duration, no loads; the state is not changed)",
             modes);
    p.add("extract_modes", ParamType::Array, "eigen extractions at instants of this (dynamic) step; the run goes on")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("extraction", ParamType::Object, "an extraction").withFields(modes));
}

}  // namespace

ParamSet ExplicitAnalysis::params()
{
    ParamSet iv;
    iv.string("nodes", "node set").required();
    iv.add("velocity", ParamType::Array, "[vx, vy, vz]").inUnit("m/s").required();

    ParamSet time;
    time.number("end", "end time (a run without \"steps\")").inUnit("s").positive();
    time.number("safety", "time step safety factor on the smallest element time step").positive().max(1.0).withDefault(0.9);
    time.integer("max_steps", "stop with a numerical failure after this many steps (0 = no limit)").min(0).withDefault(0);

    ParamSet output;
    output.number("history_interval", "time between rows of history.csv").inUnit("s").positive().required();
    output.number("field_interval", "time between VTK field outputs (absent: first and last state only)")
        .inUnit("s")
        .positive();
    output.number("checkpoint_interval",
                  "time between restart checkpoints (absent: only when the step limit stops the run); "
                  "continue with tyrelab run CONFIG --resume DIR")
        .inUnit("s")
        .positive();

    ParamSet p;
    p.add("mesh", ParamType::Object, "mesh source: {\"type\": \"block\", ...}").required();
    ExplicitModel::addPartParams(p);
    p.add("node_sets", ParamType::Object,
          "node sets by region, beside the mesh's: {\"NAME\": {\"box_min\": [x, y, z], \"box_max\": [x, y, z]}} or "
          "{\"NAME\": {\"nearest\": [x, y, z]}} (the one node nearest the point)")
        .withDefault(json::object());
    p.add("curves", ParamType::Object, "named load curves: {\"ramp\": [[t0, v0], [t1, v1], ...]}").withDefault(json::object());
    p.add("initial_velocity", ParamType::Array, "initial velocities of node sets")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("initial", ParamType::Object, "an initial velocity").withFields(iv));
    p.add("contact", ParamType::Array, "contacts, active through all the steps (plugin contact, docs/contact.md)")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("contact", ParamType::Object, "a contact: {\"type\": \"rigid_surface\", \"name\": ..., ...}"));
    addStepParams(p);
    ParamSet step;
    step.string("name", "step name (default step-N)");
    step.number("duration", "step time; the step's curves are evaluated in step time (required but in a frequency step)")
        .inUnit("s")
        .positive();
    addStepParams(step);
    p.add("steps", ParamType::Array,
          "steps in order, each with the complete set of boundary conditions, loads and damping active in it "
          "(absent: one step, from the keys above and time.end)")
        .withDefault(json::array())
        .eachItem(ParamSpec::of("step", ParamType::Object, "a step").withFields(step));
    ParamSet scaling;
    scaling.number("time_step", "target time step: elements whose stable step (times the safety factor) is below it "
                                "get the mass that brings them to it; reported per part")
        .inUnit("s")
        .positive()
        .required();
    p.object("mass_scaling", "selective mass scaling to a target time step (absent: physical masses)", scaling);
    p.object("time", "time span and step control", time).required();
    p.object("output", "output intervals", output).required();
    return p;
}

ExplicitAnalysis::ExplicitAnalysis(const ConfigNode& node, const Registry& registry)
    : model_(ExplicitModel::build(node, registry)),
      checkpointInterval_(node["output"].has("checkpoint_interval") ? node["output"].number("checkpoint_interval") : 0.0)
{
}

namespace {

// Keeps the header and the first `rows` data rows of a continued run's history.csv: the rows
// written after the checkpoint are written again by the continued run.
void trimHistory(const std::filesystem::path& file, std::size_t rows)
{
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": missing; cannot resume");
    std::vector<std::string> lines;
    std::string line;
    while (lines.size() < rows + 1 && std::getline(in, line)) lines.push_back(line);
    if (lines.size() < rows + 1) throw InputError(file.string() + ": shorter than at the checkpoint; cannot resume");
    in.close();
    std::ofstream out(file, std::ios::trunc);
    for (const auto& l : lines) out << l << '\n';
}

}  // namespace

void ExplicitAnalysis::run(RunContext& ctx)
{
    ExplicitModel& model = model_;
    CentralDifference solver(model, ctx.log);
    for (const auto& p : solver.massScaling())
        if (p.addedMass > 0.0)
            ctx.log.info("mass scaling: part '" + p.part + "' gains " + formatNumber(p.addedMass) + " kg (" +
                         formatNumber(100.0 * p.addedMass / p.physicalMass) + " % of " + formatNumber(p.physicalMass) +
                         " kg) on " + std::to_string(p.scaledElements) + " elements");
    const auto checkpointFile = ctx.outputDir / "checkpoint.bin";
    std::vector<FieldOutput::Entry> fieldEntries;
    std::size_t historyRows = 0;
    // The steps done, and the time step and wall time at which the current one began (a
    // resumed run continues them).
    json stepSummaries = json::array();
    json extractionSummaries = json::array();
    long long stepFirstTimeStep = 0;
    double stepWallBefore = 0.0;
    auto stepWallStart = std::chrono::steady_clock::now();
    auto stepWall = [&] {
        return stepWallBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - stepWallStart).count();
    };
    if (ctx.resume) {
        if (!std::filesystem::exists(checkpointFile))
            throw InputError(ctx.outputDir.string() + ": no checkpoint.bin to resume from (set output.checkpoint_interval)");
        std::ifstream in(checkpointFile, std::ios::binary);
        std::uint64_t length = 0;
        in.read(reinterpret_cast<char*>(&length), sizeof length);
        std::string text(in ? length : 0, '\0');
        in.read(text.data(), static_cast<std::streamsize>(text.size()));
        const json meta = json::parse(text, nullptr, false);
        if (!in || meta.is_discarded() || !meta.contains("history_rows"))
            throw InputError(checkpointFile.string() + ": not a tyrelab checkpoint");
        historyRows = meta["history_rows"].get<std::size_t>();
        stepSummaries = meta.value("steps", json::array());
        extractionSummaries = meta.value("extractions", json::array());
        stepFirstTimeStep = meta.value("step_first_time_step", 0LL);
        stepWallBefore = meta.value("step_wall_seconds", 0.0);
        for (const auto& e : meta["fields"]) fieldEntries.emplace_back(e.at(0).get<double>(), e.at(1).get<std::string>());
        solver.load(in);
        trimHistory(ctx.outputDir / "history.csv", historyRows);
        ctx.log.info("resuming at t = " + formatNumber(solver.state().time) + " s, step " +
                     std::to_string(solver.state().step));
    }

    std::vector<std::string> columns = {"time[s]",     "step",        "dt[s]",          "kinetic[J]",
                                        "internal[J]", "hourglass[J]", "damping[J]",     "external_work[J]",
                                        "energy_error"};
    // With contacts: their energy (in the balance) and its dissipated part, after damping[J];
    // and each contact's own columns at the end.
    const bool contacts = !model.contacts.empty();
    if (contacts) columns.insert(columns.begin() + 7, {"contact[J]", "contact_dissipation[J]"});
    // Sets with shell nodes also have their mean rotation and summed reaction moment.
    auto rotational = [&](const HistoryRequest& h) {
        return model.hasRotations() &&
               std::any_of(h.nodes.begin(), h.nodes.end(), [&](std::int32_t i) { return model.rotationalNodes[i] != 0; });
    };
    for (const auto& h : model.histories) {
        for (const char* q : {".ux[m]", ".uy[m]", ".uz[m]", ".vx[m/s]", ".vy[m/s]", ".vz[m/s]", ".fx[N]", ".fy[N]", ".fz[N]"})
            columns.push_back(h.set + q);
        if (rotational(h))
            for (const char* q : {".rx[rad]", ".ry[rad]", ".rz[rad]", ".mx[N*m]", ".my[N*m]", ".mz[N*m]"})
                columns.push_back(h.set + q);
    }
    for (const auto& body : model.rigidBodies)
        for (const char* q : {".ux[m]", ".uy[m]", ".uz[m]", ".vx[m/s]", ".vy[m/s]", ".vz[m/s]", ".wx[rad/s]", ".wy[rad/s]",
                              ".wz[rad/s]", ".rx[rad]", ".ry[rad]", ".rz[rad]", ".fx[N]", ".fy[N]", ".fz[N]", ".mx[N*m]",
                              ".my[N*m]", ".mz[N*m]"})
            columns.push_back(body.name + q);
    std::vector<std::vector<std::string>> contactNames;
    for (const auto& c : model.contacts) {
        contactNames.push_back(c.contact->historyNames());
        for (const auto& q : contactNames.back()) columns.push_back(c.name + "." + q);
    }
    std::vector<double> contactValues;
    CsvWriter history(ctx.outputDir / "history.csv", columns, ctx.resume);
    std::vector<double> row;
    // Per node set: mean displacement, mean (mid-step) velocity, summed reaction; with shell
    // nodes, their mean rotation and summed reaction moment (values 9-14).
    auto setValues = [&](const SolverState& s, const HistoryRequest& h) {
        std::array<double, 15> v{};
        const double share = 1.0 / static_cast<double>(h.nodes.size());
        std::size_t turning = 0;
        for (std::int32_t i : h.nodes) {
            for (int k = 0; k < 3; ++k) {
                v[k] += s.u[3 * i + k] * share;
                v[3 + k] += s.v[3 * i + k] * share;
                v[6 + k] += s.reaction[3 * i + k];
            }
            if (!model.hasRotations() || !model.rotationalNodes[i]) continue;
            ++turning;
            for (int k = 0; k < 3; ++k) {
                v[9 + k] += s.rotation[3 * i + k];
                v[12 + k] += s.momentReaction[3 * i + k];
            }
        }
        for (int k = 0; k < 3 && turning > 0; ++k) v[9 + k] /= static_cast<double>(turning);
        return v;
    };
    // Per rigid body: displacement of the reference point, its velocity, the angular velocity,
    // the rotation (integral of the angular velocity), and the constraint force and moment.
    auto rigidValues = [](const RigidBodyState& r) {
        std::array<Vec3, 6> parts = {Vec3{r.point[0] - r.initialPoint[0], r.point[1] - r.initialPoint[1],
                                          r.point[2] - r.initialPoint[2]},
                                     r.velocity, r.angularVelocity, r.rotation, r.force, r.moment};
        return parts;
    };
    auto recordHistory = [&](const SolverState& s) {
        row = {s.time,
               static_cast<double>(s.step),
               s.dt,
               s.energy.kinetic,
               s.energy.internal,
               s.energy.hourglass,
               s.energy.damping,
               s.energy.external,
               s.energy.balanceError()};
        if (contacts) row.insert(row.begin() + 7, {s.energy.contact, s.energy.contactDissipation});
        for (const auto& h : model.histories) {
            const auto v = setValues(s, h);
            row.insert(row.end(), v.begin(), v.begin() + (rotational(h) ? 15 : 9));
        }
        for (const auto& r : s.rigid)
            for (const auto& v : rigidValues(r)) row.insert(row.end(), v.begin(), v.end());
        for (std::size_t c = 0; c < model.contacts.size(); ++c) {
            contactValues.resize(contactNames[c].size());
            model.contacts[c].contact->historyValues(s.contacts[c], contactValues);
            row.insert(row.end(), contactValues.begin(), contactValues.end());
        }
        history.row(row);
        ++historyRows;
    };
    FieldOutput fields(ctx.outputDir, model, fieldEntries);
    auto recordFields = [&](const SolverState& s) { fields.write(s); };
    // One file: what the outputs hold at this point (history rows, field series) and the
    // integrator state; written beside and renamed into place, so a crash while writing
    // leaves the previous checkpoint whole.
    auto recordCheckpoint = [&](const SolverState&) {
        json meta = {{"time", solver.state().time},
                     {"step", solver.state().step},
                     {"history_rows", historyRows},
                     {"fields", json::array()},
                     {"steps", stepSummaries},
                     {"extractions", extractionSummaries},
                     {"step_first_time_step", stepFirstTimeStep},
                     {"step_wall_seconds", stepWall()}};
        for (const auto& [t, f] : fields.entries()) meta["fields"].push_back({t, f});
        const std::string text = meta.dump();
        const std::uint64_t length = text.size();
        {
            std::ofstream out(checkpointFile.string() + ".tmp", std::ios::binary | std::ios::trunc);
            out.write(reinterpret_cast<const char*>(&length), sizeof length);
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            solver.save(out);
            if (!out) throw NumericalError(checkpointFile.string() + ": the checkpoint could not be written");
        }
        std::filesystem::rename(checkpointFile.string() + ".tmp", checkpointFile);
    };

    // The state's energies and node-set values, for the summary of a step and of the run.
    auto stateSummary = [&](const SolverState& s) {
        json out = {{"end_time", s.time},
                    {"energy",
                     {{"kinetic", s.energy.kinetic},
                      {"internal", s.energy.internal},
                      {"hourglass", s.energy.hourglass},
                      {"damping", s.energy.damping},
                      {"external_work", s.energy.external},
                      {"balance_error", s.energy.balanceError()}}},
                    {"nset_displacement", json::object()},
                    {"nset_velocity", json::object()},
                    {"reaction_force", json::object()}};
        for (const auto& h : model.histories) {
            const auto v = setValues(s, h);
            out["nset_displacement"][h.set] = {v[0], v[1], v[2]};
            out["nset_velocity"][h.set] = {v[3], v[4], v[5]};
            out["reaction_force"][h.set] = {v[6], v[7], v[8]};
            if (!rotational(h)) continue;
            out["nset_rotation"][h.set] = {v[9], v[10], v[11]};
            out["reaction_moment"][h.set] = {v[12], v[13], v[14]};
        }
        for (std::size_t b = 0; b < model.rigidBodies.size(); ++b) {
            const auto v = rigidValues(s.rigid[b]);
            out["rigid_bodies"][model.rigidBodies[b].name] = {{"displacement", v[0]}, {"velocity", v[1]},
                                                              {"angular_velocity", v[2]}, {"rotation", v[3]},
                                                              {"reaction_force", v[4]}, {"reaction_moment", v[5]}};
        }
        if (contacts) {
            out["energy"]["contact"] = s.energy.contact;
            out["energy"]["contact_dissipation"] = s.energy.contactDissipation;
        }
        // Per contact its history columns, by name without the unit ("fx[N]" -> "fx").
        for (std::size_t c = 0; c < model.contacts.size(); ++c) {
            contactValues.resize(contactNames[c].size());
            model.contacts[c].contact->historyValues(s.contacts[c], contactValues);
            json& entry = out["contact"][model.contacts[c].name];
            for (std::size_t k = 0; k < contactValues.size(); ++k)
                entry[contactNames[c][k].substr(0, contactNames[c][k].find('['))] = contactValues[k];
        }
        return out;
    };
    auto recordStepEnd = [&](const SolverState& s, const Step& step) {
        json entry = {{"name", step.name},
                      {"static", step.equilibrium.has_value()},
                      {"time_steps", s.step - stepFirstTimeStep},
                      {"wall_seconds", stepWall()}};
        entry.update(stateSummary(s));
        if (!step.frequency && !model.contacts.empty()) entry["footprints"] = writeFootprints(ctx.outputDir, model, s, step.name);
        if (step.frequency) {
            entry["frequency"] = true;
            entry["frequencies_hz"] = extractionSummaries.back()["frequencies_hz"];
            entry["labels"] = extractionSummaries.back()["labels"];
            entry["pairs"] = extractionSummaries.back()["pairs"];
        }
        stepSummaries.push_back(std::move(entry));
        stepFirstTimeStep = s.step;
        stepWallBefore = 0.0;
        stepWallStart = std::chrono::steady_clock::now();
        ctx.log.info("step '" + step.name + "' done at t = " + formatNumber(s.time) + " s after " +
                     std::to_string(stepSummaries.back()["time_steps"].get<long long>()) + " time steps");
    };

    // An eigen extraction: solved on the frozen state, written, summarised; the run goes on.
    auto recordModes = [&](const SolverState& s, const Step& step, const std::vector<ActivePressure>& pressures,
                           const ExtractionRequest& request) {
        const ExtractedModes modes = extractModes(model, s, step, pressures, request, ctx.log);
        extractionSummaries.push_back(writeModes(ctx.outputDir, model, s, step.name, modes));
        std::string list;
        for (Eigen::Index k = 0; k < std::min<Eigen::Index>(modes.frequencyHz.size(), 6); ++k)
            list += (k ? ", " : "") + formatNumber(modes.frequencyHz[k]);
        ctx.log.info("modes '" + modes.name + "' at t = " + formatNumber(s.time) + " s: " +
                     std::to_string(modes.frequencyHz.size()) + " modes, " + std::to_string(modes.freeDofs) +
                     " free dofs, " + formatNumber(modes.assemblySeconds + modes.info.seconds) + " s; f = " + list +
                     (modes.frequencyHz.size() > 6 ? ", ... Hz" : " Hz"));
    };

    const auto t0 = std::chrono::steady_clock::now();
    stepWallStart = t0;
    solver.run({recordHistory, recordFields, recordCheckpoint, recordStepEnd, recordModes}, checkpointInterval_);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const SolverState& s = solver.state();

    json& out = ctx.summary;
    out.update(stateSummary(s));
    out["time_steps"] = s.step;
    out["wall_seconds"] = wall;
    out["elements"] = model.mesh.elementCount();
    out["nodes"] = model.mesh.nodeCount();
    out["us_per_element_cycle"] = s.step > 0 ? 1e6 * wall / (static_cast<double>(s.step) * model.mesh.elementCount()) : 0.0;
    out["steps"] = stepSummaries;
    if (!extractionSummaries.empty()) out["extractions"] = extractionSummaries;
    if (model.massScalingTimeStep > 0.0) {
        out["mass_scaling"]["time_step"] = model.massScalingTimeStep;
        for (const auto& p : solver.massScaling())
            out["mass_scaling"]["parts"][p.part] = {{"physical_mass", p.physicalMass},
                                                    {"added_mass", p.addedMass},
                                                    {"added_fraction", p.physicalMass > 0.0 ? p.addedMass / p.physicalMass : 0.0},
                                                    {"scaled_elements", p.scaledElements}};
    }
    if (ctx.plots) {
        // The energies over the run, the balance error on the right axis: the first thing to
        // look at after an explicit run.
        history.flush();
        const auto csv = ctx.outputDir / "history.csv";
        LinePlot plot{.title = "energies", .xlabel = "time [s]", .ylabel = "energy [J]", .y2label = "balance error"};
        for (const char* e : {"kinetic[J]", "internal[J]", "hourglass[J]", "damping[J]", "external_work[J]"})
            plot.series.push_back({.csv = csv, .x = "time[s]", .y = e, .title = std::string(e).substr(0, std::string(e).find('['))});
        plot.series.push_back({.csv = csv, .x = "time[s]", .y = "energy_error", .title = "balance error", .rightAxis = true});
        renderPlot(plot, ctx.outputDir / "energies.png", ctx.log);
    }
    if (s.energy.internal > 0.0 && s.energy.hourglass > 0.1 * s.energy.internal)
        ctx.log.warn("hourglass energy is " + formatNumber(100.0 * s.energy.hourglass / s.energy.internal) +
                     " % of the internal energy (above 10 %): refine the mesh or raise the hourglass coefficient");
}

}  // namespace tyrelab::fe
