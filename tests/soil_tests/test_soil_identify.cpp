// soil.identify (docs/soil-tests.md; soil.md virtual test 4, terramechanics.md identification).
#include "SoilTestRun.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

using namespace tyrelab::test;
using nlohmann::json;

TEST_CASE("soil.identify: Bekker and Mohr-Coulomb parameters of a Drucker-Prager library soil")
{
    const auto r = runSoilTest(
        "identify", {{"type", "soil.identify"},
                     {"soil", {{"type", "drucker_prager"}, {"soil", "hd_wet_sand"}}},
                     {"plate_sinkage",
                      {{"plate_radii", {0.06, 0.09}}, {"box", {0.24, 0.24, 0.24}}, {"divisions", {12, 12, 10}},
                       {"grading", {1, 1, 1}}, {"sinkage", 0.012}}},
                     {"shear_box", {{"normal_pressures", {50e3, 150e3}}, {"divisions", {10, 5, 6}}, {"shear_displacement", 0.02}}}});
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto soil = json::parse(std::ifstream(r.dir / "soil.json"));
    for (const char* key : {"n", "k_c", "k_phi", "c", "phi_deg", "K0", "K_slope"}) CHECK(soil.contains(key));
    CHECK(soil["n"].get<double>() > 0.0);
    CHECK(soil["n"].get<double>() < 1.5);
    const auto s = r.summary();
    // The law's own strength probe against the library cone: sqrt(J2') = sqrt(a2) p + sqrt(a0)
    // with the soil.md table's a0 = 65.17 kPa^2, a2 = 0.6368 (docs/soil-materials.md).
    for (const auto& m : s["material_strength"])
        CHECK(m["shear_strength"].get<double>() ==
              doctest::Approx(std::sqrt(0.6368) * m["mean_pressure"].get<double>() + std::sqrt(65.17e6)).epsilon(1e-3));
    CHECK(s["material_phi_deg"].get<double>() == doctest::Approx(std::atan(std::sqrt(0.6368)) * 180.0 / std::numbers::pi).epsilon(1e-3));
    // Identified strength against the law's at the tested pressures (FE box: within 20 %).
    const double tanPhi = std::tan(soil["phi_deg"].get<double>() * std::numbers::pi / 180.0);
    for (const auto& m : s["material_strength"]) {
        const double sigma = m["normal_pressure"];
        CHECK(soil["c"].get<double>() + sigma * tanPhi == doctest::Approx(m["shear_strength"].get<double>()).epsilon(0.2));
    }
    CHECK(std::filesystem::exists(r.dir / "report.md"));
    CHECK(std::filesystem::exists(r.dir / "identify_bekker" / "curves.csv"));
}

TEST_CASE("soil.identify from SPH tests, FE sinkage beside: all seven parameters and the comparison's fit")
{
    // The README example in small: SPH plate sinkage (6^3 particles of 30 mm, plates of 2 and 3
    // spacings, 10 periods), SPH shear box (40 mm particles), and the FE sinkage of the same box.
    const auto r = runSoilTest(
        "identify_sph",
        {{"type", "soil.identify"},
         {"soil", {{"type", "drucker_prager"}, {"soil", "hd_wet_sand"}}},
         {"plate_sinkage",
          {{"method", "sph"}, {"plate_radii", {0.06, 0.09}}, {"box", {0.18, 0.18, 0.18}}, {"spacing", 0.03},
           {"sinkage", 0.012}, {"periods", 10}}},
         {"compare_sinkage", {{"box", {0.18, 0.18, 0.18}}, {"divisions", {9, 9, 8}}, {"grading", {1, 1, 1}}, {"sinkage", 0.012}}},
         {"shear_box",
          {{"method", "sph"}, {"normal_pressures", {50e3, 150e3}}, {"spacing", 0.04}, {"shear_displacement", 0.02}}},
         {"identify_shear", {{"strength", "residual"}}}},
        json{"soil", "sph", "explicit", "meshing", "materials", "solid_elements", "soil_materials", "contact", "identify"});
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto soil = json::parse(std::ifstream(r.dir / "soil.json"));
    for (const char* key : {"n", "k_c", "k_phi", "c", "phi_deg", "K0", "K_slope"}) CHECK(soil.contains(key));
    const auto s = r.summary();
    CHECK(s["compare_sinkage"]["method"] == "fe");
    for (const char* key : {"n", "k_c", "k_phi", "r2", "fit_rms"}) CHECK(s["compare_sinkage"].contains(key));
    // The identified strength against the law's own simple-shear strength (SPH box of 40 mm
    // particles sheared 20 mm, residual strength of the second half of the travel: measured
    // +9 % at 50 kPa, -16 % at 150 kPa). The README example's constant-area box of 20 mm
    // particles does better (docs/soil-tests.md).
    CHECK(r.summary()["shear_strength"] == "residual");
    const double tanPhi = std::tan(soil["phi_deg"].get<double>() * std::numbers::pi / 180.0);
    for (const auto& m : s["material_strength"])
        CHECK(soil["c"].get<double>() + m["normal_pressure"].get<double>() * tanPhi ==
              doctest::Approx(m["shear_strength"].get<double>()).epsilon(0.2));
    // Bekker exponents of a bearing soil by either method: between linear-elastic-like 1 and
    // rigid-plastic 0 (measured 0.72 SPH, 0.87 FE; 0.73 and 0.73 in the README example).
    for (const double n : {soil["n"].get<double>(), s["compare_sinkage"]["n"].get<double>()}) {
        CHECK(n > 0.2);
        CHECK(n < 1.2);
    }
    CHECK(std::filesystem::exists(r.dir / "identify_bekker_compare" / "curves.csv"));
    std::ostringstream report;
    report << std::ifstream(r.dir / "report.md").rdbuf();
    CHECK(report.str().find("Box: method sph, soil.md's split box, travel 0.02 m") != std::string::npos);
}

TEST_CASE("soil.identify bad input: one radius, soil given twice, a second sinkage test with one radius, a key of the other method, bad identify_shear keys")
{
    auto r = runSoilTest("identify_one_radius",
                         {{"type", "soil.identify"}, {"soil", "hd_wet_sand"}, {"plate_sinkage", {{"plate_radii", {0.1}}}}});
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/plate_sinkage") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(r.dir));
    r = runSoilTest("identify_twice", {{"type", "soil.identify"},
                                       {"soil", "hd_wet_sand"},
                                       {"shear_box", {{"soil", "ld_dry_sand"}}}});
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/shear_box/soil") != std::string::npos);
    r = runSoilTest("identify_compare_one_radius", {{"type", "soil.identify"},
                                                    {"soil", "hd_wet_sand"},
                                                    {"compare_sinkage", {{"plate_radii", {0.1}}}}});
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/compare_sinkage") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(r.dir));
    r = runSoilTest("identify_compare_sph_key", {{"type", "soil.identify"},
                                                 {"soil", "hd_wet_sand"},
                                                 {"compare_sinkage", {{"spacing", 0.02}}}});
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/compare_sinkage/spacing: is a key of method sph only") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(r.dir));
    // identify.shear runs last, on the shear box's table: its keys are refused before any test runs.
    for (const auto& [keys, where] : {std::pair{json{{"strength", "plateau"}}, "/analysis/identify_shear/strength"},
                                      std::pair{json{{"residual_window", 0.0}}, "/analysis/identify_shear/residual_window"},
                                      std::pair{json{{"data", "x.csv"}}, "/analysis/identify_shear/data: is set by soil.identify"},
                                      std::pair{json{{"strenght", "peak"}}, "/analysis/identify_shear"}}) {
        r = runSoilTest("identify_shear_keys", {{"type", "soil.identify"}, {"soil", "hd_wet_sand"}, {"identify_shear", keys}});
        CHECK(r.code == 2);
        CHECK_MESSAGE(r.output.find(where) != std::string::npos, r.output);
        CHECK_FALSE(std::filesystem::exists(r.dir));
    }
}
