#include "SphAnalysis.hpp"

#include "ParticleSeries.hpp"
#include "SphSolver.hpp"

#include "tyrelab/Csv.hpp"
#include "tyrelab/Plot.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <optional>

namespace tyrelab::sph {

SphAnalysis::SphAnalysis(const ConfigNode& node, const Registry& registry) : model_(SphModel::build(node, registry)) {}

namespace {

// Bounding box of a body's particles: x_min, x_max, y_min, y_max, z_min, z_max.
std::array<double, 6> extent(const ParticleSet& p, const Body& b)
{
    Vec3 lo = p.x[b.begin], hi = p.x[b.begin];
    for (std::size_t i = b.begin; i < b.end; ++i) {
        lo = lo.cwiseMin(p.x[i]);
        hi = hi.cwiseMax(p.x[i]);
    }
    return {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]};
}

}  // namespace

void SphAnalysis::run(RunContext& ctx)
{
    SphModel& m = model_;
    const SphSettings& s = m.settings;
    const auto wallStart = std::chrono::steady_clock::now();
    SphSolver solver(m);
    const ParticleSet& p = m.particles;
    ctx.log.info("sph: " + std::to_string(p.real) + " particles, " + std::to_string(p.size() - p.real) +
                 " ghosts, first time step " + formatNumber(solver.timeStep()) + " s");

    std::vector<std::string> columns = {"time[s]",     "step",       "dt[s]",      "kinetic[J]",
                                        "internal[J]", "viscous[J]", "damping[J]", "external_work[J]"};
    for (const Body& b : m.bodies)
        for (const char* q : {".x_min[m]", ".x_max[m]", ".y_min[m]", ".y_max[m]", ".z_min[m]", ".z_max[m]"})
            columns.push_back(b.name + q);
    for (std::size_t k = 0; k < m.surfaces.size(); ++k) {
        for (const char* q : {".fx[N]", ".fy[N]", ".fz[N]", ".mx[N*m]", ".my[N*m]", ".mz[N*m]"})
            columns.push_back(m.surfaces[k].name + q);
        if (k >= m.walls)
            for (const char* q : {".ux[m]", ".uy[m]", ".uz[m]"}) columns.push_back(m.surfaces[k].name + q);
    }
    CsvWriter history(ctx.outputDir / "history.csv", columns);
    std::vector<double> row;
    auto record = [&] {
        const SphEnergies& e = solver.energies();
        row = {solver.time(), double(solver.steps()), solver.timeStep(), e.kinetic, e.internal, e.viscous, e.damping, e.external};
        for (const Body& b : m.bodies) {
            const auto box = extent(p, b);
            row.insert(row.end(), box.begin(), box.end());
        }
        for (std::size_t k = 0; k < m.surfaces.size(); ++k) {
            const ContactSurface& c = m.surfaces[k];
            row.insert(row.end(), {c.force[0], c.force[1], c.force[2], c.moment[0], c.moment[1], c.moment[2]});
            if (k >= m.walls) row.insert(row.end(), {c.motion.displacement[0], c.motion.displacement[1], c.motion.displacement[2]});
        }
        history.row(row);
    };
    std::optional<ParticleSeries> fields;
    if (s.fields) fields.emplace(ctx.outputDir);

    record();
    if (fields) fields->write(0.0, m);
    double nextHistory = s.historyInterval, nextField = s.fieldInterval > 0.0 ? s.fieldInterval : s.endTime;
    const auto loopStart = std::chrono::steady_clock::now();
    while (solver.time() < s.endTime) {
        if (s.maxSteps > 0 && solver.steps() >= s.maxSteps)
            throw NumericalError("sph: stopped at the step limit time.max_steps = " + std::to_string(s.maxSteps) +
                                 " at t = " + formatNumber(solver.time()) + " s");
        solver.step();
        const bool last = solver.time() >= s.endTime;
        if (solver.time() >= nextHistory || last) {
            record();
            while (nextHistory <= solver.time()) nextHistory += s.historyInterval;
        }
        if (fields && (solver.time() >= nextField || last)) {
            fields->write(solver.time(), m);
            while (nextField <= solver.time()) nextField += s.fieldInterval > 0.0 ? s.fieldInterval : s.endTime;
        }
    }
    const double loopSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

    const SphEnergies& e = solver.energies();
    const SphStatistics& st = solver.statistics();
    json& out = ctx.summary;
    out["end_time"] = solver.time();
    out["time_steps"] = solver.steps();
    out["particles"] = p.real;
    out["ghosts"] = p.size() - p.real;
    out["kernel"] = kernelName(s.kernel);
    out["energy"] = {{"kinetic", e.kinetic}, {"internal", e.internal}, {"viscous", e.viscous},
                     {"damping", e.damping}, {"external_work", e.external}};
    for (const Body& b : m.bodies) {
        double mass = 0.0;
        for (std::size_t i = b.begin; i < b.end; ++i) mass += p.mass[i];
        const auto box = extent(p, b);
        out["bodies"][b.name] = {{"particles", b.end - b.begin},
                                 {"mass", mass},
                                 {"wave_speed", b.waveSpeed},
                                 {"min", {box[0], box[2], box[4]}},
                                 {"max", {box[1], box[3], box[5]}}};
    }
    for (std::size_t k = 0; k < m.surfaces.size(); ++k) {
        const ContactSurface& c = m.surfaces[k];
        json entry = {{"force", {c.force[0], c.force[1], c.force[2]}}, {"moment", {c.moment[0], c.moment[1], c.moment[2]}}};
        if (k >= m.walls) entry["displacement"] = {c.motion.displacement[0], c.motion.displacement[1], c.motion.displacement[2]};
        out[k < m.walls ? "walls" : "rigid_bodies"][c.name] = entry;
    }
    const double meanNeighbours = st.particleSteps > 0.0 ? st.interactions / st.particleSteps : 0.0;
    out["performance"] = {{"wall_seconds", wall},
                          {"threads", omp_get_max_threads()},
                          {"mean_neighbours", meanNeighbours},
                          {"neighbour_rebuilds", st.rebuilds},
                          {"list_compactions", st.compactions},
                          {"particle_steps_per_second", loopSeconds > 0.0 ? st.particleSteps / loopSeconds : 0.0},
                          {"interactions_per_second", loopSeconds > 0.0 ? st.interactions / loopSeconds : 0.0}};
    if (s.finalParticlesCsv) {
        CsvWriter table(ctx.outputDir / "particles.csv",
                        {"id", "body", "x[m]", "y[m]", "z[m]", "x0[m]", "y0[m]", "z0[m]", "vx[m/s]", "vy[m/s]", "vz[m/s]",
                         "pressure[Pa]", "density[kg/m^3]", "von_mises[Pa]", "smoothing_length[m]", "neighbours"});
        for (std::size_t i = 0; i < p.real; ++i) {
            const Vec6& t = p.stress[i];
            const double mean = (t[0] + t[1] + t[2]) / 3.0;
            const Vec3 d(t[0] - mean, t[1] - mean, t[2] - mean);
            const double vm = std::sqrt(1.5 * d.squaredNorm() + 3.0 * t.tail<3>().squaredNorm());
            table.row({double(p.id[i]), double(p.body[i]), p.x[i][0], p.x[i][1], p.x[i][2], p.x0[i][0], p.x0[i][1],
                       p.x0[i][2], p.v[i][0], p.v[i][1], p.v[i][2], -mean, p.rho[i], vm, p.h[i],
                       double(p.neighbours[i])});
        }
    }
    if (ctx.plots) {
        history.flush();
        const auto csv = ctx.outputDir / "history.csv";
        LinePlot plot{.title = "energies", .xlabel = "time [s]", .ylabel = "energy [J]"};
        for (const char* q : {"kinetic[J]", "internal[J]", "viscous[J]", "damping[J]", "external_work[J]"})
            plot.series.push_back({.csv = csv, .x = "time[s]", .y = q, .title = std::string(q).substr(0, std::string(q).find('['))});
        renderPlot(plot, ctx.outputDir / "energies.png", ctx.log);
    }
}

}  // namespace tyrelab::sph
