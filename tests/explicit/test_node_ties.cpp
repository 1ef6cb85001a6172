// Node ties (multi-point constraints of the mesh, Mesh::ties) in the explicit engine, on the test
// mesh source test.tied_bar (tests/plugins/TiedBarMesh.hpp): a bar 0.4 x 0.1 x 0.1 m, its half
// x < 0.2 with 2 x 2 elements across, the other half with 4 x 4, the 16 fine interface nodes
// that are no coarse nodes tied to them (12 edge midpoints at 1/2, 4 face centres at 1/4).
// - patch test: a static uniaxial stretch gives the uniform stress E u / L in every element and
//   the end reaction E A u / L (and the same bar without the ties does not);
// - free vibration: the energy balance closes to round-off and the tied nodes stay on their
//   masters' weighted position; a rigid translation carries the kinetic energy of rho V;
// - a contact at tied nodes (their masters carry the mass the springs see) holds the weight;
// - a run stopped and resumed gives the same history;
// - a tied node in a boundary condition or a rigid body, and Newton or eigen steps with ties,
//   exit 2 naming the node and the JSON path.
#include "ExplicitRun.hpp"
#include "VtkRead.hpp"
#include "plugins/TiedBarMesh.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;
using tyrelab::test::runCli;

namespace {

using Run = tyrelab::test::ExplicitRun;

constexpr double E = 1e7, nu = 0.3, rho = 1000.0, L = 0.4, b = 0.1;

Run run(const std::string& name, const json& analysis, std::vector<std::string> plugins = {})
{
    plugins.push_back(tyrelab::test::testPlugin("tied_bar"));
    return tyrelab::test::runExplicit("ties_" + name, analysis, plugins);
}

json tiedBar(const std::string& element, const json& mesh = json::object())
{
    json m = {{"type", "test.tied_bar"}};
    m.update(mesh);
    return {{"type", "explicit.dynamics"},
            {"mesh", m},
            {"parts", {{{"name", "bar"}, {"elements", "all"}, {"material", tyrelab::test::elasticMaterial(E, nu, rho)},
                        {"element", {{"type", element}}}}}},
            {"time", {{"end", 0.04}}},
            {"output", {{"history_interval", 1e-3}}}};
}

// Pulled by u at x = L, x held at x = 0, lateral contraction free (three point supports at x = 0
// take the rigid motions): uniaxial stress E u / L.
json stretched(json a, double u)
{
    a["node_sets"] = {{"origin", {{"nearest", {0.0, 0.0, 0.0}}}},
                      {"corner_y", {{"nearest", {0.0, b, 0.0}}}},
                      {"corner_z", {{"nearest", {0.0, 0.0, b}}}}};
    a["curves"] = {{"ramp", {{0.0, 0.0}, {1.0, 1.0}}}};
    a["boundary"] = {{{"nodes", "xmin"}, {"components", {"x"}}},
                     {{"nodes", "origin"}, {"components", {"y", "z"}}},
                     {{"nodes", "corner_y"}, {"components", {"z"}}},
                     {{"nodes", "corner_z"}, {"components", {"y"}}},
                     {{"nodes", "xmax"}, {"type", "displacement"}, {"components", {"x"}}, {"value", u}, {"curve", "ramp"}}};
    a["static"] = {{"tolerance", 1e-10}};
    a["time"]["end"] = 1.0;
    a["output"]["history_interval"] = 0.5;
    return a;
}

// Largest relative deviation of the cells' stress from uniaxial sigma_xx = s.
double stressDeviation(const fs::path& vtu, double s)
{
    const auto stress = tyrelab::test::Written(vtu).values<double>("CellData/stress");
    double worst = 0.0;
    for (std::size_t e = 0; e < stress.size() / 6; ++e)
        for (int c = 0; c < 6; ++c) worst = std::max(worst, std::abs(stress[6 * e + c] - (c == 0 ? s : 0.0)) / s);
    return worst;
}

std::string text(const fs::path& f)
{
    std::stringstream ss;
    ss << std::ifstream(f).rdbuf();
    return ss.str();
}

}  // namespace

TEST_CASE("node ties: a statically stretched bar, coarse and fine, has the uniform stress E u / L and reaction E A u / L")
{
    // At the strain 1e-7 the large-strain law departs from E u / L by -(1/2 + 2 nu) 1e-7 (log
    // strain, lateral contraction): the same on a conforming mesh, which needs no ties.
    const double u = 1e-7 * L, stress = E * u / L, reaction = stress * b * b;
    const Run conforming = run("patch_conforming", stretched(tiedBar("hex8_full", {{"conforming", true}}), u));
    REQUIRE_MESSAGE(conforming.code == 0, conforming.output);
    const double reference = conforming.summary()["reaction_force"]["xmax"][0].get<double>();
    CHECK(reference == doctest::Approx(reaction).epsilon(1e-6));
    for (const std::string element : {"hex8_full", "hex8_reduced"}) {
        CAPTURE(element);
        const Run r = run("patch_" + element, stretched(tiedBar(element), u));
        REQUIRE_MESSAGE(r.code == 0, r.output);
        const double force = r.summary()["reaction_force"]["xmax"][0].get<double>();
        const double deviation = stressDeviation(r.dir / "fields_0001.vtu", stress);
        MESSAGE(element << ": reaction error " << force / reaction - 1.0 << " (conforming mesh: " << reference / reaction - 1.0
                        << "), largest stress deviation " << deviation);
        CHECK(std::abs(force / reaction - 1.0) < 1e-6);
        CHECK(std::abs(force / reference - 1.0) < 1e-9);
        CHECK(deviation < 1e-6);
    }
    // With the fine interface nodes left hanging the patch test fails.
    const Run hanging = run("patch_hanging", stretched(tiedBar("hex8_full", {{"ties", false}}), u));
    REQUIRE_MESSAGE(hanging.code == 0, hanging.output);
    const double untied = stressDeviation(hanging.dir / "fields_0001.vtu", stress);
    MESSAGE("without the ties: largest stress deviation " << untied);
    CHECK(untied > 1e-2);
}

TEST_CASE("node ties: a free vibration keeps the energy balance and the tied nodes on their masters")
{
    // Small amplitudes (strains ~ v / c = 1e-6): the hypoelastic law's own departure from an
    // elastic energy, of the order of the strain, stays below the check.
    json a = tiedBar("hex8_full");
    const double v = 1e-4;
    a["initial_velocity"] = {{{"nodes", "xmax"}, {"velocity", {v, 0.5 * v, 0.3 * v}}},
                             {{"nodes", "xmin"}, {"velocity", {-v, 0.0, 0.0}}}};
    const Run r = run("vibration", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    double worst = 0.0;
    for (double e : r.history().numbers("energy_error")) worst = std::max(worst, std::abs(e));
    MESSAGE("largest energy balance error " << worst);
    CHECK(worst < 1e-6);
    CHECK(r.summary()["energy"]["internal"].get<double>() > 0.1 * r.summary()["energy"]["kinetic"].get<double>());

    // Every tie at the end (x = X + u): u_h = sum_i w_i u_i, to round-off.
    const tyrelab::test::Written last(r.dir / "fields_0001.vtu");
    const auto x = last.values<double>("Points/Points"), u = last.values<double>("PointData/displacement");
    const double scale = std::abs(*std::max_element(u.begin(), u.end(), [](double p, double q) { return std::abs(p) < std::abs(q); }));
    const tyrelab::fe::Mesh mesh = tyrelab::test::tiedBarMesh({});
    REQUIRE(mesh.ties.size() == 16);
    double offTie = 0.0, offPosition = 0.0;
    for (const auto& t : mesh.ties)
        for (int k = 0; k < 3; ++k) {
            double uw = 0.0, xw = 0.0;
            for (int i = 0; i < t.count; ++i) {
                uw += t.weights[i] * u[3 * t.masters[i] + k];
                xw += t.weights[i] * x[3 * t.masters[i] + k];
            }
            offTie = std::max(offTie, std::abs(u[3 * t.node + k] - uw) / scale);
            offPosition = std::max(offPosition, std::abs(x[3 * t.node + k] - xw) / L);
        }
    MESSAGE("tied displacements off their masters' by " << offTie << " of the largest, positions by " << offPosition
                                                        << " of L");
    CHECK(offTie < 1e-12);
    CHECK(offPosition < 1e-12);

    // A rigid translation: the kinetic energy of the whole mass, the tied nodes' included at
    // their masters, and no strain.
    json t = tiedBar("hex8_full");
    const double w = 0.2;
    t["initial_velocity"] = {{{"nodes", "all"}, {"velocity", {0.0, 0.0, w}}}};
    t["time"]["end"] = 0.005;
    const Run moved = run("translation", t);
    REQUIRE_MESSAGE(moved.code == 0, moved.output);
    const auto ke = moved.history().numbers("kinetic[J]");
    const double expected = 0.5 * rho * L * b * b * w * w;
    MESSAGE("kinetic energy of the translation: relative error " << ke.front() / expected - 1.0);
    CHECK(std::abs(ke.front() / expected - 1.0) < 1e-12);
    CHECK(std::abs(ke.back() / expected - 1.0) < 1e-12);
    CHECK(std::abs(moved.summary()["energy"]["internal"].get<double>()) < 1e-12 * expected);
}

TEST_CASE("node ties: a bar on a rigid floor with tied nodes in contact carries its weight")
{
    // Soft contact takes its springs from the nodal masses: a tied node's is what it moves, its
    // masters'.
    json a = tiedBar("hex8_full");
    a["contact"] = {{{"type", "rigid_surface"}, {"name", "floor"}, {"nodes", "ymin"}, {"soft", true},
                     {"surface", {{"shape", "plane"}, {"point", {0.0, 0.0, 0.0}}, {"normal", {0.0, 1.0, 0.0}}}}}};
    a["curves"] = {{"ramp", {{0.0, 0.0}, {0.02, 1.0}}}};
    a["loads"] = {{{"type", "gravity"}, {"acceleration", {0.0, -9.81, 0.0}}, {"curve", "ramp"}}};
    a["damping"] = {{{"fraction", 1.0}, {"frequency_hz", 100.0}}};
    a["time"]["end"] = 0.1;
    const Run r = run("floor", a, {"contact"});
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const double weight = rho * L * b * b * 9.81, force = r.summary()["contact"]["floor"]["fy"].get<double>();
    MESSAGE("floor force " << force / -weight - 1.0 << " off the weight");
    CHECK(force == doctest::Approx(-weight).epsilon(0.005));
}

TEST_CASE("node ties: a run stopped by the step limit and resumed gives the same history")
{
    json a = tiedBar("hex8_reduced");
    a["initial_velocity"] = {{{"nodes", "xmax"}, {"velocity", {0.01, 0.005, 0.0}}}};
    a["output"]["checkpoint_interval"] = 0.005;
    a["time"]["end"] = 0.02;
    const Run whole = run("restart_whole", a);
    REQUIRE_MESSAGE(whole.code == 0, whole.output);
    json limited = a;
    limited["time"]["max_steps"] = 60;
    const Run stopped = run("restart_split", limited);
    REQUIRE(stopped.code == 3);
    const auto resumed = runCli("run " + stopped.config().string() + " --resume " + stopped.dir.string() +
                                " --set analysis.time.max_steps=0 --quiet");
    REQUIRE_MESSAGE(resumed.code == 0, resumed.output);
    CHECK(text(stopped.dir / "history.csv") == text(whole.dir / "history.csv"));
    CHECK(whole.summary()["energy"] == stopped.summary()["energy"]);
}

TEST_CASE("node ties: a tied node in a boundary condition or a rigid body, and Newton or eigen steps, exit 2")
{
    const tyrelab::fe::Mesh mesh = tyrelab::test::tiedBarMesh({});
    std::int64_t firstTied = -1;  // the first tied node of the set ymin, which the message names
    for (std::int32_t i : mesh.nodeSets.at("ymin"))
        if (std::any_of(mesh.ties.begin(), mesh.ties.end(), [&](const auto& t) { return t.node == i; })) {
            firstTied = mesh.nodeIds[i];
            break;
        }
    REQUIRE(firstTied > 0);
    struct Case {
        const char* name;
        std::function<void(json&)> edit;
        std::vector<std::string> message;
    };
    const json held = {{{"nodes", "xmin"}, {"type", "fixed"}}};
    const Case cases[] = {
        {"boundary", [](json& a) { a["boundary"] = {{{"nodes", "ymin"}, {"components", {"y"}}}}; },
         {"/analysis/boundary/0/nodes", "node " + std::to_string(firstTied) + " of set 'ymin' is tied to master nodes"}},
        {"rigid_body", [](json& a) { a["rigid_bodies"] = {{{"name", "grip"}, {"nodes", "tied"}}}; },
         {"/analysis/rigid_bodies/0", "of rigid body 'grip' is tied to master nodes by the mesh"}},
        {"newton",
         [&](json& a) {
             a["boundary"] = held;
             a["static"] = {{"solver", "newton"}};
         },
         {"/analysis/static", "node ties of the mesh (multi-point constraints) are not yet supported"}},
        {"frequency",
         [&](json& a) {
             a["time"].erase("end");
             a["steps"] = {{{"name", "modes"}, {"boundary", held}, {"frequency", {{"modes", 3}}}}};
         },
         {"/analysis/steps/0/frequency", "node ties of the mesh"}},
        {"extract_modes", [&](json& a) { a["extract_modes"] = {{{"at", 0.01}}}; },
         {"/analysis/extract_modes", "node ties of the mesh"}},
    };
    for (const auto& c : cases) {
        json a = tiedBar("hex8_full");
        c.edit(a);
        const Run r = run(std::string("bad_") + c.name, a);
        INFO(c.name << ": " << r.output);
        CHECK(r.code == 2);
        for (const auto& m : c.message) CHECK(r.output.find(m) != std::string::npos);
    }
}
