// soil.shear_box (docs/soil-tests.md; soil.md virtual test 3).
#include "SoilTestRun.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string>
#include <vector>

using namespace tyrelab::test;
using nlohmann::json;

namespace {

// The Drucker-Prager soil of the shear-box tests and its simple-shear strength eta sigma + xi c
// (compression-cone constants, docs/soil-materials.md).
const json dpSoil = {{"type", "drucker_prager"}, {"density", 1600},           {"cohesion", 10e3},
                     {"friction_angle_deg", 30},  {"dilatancy_angle_deg", 0}, {"youngs_modulus", 20e6},
                     {"poisson_ratio", 0.3}};
double dpStrength(double sigma)
{
    const double phi = 30.0 * std::numbers::pi / 180.0;
    const double eta = 6.0 * std::sin(phi) / (std::sqrt(3.0) * (3.0 - std::sin(phi)));
    const double xi = 6.0 * std::cos(phi) / (std::sqrt(3.0) * (3.0 - std::sin(phi)));
    return eta * sigma + xi * 10e3;
}

// The x force on a set of rigid parts, row by row of an SPH history ("<part>.fx[N]" summed).
std::vector<double> xForce(const tyrelab::CsvTable& history, std::initializer_list<const char*> parts)
{
    std::vector<double> sum(history.numbers("time[s]").size(), 0.0);
    for (const char* part : parts) {
        const auto f = history.numbers(std::string(part) + ".fx[N]");
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += f[i];
    }
    return sum;
}

}  // namespace

TEST_CASE("shear box: the peak shear stress of a Drucker-Prager soil is its simple-shear strength eta sigma + xi c")
{
    // At failure the soil flows in shear on the horizontal plane with no volume change (psi = 0)
    // and no lateral strain, so its deviator is the shear stress alone: tau = sqrt(J2') =
    // eta sigma_n + xi c. Measured (rigid top plate, the force on the fixed half): 1.00, 0.97, 0.90 at
    // 50, 100, 200 kPa.
    const auto r = runSoilTest("sb_dp", {{"type", "soil.shear_box"},
                                         {"soil", dpSoil},
                                         {"normal_pressures", {50e3, 100e3, 200e3}},
                                         {"divisions", {10, 5, 6}},
                                         {"shear_displacement", 0.02}});
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto s = r.summary();
    REQUIRE(s["tests"].size() == 3);
    for (const auto& test : s["tests"]) {
        CHECK(test["peak_shear_stress"].get<double>() == doctest::Approx(dpStrength(test["normal_pressure"])).epsilon(0.10));
        CHECK(test["kinetic_to_internal_max"].get<double>() < 0.05);
    }
    // The table identify.shear reads: rising shear displacement per pressure, from 0 to 20 mm.
    const auto t = r.table("shear_box.csv");
    const auto p = t.numbers("normal_pressure"), j = t.numbers("shear_displacement");
    for (std::size_t i = 1; i < p.size(); ++i)
        if (p[i] == p[i - 1]) CHECK(j[i] > j[i - 1]);
    CHECK(j.back() == doctest::Approx(0.02).epsilon(1e-6));
}

TEST_CASE("shear box bad input: odd division in height, empty pressure list")
{
    auto r = runSoilTest("sb_bad_div", {{"type", "soil.shear_box"}, {"soil", "hd_wet_sand"}, {"divisions", {10, 5, 5}}});
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/divisions/2") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(r.dir));
    r = runSoilTest("sb_bad_list", {{"type", "soil.shear_box"}, {"soil", "hd_wet_sand"}, {"normal_pressures", json::array()}});
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/normal_pressures") != std::string::npos);
}


TEST_CASE("SPH shear box: Drucker-Prager peak and steady flow against eta sigma + xi c, plate and frame equilibrium")
{
    // 10 x 5 x 6 particles of 40 mm (coarse, for CI; 20 mm gives the same to 1 %). The SPH box
    // overshoots before it flows: measured peak / (eta sigma + xi c) 1.17 and 1.02 at 50 and
    // 200 kPa; the steady flow of the second half of the travel 1.03 and 0.99.
    const auto r = runSoilTest("sb_sph", {{"type", "soil.shear_box"},
                                          {"method", "sph"},
                                          {"soil", dpSoil},
                                          {"normal_pressures", {50e3, 200e3}},
                                          {"spacing", 0.04},
                                          {"shear_displacement", 0.02}},
                               json{"soil", "sph", "materials", "soil_materials"});
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto s = r.summary();
    REQUIRE(s["tests"].size() == 2);
    for (const auto& test : s["tests"]) {
        const double strength = dpStrength(test["normal_pressure"]);
        CHECK(test["peak_shear_stress"].get<double>() == doctest::Approx(strength).epsilon(0.25));
        CHECK(test["residual_shear_stress"].get<double>() == doctest::Approx(strength).epsilon(0.06));
        CHECK(test["kinetic_to_internal_max"].get<double>() < 0.05);
    }

    const auto history = tyrelab::CsvTable::read(r.dir / "sph_p200kPa" / "history.csv");
    const auto t = history.numbers("time[s]"), fz = history.numbers("top_plate.fz[N]");
    const double duration = s["duration"], force = 200e3 * 0.4 * 0.2;
    const auto lower = xForce(history, {"lower_xmin", "lower_xmax", "zmin"});
    const auto upper = xForce(history, {"upper_xmin", "upper_xmax", "top_plate"});
    std::size_t worst = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        // Over the end of the consolidation ramp the particles carry the free plate's applied
        // force, force (1 - cos(pi t / duration)) / 2, upwards (its own inertia is small).
        if (t[i] > 0.8 * duration && t[i] <= duration)
            CHECK(fz[i] == doctest::Approx(0.5 * force * (1.0 - std::cos(std::numbers::pi * t[i] / duration))).epsilon(0.01));
        if (std::abs(lower[i]) > std::abs(lower[worst])) worst = i;
    }
    // Quasi-static shear: the soil passes the lower frame's force to the upper frame and plate.
    CHECK(-upper[worst] == doctest::Approx(lower[worst]).epsilon(0.05));
}

TEST_CASE("shear box bad input: keys of the other method, a spacing that misses the split plane")
{
    const json base = {{"type", "soil.shear_box"}, {"soil", "hd_wet_sand"}};
    json a = base;
    a["method"] = "sph";
    a["divisions"] = {10, 5, 6};
    auto r = runSoilTest("sb_sph_divisions", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/divisions: is a key of method fe only") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(r.dir));

    a = base;
    a["spacing"] = 0.02;
    r = runSoilTest("sb_fe_spacing", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/spacing: is a key of method sph only") != std::string::npos);

    a = base;
    a["method"] = "sph";
    a["spacing"] = 0.05;
    r = runSoilTest("sb_sph_split", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/spacing") != std::string::npos);
    CHECK(r.output.find("whole number") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(r.dir));
}

TEST_CASE("SPH constant-area shear box: Drucker-Prager residual strength over 100 mm, and the damping impulse only the moving half carries")
{
    // The lower half 100 mm longer under fixed frictionless flanges: the shear plane keeps the
    // cross-section over the whole travel. 20 mm particles (2700). Measured residual / (eta sigma
    // + xi c): 1.07 at 50 and 200 kPa (the flush box parts: 0.94, 0.91).
    const auto r = runSoilTest("sb_sph_area", {{"type", "soil.shear_box"},
                                               {"method", "sph"},
                                               {"soil", dpSoil},
                                               {"normal_pressures", {50e3, 200e3}},
                                               {"spacing", 0.02},
                                               {"shear_displacement", 0.1},
                                               {"constant_area", true}},
                               json{"soil", "sph", "materials", "soil_materials"});
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto s = r.summary();
    CHECK(s["constant_area"] == true);
    CHECK(s["shear_displacement"] == 0.1);
    REQUIRE(s["tests"].size() == 2);
    for (const auto& test : s["tests"])
        CHECK(test["residual_shear_stress"].get<double>() == doctest::Approx(dpStrength(test["normal_pressure"])).epsilon(0.10));

    // The lower half (0.5 x 0.2 x 0.12 m of soil) moves 100 mm from rest to rest: the impulse of
    // its frame's force beyond the fixed half's is that of the mass-weighted damping alone,
    // alpha M travel (its inertia's impulse vanishes), alpha = 4 pi zeta f1 with f1 = c/(4H).
    const double modulus = 20e6 * 0.7 / (1.3 * 0.4), f1 = std::sqrt(modulus / 1600.0) / (4.0 * 0.24);
    const double alpha = 4.0 * std::numbers::pi * 0.05 * f1, mass = 1600.0 * 0.5 * 0.2 * 0.12;
    const double duration = s["duration"];
    for (const char* run : {"sph_p50kPa", "sph_p200kPa"}) {
        const auto history = tyrelab::CsvTable::read(r.dir / run / "history.csv");
        CHECK(history.numbers("soil_lower.x_min[m]").front() == doctest::Approx(-0.1 + 0.01));
        const auto t = history.numbers("time[s]");
        const auto excess =
            xForce(history, {"lower_xmin", "lower_xmax", "zmin", "upper_xmin", "upper_xmax", "top_plate", "flange_xmin", "flange_xmax"});
        double impulse = 0.0;
        for (std::size_t i = 1; i < t.size(); ++i)
            if (t[i - 1] >= duration * (1.0 - 1e-9)) impulse += 0.5 * (excess[i] + excess[i - 1]) * (t[i] - t[i - 1]);
        CHECK(-impulse == doctest::Approx(alpha * mass * 0.1).epsilon(0.05));
    }
}

TEST_CASE("shear box bad input: constant_area with method fe")
{
    const auto r = runSoilTest("sb_fe_area", {{"type", "soil.shear_box"}, {"soil", "hd_wet_sand"}, {"constant_area", true}});
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/constant_area: is a key of method sph only") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(r.dir));
}
