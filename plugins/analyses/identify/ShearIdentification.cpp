#include "ShearIdentification.hpp"

#include "TestCurves.hpp"
#include "tyrelab/Errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tyrelab::identify {

namespace {

constexpr CurveNaming kNaming{"normal pressure p", "Pa", "shear displacement j", "m"};

using Curve = TestCurve<ShearBoxSample>;

std::string curveName(const Curve& curve)
{
    return "the curve of normal pressure p = " + quantity(curve.key, "Pa");
}

// A shear box can be run without normal load (p = 0 gives tau_max = c), never in tension;
// j is a displacement magnitude measured from the start of shearing. tau itself may be
// slightly negative near j = 0 (noise), so only its finiteness is checked per row.
void checkSample(const std::string& source, const ShearBoxSample& s)
{
    requireFinite(source, s.row, "normal pressure p", s.normal_pressure, "Pa");
    requireFinite(source, s.row, "shear displacement j", s.shear_displacement, "m");
    requireFinite(source, s.row, "shear stress tau", s.shear_stress, "Pa");
    const std::string row = rowsLocation(s.row, s.row);
    if (!(s.normal_pressure >= 0.0))
        throw InputError::at(source, row, "normal pressure p >= 0 (compression)",
                             quantity(s.normal_pressure, "Pa"));
    if (!(s.shear_displacement >= 0.0))
        throw InputError::at(source, row, "shear displacement j >= 0",
                             quantity(s.shear_displacement, "m"));
}

// (B2) on one curve, with tau_max and K as they are identified.
double janosi(double tau_max, double K, double j) { return tau_max * (1.0 - std::exp(-j / K)); }

// Step 1, initial-slope rule of the header: tau_max = the chosen strength (maximum, or the
// residual mean), and y = −ln(1 − tau/tau_max) fitted as j/K through the origin over the
// leading samples with tau ≤ f·tau_max. With a residual below the peak the window still ends
// at the first sample above f·tau_max, on the rising branch.
NormalPressureFit fitInitialSlope(const std::string& source, const Curve& curve,
                                  const ShearIdentificationOptions& options)
{
    const double fraction = options.initial_fraction;
    NormalPressureFit fit;
    fit.normal_pressure = curve.key;
    fit.points = curve.samples.size();
    fit.first_row = curve.samples.front().row;
    fit.last_row = curve.samples.back().row;
    fit.peak = std::max_element(curve.samples.begin(), curve.samples.end(),
                                [](const ShearBoxSample& a, const ShearBoxSample& b) {
                                    return a.shear_stress < b.shear_stress;
                                })->shear_stress;
    const double j_start = (1.0 - options.residual_window) * curve.samples.back().shear_displacement;
    double sum = 0.0;
    for (const ShearBoxSample& s : curve.samples)
        if (s.shear_displacement >= j_start) {
            sum += s.shear_stress;
            ++fit.residual_points;
        }
    fit.residual = sum / static_cast<double>(fit.residual_points);
    const bool residual = options.strength == ShearStrength::Residual;
    fit.tau_max = residual ? fit.residual : fit.peak;
    if (!(fit.tau_max > 0.0))
        throw InputError::at(source, curve.rows(),
                             "a positive shear stress on " + curveName(curve) +
                                 (residual ? " over its residual window (its mean is tau_max of (B2))"
                                           : " (its maximum is tau_max of (B2))"),
                             (residual ? "mean tau = " : "maximum tau = ") + quantity(fit.tau_max, "Pa"));

    std::vector<double> j;
    std::vector<double> y;
    bool displaced = false;
    for (const ShearBoxSample& s : curve.samples) {
        if (s.shear_stress > fraction * fit.tau_max) break;
        j.push_back(s.shear_displacement);
        y.push_back(-std::log1p(-s.shear_stress / fit.tau_max));
        displaced = displaced || s.shear_displacement > 0.0;
    }
    if (!displaced)
        throw InputError::at(source, curve.rows(),
                             "a sample with j > 0 and tau <= " + quantity(fraction, "") +
                                 "·tau_max at the start of " + curveName(curve) +
                                 " (initial slope of (B2)); sample the start more finely or "
                                 "raise initial_fraction",
                             "none (tau_max = " + quantity(fit.tau_max, "Pa") + ")");
    const numerics::LineFit line = numerics::fitLineThroughOrigin(j, y);
    if (!(line.slope > 0.0))
        throw InputError::at(source, curve.rows(),
                             "shear stress rising from j = 0 on " + curveName(curve) +
                                 " (initial slope tau_max/K > 0 in (B2))",
                             "slope of -ln(1 - tau/tau_max) vs j = " + quantity(line.slope, "1/m"));
    fit.K = 1.0 / line.slope;
    fit.initial_points = j.size();
    return fit;
}

// Nonlinear option of step 1: least squares of (B2) on the whole curve, started from the
// initial-slope estimate. Parameters x = (ln(K/K0), ln(tau_max/tau_max0)) are O(1) and
// keep tau_max, K > 0, which the solver's relative step test needs and (B2) requires. With the
// residual strength tau_max stays the residual and only K is fitted (x = ln(K/K0)): the peak
// would otherwise pull tau_max above the strength the soil keeps.
void fitNonlinear(const std::string& source, const Curve& curve, const ShearIdentificationOptions& options,
                  NormalPressureFit& fit)
{
    const double tau_start = fit.tau_max;
    const double K_start = fit.K;
    const bool fit_strength = options.strength == ShearStrength::Peak;
    const auto residual = [&curve, tau_start, K_start, fit_strength](
                              const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) {
        const double K = K_start * std::exp(x(0));
        const double tau_max = fit_strength ? tau_start * std::exp(x(1)) : tau_start;
        const auto m = static_cast<Eigen::Index>(curve.samples.size());
        r.resize(m);
        jacobian.resize(m, x.size());
        for (Eigen::Index i = 0; i < m; ++i) {
            const ShearBoxSample& s = curve.samples[static_cast<std::size_t>(i)];
            const double decay = std::exp(-s.shear_displacement / K);
            r(i) = tau_max * (1.0 - decay) - s.shear_stress;
            jacobian(i, 0) = -tau_max * decay * s.shear_displacement / K;
            if (fit_strength) jacobian(i, 1) = tau_max * (1.0 - decay);
        }
    };
    try {
        const numerics::LevenbergMarquardtResult result =
            numerics::levenbergMarquardt(residual, Eigen::VectorXd::Zero(fit_strength ? 2 : 1), options.solver);
        fit.K = K_start * std::exp(result.parameters(0));
        if (fit_strength) fit.tau_max = tau_start * std::exp(result.parameters(1));
        fit.nonlinear_fit = result.convergence;
    } catch (const NumericalError& e) {
        throw NumericalError(source + ": " + curve.rows() + ": nonlinear fit of (B2) to " +
                             curveName(curve) + ": " + e.what());
    }
}

double goodnessOfFit(const Curve& curve, const NormalPressureFit& fit)
{
    std::vector<double> observed;
    std::vector<double> predicted;
    for (const ShearBoxSample& s : curve.samples) {
        observed.push_back(s.shear_stress);
        predicted.push_back(janosi(fit.tau_max, fit.K, s.shear_displacement));
    }
    return numerics::coefficientOfDetermination(observed, predicted);
}

// Errors where the identified (B2) fails on its own data or where the wheel model must
// evaluate it (K at p → 0); flags where only the sign is unusual and (B2) stays defined.
void checkResult(const ShearBoxData& data, ShearIdentification& result)
{
    const std::string all_rows = rowsLocation(data.samples.front().row, data.samples.back().row);
    const std::string found = "c = " + quantity(result.c, "Pa") + ", tan(phi) = " +
                              quantity(result.tan_phi, "") + ", K0 = " + quantity(result.K0, "m") +
                              ", K_slope = " + quantity(result.K_slope, "m/Pa");
    for (const NormalPressureFit& pressure : result.per_pressure) {
        const double p = pressure.normal_pressure;
        if (!(result.c + p * result.tan_phi > 0.0))
            throw InputError::at(data.source, all_rows,
                                 "tau_max = c + p·tan(phi) > 0 at every tested pressure, here p = " +
                                     quantity(p, "Pa") +
                                     " (the tau_max per pressure scatter too much for a line)",
                                 found);
        if (!(result.K0 + p * result.K_slope > 0.0))
            throw InputError::at(data.source, all_rows,
                                 "K = K0 + K_slope·p > 0 at every tested pressure, here p = " +
                                     quantity(p, "Pa") +
                                     " (the K per pressure scatter too much for a line)",
                                 found);
    }
    if (!(result.K0 > 0.0))
        throw InputError::at(data.source, all_rows,
                             "K0 > 0: the wheel model evaluates K(p) = K0 + K_slope·p down to "
                             "p = 0 at the contact edges, where (B2) needs K > 0; check the "
                             "curves at the lowest pressures",
                             found);
    if (result.c < 0.0)
        result.flags.push_back(
            "negative_cohesion: c = " + quantity(result.c, "Pa") + " < 0; tau_max < 0 for p < " +
            quantity(-result.c / result.tan_phi, "Pa") + " (near the contact edges)");
    if (!(result.tan_phi > 0.0))
        result.flags.push_back("non_positive_friction: phi = " + quantity(result.phi_deg, "deg") +
                               "; the strength does not rise with normal pressure");
    if (result.K_slope < 0.0)
        result.flags.push_back("negative_K_slope: K_slope = " + quantity(result.K_slope, "m/Pa") +
                               " < 0; K(p) <= 0 for p >= " +
                               quantity(-result.K0 / result.K_slope, "Pa"));
}

}  // namespace

ShearIdentification identifyShear(const ShearBoxData& data, const ShearIdentificationOptions& options)
{
    if (!(options.initial_fraction > 0.0 && options.initial_fraction < 1.0))
        throw InputError("shear identification: initial_fraction must be in (0, 1), found " +
                         quantity(options.initial_fraction, ""));
    if (!(options.residual_window > 0.0 && options.residual_window <= 1.0))
        throw InputError("shear identification: residual_window must be in (0, 1], found " +
                         quantity(options.residual_window, ""));
    for (const ShearBoxSample& s : data.samples) checkSample(data.source, s);
    const auto curves = splitIntoCurves(
        data.source, data.samples, [](const ShearBoxSample& s) { return s.normal_pressure; },
        [](const ShearBoxSample& s) { return s.shear_displacement; }, kNaming);

    ShearIdentification result;
    result.method = options.method;
    result.strength = options.strength;
    std::vector<double> pressure;
    std::vector<double> tau_max;
    std::vector<double> K;
    for (const Curve& curve : curves) {
        NormalPressureFit fit = fitInitialSlope(data.source, curve, options);
        if (options.method == ShearModulusMethod::NonlinearFit)
            fitNonlinear(data.source, curve, options, fit);
        fit.r2 = goodnessOfFit(curve, fit);
        pressure.push_back(fit.normal_pressure);
        tau_max.push_back(fit.tau_max);
        K.push_back(fit.K);
        result.per_pressure.push_back(std::move(fit));
    }

    const numerics::LineFit strength = numerics::fitLine(pressure, tau_max);
    result.c = strength.intercept;
    result.tan_phi = strength.slope;
    result.phi = std::atan(strength.slope);
    result.phi_deg = result.phi * 180.0 / std::numbers::pi;
    result.c_stderr = strength.intercept_stderr;
    result.tan_phi_stderr = strength.slope_stderr;
    result.r2_strength = strength.r2;

    const numerics::LineFit modulus = numerics::fitLine(pressure, K);
    result.K0 = modulus.intercept;
    result.K_slope = modulus.slope;
    result.K0_stderr = modulus.intercept_stderr;
    result.K_slope_stderr = modulus.slope_stderr;
    result.r2_K = modulus.r2;
    checkResult(data, result);
    return result;
}

}  // namespace tyrelab::identify
