// The tyre's rigid-road tests on a coarse tyre (12/24 sectors keep CI fast; the full 96/192
// figures are in docs/tyre.md and bench/): the mesh source in a plain explicit config, inflation
// growing linearly with the pressure, load-deflection in equilibrium with the loads and stiffer
// at a higher pressure, and the refusals.
#include "CliRunner.hpp"
#include "TestSupport.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using nlohmann::json;

namespace {

const char* plugins = R"(["tyre", "explicit", "contact", "materials", "composite", "solid_elements", "solid_shell", "shell_elements"])";
const json coarse = {{"model", "simplified"}, {"sectors", 12}, {"refined_sectors", 24}};

json run(const std::string& name, const json& analysis, int expected = 0)
{
    const auto dir = tyrelab::test::scratchDir(name);
    std::ofstream(dir / "config.json") << json{{"plugins", json::parse(plugins)}, {"analysis", analysis}}.dump();
    const auto r = tyrelab::test::runCli("run " + (dir / "config.json").string() + " --out " + (dir / "out").string() + " --quiet");
    REQUIRE_MESSAGE(r.code == expected, r.output);
    if (expected != 0) {
        CHECK(!std::filesystem::exists(dir / "out"));
        return {{"output", r.output}};
    }
    return json::parse(std::ifstream(dir / "out" / "summary.json"));
}

}  // namespace

TEST_CASE("the tyre mesh source in an explicit config without parts: its parts, rim and tied seam run")
{
    // Inflation by hand: the config lists no parts and no rigid bodies.
    json mesh = coarse;
    mesh["type"] = "tyre";
    const json s = run("tyre_source_explicit",
                       {{"type", "explicit.dynamics"},
                        {"mesh", mesh},
                        {"curves", {{"ramp", {{0, 0}, {1, 1}}}}},
                        {"static", {{"tolerance", 1e-3}}},
                        {"boundary", {{{"rigid_body", "rim"}}}},
                        {"loads", {{{"type", "pressure"}, {"faces", "inner_surface"}, {"value", 758e3}, {"curve", "ramp"}}}},
                        {"time", {{"end", 1.0}}},
                        {"output", {{"history_interval", 0.1}}},
                        {"mass_scaling", {{"time_step", 4e-6}}}});
    // The crown probe moved outwards (down at theta = 0) by millimetres.
    CHECK(s["nset_displacement"]["probe_crown_bottom"][2].get<double>() < -1e-3);
}

TEST_CASE("tyre.inflation: the tyre grows outwards, in proportion to the pressure at these small strains")
{
    json a = {{"type", "tyre.inflation"}, {"tyre", coarse}, {"pressure", 400e3}};
    const json low = run("tyre_inflation_low", a);
    a["pressure"] = 800e3;
    const json high = run("tyre_inflation_high", a);
    const double g1 = low["radial_growth"].get<double>(), g2 = high["radial_growth"].get<double>();
    CHECK(g1 > 5e-4);
    CHECK(g2 / g1 == doctest::Approx(2.0).epsilon(0.1));
    CHECK(high["outer_radius"].get<double>() == doctest::Approx(high["unloaded_outer_radius"].get<double>() + g2));
    CHECK(high["width_growth"].get<double>() > 0.0);
    // The comprehensive model of the same tyre inflates too (no element inverts) and grows alike:
    // the two models' stacks differ in bending (three cord surfaces 8 mm apart against one
    // laminate), so only the same order is asked here; docs/tyre.md gives the figures.
    a["tyre"]["model"] = "comprehensive";
    const json full = run("tyre_inflation_comprehensive", a);
    CHECK(full["radial_growth"].get<double>() / g2 == doctest::Approx(1.0).epsilon(0.35));
}

TEST_CASE("tyre.load_deflection: the road carries each load, deflection and patch grow with it, a higher pressure is stiffer")
{
    json a = {{"type", "tyre.load_deflection"}, {"tyre", coarse}, {"pressure", 758e3}, {"loads", {10e3, 26.7e3}}};
    const json nominal = run("tyre_ld_nominal", a);
    const auto& p = nominal["points"];
    REQUIRE(p.size() == 2);
    // Equilibrium at the last state: the rim's reaction is the road's force (static tolerance 1e-3).
    const json& engine = nominal["engine"];
    CHECK(engine["rigid_bodies"]["rim"]["reaction_force"][2].get<double>() ==
          doctest::Approx(engine["contact"]["road"]["fz"].get<double>()).epsilon(0.01));
    CHECK(-engine["contact"]["road"]["fz"].get<double>() == doctest::Approx(nominal["steps"].back()["load"].get<double>()));
    for (const auto& point : p) {
        // 12 lateral tread columns resolve the patch's width (24 sectors do not resolve its length).
        CHECK(point["contact_width"].get<double>() > 0.1);
        CHECK(point["peak_pressure"].get<double>() >= point["mean_pressure"].get<double>());
    }
    CHECK(p[1]["contact_length"].get<double>() > 0.1);
    CHECK(p[1]["deflection"].get<double>() > p[0]["deflection"].get<double>());
    CHECK(p[1]["contact_area"].get<double>() > p[0]["contact_area"].get<double>());
    a["pressure"] = 1034e3;
    a["loads"] = {26.7e3};
    const json stiff = run("tyre_ld_stiff", a);
    CHECK(stiff["points"][0]["deflection"].get<double>() < p[1]["deflection"].get<double>());
}

TEST_CASE("tyre tests: bad input exits 2 naming the value, before any output")
{
    const json base = {{"type", "tyre.load_deflection"}, {"tyre", coarse}};
    struct Case {
        json patch;
        std::string expect;
    };
    for (const Case& c : {Case{{{"pressure", -1.0}}, "/analysis/pressure"},
                          Case{{{"pressure", 0.0}}, "/analysis/pressure"},
                          Case{{{"loads", {20e3, 10e3}}}, "loads must increase"},
                          Case{{{"loads", {10e3, 400e3}}}, "bottom the tyre out"},
                          Case{{{"deflections", {0.01, 0.2}}}, "/analysis/deflections"},
                          Case{{{"deflections", {0.02, 0.01}}}, "deflections must increase"},
                          Case{{{"loads", {10e3}}, {"deflections", {0.01}}}, "not both"},
                          Case{{{"road", {{"surface", "ice"}}}}, "/analysis/road/surface"},
                          Case{{{"road", {{"surface", {{"static", 0.3}, {"dynamic", 0.5}}}}}}, "exceeds the static"},
                          Case{{{"road", {{"surface", {{"static", 0.3}, {"kinetic", 0.2}}}}}}, "/analysis/road/surface/kinetic"}}) {
        json a = base;
        a.merge_patch(c.patch);
        CAPTURE(c.patch.dump());
        const json r = run("tyre_bad", a, 2);
        CHECK(r["output"].get<std::string>().find(c.expect) != std::string::npos);
    }
}
