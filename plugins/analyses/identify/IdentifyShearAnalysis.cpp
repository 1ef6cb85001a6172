#include "IdentifyShearAnalysis.hpp"

#include "FitPlot.hpp"
#include "SoilFile.hpp"

#include "tyrelab/Csv.hpp"

#include <cmath>

namespace tyrelab::identify {

ParamSet IdentifyShearAnalysis::params()
{
    ParamSet p;
    p.string("data", "CSV with columns normal_pressure,shear_displacement,shear_stress (SI), relative to the config")
        .required();
    p.string("K_method",
             "how K (and tau_max) are found per pressure: initial_slope (spec rule) or nonlinear_fit "
             "(least squares of (B2) on the whole curve)")
        .oneOf({"initial_slope", "nonlinear_fit"})
        .withDefault("initial_slope");
    p.number("initial_fraction", "initial-slope window: leading samples with tau <= fraction * tau_max")
        .min(0.0, true)
        .max(1.0, true)
        .withDefault(0.5);
    p.string("strength",
             "which strength of each curve is tau_max of (B2): peak (its maximum, the spec rule) or residual "
             "(its mean over the last residual_window of the travel, for curves that peak and soften; "
             "with K_method nonlinear_fit only K is fitted then)")
        .oneOf({"peak", "residual"})
        .withDefault("peak");
    p.number("residual_window", "strength residual: the final fraction of each curve's travel averaged")
        .min(0.0, true)
        .max(1.0)
        .withDefault(0.5);
    return p;
}

IdentifyShearAnalysis::IdentifyShearAnalysis(const ConfigNode& node)
{
    const CsvTable table = CsvTable::read(node.resolvePath(node.string("data")));
    const auto p = table.numbers("normal_pressure"), j = table.numbers("shear_displacement"),
               tau = table.numbers("shear_stress");
    data_.source = table.source();
    for (std::size_t i = 0; i < table.rows(); ++i)
        data_.samples.push_back({static_cast<std::size_t>(table.lineOf(i)), p[i], j[i], tau[i]});
    options_.method = node.string("K_method") == "nonlinear_fit" ? ShearModulusMethod::NonlinearFit
                                                                  : ShearModulusMethod::InitialSlope;
    options_.initial_fraction = node.number("initial_fraction");
    options_.strength = node.string("strength") == "residual" ? ShearStrength::Residual : ShearStrength::Peak;
    options_.residual_window = node.number("residual_window");
}

void IdentifyShearAnalysis::run(RunContext& ctx)
{
    const ShearIdentification r = identifyShear(data_, options_);
    json& s = ctx.summary;
    s["c"] = r.c;
    s["phi_deg"] = r.phi_deg;
    s["K0"] = r.K0;
    s["K_slope"] = r.K_slope;
    s["r2_strength"] = r.r2_strength;
    s["r2_K"] = r.r2_K;
    s["K_method"] = r.method == ShearModulusMethod::NonlinearFit ? "nonlinear_fit" : "initial_slope";
    s["strength"] = r.strength == ShearStrength::Residual ? "residual" : "peak";
    s["per_pressure"] = json::array();
    for (const auto& f : r.per_pressure) {
        json e = {{"normal_pressure", f.normal_pressure}, {"tau_max", f.tau_max}, {"peak", f.peak},
                  {"residual", f.residual}, {"residual_points", f.residual_points}, {"K", f.K},
                  {"points", f.points}, {"initial_points", f.initial_points}, {"r2", f.r2}};
        if (f.nonlinear_fit) {
            e["fit_iterations"] = f.nonlinear_fit->iterations;
            e["fit_cost"] = f.nonlinear_fit->final_cost;
        }
        s["per_pressure"].push_back(e);
    }
    // Standard errors need three pressures or more (two give an exact line): written when defined.
    for (const auto& [key, value] : {std::pair{"c_stderr", r.c_stderr}, {"tan_phi_stderr", r.tan_phi_stderr},
                                     {"K0_stderr", r.K0_stderr}, {"K_slope_stderr", r.K_slope_stderr}})
        if (std::isfinite(value)) s[key] = value;
    s["flags"] = r.flags;
    for (const auto& f : r.flags) ctx.log.warn(data_.source + ": " + f);
    writeSoilFile(ctx.outputDir, {{"c", r.c}, {"phi_deg", r.phi_deg}, {"K0", r.K0}, {"K_slope", r.K_slope}},
                  data_.source);

    // Measured curves beside (B2) with the per-pressure tau_max and K.
    const auto curves = ctx.outputDir / "curves.csv";
    {
        CsvWriter out(curves, {"normal_pressure", "shear_displacement", "shear_stress", "shear_stress_fit"});
        for (const auto& smp : data_.samples) {
            const NormalPressureFit* fit = nullptr;
            for (const auto& f : r.per_pressure)
                if (f.normal_pressure == smp.normal_pressure) fit = &f;
            out.row({smp.normal_pressure, smp.shear_displacement, smp.shear_stress,
                     fit->tau_max * (1.0 - std::exp(-smp.shear_displacement / fit->K))});
        }
    }
    if (!ctx.plots) return;
    std::vector<double> pressures;
    for (const auto& f : r.per_pressure) pressures.push_back(f.normal_pressure);
    plotFit({.title = "Shear box: data and Janosi-Hanamoto fit",
             .xlabel = "shear displacement j [m]",
             .ylabel = "shear stress tau [Pa]"},
            curves, {"shear_displacement", "shear_stress", "shear_stress_fit", "normal_pressure", "p", "Pa"},
            pressures, ctx.outputDir / "shear_curves.png", ctx.log);
}

}  // namespace tyrelab::identify
