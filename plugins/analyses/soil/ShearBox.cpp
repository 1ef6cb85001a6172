#include "ShearBox.hpp"

#include "MethodKeys.hpp"
#include "QuasiStatic.hpp"
#include "ShearBoxModels.hpp"

#include "tyrelab/Plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tyrelab::soiltest {

namespace {

// The FE mesh and the SPH spacing when not given (each refused with the other method).
const std::vector<double> defaultDivisions = {20, 10, 12};
constexpr double defaultSpacing = 0.02;

}  // namespace

ParamSet ShearBox::params()
{
    ParamSet p;
    addLoadingParams(p, true, 30.0);
    p.add("normal_pressures", ParamType::Array, "normal pressures on the top plate, one test each (soil.md: 0-700 kPa)")
        .inUnit("Pa")
        .withDefault(json::array({100e3, 200e3, 300e3}))
        .eachItem(ParamSpec::of("pressure", ParamType::Number, "normal pressure").positive());
    p.add("box", ParamType::Array, "soil block of the half model [length, half-width, height] (soil.md: 400 x 200 x 240 mm)")
        .inUnit("m")
        .withDefault(json::array({0.4, 0.2, 0.24}));
    p.add("divisions", ParamType::Array, "FE elements [length, half-width, height]; an even number in height (default [20, 10, 12])");
    p.number("spacing", "SPH particle spacing; the half-height a whole number of spacings (default 0.02, soil.md: 10 mm)")
        .inUnit("m")
        .positive();
    p.boolean("constant_area",
              "SPH: the lower half longer by the travel under fixed frictionless flanges, so the shear plane keeps "
              "the cross-section over the whole travel (default false: the halves of soil.md's box part)");
    p.number("shear_displacement", "travel of the lower half (soil.md: 40-100 mm)").inUnit("m").positive().withDefault(0.04);
    return p;
}

ShearBox::ShearBox(const ConfigNode& node, const Registry& registry) : method_(node.string("method"))
{
    refuseOtherMethodKeys(node, method_, {"divisions"}, {"spacing", "constant_area"});
    const auto size = node.numbers("box", 3), div = numbersOr(node, "divisions", 3, defaultDivisions);
    for (std::size_t i = 0; i < 3; ++i) {
        if (!(size[i] > 0.0)) throw node["box"][i].error("a positive size in m");
        if (method_ == "fe" && (!(div[i] >= 1.0) || div[i] != std::floor(div[i])))
            throw node["divisions"][i].error("a whole number of elements >= 1");
    }
    if (method_ == "fe" && std::lround(div[2]) % 2 != 0)
        throw node["divisions"][2].error("an even number of elements in height (the split plane is a node layer)");
    const double spacing = numberOr(node, "spacing", defaultSpacing);
    if (method_ == "sph") {
        // The split plane must fall between two particle layers, and each half needs two of them.
        const double layers = 0.5 * size[2] / spacing;
        const auto where = node.has("spacing") ? node["spacing"] : node["box"][2];
        if (std::abs(layers - std::round(layers)) > 1e-6 || std::round(layers) < 2.0)
            throw where.error("a spacing that divides the half-height " + std::to_string(0.5 * size[2]) +
                              " m into a whole number (at least 2) of particle layers");
        if (spacing > std::min(size[0], size[1]) / 2.0)
            throw where.error("a spacing of at most half the box's length and half-width (two particles across)");
    }
    const ConfigNode list = node["normal_pressures"];
    if (list.value().empty()) throw list.error("at least one normal pressure");
    area_ = size[0] * size[1];
    constantArea_ = node.has("constant_area") && node.boolean("constant_area");
    travel_ = node.number("shear_displacement");
    const SoilMaterial soil = resolveSoil(node, registry);
    const double f1 = layerFrequency(soil.constrainedModulus, soil.density, size[2]);
    duration_ = node.has("duration") ? node.number("duration") : node.number("periods") / f1;
    for (const auto& sigma : list.value()) {
        const ShearBoxSetup setup{size[0], size[1], size[2], sigma.get<double>(), travel_,
                                  duration_, f1, node.number("damping_fraction"), node.integer("points"),
                                  soil.density, soil.config, constantArea_};
        ShearBoxModel model = method_ == "fe" ? feShearBox(setup, div) : sphShearBox(setup, spacing);
        tests_.push_back({setup.normalPressure,
                          EngineRun(node, registry, std::move(model.analysis), method_ == "fe" ? fePlugins(false) : sphPlugins())});
        fixedHalf_ = std::move(model.fixedHalf);
    }
}

std::vector<double> ShearBox::normalPressures() const
{
    std::vector<double> p;
    for (const auto& t : tests_) p.push_back(t.normalPressure);
    return p;
}

void ShearBox::run(RunContext& ctx)
{
    const auto csv = ctx.outputDir / "shear_box.csv";
    json& s = ctx.summary;
    s["method"] = method_;
    s["constant_area"] = constantArea_;
    s["shear_displacement"] = travel_;
    s["duration"] = duration_;
    s["tests"] = json::array();
    double worst = 0.0;
    {
        CsvWriter out(csv, {"normal_pressure", "shear_displacement", "shear_stress", "time"});
        for (const auto& test : tests_) {
            char name[40];
            std::snprintf(name, sizeof name, "%s_p%.0fkPa", method_.c_str(), test.normalPressure / 1e3);
            const auto dir = test.engine.run(ctx, name);
            const CsvTable history = CsvTable::read(dir / "history.csv");
            const auto t = history.numbers("time[s]"), ux = history.numbers(frameTravel);
            std::vector<double> fx(t.size(), 0.0);
            for (const auto& part : fixedHalf_) {
                const auto f = history.numbers(part + ".fx[N]");
                for (std::size_t i = 0; i < t.size(); ++i) fx[i] += f[i];
            }
            // Residual: the mean over the second half of the travel, the steady flow that follows
            // the peak (docs/soil-tests.md: the SPH box overshoots before it flows).
            const double travel = ux.empty() ? 0.0 : ux.back();
            double peak = 0.0, last = -1.0, residual = 0.0;
            std::size_t flowing = 0;
            for (std::size_t i = 0; i < t.size(); ++i) {
                // The shear phase only (consolidation has no shear), j strictly rising.
                if (!(t[i] > duration_ * (1.0 + 1e-9)) || !(ux[i] > last)) continue;
                const double tau = std::abs(fx[i]) / area_;
                out.row({test.normalPressure, ux[i], tau, t[i]});
                last = ux[i];
                peak = std::max(peak, tau);
                if (ux[i] >= 0.5 * travel) {
                    residual += tau;
                    ++flowing;
                }
            }
            const double ratio = kineticToInternal(history);
            worst = std::max(worst, ratio);
            s["tests"].push_back({{"normal_pressure", test.normalPressure}, {"peak_shear_stress", peak},
                                  {"residual_shear_stress", flowing ? residual / static_cast<double>(flowing) : 0.0},
                                  {"kinetic_to_internal_max", ratio}, {"engine_run", dir.filename().string()}});
        }
    }
    reportRate(worst, s, ctx.log, "shear box");
    if (ctx.plots) {
        LinePlot plot{"Shear box (" + method_ + ")", "shear displacement [m]", "shear stress [Pa]", "", {}};
        for (const auto& test : tests_) {
            PlotSeries series{csv, "shear_displacement", "shear_stress", std::to_string(std::lround(test.normalPressure / 1e3)) + " kPa"};
            series.whereColumn = "normal_pressure";
            series.whereValue = test.normalPressure;
            plot.series.push_back(series);
        }
        renderPlot(plot, ctx.outputDir / "shear_box.png", ctx.log);
    }
}

}  // namespace tyrelab::soiltest
