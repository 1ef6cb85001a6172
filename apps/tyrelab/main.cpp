// tyrelab command line: run a config, list plugins, print the config schema.
#include "tyrelab/Errors.hpp"
#include "tyrelab/PluginHost.hpp"
#include "tyrelab/Study.hpp"
#include "tyrelab/Version.hpp"

#include <boost/program_options.hpp>

#include <cstdlib>
#include <filesystem>

#include <iostream>
#include <thread>

#include <unistd.h>

namespace po = boost::program_options;
using namespace tyrelab;

namespace {

const char* usage = R"(tyrelab - virtual test laboratory for tyres on rigid and deformable terrain

Usage:
  tyrelab run CONFIG.json|DECK.inp [--out DIR | --resume DIR] [--set PATH=VALUE ...] [--jobs N] [--force] [--no-plots] [--quiet]
  tyrelab plugins            list the plugins on the search path and what they register
  tyrelab schema [TYPE]      JSON Schema of the config (or of one component, e.g. terramechanics.wheel)
  tyrelab --version | --help

run:
  CONFIG.json names its plugins and an "analysis"; an optional "sweep" runs one point per
  combination of values ({"path": "analysis.state.slip", "values": [...]} or a list of them).
  Results: DIR/summary.json (scalars), CSV tables, PNG plots; for sweeps DIR/sweep.csv,
  DIR/sweep.json and one folder per point under DIR/points/.
  DECK.inp, a CalculiX/Abaqus input deck, runs on the explicit engine (analysis
  deck.abaqus, docs/deck.md); DIR/deck.json is its translation, a config of its own.

Analyses of the shipped plugins (see `tyrelab plugins` for all):
  terramechanics.wheel   Wong-Reece wheel/tyre on soil: stresses, forces, moments
                         (stationary, driven, towed, steered; sinkage or load given)
  identify.bekker        n, k_c, k_phi from plate sinkage data (CSV)
  identify.shear         c, phi, K0, K_slope from shear-box data (CSV; peak or residual
                         strength)
  explicit.dynamics      FE in steps: explicit dynamics (central differences), static by
                         Newton (KINSOL, CHOLMOD/UMFPACK) or dynamic relaxation, frequency
                         steps and modes extracted during a run (pre-stressed, contact held,
                         Lanczos on CHOLMOD, Sturm check); solids, shells with layered
                         composite sections (6 dofs per node), rigid bodies, contact
                         with footprints, energy balance, VTK fields, restart
  deck.abaqus            a CalculiX/Abaqus deck (C3D8/C3D8R, S4/S4R, *SHELL SECTION,
                         *CONTACT PAIR, *RIGID BODY, *STATIC, *DYNAMIC,EXPLICIT, *FREQUENCY,
                         orthotropic plies) translated into explicit.dynamics
  sph.dynamics           SPH particles with any material (soil, fluid): walls, symmetry,
                         rigid plates moved or driven by loads, forces in the history, .vtp
  soil.*                 virtual soil lab: confined_compression, plate_sinkage, shear_box
                         (FE or SPH; constant-area SPH box), identify (Bekker and shear
                         parameters), block_eigen
  tyre.*                 the FE radial tyre from its size code (295/75R22.5, ...):
                         build (tyre.vtu, model.json, counts, masses, mesh checks),
                         inflation, load_deflection (beside the published curve); the
                         mesh source {"type": "tyre"} gives any explicit config the tyre
                         (comprehensive or simplified model) with its parts and rim
  composite.halpin_tsai  cord-rubber ply constants from cords and rubber
  composite.laminate     classical laminate theory: A, B, D of a ply stack
  material.point         one material point along a strain or stress path

Plugin search path: $TYRELAB_PLUGIN_PATH (':'-separated), the executable's folder,
<exe>/../lib/tyrelab/plugins, and <libtyrelab_core>/tyrelab/plugins.

Exit codes: 0 success, 2 bad input (config, data, impossible values), 3 numerical failure.
)";

const char* runOptionsHelp = R"(Options of run:
  --out DIR           output folder (default: CONFIG-stem.out in the current folder)
  --set PATH=VALUE    override a config value, e.g. --set analysis.state.slip=0.2 (repeatable)
  --jobs N            sweep points run in N threads (default 1; 0 = all cores)
  --force             replace a previous tyrelab run in DIR
  --resume DIR        continue the run in DIR from its last checkpoint (explicit dynamics)
  --no-plots          skip PNG plots
  --quiet             no progress/info lines
)";

// Each plugin is described as it loads on its own (so one plugin's problem does not hide
// another's components); then all of them together, which is how a config may combine them,
// to report registrations that clash.
int listPlugins()
{
    const PluginHost probe;
    const auto files = probe.discover();
    if (files.empty()) {
        std::cout << "no plugins found; search path:\n";
        for (const auto& d : probe.searchPath()) std::cout << "  " << d.string() << '\n';
        return Success;
    }
    int code = Success;
    std::vector<std::filesystem::path> loadable;
    for (const auto& f : files) {
        try {
            PluginHost host;
            const LoadedPlugin& p = host.load(f.string());
            std::cout << p.name << " " << p.version << "  (ABI " << p.abiMajor << "." << p.abiMinor << ")  "
                      << p.file.string() << "\n  " << p.description << '\n';
            for (const auto& [kind, name] : p.components) {
                const ComponentInfo* info = host.registry().find(kind, name);
                std::cout << "    " << kindName(kind) << "  " << name << "  - " << info->summary << '\n';
            }
            loadable.push_back(f);
        } catch (const InputError& e) {
            std::cerr << "error: " << e.what() << '\n';
            code = BadInput;
        }
    }
    PluginHost together;
    for (const auto& f : loadable) {
        try {
            together.load(f.string());
        } catch (const InputError& e) {
            std::cerr << "error: these plugins cannot be used together: " << e.what() << '\n';
            code = BadInput;
        }
    }
    return code;
}

int printSchema(const std::string& type)
{
    PluginHost host;
    for (const auto& f : host.discover()) host.load(f.string());
    if (!type.empty()) {
        for (ComponentKind kind : allKinds)
            if (const ComponentInfo* info = host.registry().find(kind, type)) {
                json s = info->params.schema();
                s["description"] = info->summary;
                std::cout << s.dump(2) << '\n';
                return Success;
            }
        throw InputError("schema: no component named '" + type + "' (see `tyrelab plugins`)");
    }
    json s = Study::configParams().schema();
    s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
    s["title"] = "tyrelab config";
    json variants = json::array();
    for (const auto* info : host.registry().list(ComponentKind::Analysis)) {
        json v = info->params.schema();
        v["properties"]["type"] = {{"const", info->name}};
        v["description"] = info->summary;
        variants.push_back(v);
    }
    s["properties"]["analysis"] = {{"oneOf", variants}};
    std::cout << s.dump(2) << '\n';
    return Success;
}

int runCommand(const std::vector<std::string>& args)
{
    po::options_description opts("run");
    std::string out;
    unsigned jobs = 1;
    opts.add_options()("config", po::value<std::string>()->required(), "config file")(
        "out", po::value<std::string>(&out), "output folder")("resume", po::value<std::string>(), "folder")("set", po::value<std::vector<std::string>>(),
                                                              "PATH=VALUE")("jobs", po::value<unsigned>(&jobs),
                                                                            "threads")("force", "")("no-plots", "")(
        "quiet", "")("help,h", "");
    po::positional_options_description pos;
    pos.add("config", 1);
    po::variables_map vm;
    try {
        po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
        if (vm.count("help")) {
            std::cout << runOptionsHelp;
            return Success;
        }
        po::notify(vm);
    } catch (const po::error& e) {
        throw InputError(std::string("run: ") + e.what() + "\n" + runOptionsHelp);
    }
    StudyOptions options;
    options.outputDir = out;
    if (vm.count("resume")) {
        if (!out.empty()) throw InputError("run: give either --out or --resume, not both");
        options.outputDir = vm["resume"].as<std::string>();
        options.resume = true;
    }
    if (vm.count("set")) options.sets = vm["set"].as<std::vector<std::string>>();
    options.force = vm.count("force") > 0;
    options.plots = vm.count("no-plots") == 0;
    options.jobs = jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : jobs;
    Log log(vm.count("quiet") > 0);
    PluginHost host;
    Study study(vm["config"].as<std::string>(), options, host, log);
    return study.run();
}

}  // namespace

int main(int argc, char** argv)
{
    // OpenMP worker threads that spin while they wait (libgomp's default) take the cores from
    // each other and from other jobs on a shared machine: under load a 2-thread explicit run
    // was 2-10x slower than a 1-thread one, and as fast as expected with passive waiting
    // (bench/run_benchmarks.sh). libgomp reads OMP_WAIT_POLICY when it is loaded, before
    // main, so the passive default is set by starting once more; a value the user set stays.
    if (!std::getenv("OMP_WAIT_POLICY")) {
        setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
        execv("/proc/self/exe", argv);  // returns only on failure: then run as started
    }
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
            std::cout << usage;
            return args.empty() ? BadInput : Success;
        }
        if (args[0] == "--version") {
            std::cout << "tyrelab " << versionString() << '\n';
            return Success;
        }
        const std::string command = args[0];
        args.erase(args.begin());
        if (command == "run") return runCommand(args);
        if (command == "plugins") return listPlugins();
        if (command == "schema") return printSchema(args.empty() ? std::string() : args[0]);
        throw InputError("unknown command '" + command + "' (expected run, plugins or schema; see tyrelab --help)");
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << '\n';
        return BadInput;
    } catch (const NumericalError& e) {
        std::cerr << "numerical failure: " << e.what() << '\n';
        return NumericalFailure;
    } catch (const std::exception& e) {
        std::cerr << "internal error: " << e.what() << '\n';
        return InternalFailure;
    }
}
