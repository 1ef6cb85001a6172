#include "TyreLoadDeflection.hpp"

#include "tyrelab/Csv.hpp"
#include "tyrelab/Format.hpp"
#include "tyrelab/Plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace tyrelab::tyre {

namespace {

// A1(P) [kN/m] and A2(P) [kN/m^2] of the fit F_z = A2 d^2 + A1 d, P in kPa.
std::pair<double, double> publishedCoefficients(double pressure)
{
    const double p = pressure * 1e-3;
    return {1.951e-4 * p * p + 0.314 * p + 244.897, -6.805e-6 * p * p * p + 1.225e-2 * p * p + 1.311 * p + 620.764};
}

}  // namespace

double publishedLoad(double pressure, double d)
{
    const auto [a1, a2] = publishedCoefficients(pressure);
    return 1e3 * (a2 * d * d + a1 * d);
}

double publishedDeflection(double pressure, double load)
{
    const auto [a1, a2] = publishedCoefficients(pressure);
    return (-a1 + std::sqrt(a1 * a1 + 4.0 * a2 * load * 1e-3)) / (2.0 * a2);
}

ParamSet TyreLoadDeflection::params()
{
    ParamSet p;
    addTyreTestParams(p);
    p.add("loads", ParamType::Array, "vertical loads, increasing (default 10, 17.8, 26.7, 35.6, 45 kN; not with deflections)")
        .inUnit("N")
        .eachItem(ParamSpec::of("load", ParamType::Number, "a load").positive());
    p.add("deflections", ParamType::Array, "road rises from first contact, increasing (instead of loads)")
        .inUnit("m")
        .eachItem(ParamSpec::of("deflection", ParamType::Number, "a deflection").positive());
    return p;
}

namespace {

std::string stepName(std::size_t k) { return "deflection_" + std::to_string(k + 1); }

// Increasing values of an array, or an error at the first that is not.
std::vector<double> increasing(const ConfigNode& list, const char* what)
{
    std::vector<double> v;
    for (std::size_t k = 0; k < list.value().size(); ++k) {
        v.push_back(list.value()[k].get<double>());
        if (k > 0 && !(v[k] > v[k - 1])) throw list[k].fail(std::string(what) + " must increase");
    }
    if (v.empty()) throw list.fail(std::string("give at least one ") + what);
    return v;
}

// Monotone cubic (Fritsch and Carlson, SIAM J. Numer. Anal. 17, 1980) through (x_i, y_i), x increasing, at x.
double monotoneCubic(const std::vector<double>& x, const std::vector<double>& y, double at)
{
    const std::size_t n = x.size();
    std::vector<double> d(n - 1), m(n);
    for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
    m[0] = d[0];
    m[n - 1] = d[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) m[i] = d[i - 1] * d[i] <= 0.0 ? 0.0 : 2.0 / (1.0 / d[i - 1] + 1.0 / d[i]);
    std::size_t i = 0;
    while (i + 2 < n && at > x[i + 1]) ++i;
    const double h = x[i + 1] - x[i], t = (at - x[i]) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y[i] + (t3 - 2 * t2 + t) * h * m[i] + (-2 * t3 + 3 * t2) * y[i + 1] + (t3 - t2) * h * m[i + 1];
}

}  // namespace

TyreLoadDeflection::TyreLoadDeflection(const ConfigNode& node, const Registry& registry)
    : source_(node["tyre"]), pressure_(node.number("pressure")), node_(node)
{
    if (node.has("loads") && node.has("deflections")) throw node["deflections"].fail("give \"loads\" or \"deflections\", not both");
    // A deflection beyond 60 % of the section height over the bead would bottom the tyre out.
    const double limit = 0.6 * (source_.size().sectionHeight() - source_.shape().beadHeight);
    if (node.has("deflections")) {
        deflections_ = increasing(node["deflections"], "deflections");
        if (deflections_.back() > limit)
            throw node["deflections"].fail("a deflection of " + formatNumber(deflections_.back()) +
                                           " m would bottom the tyre out (at most " + formatNumber(limit) + " m)");
    } else {
        loads_ = node.has("loads") ? increasing(node["loads"], "loads") : std::vector<double>{10e3, 17.8e3, 26.7e3, 35.6e3, 45e3};
        for (double f : loads_) deflections_.push_back(publishedDeflection(pressure_, f));
        deflections_.push_back(1.15 * deflections_.back());
        if (deflections_.back() > limit)
            throw node["loads"].fail("a load of " + formatNumber(loads_.back()) + " N would bottom the tyre out (a deflection of about " +
                                     formatNumber(deflections_.back()) + " m; at most " + formatNumber(limit) + " m)");
    }
    initial_ = unloadedDimensions(source_.build(), source_.options().model, source_.shape());

    const double unloaded = source_.size().outerRadius();
    TyreTestConfig c = tyreTestConfig(source_, node["tyre"].value(), node, unloaded + kRoadClearance);
    inflation_.emplace(node, registry, c.analysis, c.plugins);
    loading_ = tyreTestConfig(source_, node["tyre"].value(), node, unloaded);
    json& a = loading_.analysis;
    const double tolerance = node.number("tolerance");
    // The road rises by the step's increment over each step (steps of unit duration: step k
    // spans t = k ... k + 1), at rest during the inflation.
    json road = json::array({{0.0, 0.0}, {1.0, 0.0}});
    double previous = 0.0;
    for (std::size_t k = 0; k < deflections_.size(); ++k) {
        const double t = 1.0 + double(k), rise = deflections_[k] - previous;
        previous = deflections_[k];
        road.push_back({t + 1e-9, rise});
        road.push_back({t + 1.0 - 1e-9, rise});
        a["steps"].push_back({{"name", stepName(k)},
                              {"duration", 1.0},
                              {"static", {{"tolerance", tolerance}}},
                              {"boundary", json::array({{{"rigid_body", "rim"}}})},
                              {"loads", json::array({inflationLoad(pressure_)})}});
    }
    road.push_back({1.0 + double(deflections_.size()), 0.0});
    a["curves"]["road_rise"] = road;
    a["contact"][0]["motion"] = {{"velocity", {0.0, 0.0, 1.0}}, {"velocity_curve", "road_rise"}};
    // Checked now, before any output: the loading run as it will be made, but for its road's height.
    EngineRun(node, registry, a, loading_.plugins);
}

void TyreLoadDeflection::run(RunContext& ctx)
{
    const auto inflationDir = inflation_->run(ctx, "engine_inflation");
    const CsvTable inflationHistory = CsvTable::read(inflationDir / "history.csv");
    const InflatedShape inflated = inflatedShape(inflationHistory, inflationHistory.rows() - 1, initial_);
    ctx.log.info("inflated radius " + formatNumber(inflated.outerRadius) + " m: the road starts there");
    json analysis = loading_.analysis;
    analysis["contact"][0]["surface"]["point"] = {0.0, 0.0, -inflated.outerRadius};
    const auto dir = EngineRun(node_, ctx.registry, std::move(analysis), loading_.plugins).run(ctx, "engine");
    const CsvTable h = CsvTable::read(dir / "history.csv");
    const auto time = h.numbers("time[s]");
    // The converged state of a step (inflate ends at t = 1, deflection_1 at 2, ...) is the last row at its end.
    auto rowAt = [&](double end) {
        std::size_t row = h.rows();
        for (std::size_t r = 0; r < h.rows(); ++r)
            if (std::abs(time[r] - end) < 1e-9) row = r;
        if (row == h.rows())
            throw NumericalError(dir.string() + "/history.csv: no row at the end of a step (t = " + formatNumber(end) + ")");
        return row;
    };
    // The force the road plane takes: the tyre presses it down (-z).
    const auto fz = h.numbers("road.fz[N]"), area = h.numbers("road.area[m^2]"), length = h.numbers("road.length[m]"),
               width = h.numbers("road.width[m]");
    // The computed states, from the unloaded one.
    std::vector<double> force{0.0}, defl{0.0}, len{0.0}, wid{0.0}, are{0.0}, peak{0.0};
    json steps = json::array();
    for (std::size_t k = 0; k < deflections_.size(); ++k) {
        const std::size_t r = rowAt(2.0 + double(k));
        double p = 0.0;
        const auto footprint = dir / ("footprint_road_" + stepName(k) + ".csv");
        if (std::filesystem::exists(footprint)) {
            const auto pr = CsvTable::read(footprint).numbers("pressure[Pa]");
            if (!pr.empty()) p = *std::max_element(pr.begin(), pr.end());
        }
        force.push_back(-fz[r]);
        defl.push_back(deflections_[k]);
        len.push_back(length[r]);
        wid.push_back(width[r]);
        are.push_back(area[r]);
        peak.push_back(p);
        steps.push_back({{"deflection", deflections_[k]}, {"load", -fz[r]}, {"contact_length", length[r]},
                         {"contact_width", width[r]}, {"contact_area", area[r]}, {"peak_pressure", p}});
    }
    for (std::size_t k = 1; k < force.size(); ++k)
        if (!(force[k] > force[k - 1]))
            throw NumericalError("tyre.load_deflection: the road force does not grow with the deflection (" + formatNumber(force[k]) +
                                 " N at " + formatNumber(defl[k]) + " m): look at " + dir.string());
    // Each requested load between computed states, or each computed state.
    json points = json::array();
    CsvWriter table(ctx.outputDir / "load_deflection.csv",
                    {"load[N]", "deflection[m]", "contact_length[m]", "contact_width[m]", "contact_area[m^2]",
                     "mean_pressure[Pa]", "peak_pressure[Pa]", "published_load[N]"});
    auto addPoint = [&](double load, double d, double l, double w, double a, double pk, bool interpolated) {
        const double mean = a > 0.0 ? load / a : 0.0, published = publishedLoad(pressure_, d);
        table.row({load, d, l, w, a, mean, pk, published});
        points.push_back({{"load", load}, {"deflection", d}, {"contact_length", l}, {"contact_width", w}, {"contact_area", a},
                          {"mean_pressure", mean}, {"peak_pressure", pk}, {"published_load_at_deflection", published},
                          {"interpolated", interpolated}});
        ctx.log.info("F_z " + formatNumber(load) + " N: deflection " + formatNumber(1e3 * d) + " mm (published curve: " +
                     formatNumber(published) + " N there), contact " + formatNumber(1e3 * l) + " x " + formatNumber(1e3 * w) + " mm");
    };
    if (loads_.empty()) {
        for (std::size_t k = 1; k < force.size(); ++k) addPoint(force[k], defl[k], len[k], wid[k], are[k], peak[k], false);
    } else {
        for (double f : loads_) {
            if (f > force.back())
                throw NumericalError("tyre.load_deflection: the load " + formatNumber(f) + " N is beyond the largest computed (" +
                                     formatNumber(force.back()) + " N at " + formatNumber(defl.back()) +
                                     " m): give \"deflections\" reaching further");
            addPoint(f, monotoneCubic(force, defl, f), monotoneCubic(force, len, f), monotoneCubic(force, wid, f),
                     monotoneCubic(force, are, f), monotoneCubic(force, peak, f), true);
        }
    }
    table.flush();
    std::size_t nominal = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
        if (std::abs(points[k]["load"].get<double>() - 26.7e3) < std::abs(points[nominal]["load"].get<double>() - 26.7e3)) nominal = k;
    ctx.summary["points"] = points;
    ctx.summary["steps"] = steps;
    ctx.summary["vertical_stiffness"] = points[nominal]["load"].get<double>() / points[nominal]["deflection"].get<double>();
    ctx.summary["pressure"] = pressure_;
    ctx.summary["inflated_outer_radius"] = inflated.outerRadius;
    ctx.summary["radial_growth"] = inflated.radialGrowth;
    ctx.summary["engine"] = json::parse(std::ifstream(dir / "summary.json"));
    if (ctx.plots) {
        LinePlot plot;
        plot.title = "Load-deflection at " + formatNumber(pressure_ * 1e-3) + " kPa";
        plot.xlabel = "deflection [m]";
        plot.ylabel = "F_z [N]";
        plot.series.push_back({ctx.outputDir / "load_deflection.csv", "deflection[m]", "load[N]", "tyrelab", false, true});
        plot.series.push_back({ctx.outputDir / "load_deflection.csv", "deflection[m]", "published_load[N]",
                               "published polynomial", false, false});
        renderPlot(plot, ctx.outputDir / "load_deflection.png", ctx.log);
        // The footprint of every computed state: the contact nodes seen from below, coloured by pressure.
        for (std::size_t k = 0; k < deflections_.size(); ++k) {
            const auto footprint = dir / ("footprint_road_" + stepName(k) + ".csv");
            if (!std::filesystem::exists(footprint)) continue;
            LinePlot map;
            map.title = "Footprint at F_z = " + formatNumber(std::round(force[k + 1])) + " N (deflection " +
                        formatNumber(std::round(1e4 * defl[k + 1]) / 10.0) + " mm, " + formatNumber(pressure_ * 1e-3) + " kPa)";
            map.xlabel = "x (forward) [m]";
            map.ylabel = "y (axle) [m]";
            map.equalAxes = true;
            map.colourLabel = "contact pressure [Pa]";
            PlotSeries nodes{footprint, "x[m]", "y[m]", "contact nodes"};
            nodes.colour = "pressure[Pa]";
            map.series.push_back(nodes);
            renderPlot(map, ctx.outputDir / ("footprint_" + stepName(k) + ".png"), ctx.log);
        }
    }
}

}  // namespace tyrelab::tyre
