// Shear identification (terramechanics.md (B2), "Identification from virtual (or real)
// tests") against synthetic shear-box curves generated from (B2) with known parameters.
#include "ShearIdentification.hpp"

#include "MessageChecks.hpp"
#include "MultiplicativeNoise.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

using namespace tyrelab::identify;

namespace {

struct ShearSoil {
    double c = 2e3;         // Pa
    double phi_deg = 30.0;  // °
    double K0 = 1.5e-3;     // m
    double K_slope = 2e-8;  // m/Pa
};

struct Sampling {
    std::vector<double> pressures{10e3, 20e3, 40e3, 80e3};
    double j_end = 0.08;     // m; exp(−j_end/K) < 1e-11 for K ≤ 3.1 mm: a full plateau
    double j_step = 0.25e-3;  // m
};

struct CurveSpec {
    double normal_pressure;
    double tau_max;
    double K;
};

using Scatter = std::function<double(double)>;
const Scatter kExact = [](double tau) { return tau; };

// One (B2) curve per spec, j = 0, j_step, …, j_end; rows numbered from 2 (row 1 is the CSV
// header), curves one after the other.
ShearBoxData curves(const std::vector<CurveSpec>& specs, const Sampling& sampling,
                    const Scatter& scatter = kExact)
{
    ShearBoxData data{"shear.csv", {}};
    std::size_t row = 2;
    const auto steps = static_cast<int>(std::lround(sampling.j_end / sampling.j_step));
    for (const CurveSpec& spec : specs)
        for (int k = 0; k <= steps; ++k) {
            const double j = k * sampling.j_step;
            const double tau = spec.tau_max * (1.0 - std::exp(-j / spec.K));
            data.samples.push_back({row++, spec.normal_pressure, j, scatter(tau)});
        }
    return data;
}

CurveSpec specFor(const ShearSoil& soil, double p)
{
    return {p, soil.c + p * std::tan(soil.phi_deg * std::numbers::pi / 180.0), soil.K0 + soil.K_slope * p};
}

ShearBoxData shearBox(const ShearSoil& soil, const Sampling& sampling = {}, const Scatter& scatter = kExact)
{
    std::vector<CurveSpec> specs;
    for (double p : sampling.pressures) specs.push_back(specFor(soil, p));
    return curves(specs, sampling, scatter);
}

ShearIdentificationOptions nonlinear()
{
    ShearIdentificationOptions options;
    options.method = ShearModulusMethod::NonlinearFit;
    return options;
}

void checkExact(const ShearIdentification& result, const ShearSoil& soil, double tolerance)
{
    CHECK(result.c == doctest::Approx(soil.c).epsilon(tolerance));
    CHECK(result.phi_deg == doctest::Approx(soil.phi_deg).epsilon(tolerance));
    CHECK(result.phi == doctest::Approx(soil.phi_deg * std::numbers::pi / 180.0).epsilon(tolerance));
    CHECK(result.tan_phi == doctest::Approx(std::tan(result.phi)).epsilon(1e-14));
    CHECK(result.K0 == doctest::Approx(soil.K0).epsilon(tolerance));
    CHECK(result.K_slope == doctest::Approx(soil.K_slope).epsilon(tolerance));
    CHECK(result.r2_strength == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(result.r2_K == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(result.flags.empty());
    for (const NormalPressureFit& fit : result.per_pressure) {
        const CurveSpec spec = specFor(soil, fit.normal_pressure);
        CHECK(fit.tau_max == doctest::Approx(spec.tau_max).epsilon(tolerance));
        CHECK(fit.K == doctest::Approx(spec.K).epsilon(tolerance));
        CHECK(fit.r2 == doctest::Approx(1.0).epsilon(1e-12));
    }
}

}  // namespace

TEST_CASE("Shear: exact recovery from noise-free (B2) curves, initial-slope rule")
{
    const ShearIdentification result = identifyShear(shearBox({}));
    CHECK(result.method == ShearModulusMethod::InitialSlope);
    checkExact(result, {}, 1e-9);
    REQUIRE(result.per_pressure.size() == 4);
    const NormalPressureFit& first = result.per_pressure.front();
    CHECK(first.normal_pressure == 10e3);
    CHECK(first.points == 321);
    CHECK(first.first_row == 2);
    CHECK(first.last_row == 322);
    // j ≤ K·ln 2 = 1.18 mm for K = 1.7 mm: j = 0, 0.25, …, 1 mm.
    CHECK(first.initial_points == 5);
    CHECK(!first.nonlinear_fit);
}

TEST_CASE("Shear: exact recovery from noise-free (B2) curves, nonlinear fit")
{
    const ShearIdentification result = identifyShear(shearBox({}), nonlinear());
    CHECK(result.method == ShearModulusMethod::NonlinearFit);
    checkExact(result, {}, 1e-9);
    for (const NormalPressureFit& fit : result.per_pressure) {
        REQUIRE(fit.nonlinear_fit);
        CHECK(fit.nonlinear_fit->final_cost < 1e-12);
    }
}

TEST_CASE("Shear: a curve without normal load is accepted (tau_max = c)")
{
    Sampling with_zero;
    with_zero.pressures = {0.0, 10e3, 20e3, 40e3};
    const ShearIdentification result = identifyShear(shearBox({}, with_zero));
    checkExact(result, {}, 1e-9);
    CHECK(result.per_pressure.front().tau_max == doctest::Approx(2e3).epsilon(1e-9));
}

TEST_CASE("Shear: curves cut before the plateau need the nonlinear fit")
{
    // j ≤ 6 mm: at 80 kPa the curve reaches only 1 − exp(−6/3.1) = 86 % of tau_max.
    Sampling short_curves;
    short_curves.j_end = 6e-3;
    const ShearBoxData data = shearBox({}, short_curves);
    checkExact(identifyShear(data, nonlinear()), {}, 1e-8);

    // The maximum under-reads tau_max (documented bias), most at the highest pressure.
    const ShearIdentification initial = identifyShear(data);
    CHECK(initial.per_pressure.back().tau_max ==
          doctest::Approx(specFor({}, 80e3).tau_max * (1.0 - std::exp(-6.0 / 3.1))).epsilon(1e-9));
    CHECK(std::abs(initial.phi_deg - 30.0) > 2.0);
}

TEST_CASE("Shear: recovery within tolerance from curves with 2 % scatter")
{
    // Uniform ±2 % scatter on tau. Over seeds: initial-slope rule within 2.5 % in c, 0.5° in
    // phi, 2.5 % in K0, 5 % in K_slope — its tau_max, the maximum of the noisy plateau, sits
    // above the (B2) asymptote by about the scatter amplitude; nonlinear fit within 1.5 % in
    // c, 0.05° in phi, 1 % in K0, 1.5 % in K_slope. Tolerances leave a factor of 2 or more.
    const ShearSoil soil;
    MultiplicativeNoise noise_a(0.02, 20240611u);
    const ShearBoxData data = shearBox(soil, {}, std::ref(noise_a));

    const ShearIdentification initial = identifyShear(data);
    CHECK(initial.c == doctest::Approx(soil.c).epsilon(0.05));
    CHECK(initial.phi_deg == doctest::Approx(soil.phi_deg).epsilon(0.03));
    CHECK(initial.K0 == doctest::Approx(soil.K0).epsilon(0.05));
    CHECK(initial.K_slope == doctest::Approx(soil.K_slope).epsilon(0.12));
    for (const NormalPressureFit& fit : initial.per_pressure) {
        const double bias = fit.tau_max / specFor(soil, fit.normal_pressure).tau_max - 1.0;
        CHECK(bias > 0.0);
        CHECK(bias < 0.021);
        CHECK(fit.r2 < 1.0);
        CHECK(fit.r2 > 0.9);
    }

    const ShearIdentification fitted = identifyShear(data, nonlinear());
    CHECK(fitted.c == doctest::Approx(soil.c).epsilon(0.04));
    CHECK(fitted.phi_deg == doctest::Approx(soil.phi_deg).epsilon(0.01));
    CHECK(fitted.K0 == doctest::Approx(soil.K0).epsilon(0.03));
    CHECK(fitted.K_slope == doctest::Approx(soil.K_slope).epsilon(0.05));
    CHECK(std::abs(fitted.phi_deg - soil.phi_deg) < std::abs(initial.phi_deg - soil.phi_deg));
    CHECK(fitted.r2_strength < 1.0);
    CHECK(fitted.r2_K < 1.0);
    CHECK(std::isfinite(fitted.c_stderr));
    for (const NormalPressureFit& fit : fitted.per_pressure) {
        REQUIRE(fit.nonlinear_fit);
        CHECK(fit.nonlinear_fit->final_cost < fit.nonlinear_fit->initial_cost);
        CHECK(fit.r2 < 1.0);
        CHECK(fit.r2 > 0.98);
    }
}

TEST_CASE("Shear: unusual signs are flagged where (B2) stays defined")
{
    ShearSoil negative_c;
    negative_c.c = -1e3;
    const ShearIdentification a = identifyShear(shearBox(negative_c));
    REQUIRE(a.flags.size() == 1);
    CHECK(a.flags[0].find("negative_cohesion") == 0);
    CHECK(numberAfter(a.flags[0], "p < ") == doctest::Approx(1e3 / std::tan(std::numbers::pi / 6)).epsilon(1e-8));

    ShearSoil no_friction;
    no_friction.c = 20e3;
    no_friction.phi_deg = -2.0;
    const ShearIdentification b = identifyShear(shearBox(no_friction));
    CHECK(b.phi_deg == doctest::Approx(-2.0).epsilon(1e-9));
    REQUIRE(b.flags.size() == 1);
    CHECK(b.flags[0].find("non_positive_friction") == 0);

    ShearSoil falling_K;
    falling_K.K0 = 3e-3;
    falling_K.K_slope = -1e-8;
    const ShearIdentification c = identifyShear(shearBox(falling_K));
    REQUIRE(c.flags.size() == 1);
    CHECK(c.flags[0].find("negative_K_slope") == 0);
    CHECK(numberAfter(c.flags[0], "p >= ") == doctest::Approx(3e5).epsilon(1e-8));
}

TEST_CASE("Shear: bad data is refused with the file, the row and the reason")
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const ShearBoxData good = shearBox({});
    auto with = [&](std::size_t index, auto change) {
        ShearBoxData data = good;
        change(data.samples[index]);
        return data;
    };
    auto refuses = [](const ShearBoxData& data, std::initializer_list<std::string_view> parts,
                      const ShearIdentificationOptions& options = {}) {
        checkInputError([&] { identifyShear(data, options); }, parts);
    };

    refuses(ShearBoxData{"empty.csv", {}}, {"empty.csv", "no samples"});
    // Sample index 5 is row 7 (j = 1.25 mm on the 10 kPa curve).
    refuses(with(5, [&](auto& s) { s.normal_pressure = nan; }), {"shear.csv", "row 7:", "finite normal pressure"});
    refuses(with(5, [&](auto& s) { s.shear_displacement = inf; }), {"row 7:", "finite shear displacement"});
    refuses(with(5, [&](auto& s) { s.shear_stress = nan; }), {"row 7:", "finite shear stress", "nan"});
    refuses(with(5, [](auto& s) { s.normal_pressure = -1.0; }), {"row 7:", "normal pressure p >= 0"});
    refuses(with(0, [](auto& s) { s.shear_displacement = -1e-4; }), {"row 2:", "shear displacement j >= 0"});
    refuses(with(5, [](auto& s) { s.shear_displacement = 0.5e-3; }),
            {"row 7:", "shear displacement j strictly increasing", "p = 10000 Pa", "after 0.001 m at row 6"});
    refuses(with(5, [](auto& s) { s.shear_displacement = 1e-3; }), {"row 7:", "strictly increasing"});
    refuses(with(5, [](auto& s) { s.normal_pressure = 5e3; }), {"row 7:", "at least 2 samples", "p = 5000 Pa"});

    Sampling one_pressure;
    one_pressure.pressures = {20e3};
    refuses(shearBox({}, one_pressure), {"rows 2-322:", "at least 2 distinct values of normal pressure"});

    ShearBoxData no_strength = good;
    for (std::size_t i = 0; i < 321; ++i) no_strength.samples[i].shear_stress = -10.0;
    refuses(no_strength, {"rows 2-322:", "a positive shear stress", "p = 10000 Pa", "maximum tau = -10 Pa"});

    // Sampled every 10 mm: the first sample after j = 0 is already at the plateau.
    Sampling coarse;
    coarse.j_step = 10e-3;
    refuses(shearBox({}, coarse), {"rows 2-10:", "a sample with j > 0 and tau <= 0.5", "initial_fraction"});

    // The only samples below half the maximum have negative stress (e.g. an offset sensor).
    ShearBoxData falling_start = good;
    for (std::size_t i = 1; i <= 2; ++i) falling_start.samples[i].shear_stress = -50.0;
    for (std::size_t i = 3; i <= 6; ++i) falling_start.samples[i].shear_stress = 7000.0;
    refuses(falling_start, {"rows 2-322:", "shear stress rising from j = 0", "slope"});

    // tau_max falling steeply with p: the strength line is negative at 10 kPa.
    Sampling three;
    three.pressures = {10e3, 20e3, 40e3};
    refuses(curves({{10e3, 100.0, 2e-3}, {20e3, 100.0, 2e-3}, {40e3, 5e4, 2e-3}}, three),
            {"rows 2-", "tau_max = c + p·tan(phi) > 0 at every tested pressure", "p = 10000 Pa"});
    // K falling steeply with p: the K line is negative at 10 kPa (fine sampling resolves K = 0.1 mm).
    Sampling fine = three;
    fine.j_end = 0.1;
    fine.j_step = 0.01e-3;
    refuses(curves({{10e3, 1e4, 0.1e-3}, {20e3, 2e4, 0.1e-3}, {40e3, 4e4, 10e-3}}, fine),
            {"rows 2-", "K = K0 + K_slope·p > 0 at every tested pressure", "p = 10000 Pa"});
    // K > 0 at every tested pressure but K0 < 0: K(p) ≤ 0 near the contact edges.
    ShearSoil negative_K0;
    negative_K0.K0 = -0.5e-3;
    negative_K0.K_slope = 5e-8;
    Sampling high;
    high.pressures = {20e3, 40e3, 80e3};
    refuses(shearBox(negative_K0, high), {"rows 2-964:", "K0 > 0", "contact edges", "K0 = -0.000"});

    ShearIdentificationOptions bad_fraction;
    bad_fraction.initial_fraction = 1.0;
    refuses(good, {"initial_fraction must be in (0, 1)"}, bad_fraction);
}

TEST_CASE("Shear: a nonlinear fit that does not converge names the curve")
{
    MultiplicativeNoise noise(0.02, 7u);
    ShearIdentificationOptions options = nonlinear();
    options.solver.max_iterations = 1;
    CHECK_THROWS_WITH_AS(identifyShear(shearBox({}, {}, std::ref(noise)), options),
                         doctest::Contains("shear.csv: rows 2-322: nonlinear fit of (B2) to the curve "
                                           "of normal pressure p = 10000 Pa: Levenberg-Marquardt did "
                                           "not converge in 1 iterations"),
                         tyrelab::NumericalError);
}

namespace {

// (B2) at the residual strength plus a peak that rises after the initial-slope window and has
// decayed (below 1e-9 of tau) over the second half of the travel: the shape of a dense sand,
// or of the SPH box's overshoot (docs/soil-tests.md).
ShearBoxData peakedShearBox(const ShearSoil& soil, double overshoot)
{
    const Sampling sampling;
    ShearBoxData data = shearBox(soil, sampling);
    const double j0 = 3e-3, width = 4e-3;  // the peak's start and rise, m
    for (ShearBoxSample& s : data.samples) {
        const double tau_r = specFor(soil, s.normal_pressure).tau_max;
        const double x = std::max(0.0, s.shear_displacement - j0) / width;
        s.shear_stress += overshoot * tau_r * x * x * std::exp(2.0 * (1.0 - x));
    }
    return data;
}

}  // namespace

TEST_CASE("Shear: the residual strength of curves that peak and soften recovers the soil's c and phi")
{
    const ShearSoil soil;
    const ShearBoxData data = peakedShearBox(soil, 0.3);
    ShearIdentificationOptions residual;
    residual.strength = ShearStrength::Residual;
    const ShearIdentification r = identifyShear(data, residual);
    CHECK(r.strength == ShearStrength::Residual);
    // The bump's tail over the second half is below 2e-6 of tau_r.
    CHECK(r.c == doctest::Approx(soil.c).epsilon(1e-4));
    CHECK(r.phi_deg == doctest::Approx(soil.phi_deg).epsilon(1e-5));
    CHECK(r.r2_strength == doctest::Approx(1.0).epsilon(1e-12));
    // The initial-slope window (tau <= tau_r / 2, j < 2.2 mm) lies before the peak: K exact too.
    CHECK(r.K0 == doctest::Approx(soil.K0).epsilon(1e-5));
    CHECK(r.K_slope == doctest::Approx(soil.K_slope).epsilon(1e-4));
    for (const NormalPressureFit& fit : r.per_pressure) {
        const double tau_r = specFor(soil, fit.normal_pressure).tau_max;
        CHECK(fit.tau_max == fit.residual);
        CHECK(fit.residual == doctest::Approx(tau_r).epsilon(2e-6));
        // The peak near the bump's top at j = 7 mm, where (B2) has not yet reached tau_r.
        CHECK(fit.peak > 1.15 * tau_r);
        CHECK(fit.peak < 1.3 * tau_r);
        CHECK(fit.residual_points == 161);  // j = 40, 40.25, …, 80 mm
    }

    // The spec's rule takes the maxima: 15-30 % too strong (measured c 1.74 times, tan(phi)
    // 1.19 times the soil's).
    const ShearIdentification peak = identifyShear(data);
    CHECK(peak.c > 1.5 * soil.c);
    CHECK(peak.tan_phi > 1.1 * std::tan(soil.phi_deg * std::numbers::pi / 180.0));

    // Nonlinear fit at the residual strength: tau_max held, only K fitted to the whole curve
    // (the peak pulls it, but it stays near the initial slope's and positive).
    residual.method = ShearModulusMethod::NonlinearFit;
    const ShearIdentification fitted = identifyShear(data, residual);
    CHECK(fitted.c == r.c);
    CHECK(fitted.phi_deg == r.phi_deg);
    for (std::size_t i = 0; i < fitted.per_pressure.size(); ++i) {
        const NormalPressureFit& fit = fitted.per_pressure[i];
        REQUIRE(fit.nonlinear_fit);
        CHECK(fit.tau_max == fit.residual);
        CHECK(fit.K > 0.5 * r.per_pressure[i].K);
        CHECK(fit.K < 2.0 * r.per_pressure[i].K);
    }
}

TEST_CASE("Shear: a residual window outside 0 < w <= 1 is refused")
{
    for (double window : {0.0, -0.1, 1.5}) {
        ShearIdentificationOptions options;
        options.strength = ShearStrength::Residual;
        options.residual_window = window;
        checkInputError([&] { identifyShear(shearBox({}), options); }, {"residual_window must be in (0, 1]"});
    }
}
