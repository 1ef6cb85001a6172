#pragma once
// Identification of the Janosi–Hanamoto / Mohr–Coulomb shear parameters c, phi, K0, gamma
// (K_slope) from shear-box curves at several normal pressures p (terramechanics.md, (B2) and
// "Identification from virtual (or real) tests"):
//
//     tau = tau_max · (1 − exp(−j / K)),   tau_max = c + p · tan(phi),   K(p) = K0 + gamma·p  (B2)
//
//   1. per pressure: tau_max = plateau (maximum) of the curve, and K from the initial slope
//      dtau/dj (j → 0) = tau_max / K — or, as an option, tau_max and K fitted together by
//      nonlinear least squares of (B2) on the whole curve;
//      as another option (`strength` Residual), tau_max = the residual strength, the mean of tau
//      over the last part of the travel: for curves that peak and then soften to a steady
//      flow (dense sand, and the SPH box's overshoot, docs/soil-tests.md), where (B2), which
//      never falls, should carry the strength the soil keeps under large slip;
//   2. c, tan(phi) by linear regression of tau_max on p;
//   3. K0, gamma by linear regression of K on p.
//
// Initial-slope rule (step 1). A straight line through the origin over the first points,
// tau ≈ s·j, is a secant of the concave curve and underestimates dtau/dj(0): over the points
// with tau ≤ 0.5·tau_max it returns about 0.78·tau_max/K, i.e. K 28 % too large even for exact
// data. Instead the leading points with tau ≤ f·tau_max (f = initial_fraction, 0.5 by default)
// are linearised through (B2) itself,
//     y = −ln(1 − tau/tau_max) = j / K,
// and y ≈ j/K is fitted by least squares through the origin; the slope of (B2) at the origin is
// then exactly tau_max/K. Only the rising part is used because the transform amplifies
// scatter by tau_max/(tau_max − tau), at most 1/(1 − f) inside the window and unbounded at the
// plateau. tau_max is the observed maximum, as the spec defines it; it is below the (B2)
// asymptote by tau_max·exp(−j_end/K) when the curve is cut short, and above it by about the
// noise amplitude on noisy plateaus — the nonlinear option has neither bias.
//
// All values in SI: p, tau, c in Pa; j, K, K0 in m; gamma in m/Pa; phi in rad (phi_deg in °).
// The wheel model's `soil` keys "c", "phi_deg", "K0", "K_slope" are the ShearIdentification
// members of the same names.
#include "tyrelab/numerics/LeastSquares.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tyrelab::identify {

struct ShearBoxSample {
    std::size_t row = 0;              // 1-based row in the source file, for messages
    double normal_pressure = 0.0;     // p [Pa]
    double shear_displacement = 0.0;  // j [m]
    double shear_stress = 0.0;        // tau [Pa]
};

struct ShearBoxData {
    std::string source;                   // file name, named in every message
    std::vector<ShearBoxSample> samples;  // in file order
};

enum class ShearModulusMethod {
    InitialSlope,  // tau_max = maximum of the curve, K from the linearised initial slope
    NonlinearFit,  // K (and tau_max, strength Peak) fitted to the whole curve, started from InitialSlope
};

// Which strength of a curve becomes tau_max of (B2). With NonlinearFit, Peak fits tau_max and
// K together (started from the maximum); Residual keeps tau_max at the residual and fits K.
enum class ShearStrength {
    Peak,      // the maximum (terramechanics.md: "tau_max = plateau (maximum) of the curve")
    Residual,  // the mean of tau over the samples with j >= (1 − residual_window)·j_end
};

struct ShearIdentificationOptions {
    ShearModulusMethod method = ShearModulusMethod::InitialSlope;
    ShearStrength strength = ShearStrength::Peak;
    // Residual: the final part of each curve's travel averaged, 0 < w <= 1; 0.5 is the second
    // half, as soil.shear_box's residual_shear_stress.
    double residual_window = 0.5;
    // Window of the initial-slope estimate: leading samples with tau ≤ f·tau_max, 0 < f < 1.
    // Larger f uses more points (less scatter in K) but with more amplified noise.
    double initial_fraction = 0.5;
    numerics::LevenbergMarquardtOptions solver{};  // NonlinearFit only
};

// The fit of one normal pressure's curve.
struct NormalPressureFit {
    double normal_pressure = 0.0;  // p [Pa]
    std::size_t points = 0;
    std::size_t first_row = 0;  // source rows of the curve's first and last sample
    std::size_t last_row = 0;
    double tau_max = 0.0;            // [Pa], the strength (B2) uses
    double peak = 0.0;               // [Pa], the curve's maximum
    double residual = 0.0;           // [Pa], its mean over the residual window
    std::size_t residual_points = 0;  // samples in that window
    double K = 0.0;                  // [m]
    std::size_t initial_points = 0;  // samples in the initial-slope window
    double r2 = 0.0;  // r² of (B2) with this tau_max and K against the whole curve
    // NonlinearFit only: convergence of the fit (cost = ½ Σ (tau_B2 − tau)², in Pa²).
    std::optional<numerics::LevenbergMarquardtConvergence> nonlinear_fit;
};

struct ShearIdentification {
    ShearModulusMethod method = ShearModulusMethod::InitialSlope;
    ShearStrength strength = ShearStrength::Peak;
    double c = 0.0;        // [Pa]
    double tan_phi = 0.0;
    double phi = 0.0;      // [rad]
    double phi_deg = 0.0;  // [°]
    double K0 = 0.0;       // [m]
    double K_slope = 0.0;  // gamma [m/Pa]
    double r2_strength = 0.0;  // r² of tau_max vs p
    double r2_K = 0.0;         // r² of K vs p; meaningless when K hardly varies (gamma ≈ 0):
                               // judge K_slope by K_slope_stderr then
    // Standard errors of the regressions; NaN with 2 pressures (an exact line).
    double c_stderr = 0.0;
    double tan_phi_stderr = 0.0;
    double K0_stderr = 0.0;
    double K_slope_stderr = 0.0;
    std::vector<NormalPressureFit> per_pressure;  // in order of first appearance in the file
    // Plausibility warnings on a usable result, each "<code>: <explanation>". Codes:
    //   negative_cohesion: c < 0, so tau_max < 0 below the pressure given in the message
    //     (common for cohesionless sand with scatter; tiny near the contact edges);
    //   non_positive_friction: tan(phi) ≤ 0, strength not rising with pressure;
    //   negative_K_slope: gamma < 0, so K(p) ≤ 0 above the pressure given in the message.
    std::vector<std::string> flags;
};

// Throws tyrelab::InputError naming data.source, the row(s) and the reason for: no samples;
// non-finite values; normal pressure < 0; shear displacement < 0; shear displacement not
// strictly increasing along a pressure's curve; fewer than 2 samples on a curve; fewer than
// 2 distinct pressures; a curve whose maximum shear stress is ≤ 0; no sample with j > 0 in the
// initial-slope window, or a non-positive initial slope; a fitted strength line
// c + p·tan(phi) ≤ 0 or K(p) ≤ 0 at a tested pressure (the result could not reproduce its own
// data); K0 ≤ 0 (the wheel model evaluates K(p) down to p = 0 at the contact edges, where
// (B2) needs K > 0); options.initial_fraction outside (0, 1); options.residual_window outside
// (0, 1].
// Throws tyrelab::NumericalError, naming the curve, if the nonlinear fit does not converge.
ShearIdentification identifyShear(const ShearBoxData& data,
                                  const ShearIdentificationOptions& options = {});

}  // namespace tyrelab::identify
