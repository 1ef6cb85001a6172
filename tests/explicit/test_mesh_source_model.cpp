// Parts and rigid bodies proposed by the mesh source (MeshSource::defaultModel), on the test
// mesh source test.tied_bar (tests/plugins/TiedBarPlugin.cpp), a bar 0.4 x 0.1 x 0.1 m:
// - a config without "parts" takes the source's (its material: the kinetic energy of a
//   translation is that of rho V, the defaults such as "rigid" filled in); a config's own
//   "parts" take precedence;
// - a rigid part and a rigid body from the source resolve as a config's own: the body, named in
//   a boundary condition, carries the weight of the bar hanging from it; a config's
//   "rigid_bodies": [] overrides them;
// - a broken proposal, and no parts anywhere, exit 2 with a message that names where.
#include "ExplicitRun.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using nlohmann::json;

namespace {

using Run = tyrelab::test::ExplicitRun;

constexpr double L = 0.4, b = 0.1, w = 0.2;

Run run(const std::string& name, const json& analysis)
{
    return tyrelab::test::runExplicit("source_model_" + name, analysis, {tyrelab::test::testPlugin("tied_bar")});
}

// The bar translating at w along z, without parts: the source proposes them.
json translating(const std::string& proposal)
{
    return {{"type", "explicit.dynamics"},
            {"mesh", {{"type", "test.tied_bar"}, {"proposal", proposal}}},
            {"initial_velocity", {{{"nodes", "all"}, {"velocity", {0.0, 0.0, w}}}}},
            {"time", {{"end", 0.002}}},
            {"output", {{"history_interval", 1e-3}}}};
}

// The kinetic energy at the start over that of the bar of density rho at w.
double massRatio(const Run& r, double rho)
{
    return r.history().numbers("kinetic[J]").front() / (0.5 * rho * L * b * b * w * w);
}

}  // namespace

TEST_CASE("a config without parts takes the mesh source's; its own parts take precedence")
{
    const Run proposed = run("proposed", translating("bar"));
    REQUIRE_MESSAGE(proposed.code == 0, proposed.output);
    CHECK(massRatio(proposed, 1000.0) == doctest::Approx(1.0).epsilon(1e-12));

    json own = translating("bar");
    own["parts"] = {{{"name", "heavy"}, {"elements", "all"}, {"material", tyrelab::test::elasticMaterial(1e7, 0.3, 2500.0)},
                     {"element", {{"type", "hex8_reduced"}}}}};
    const Run mine = run("own_parts", own);
    REQUIRE_MESSAGE(mine.code == 0, mine.output);
    CHECK(massRatio(mine, 2500.0) == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("a rigid part and a rigid body from the mesh source resolve as a config's own")
{
    // The source's rigid body "grip" (the coarse half, the fine half tied to it at the seam) held
    // in a static step under gravity along -x: its constraint carries the whole bar's weight.
    const double g = 9.81;
    json a = {{"type", "explicit.dynamics"},
              {"mesh", {{"type", "test.tied_bar"}, {"proposal", "rigid_coarse"}}},
              {"curves", {{"ramp", {{0.0, 0.0}, {1.0, 1.0}}}}},
              {"boundary", {{{"rigid_body", "grip"}, {"type", "fixed"}}}},
              {"loads", {{{"type", "gravity"}, {"acceleration", {-g, 0.0, 0.0}}, {"curve", "ramp"}}}},
              {"static", {{"tolerance", 1e-8}}},
              {"time", {{"end", 1.0}}},
              {"output", {{"history_interval", 0.5}}}};
    const Run r = run("rigid", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const json s = r.summary();
    REQUIRE(s["rigid_bodies"].contains("grip"));
    const double weight = 1000.0 * L * b * b * g;
    MESSAGE("grip carries " << s["rigid_bodies"]["grip"]["reaction_force"][0].get<double>() / weight - 1.0
                            << " more than the weight");
    CHECK(s["rigid_bodies"]["grip"]["reaction_force"][0].get<double>() == doctest::Approx(weight).epsilon(1e-6));

    // The config's own (empty) rigid bodies override the source's: its rigid part has none.
    a["rigid_bodies"] = json::array();
    a["boundary"] = json::array();
    const Run none = run("rigid_overridden", a);
    INFO(none.output);
    CHECK(none.code == 2);
    CHECK(none.output.find("/analysis/rigid_bodies: rigid part 'grip' belongs to no rigid body") != std::string::npos);
}

TEST_CASE("a broken proposal, and parts neither in the config nor from the mesh source, exit 2 saying where")
{
    const Run broken = run("broken", translating("broken"));
    INFO(broken.output);
    CHECK(broken.code == 2);
    CHECK(broken.output.find("/analysis/mesh (parts and rigid bodies of the 'test.tied_bar' mesh source): /parts/0: "
                             "missing required key 'element'") != std::string::npos);

    const Run none = run("none", translating("none"));
    INFO(none.output);
    CHECK(none.code == 2);
    CHECK(none.output.find("/analysis: \"parts\" is required (the mesh source defines none)") != std::string::npos);
}
