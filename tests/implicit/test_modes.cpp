// Eigen extraction of explicit.dynamics (frequency steps and extract_modes; spec modal.md),
// run through the CLI, against closed-form frequencies: axial and bending modes of bars,
// rigid-body modes of a free body, the string-plus-beam law of a pre-stressed beam, and the
// in-plane modes of a free ring with its conjugate pairs.
#include "explicit/ExplicitRun.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace tyrelab::test;
using nlohmann::json;

namespace {

constexpr double pi = std::numbers::pi;

json block(double lx, double ly, double lz, int nx, int ny, int nz)
{
    return {{"type", "block"}, {"size", {lx, ly, lz}}, {"divisions", {nx, ny, nz}}};
}

json part(const json& material, const std::string& element = "hex8_full")
{
    return json::array({{{"name", "solid"}, {"elements", "all"}, {"material", material}, {"element", {{"type", element}}}}});
}

// A run of one frequency step of `modes` modes: the unstressed modes.
json frequencyAnalysis(const json& mesh, const json& parts, const json& boundary, const json& frequency)
{
    return {{"type", "explicit.dynamics"}, {"mesh", mesh}, {"parts", parts}, {"boundary", boundary}, {"frequency", frequency},
            {"time", json::object()}, {"output", {{"history_interval", 1.0}}}};
}

std::vector<double> frequencies(const ExplicitRun& r)
{
    REQUIRE_MESSAGE(r.code == 0, r.output);
    return r.summary()["steps"][0]["frequencies_hz"].get<std::vector<double>>();
}

}  // namespace

TEST_CASE("modes: axial modes of a fixed-free bar follow (2n - 1) c / 4L and converge at second order")
{
    const double E = 2e11, rho = 7800.0, L = 1.0, a = 0.05;
    const double c = std::sqrt(E / rho);
    std::vector<double> errors;
    for (int nx : {10, 20}) {
        // Lateral motion held everywhere: a one-dimensional bar (nu = 0), fixed at x = 0.
        const json bc = json::array({{{"nodes", "all"}, {"components", {"y", "z"}}}, {{"nodes", "xmin"}}});
        const auto r = runExplicit("axial_" + std::to_string(nx),
                                   frequencyAnalysis(block(L, a, a, nx, 1, 1), part(elasticMaterial(E, 0.0, rho)), bc,
                                                     {{"modes", 3}}));
        const auto f = frequencies(r);
        REQUIRE(f.size() == 3);
        double worst = 0.0;
        for (int n = 1; n <= 3; ++n) {
            const double exact = (2 * n - 1) * c / (4 * L);
            // Consistent mass: the discrete frequencies lie above the exact ones.
            CHECK(f[n - 1] > exact);
            worst = std::max(worst, f[n - 1] / exact - 1.0);
        }
        errors.push_back(worst);
        MESSAGE("nx = " << nx << ": largest relative error of the first three modes " << worst);
    }
    CHECK(errors[1] < 1e-2);
    CHECK(errors[0] / errors[1] == doctest::Approx(4.0).epsilon(0.1));
}

TEST_CASE("modes: bending and torsion of a clamped cantilever converge to beam theory with refinement")
{
    const double E = 2e11, rho = 7800.0, L = 1.0, h = 0.05;
    const double EI = E * h * h * h * h / 12.0, m = rho * h * h;
    const double f1 = 1.875104068711961 * 1.875104068711961 / (2 * pi) * std::sqrt(EI / (m * L * L * L * L));
    // Saint-Venant torsion of a square section: J = 0.1406 a^4, polar moment a^4 / 6, G = E/2
    // (nu = 0); fixed-free: f = sqrt(G J / (rho I_p)) / 4L.
    const double fTorsion = std::sqrt(0.5 * E * 0.1406 * 6.0 / rho) / (4.0 * L);
    std::vector<double> errors, torsionErrors;
    for (int k : {1, 2, 4}) {
        const auto r = runExplicit("cantilever_" + std::to_string(k),
                                   frequencyAnalysis(block(L, h, h, 20 * k, k, k), part(elasticMaterial(E, 0.0, rho)),
                                                     json::array({{{"nodes", "xmin"}}}), {{"modes", 8}}));
        const auto f = frequencies(r);
        // The first two modes are the bending pair in y and z (a square section): equal.
        CHECK(f[1] == doctest::Approx(f[0]).epsilon(1e-6));
        errors.push_back(f[0] / f1 - 1.0);
        MESSAGE("20x" << k << "x" << k << ": f1 = " << f[0] << " Hz, Euler-Bernoulli " << f1 << " Hz, error " << errors.back());
        // The torsion mode: the one whose shape is mostly the rotation about the beam's axis.
        const auto labels = r.summary()["steps"][0]["labels"].get<std::vector<std::string>>();
        const auto t = std::find(labels.begin(), labels.end(), "rotation about x");
        REQUIRE(t != labels.end());
        torsionErrors.push_back(f[static_cast<std::size_t>(t - labels.begin())] / fTorsion - 1.0);
        MESSAGE("  torsion " << f[static_cast<std::size_t>(t - labels.begin())] << " Hz, Saint-Venant " << fTorsion
                             << " Hz, error " << torsionErrors.back());
    }
    CHECK(errors[0] > errors[1]);
    CHECK(errors[1] > errors[2]);
    CHECK(std::abs(errors[2]) < 0.03);
    CHECK(std::abs(torsionErrors[2]) < std::abs(torsionErrors[0]));
    CHECK(std::abs(torsionErrors[2]) < 0.03);
}

TEST_CASE("modes: a free block has six rigid-body modes at zero frequency, each wholly rigid")
{
    const auto r = runExplicit("free_block", frequencyAnalysis(block(0.3, 0.2, 0.1, 6, 4, 2),
                                                               part(elasticMaterial(5e6, 0.3, 1100.0)), json::array(),
                                                               {{"modes", 8}}));
    const auto f = frequencies(r);
    for (int k = 0; k < 6; ++k) CHECK(std::abs(f[k]) < 1e-4 * f[6]);
    CHECK(f[6] > 0.0);
    // The zero modes are any basis of the rigid motions; about the centre of a box the six
    // rigid motions are mass-orthogonal, so the shares of a rigid mode add up to one, and those
    // of a deformation mode do not come near.
    const auto table = tyrelab::CsvTable::read(r.dir / "modes_step-1.csv");
    std::vector<double> total(8, 0.0);
    for (const char* c : {"tx", "ty", "tz", "rx", "ry", "rz"}) {
        const auto share = table.numbers(c);
        for (std::size_t k = 0; k < 8; ++k) total[k] += share[k];
    }
    for (int k = 0; k < 6; ++k) CHECK(total[k] == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(total[6] < 0.5);
    CHECK(table.texts("label")[6] == "flexible");
}

TEST_CASE("modes: sturm_check off saves the inertia factorisation and gives the same modes")
{
    // Two identical clamped bars side by side would need the check (test_generalized_eigen);
    // a cantilever's spectrum is simple, so both solves must agree, one factorisation apart.
    const json mesh = block(0.4, 0.04, 0.02, 20, 2, 1);
    const json fixed = json::array({{{"nodes", "xmin"}, {"type", "fixed"}}});
    const auto checked = runExplicit("sturm_on", frequencyAnalysis(mesh, part(elasticMaterial(5e6, 0.3, 1100.0)), fixed,
                                                                   {{"modes", 6}}));
    const auto unchecked = runExplicit("sturm_off", frequencyAnalysis(mesh, part(elasticMaterial(5e6, 0.3, 1100.0)), fixed,
                                                                      {{"modes", 6}, {"sturm_check", false}}));
    const auto f = frequencies(checked), g = frequencies(unchecked);
    REQUIRE(f.size() == g.size());
    for (std::size_t k = 0; k < f.size(); ++k) CHECK(g[k] == doctest::Approx(f[k]).epsilon(1e-9));
    const json on = checked.summary()["extractions"][0]["eigen"], off = unchecked.summary()["extractions"][0]["eigen"];
    CHECK(on["sturm_count"].get<int>() == 6);
    CHECK(off["sturm_count"].get<int>() == -1);
    CHECK(off["factorisations"].get<int>() == on["factorisations"].get<int>() - 1);
}

TEST_CASE("modes: a pinned beam under axial load follows the string-plus-beam law and softens to buckling")
{
    // Simply supported: lateral motion held on both end faces (their rotation free), x held at
    // the centre of one end; the axial force as nodal forces on the other end face (a dead
    // load). Beam theory: omega^2 = (pi/L)^4 EI/(rho A) + (pi/L)^2 T/(rho A), so f^2 is linear
    // in T and reaches zero at T = -P_cr = -pi^2 EI / L^2 (Euler).
    const double E = 2e11, rho = 7800.0, L = 1.0, h = 0.04;
    const int nx = 40, k = 4;
    const double EI = E * h * h * h * h / 12.0, Pcr = pi * pi * EI / (L * L);
    const int faceNodes = (k + 1) * (k + 1);
    const json boundary = json::array({{{"nodes", "xmin"}, {"components", {"y", "z"}}},
                                       {{"nodes", "xmax"}, {"components", {"y", "z"}}},
                                       {{"nodes", "centre"}, {"components", {"x"}}}});
    std::vector<double> f2;
    for (double share : {0.0, 0.5, -0.5}) {
        const double T = share * Pcr;
        json analysis = {{"type", "explicit.dynamics"},
                         {"mesh", block(L, h, h, nx, k, k)},
                         {"node_sets", {{"centre", {{"nearest", {0.0, 0.5 * h, 0.5 * h}}}}}},
                         {"parts", part(elasticMaterial(E, 0.0, rho))},
                         {"time", json::object()},
                         {"output", {{"history_interval", 1.0}}},
                         {"steps",
                          {{{"name", "load"},
                            {"duration", 1.0},
                            {"boundary", boundary},
                            {"loads", json::array({{{"type", "nodal_force"}, {"nodes", "xmax"}, {"force", {T / faceNodes, 0.0, 0.0}}}})},
                            {"static", {{"tolerance", 1e-8}}}},
                           {{"name", "modes"}, {"boundary", boundary}, {"frequency", {{"modes", 1}}}}}}};
        const auto r = runExplicit("prestress_" + std::to_string(static_cast<int>(100 * share)), analysis);
        REQUIRE_MESSAGE(r.code == 0, r.output);
        const double f = r.summary()["steps"][1]["frequencies_hz"][0].get<double>();
        f2.push_back(f * f);
    }
    // The string term does not depend on EI: d(f^2)/dT = 1/(4 rho A L^2), the string's
    // f = (1/2L) sqrt(T / rho A). With it the beam's own buckling load, where f^2 reaches zero,
    // is T = -4 rho A L^2 f0^2 (= P_cr with the discrete beam's bending stiffness).
    const double slope = (f2[1] - f2[2]) / Pcr;
    const double string = 1.0 / (4.0 * rho * h * h * L * L);
    const double buckling = f2[0] / slope;
    MESSAGE("f(0) = " << std::sqrt(f2[0]) << " Hz, f(+P/2) = " << std::sqrt(f2[1]) << " Hz, f(-P/2) = "
                      << std::sqrt(f2[2]) << " Hz; d(f^2)/dT = " << slope << ", string " << string
                      << "; f^2 = 0 at T = -" << buckling << " N, Euler P_cr " << Pcr << " N (f0 beam theory "
                      << 0.5 * pi * std::sqrt(EI / (rho * h * h)) / (L * L) << " Hz)");
    // Linear in T: the mean of the loaded cases is the unloaded one (to the strain, 1e-3).
    CHECK(0.5 * (f2[1] + f2[2]) == doctest::Approx(f2[0]).epsilon(2e-3));
    CHECK(slope == doctest::Approx(string).epsilon(0.02));
    CHECK(buckling == doctest::Approx(4.0 * rho * h * h * L * L * f2[0]).epsilon(0.02));
}

TEST_CASE("modes: a free ring has degenerate in-plane pairs that split when one point is held")
{
    // In-plane inextensional ring modes (thin ring theory):
    // omega_n^2 = EI n^2 (n^2 - 1)^2 / (rho A R^4 (n^2 + 1)).
    const double E = 1e9, rho = 1000.0, R = 0.5, t = 0.04, b = 0.1;
    const double Rm = R + 0.5 * t;
    const double EI = E * b * t * t * t / 12.0, m = rho * b * t;
    auto ringMode = [&](int n) {
        return std::sqrt(EI * n * n * (n * n - 1.0) * (n * n - 1.0) / (m * Rm * Rm * Rm * Rm * (n * n + 1.0))) / (2 * pi);
    };
    const json mesh = {{"type", "cylinder"}, {"inner_radius", R}, {"outer_radius", R + t}, {"length", b},
                       {"angle_deg", 360.0}, {"divisions", {4, 256, 2}}};
    const json frequency = {{"modes", 12}, {"ring_axis", {0.0, 0.0, 1.0}}, {"pair_tolerance", 1e-3}};
    auto run = [&](const std::string& name, const json& boundary, const json& sets) {
        json a = frequencyAnalysis(mesh, part(elasticMaterial(E, 0.0, rho)), boundary, frequency);
        a["node_sets"] = sets;
        const auto r = runExplicit(name, a);
        REQUIRE_MESSAGE(r.code == 0, r.output);
        return r.summary()["steps"][0];
    };
    const json free = run("ring_free", json::array(), json::object());
    const auto f = free["frequencies_hz"].get<std::vector<double>>();
    const auto labels = free["labels"].get<std::vector<std::string>>();
    for (int k = 0; k < 6; ++k) CHECK(std::abs(f[k]) < 1e-4 * f[6]);
    CHECK(labels[6] == "n=2 in-plane");
    CHECK(labels[7] == "n=2 in-plane");
    MESSAGE("n=2: " << f[6] << ", " << f[7] << " Hz; thin ring theory " << ringMode(2) << " Hz");
    CHECK(f[6] == doctest::Approx(ringMode(2)).epsilon(0.04));
    bool degenerate = false;
    for (const auto& p : free["pairs"])
        if (p["label"] == "n=2 in-plane") degenerate = p["degenerate"].get<bool>();
    CHECK(degenerate);

    // One point of the outer surface held radially (a sliding support: the tyre on the ground in
    // miniature): the rigid translation y becomes the hop on the support, and the pairs split.
    const json held = run("ring_point", json::array({{{"nodes", "point"}, {"components", {"y"}}}}),
                          {{"point", {{"nearest", {0.0, -(R + t), 0.5 * b}}}}});
    const auto g = held["frequencies_hz"].get<std::vector<double>>();
    const auto heldLabels = held["labels"].get<std::vector<std::string>>();
    for (std::size_t k = 0; k < g.size(); ++k)
        if (heldLabels[k] == "translation y") {
            MESSAGE("hop on the support: " << g[k] << " Hz");
            CHECK(g[k] > 0.1 * f[6]);
        }
    double split = -1.0;
    for (const auto& p : held["pairs"])
        if (p["label"] == "n=3 in-plane") split = p["split"].get<double>();
    MESSAGE("held point: the n=3 in-plane pair splits by " << split);
    CHECK(split > 0.05);
}

TEST_CASE("modes: an inflated ring stiffens linearly with the pressure, and the load stiffness is a switch")
{
    // In-plane ring modes under internal pressure p: the hoop force N = p b R adds to omega_n^2
    // a term proportional to N (the string-like stiffening of a tyre by inflation), so f^2 of
    // the oval mode is linear in p. The pressure is inflated by a Newton static step on point
    // supports that take no reaction under a uniform expansion; the modes are those of the
    // free inflated ring. The follower pressure's own load stiffness changes the answer (modal.md:
    // a switch, tested): with "off" the pressure acts as a dead load in the eigenproblem.
    const double E = 1e9, rho = 1000.0, R = 0.5, t = 0.04, b = 0.1;
    const json mesh = {{"type", "cylinder"}, {"inner_radius", R}, {"outer_radius", R + t}, {"length", b},
                       {"angle_deg", 360.0}, {"divisions", {2, 128, 1}}};
    const json supports = json::array({{{"nodes", "p1"}, {"components", {"y", "z"}}},
                                       {{"nodes", "p2"}, {"components", {"x", "z"}}},
                                       {{"nodes", "p3"}, {"components", {"y", "z"}}}});
    auto oval = [&](double p, const std::string& loadStiffness) {
        json a = {{"type", "explicit.dynamics"},
                  {"mesh", mesh},
                  {"node_sets",
                   {{"p1", {{"nearest", {R + t, 0.0, 0.0}}}}, {"p2", {{"nearest", {0.0, R + t, 0.0}}}},
                    {"p3", {{"nearest", {-(R + t), 0.0, 0.0}}}}}},
                  {"parts", part(elasticMaterial(E, 0.0, rho))},
                  {"time", json::object()},
                  {"output", {{"history_interval", 1.0}}},
                  {"steps",
                   {{{"name", "inflate"},
                     {"duration", 1.0},
                     {"boundary", supports},
                     {"loads", json::array({{{"type", "pressure"}, {"faces", "inner"}, {"value", p}}})},
                     {"static", {{"solver", "newton"}, {"tolerance", 1e-9}}}},
                    {{"name", "modes"},
                     {"boundary", json::array()},
                     {"frequency", {{"modes", 8}, {"ring_axis", {0.0, 0.0, 1.0}}, {"load_stiffness", loadStiffness}}}}}}};
        const auto r = runExplicit("inflated_" + std::to_string(static_cast<int>(p)) + "_" + loadStiffness, a);
        REQUIRE_MESSAGE(r.code == 0, r.output);
        const json s = r.summary()["steps"][1];
        // The supports carry nothing under the uniform inflation.
        for (const char* set : {"p1", "p2", "p3"})
            for (int k = 0; k < 3; ++k)
                CHECK(std::abs(r.summary()["steps"][0]["reaction_force"][set][k].get<double>()) <= 1e-6 * p * b * R);
        for (std::size_t k = 0; k < s["labels"].size(); ++k)
            if (s["labels"][k] == "n=2 in-plane") return s["frequencies_hz"][k].get<double>();
        FAIL("no n=2 in-plane mode among the lowest 8");
        return 0.0;
    };
    const double f0 = oval(0.0, "symmetric"), f1 = oval(5e4, "symmetric"), f2 = oval(1e5, "symmetric");
    const double dead = oval(1e5, "off");
    MESSAGE("n=2 in-plane: " << f0 << " Hz at 0, " << f1 << " Hz at 50 kPa, " << f2 << " Hz at 100 kPa; " << dead
                             << " Hz at 100 kPa without the load stiffness");
    CHECK(f1 > 1.1 * f0);
    CHECK(f2 * f2 - f0 * f0 == doctest::Approx(2.0 * (f1 * f1 - f0 * f0)).epsilon(0.03));
    // Thin-ring theory with the hoop force N = p b R (the inner radius carries the pressure):
    // d(omega^2) = N n^2 (n^2 - 1) / (rho A Rm^2 (n^2 + 1)), n = 2, at the mid-radius Rm.
    const double Rm = R + 0.5 * t, N = 1e5 * b * R;
    const double rise = N * 12.0 / (rho * b * t * Rm * Rm * 5.0) / (4.0 * pi * pi);
    MESSAGE("f^2 rise at 100 kPa: " << f2 * f2 - f0 * f0 << " Hz^2, thin-ring theory " << rise << " Hz^2");
    CHECK(f2 * f2 - f0 * f0 == doctest::Approx(rise).epsilon(0.06));
    CHECK(std::abs(dead - f2) > 1e-3 * f2);
}

TEST_CASE("modes: extract_modes in a dynamic step leaves the run unchanged and matches a frequency step")
{
    const double E = 2e11, rho = 7800.0, L = 1.0, h = 0.05;
    const json clamp = json::array({{{"nodes", "xmin"}}});
    auto analysis = [&](bool extract) {
        json dynamic = {{"name", "swing"},
                        {"duration", 2e-3},
                        {"boundary", clamp},
                        {"loads", json::array({{{"type", "nodal_force"}, {"nodes", "xmax"}, {"force", {0.0, 0.0, -2e4}}}})}};
        if (extract)
            dynamic["extract_modes"] = json::array({{{"name", "early"}, {"at", 1e-3}, {"modes", 4}},
                                                    {{"name", "late"}, {"at", 2e-3}, {"modes", 4}}});
        return json{{"type", "explicit.dynamics"},
                    {"mesh", block(L, h, h, 20, 2, 2)},
                    {"parts", part(elasticMaterial(E, 0.0, rho))},
                    {"time", json::object()},
                    {"output", {{"history_interval", 2e-4}}},
                    {"steps", {dynamic, {{"name", "after"}, {"boundary", clamp}, {"frequency", {{"modes", 4}}}}}}};
    };
    const auto with = runExplicit("extract_with", analysis(true));
    const auto without = runExplicit("extract_without", analysis(false));
    REQUIRE_MESSAGE(with.code == 0, with.output);
    REQUIRE_MESSAGE(without.code == 0, without.output);
    // The same run: every history value identical.
    const auto a = with.history(), b = without.history();
    REQUIRE(a.rows() == b.rows());
    for (const auto& column : {"time[s]", "kinetic[J]", "internal[J]", "xmax.uz[m]"})
        CHECK(a.numbers(column) == b.numbers(column));
    const json s = with.summary();
    REQUIRE(s["extractions"].size() == 3);
    CHECK(s["extractions"][0]["name"] == "early");
    CHECK(s["extractions"][0]["time"].get<double>() >= 1e-3);
    CHECK(s["extractions"][0]["time"].get<double>() < 1.01e-3);
    CHECK(std::filesystem::exists(with.dir / "modes_early.csv"));
    CHECK(std::filesystem::exists(with.dir / "modes_late.vtu"));
    // The last instant is the state the frequency step after the swing sees.
    const auto late = s["extractions"][1]["frequencies_hz"].get<std::vector<double>>();
    const auto after = s["steps"][1]["frequencies_hz"].get<std::vector<double>>();
    for (int k = 0; k < 4; ++k) CHECK(late[k] == doctest::Approx(after[k]).epsilon(1e-9));
    // An instant past the step is refused with its path.
    json bad = analysis(true);
    bad["steps"][0]["extract_modes"][1]["at"] = 3e-3;
    const auto refused = runExplicit("extract_bad", bad);
    CHECK(refused.code == 2);
    CHECK(refused.output.find("/analysis/steps/0/extract_modes") != std::string::npos);
}

TEST_CASE("modes: ground contact holds the contact nodes of an extraction, sticking or sliding")
{
    // A rubber-like block settled on a rigid plane under gravity (its own weight: strain 2e-4,
    // a negligible pre-stress). Its modes with the contact as the only support equal those of the
    // block with its base held by boundary conditions: clamped where the contact sticks, on
    // rollers (z held) where it slides frictionlessly, with three rigid in-plane motions.
    const json mesh = block(0.2, 0.2, 0.1, 4, 4, 2);
    const json material = elasticMaterial(5e6, 0.3, 1100.0);
    auto run = [&](const std::string& name, const json& contact, const json& boundary) {
        json a = {{"type", "explicit.dynamics"},
                  {"mesh", mesh},
                  {"parts", part(material)},
                  {"time", json::object()},
                  {"output", {{"history_interval", 0.01}}},
                  {"steps",
                   {{{"name", "settle"},
                     {"duration", 0.1},
                     {"boundary", boundary},
                     {"loads", json::array({{{"type", "gravity"}, {"acceleration", {0.0, 0.0, -9.81}}}})},
                     {"static", {{"tolerance", 1e-7}}}},
                    {{"name", "modes"}, {"boundary", boundary}, {"frequency", {{"modes", 8}}}}}}};
        if (!contact.is_null()) a["contact"] = json::array({contact});
        const auto d = scratchDir("contact_modes_" + name);
        std::ofstream(d / "config.json")
            << json{{"plugins", {"explicit", "meshing", "materials", "solid_elements", "contact"}}, {"analysis", a}}.dump(2);
        const auto r = runCli("run " + (d / "config.json").string() + " --out " + (d / "out").string() + " --quiet --no-plots");
        REQUIRE_MESSAGE(r.code == 0, r.output);
        return json::parse(std::ifstream(d / "out" / "summary.json"));
    };
    auto plane = [](const json& friction) {
        json c = {{"type", "rigid_surface"}, {"name", "ground"}, {"nodes", "zmin"},
                  {"surface", {{"shape", "plane"}, {"point", {0.0, 0.0, 0.0}}, {"normal", {0.0, 0.0, 1.0}}}}};
        if (!friction.is_null()) c["friction"] = friction;
        return c;
    };
    const json sticking = run("stick", plane({{"static", 1.0}, {"dynamic", 1.0}}), json::array());
    const json clamped = run("clamped", nullptr, json::array({{{"nodes", "zmin"}}}));
    const json sliding = run("slide", plane(nullptr), json::array());
    const json rollers = run("rollers", nullptr, json::array({{{"nodes", "zmin"}, {"components", {"z"}}}}));
    const json e = sticking["extractions"][0];
    CHECK(e["contact_nodes"]["sticking"] == 25);
    CHECK(e["contact_nodes"]["sliding"] == 0);
    CHECK(sliding["extractions"][0]["contact_nodes"]["sliding"] == 25);
    const auto fs = sticking["steps"][1]["frequencies_hz"].get<std::vector<double>>();
    const auto fc = clamped["steps"][1]["frequencies_hz"].get<std::vector<double>>();
    for (int k = 0; k < 8; ++k) CHECK(fs[k] == doctest::Approx(fc[k]).epsilon(2e-3));
    const auto fl = sliding["steps"][1]["frequencies_hz"].get<std::vector<double>>();
    const auto fr = rollers["steps"][1]["frequencies_hz"].get<std::vector<double>>();
    for (int k = 0; k < 3; ++k) CHECK(std::abs(fl[k]) < 1e-4 * fl[3]);
    for (int k = 3; k < 8; ++k) CHECK(fl[k] == doctest::Approx(fr[k]).epsilon(2e-3));
}

TEST_CASE("modes: bad extraction input exits 2 naming the JSON path")
{
    const json clamp = json::array({{{"nodes", "xmin"}}});
    auto base = [&] {
        return json{{"type", "explicit.dynamics"},
                    {"mesh", block(1.0, 0.1, 0.1, 4, 1, 1)},
                    {"parts", part(elasticMaterial(2e11, 0.0, 7800.0))},
                    {"time", json::object()},
                    {"output", {{"history_interval", 1e-3}}}};
    };
    struct Case {
        const char* name;
        json analysis;
        const char* path;
        const char* says;
    };
    json loads = base();
    loads["steps"] = {{{"name", "m"}, {"boundary", clamp}, {"frequency", json::object()},
                       {"loads", {{{"type", "gravity"}, {"acceleration", {0, 0, -9.81}}}}}}};
    json relaxing = base();
    relaxing["steps"] = {{{"name", "s"}, {"duration", 1.0}, {"boundary", clamp}, {"static", json::object()},
                          {"extract_modes", {{{"at", 0.5}}}}}};
    json freeBody = base();
    freeBody["rigid_bodies"] = {{{"name", "grip"}, {"nodes", "xmax"}}};
    freeBody["boundary"] = clamp;
    freeBody["frequency"] = json::object();
    json emptyBox = base();
    emptyBox["node_sets"] = {{"probe", {{"box_min", {5, 5, 5}}, {"box_max", {6, 6, 6}}}}};
    emptyBox["boundary"] = clamp;
    emptyBox["frequency"] = json::object();
    json centre = base();
    centre["boundary"] = clamp;
    centre["frequency"] = {{"ring_center", {0, 0, 0}}};
    const Case cases[] = {{"loads", loads, "/analysis/steps/0/loads", "a frequency step takes the state"},
                          {"static", relaxing, "/analysis/steps/0/extract_modes/0", "a static step has no instants"},
                          {"free_body", freeBody, "", "rigid body 'grip' is free in"},
                          {"empty_box", emptyBox, "/analysis/node_sets/probe", "no node of the mesh lies in this box"},
                          {"centre", centre, "/analysis/frequency/ring_center", "goes with"}};
    for (const auto& c : cases) {
        CAPTURE(c.name);
        const auto r = runExplicit(std::string("modes_bad_") + c.name, c.analysis);
        CHECK(r.code == 2);
        CHECK_MESSAGE(r.output.find(c.path) != std::string::npos, r.output);
        CHECK_MESSAGE(r.output.find(c.says) != std::string::npos, r.output);
    }
}
