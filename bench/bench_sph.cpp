// Benchmark of the SPH method (plugins/particles/sph): particle-steps per second and neighbour
// interactions per second (pairs within the kernel support summed over the steps' force
// passes, both sides of a pair = particle-steps x mean neighbours) on 1 and 2 threads, for
// cubes of ~10^4, 10^5 and 10^6 particles of Tait water (fluid.tait) falling under gravity onto
// a floor wall (moving particles: the neighbour lists are rebuilt as in a run), and cubes of
// the same sizes of the soil law the target names (soil_and_foam, hd_wet_sand of the
// plugin soil_materials). Each step has two neighbour passes (momentum; velocity gradient) plus the
// material update; rebuilds and ghosts are included. The best of three timings of a few steps
// is reported, and the load average, since the machine is shared; run it with
// OMP_WAIT_POLICY=PASSIVE there (as tyrelab itself does), or spinning workers make 2 threads
// slower than 1. "per CPU-s" divides by the process CPU time of the timed steps instead of the
// wall time: the throughput per busy core, much less sensitive to the other users of the
// machine. "compactions" counts the compactions of the lists to the kernel supports per step
// (SupportList.hpp; at most two), "rebuilds" the neighbour-list rebuilds per step. Target of the issue: >= 1.5e8 interactions/s on 2 cores.
// Usage: bench_sph [largest particle count, default 1000000] [thread counts, default 1 2]
#include "SphModel.hpp"
#include "SphSolver.hpp"
#include "SoilMaterials.hpp"
#include "TaitFluid.hpp"

#include "tyrelab/PluginApi.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <vector>

using namespace tyrelab;
using namespace tyrelab::sph;

namespace {

void registerFluid(Registrar& r)
{
    r.add<materials::TaitFluid>(ComponentKind::Material, "fluid.tait", "Tait fluid", materials::TaitFluid::params());
}

const json water = {{"type", "fluid.tait"}, {"density", 1000.0}, {"sound_speed", 20.0}};
// The soil law of the plate-sinkage cost target (bench/soil_sinkage_cost.sh), from the source tree's library.
const json soilLaw = {{"type", "soil_and_foam"}, {"soil", "hd_wet_sand"}, {"soil_library", TYRELAB_SOIL_LIBRARY}};

json analysisFor(int n, const json& material)
{
    const double dx = 0.01, side = n * dx;
    return {{"bodies",
             {{{"name", "water"},
               {"region", {{"box", {{"min", {0, 0, 0.5 * dx}}, {"max", {side, side, side + 0.5 * dx}}}}}},
               {"spacing", dx},
               {"material", material}}}},
            {"gravity", {0, 0, -9.81}},
            {"walls", {{{"name", "floor"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}}},
            {"time", {{"end", 1.0}}},
            {"output", {{"history_interval", 1.0}}}};
}

double loadAverage()
{
    double l = 0.0;
    std::ifstream("/proc/loadavg") >> l;
    return l;
}

}  // namespace

int main(int argc, char** argv)
{
    const double largest = argc > 1 ? std::atof(argv[1]) : 1e6;
    std::vector<int> threadCounts;
    for (int k = 2; k < argc; ++k) threadCounts.push_back(std::atoi(argv[k]));
    if (threadCounts.empty()) threadCounts = {1, 2};
    Registry registry;
    Registrar registrar(registry, "fluid", nullptr);
    registerFluid(registrar);
    Registrar soilRegistrar(registry, "soil_materials", nullptr);
    soil::registerSoilMaterials(soilRegistrar);
    const ParamSet params = SphModel::params();
    std::printf("load average %.2f\n", loadAverage());
    std::printf("%-6s %10s %8s %7s %14s %16s %16s %10s %12s %9s\n", "law", "particles", "threads", "steps", "particle-st/s",
                "interactions/s", "per CPU-s", "neighbours", "compactions", "rebuilds");
    struct Case {
        const char* law;
        int n;
        const json& material;
    };
    for (const Case& c : {Case{"water", 22, water}, Case{"soil", 22, soilLaw}, Case{"water", 46, water}, Case{"soil", 46, soilLaw},
                          Case{"water", 100, water}, Case{"soil", 100, soilLaw}}) {
        const int n = c.n;
        if (double(n) * n * n > 1.2 * largest) break;
        const auto root = std::make_shared<const json>(json{{"analysis", analysisFor(n, c.material)}});
        const ConfigNode raw(root, "bench.json");
        const auto validated = std::make_shared<const json>(json{{"analysis", params.validate(raw["analysis"])}});
        const ConfigNode node(validated, "bench.json");
        const int steps = n < 50 ? 40 : (n < 80 ? 10 : 3);
        for (int threads : threadCounts) {
            omp_set_num_threads(threads);
            double best = 1e300, bestCpu = 0.0, bestInteractions = 0.0, bestParticleSteps = 0.0, bestCompactions = 0.0,
                   bestRebuilds = 0.0;
            for (int repeat = 0; repeat < (n < 80 ? 3 : 1); ++repeat) {
                SphModel model = SphModel::build(node["analysis"], registry);
                SphSolver solver(model);
                solver.step();  // first touch of every array
                const SphStatistics before = solver.statistics();
                const auto t0 = std::chrono::steady_clock::now();
                const std::clock_t cpu0 = std::clock();
                for (int s = 0; s < steps; ++s) solver.step();
                const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                if (seconds < best) {
                    best = seconds;
                    bestCpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
                    bestInteractions = solver.statistics().interactions - before.interactions;
                    bestParticleSteps = solver.statistics().particleSteps - before.particleSteps;
                    bestCompactions = double(solver.statistics().compactions - before.compactions) / steps;
                    bestRebuilds = double(solver.statistics().rebuilds - before.rebuilds) / steps;
                }
            }
            std::printf("%-6s %10d %8d %7d %14.3e %16.3e %16.3e %10.1f %12.2f %9.2f\n", c.law, n * n * n, threads, steps,
                        bestParticleSteps / best, bestInteractions / best, bestInteractions / bestCpu,
                        bestInteractions / bestParticleSteps, bestCompactions, bestRebuilds);
            std::fflush(stdout);
        }
    }
    std::printf("target: >= 1.5e8 interactions/s on 2 cores\n");
    return 0;
}
