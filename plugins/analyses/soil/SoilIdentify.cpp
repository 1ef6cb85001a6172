#include "SoilIdentify.hpp"

#include "ShearBox.hpp"

#include "tyrelab/Csv.hpp"
#include "tyrelab/Plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace tyrelab::soiltest {

namespace {

// The user's object `key` with `set` keys set (a type, the shared soil, ...) and `inherited`
// keys filling those it lacks, at the user's JSON path, so its errors name
// /analysis/plate_sinkage/... as written.
ConfigNode subObject(const ConfigNode& node, const std::string& key, const json& set, const json& inherited = json::object())
{
    json analysis = node.value();
    json& sub = analysis[key];
    for (const auto& [k, v] : set.items()) sub[k] = v;
    for (const auto& [k, v] : inherited.items())
        if (!sub.contains(k)) sub[k] = v;
    auto root = std::make_shared<json>();
    (*root)[node.pointer()] = analysis;
    return ConfigNode(root, node.source(), node.pointer() / key);
}

// A sub-test of the given type on the shared soil.
std::shared_ptr<Analysis> makeTest(const ConfigNode& node, const Registry& registry, const std::string& key,
                                   const std::string& type, const json& inherited = json::object())
{
    return registry.create<Analysis>(ComponentKind::Analysis,
                                     subObject(node, key, {{"type", type}, {"soil", node["soil"].value()}}, inherited));
}

// Runs identify.NAME on `data` with the user's `options` (its keys but data) into
// ctx.outputDir / folder; returns its summary.
json identify(RunContext& ctx, const ConfigNode& node, const std::string& name, const std::filesystem::path& data,
              const std::string& folder, json options = json::object())
{
    json analysis = std::move(options);
    analysis["type"] = "identify." + name;
    analysis["data"] = std::filesystem::absolute(data).string();
    const EngineRun run(node, ctx.registry, analysis, {"identify"});
    const auto dir = run.run(ctx, folder);
    return json::parse(std::ifstream(dir / "summary.json"));
}

// Least-squares line y = a + b x.
std::pair<double, double> line(const std::vector<double>& x, const std::vector<double>& y)
{
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return {(sy - b * sx) / n, b};
}

// RMS of (fit − data)/data over the rows of an identify curves.csv whose data is at least 10 %
// of the largest: the curves start from zero, where a relative misfit means nothing.
double relativeRms(const std::filesystem::path& curves, const std::string& data, const std::string& fit)
{
    const CsvTable t = CsvTable::read(curves);
    const auto y = t.numbers(data), f = t.numbers(fit);
    const double floor = 0.1 * (y.empty() ? 0.0 : *std::max_element(y.begin(), y.end()));
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < y.size(); ++i)
        if (y[i] > floor && y[i] > 0.0) {
            sum += std::pow((f[i] - y[i]) / y[i], 2);
            ++n;
        }
    return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

// Both sinkage tests' curves, radius by radius, in one plot (pressure_sinkage_methods.png).
void plotMethods(const RunContext& ctx, const std::filesystem::path& first, const std::filesystem::path& second)
{
    LinePlot plot{"Plate sinkage by two methods", "sinkage [m]", "pressure [Pa]", "", {}};
    for (const auto& dir : {first, second}) {
        const json summary = json::parse(std::ifstream(dir / "summary.json"));
        const std::string method = summary["method"];
        for (const auto& plate : summary["plates"]) {
            const double b = plate["plate_radius"];
            PlotSeries series{dir / "plate_sinkage.csv", "sinkage", "pressure",
                              method + ", b = " + std::to_string(std::lround(1000.0 * b)) + " mm"};
            series.whereColumn = "plate_radius";
            series.whereValue = b;
            plot.series.push_back(series);
        }
    }
    renderPlot(plot, ctx.outputDir / "pressure_sinkage_methods.png", ctx.log);
}

}  // namespace

ParamSet SoilIdentify::params()
{
    ParamSet p;
    p.add("soil", ParamType::String | ParamType::Object, soilDoc).required();
    p.add("plate_sinkage", ParamType::Object, "keys of soil.plate_sinkage (without type and soil); plate_radii gives the radii")
        .withDefault(json{{"plate_radii", {0.09, 0.15, 0.21}}});
    p.add("shear_box", ParamType::Object, "keys of soil.shear_box (without type and soil)").withDefault(json::object());
    p.add("compare_sinkage", ParamType::Object,
          "keys of a second soil.plate_sinkage (without type and soil), typically the other method (FE beside SPH): "
          "identified and reported beside the first; plate_radii default to those of plate_sinkage");
    p.add("identify_shear", ParamType::Object,
          "keys of identify.shear (without type and data), e.g. {\"strength\": \"residual\"} for curves that peak "
          "and soften, as the SPH shear box's")
        .withDefault(json::object());
    return p;
}

SoilIdentify::SoilIdentify(const ConfigNode& node, const Registry& registry)
    : source_(node.source()), soil_(resolveSoil(node, registry))
{
    for (const char* name : {"identify.bekker", "identify.shear"})
        if (!registry.find(ComponentKind::Analysis, name))
            throw node.fail(std::string("this test identifies with '") + name +
                            "', which no loaded plugin provides; add to \"plugins\": \"identify\"");
    const bool compare = node.has("compare_sinkage");
    for (const char* key : {"plate_sinkage", "shear_box", "compare_sinkage"})
        for (const char* own : {"type", "soil"})
            if (node.has(key) && node[key].has(own))
                throw node[key][own].fail(std::string("is set by soil.identify (give \"soil\" once, at the top)"));
    // identify.shear runs on the shear box's table at the end: its keys are checked now, at the
    // user's JSON path, before any test runs.
    for (const char* own : {"type", "data"})
        if (node["identify_shear"].has(own))
            throw node["identify_shear"][own].fail(std::string("is set by soil.identify"));
    shearOptions_ = node["identify_shear"].value();
    registry.validate(ComponentKind::Analysis,
                      subObject(node, "identify_shear", {{"type", "identify.shear"}, {"data", "shear_box/shear_box.csv"}}));
    // identify.bekker fits k_c and k_phi over the radii: at least two per sinkage test.
    const auto requireRadii = [&](const char* key) {
        if (!node[key].has("plate_radii") || node[key]["plate_radii"].value().size() < 2)
            throw node[key].error("\"plate_radii\" with at least two radii (identify.bekker fits k_c and k_phi over radii)");
    };
    requireRadii("plate_sinkage");
    if (compare && node["compare_sinkage"].has("plate_radii")) requireRadii("compare_sinkage");
    sinkage_ = makeTest(node, registry, "plate_sinkage", "soil.plate_sinkage");
    if (compare)
        compare_ = makeTest(node, registry, "compare_sinkage", "soil.plate_sinkage",
                            {{"plate_radii", node["plate_sinkage"]["plate_radii"].value()}});
    shear_ = makeTest(node, registry, "shear_box", "soil.shear_box");
    pressures_ = std::dynamic_pointer_cast<ShearBox>(shear_)->normalPressures();
}

void SoilIdentify::run(RunContext& ctx)
{
    const auto sinkDir = runInto(*sinkage_, ctx, "plate_sinkage");
    const auto shearDir = runInto(*shear_, ctx, "shear_box");
    const json bekker = identify(ctx, ConfigNode(std::make_shared<json>(json::object()), source_), "bekker",
                                 sinkDir / "plate_sinkage.csv", "identify_bekker");
    const json shear = identify(ctx, ConfigNode(std::make_shared<json>(json::object()), source_), "shear",
                                shearDir / "shear_box.csv", "identify_shear", shearOptions_);
    json compared;
    if (compare_) {
        const auto dir = runInto(*compare_, ctx, "compare_sinkage");
        const json fit = identify(ctx, ConfigNode(std::make_shared<json>(json::object()), source_), "bekker",
                                  dir / "plate_sinkage.csv", "identify_bekker_compare");
        compared = {{"method", json::parse(std::ifstream(dir / "summary.json"))["method"]},
                    {"n", fit["n"]}, {"k_c", fit["k_c"]}, {"k_phi", fit["k_phi"]}, {"r2", fit["r2"]},
                    {"fit_rms", relativeRms(ctx.outputDir / "identify_bekker_compare" / "curves.csv", "pressure", "pressure_fit")}};
        if (ctx.plots) plotMethods(ctx, sinkDir, dir);
    }

    // The law's own strength at the tested pressures, as c and φ of the line through them.
    std::vector<double> p, tau;
    json material = json::array();
    for (double sigma : pressures_) {
        const auto [mean, strength] = shearStrength(*soil_.law, sigma);
        p.push_back(mean);
        tau.push_back(strength);
        material.push_back({{"normal_pressure", sigma}, {"mean_pressure", mean}, {"shear_strength", strength}});
    }
    const auto [cMat, tanMat] = pressures_.size() >= 2 ? line(p, tau) : std::pair{0.0, tau[0] / p[0]};
    const double phiMat = std::atan(tanMat) * 180.0 / std::numbers::pi;

    const json soil = {{"n", bekker["n"]},        {"k_c", bekker["k_c"]}, {"k_phi", bekker["k_phi"]},
                       {"c", shear["c"]},         {"phi_deg", shear["phi_deg"]}, {"K0", shear["K0"]},
                       {"K_slope", shear["K_slope"]},
                       {"source", "soil.identify: virtual plate sinkage and shear box (" + source_ + ")"},
                       {"description", "identified from " + soil_.config.dump()}};
    writeJson(ctx.outputDir / "soil.json", soil);

    json& s = ctx.summary;
    s["soil"] = soil;
    s["bekker_r2"] = bekker["r2"];
    s["bekker_fit_rms"] = relativeRms(ctx.outputDir / "identify_bekker" / "curves.csv", "pressure", "pressure_fit");
    s["shear_strength"] = shear["strength"];
    s["shear_r2_strength"] = shear["r2_strength"];
    s["shear_fit_rms"] = relativeRms(ctx.outputDir / "identify_shear" / "curves.csv", "shear_stress", "shear_stress_fit");
    s["material_strength"] = material;
    s["material_c"] = cMat;
    s["material_phi_deg"] = phiMat;
    s["c_difference"] = shear["c"].get<double>() - cMat;
    s["phi_difference_deg"] = shear["phi_deg"].get<double>() - phiMat;
    if (compare_) s["compare_sinkage"] = compared;

    std::ofstream report(ctx.outputDir / "report.md");
    report << "# Soil identification report\n\nSoil: `" << soil_.config.dump() << "`\n\n"
           << "## Bekker (plate sinkage)\n\nn = " << bekker["n"] << ", k_c = " << bekker["k_c"]
           << " N/m^(n+1), k_phi = " << bekker["k_phi"] << " N/m^(n+2); r² = " << bekker["r2"]
           << "; RMS relative misfit of (B1) to the simulated points: " << s["bekker_fit_rms"]
           << " (identify_bekker/curves.csv, pressure_sinkage.png).\n\n";
    if (compare_)
        report << "Second sinkage test (compare_sinkage, method " << compared["method"].get<std::string>()
               << "): n = " << compared["n"] << ", k_c = " << compared["k_c"] << ", k_phi = " << compared["k_phi"]
               << "; r² = " << compared["r2"] << "; RMS misfit " << compared["fit_rms"]
               << " (identify_bekker_compare/, both methods' curves in pressure_sinkage_methods.png).\n\n";
    const json box = json::parse(std::ifstream(shearDir / "summary.json"));
    report << "## Shear (shear box)\n\nBox: method " << box["method"].get<std::string>() << ", "
           << (box["constant_area"].get<bool>() ? "constant area (the lower half longer by the travel)" : "soil.md's split box")
           << ", travel " << box["shear_displacement"] << " m; the shear force weighed on the fixed half.\n\n"
           << "Strength per curve: " << shear["strength"].get<std::string>()
           << " (identify_shear/summary.json per_pressure: peak and residual of each curve).\n\nc = "
           << shear["c"] << " Pa, phi = " << shear["phi_deg"] << " deg, K0 = "
           << shear["K0"] << " m, K_slope = " << shear["K_slope"] << " m/Pa; RMS relative misfit of (B2): "
           << s["shear_fit_rms"] << " (identify_shear/curves.csv, shear_curves.png).\n\n"
           << "## Against the law's own strength\n\n"
           << "| normal pressure [Pa] | sqrt(J2') at p = sigma [Pa] | identified c + sigma tan(phi) [Pa] |\n|---|---|---|\n";
    const double tanFit = std::tan(shear["phi_deg"].get<double>() * std::numbers::pi / 180.0);
    for (std::size_t i = 0; i < pressures_.size(); ++i)
        report << "| " << pressures_[i] << " | " << tau[i] << " | " << shear["c"].get<double>() + pressures_[i] * tanFit
               << " |\n";
    report << "\nThe law's strength over these pressures as a line: c = " << cMat << " Pa, phi = " << phiMat
           << " deg (identified: c = " << shear["c"] << " Pa, phi = " << shear["phi_deg"] << " deg).\n";
    if (!report) throw InputError((ctx.outputDir / "report.md").string() + ": cannot write");
}

}  // namespace tyrelab::soiltest
