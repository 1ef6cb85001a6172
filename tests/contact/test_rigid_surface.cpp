// Contact with rigid analytic surfaces (plugin contact, "rigid_surface") against closed forms,
// through the CLI:
// - a block dropped on a plane comes to rest carrying its weight, on its whole bottom face
//   (area, footprint length and width, pressure and status in the VTK fields);
// - an elastic block bouncing on a frictionless plane: its momentum reverses, the energy
//   balance closes and the contact gives back what it took (contact energy ~ 0 after it);
// - a block sliding with an initial velocity stops after v0^2 / (2 mu g); friction dissipates
//   the kinetic energy and never generates any (every time step);
// - a block held on a moving plane: the friction force follows mu = mu_d + (mu_s - mu_d)
//   exp(-d_c v) at two sliding speeds; a free block on a moving belt takes the belt's speed,
//   friction dissipating half the work the belt's drive puts in;
// - a block held on a spinning drum: weight, friction force and moment mu m g R about the axis;
//   the drum's cleat lifts it by the cleat's height as it passes;
// - stiff penalties shorten the time step as 1/dt^2 = 1/dt_e^2 + 1/dt_c^2 and the run stays
//   stable; the penalty and soft stiffnesses give the closed-form penetration under a weight;
// - initial penetrations are reported and pushed out over the ramp;
// - bad contacts exit 2 naming the path; a run stopped mid-contact and resumed is bit for bit.
#include "ContactRun.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <functional>

using nlohmann::json;
using namespace tyrelab::test;

namespace {

constexpr double g = 9.81;

// Rows of a history column.
std::vector<double> column(const ExplicitRun& r, const std::string& name) { return r.history().numbers(name); }

double last(const std::vector<double>& v) { return v.back(); }

}  // namespace

TEST_CASE("a block dropped on a plane comes to rest carrying its weight on its whole bottom face")
{
    // 0.1 m cube of 1 kg, 2 mm above the floor.
    json a = blockModel({0.1, 0.1, 0.1}, {2, 2, 2}, {0.0, 0.0, 0.002});
    a["loads"] = {gravity()};
    json c = floorContact();
    c["damping"] = 0.2;
    a["contact"] = {c};
    a["damping"] = {{{"until", 0.3}, {"fraction", 0.5}, {"frequency_hz", 20.0}}};
    a["time"] = {{"end", 0.5}};
    const auto r = runContact("rest", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const json s = r.summary();
    const json& floor = s["contact"]["floor"];
    const double weight = 1.0 * g;
    CHECK(floor["fz"].get<double>() == doctest::Approx(-weight).epsilon(1e-3).scale(0));  // the force on the floor
    CHECK(std::abs(floor["fx"].get<double>()) < 1e-9 * weight);
    CHECK(floor["active"].get<double>() == 9.0);
    CHECK(floor["area"].get<double>() == doctest::Approx(0.01).epsilon(1e-12).scale(0));
    CHECK(floor["length"].get<double>() == doctest::Approx(0.1).epsilon(1e-3).scale(0));  // bulged a little by the weight
    CHECK(floor["width"].get<double>() == doctest::Approx(0.1).epsilon(1e-3).scale(0));
    // Tributary areas of 2 x 2 faces: the trapezoidal rule's second moment, L sqrt(1 + 2/n^2).
    CHECK(floor["length_eq"].get<double>() == doctest::Approx(0.1 * std::sqrt(1.5)).epsilon(1e-3).scale(0));
    // The moment about the plane's point (the origin) of the weight at the centre (0.05, 0.05).
    CHECK(floor["mx"].get<double>() == doctest::Approx(-0.05 * weight).epsilon(1e-3).scale(0));
    CHECK(floor["my"].get<double>() == doctest::Approx(0.05 * weight).epsilon(1e-3).scale(0));
    // The footprint file of the step: the nine bottom nodes, whose pressures times their
    // tributary areas (a quarter, a half or the whole of a 0.05 m face square) carry the weight.
    const json& files = s["steps"][0]["footprints"];
    const auto footprint = tyrelab::CsvTable::read(r.dir / files["floor"].get<std::string>());
    REQUIRE(footprint.rows() == 9);
    const auto x = footprint.numbers("x[m]"), y = footprint.numbers("y[m]"), p = footprint.numbers("pressure[Pa]");
    double carried = 0.0;
    for (std::size_t i = 0; i < 9; ++i) {
        const bool edgeX = x[i] < 0.01 || x[i] > 0.09, edgeY = y[i] < 0.01 || y[i] > 0.09;
        carried += p[i] * (edgeX ? 0.025 : 0.05) * (edgeY ? 0.025 : 0.05);
    }
    CHECK(carried == doctest::Approx(weight).epsilon(1e-3));
    // Contact energy stays small against the work of gravity, and the balance holds.
    CHECK(std::abs(s["energy"]["balance_error"].get<double>()) < 1e-4);
    CHECK(s["energy"]["contact"].get<double>() > 0.0);
    // Pressure and status are node fields of the VTK output.
    std::string last;
    for (const auto& e : std::filesystem::directory_iterator(r.dir))
        if (e.path().extension() == ".vtu") last = std::max(last, e.path().string());
    REQUIRE(!last.empty());
    const std::string vtu = fileText(last);
    CHECK(vtu.find("Name=\"contact_pressure\"") != std::string::npos);
    CHECK(vtu.find("Name=\"contact_status\"") != std::string::npos);
}

TEST_CASE("an elastic block bouncing on a frictionless plane: momentum reverses, the contact gives back its energy")
{
    // One element: the mean velocity of zmin and zmax (four nodes of equal mass each) is the
    // centre of mass's. A fixed time step keeps the energy balance at round-off.
    const double h = 0.01;
    json a = blockModel({0.1, 0.1, 0.1}, {1, 1, 1}, {0.0, 0.0, h});
    a["loads"] = {gravity()};
    a["contact"] = {floorContact()};
    fixedStepRun(a, 2e-4, 0.07);
    const auto r = runContact("bounce", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto t = column(r, "time[s]"), active = column(r, "floor.active"), contact = column(r, "contact[J]");
    const auto v1 = column(r, "zmin.vz[m/s]"), v2 = column(r, "zmax.vz[m/s]"), error = column(r, "energy_error");
    std::size_t first = 0, after = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!first && active[i] > 0) first = i;
        if (first && !after && active[i] == 0) after = i;
    }
    REQUIRE(first > 0);
    REQUIRE(after > first);
    const double vBefore = 0.5 * (v1[first - 1] + v2[first - 1]), vAfter = 0.5 * (v1[after] + v2[after]);
    const double v0 = std::sqrt(2.0 * g * h);
    MESSAGE("impact at " << vBefore << " m/s (free fall " << -v0 << "), rebound at " << vAfter << " m/s");
    CHECK(vBefore == doctest::Approx(-v0).epsilon(0.02).scale(0));
    // The rebound keeps all but the vibration the impact leaves in the block.
    CHECK(vAfter > 0.9 * v0);
    CHECK(vAfter < 1.001 * v0);
    double peak = 0.0;
    for (double e : contact) peak = std::max(peak, e);
    const double kinetic = 0.5 * 1.0 * v0 * v0;
    CHECK(peak > 0.5 * kinetic);  // the penalty springs took the impact ...
    CHECK(std::abs(contact[after]) < 2e-3 * kinetic);  // ... and gave it back
    for (double e : error) CHECK(std::abs(e) < 1e-10);
}

TEST_CASE("a block sliding into a disc's rim from the side bounces back radially - it is not thrown along the axis")
{
    // A plate (disc of 0.1 m radius facing -z, its face at z = 0, 0.05 m deep) and an elastic
    // block beside it, wholly behind the face plane (z 10..30 mm), sliding towards the rim at
    // 1 m/s without gravity. Its leading nodes cross the rim 10–30 mm behind the face: caught by
    // the face they would be pushed along -z by that depth at once (the FE plate drops of
    // docs/soil-tests.md); caught by the rim they are pushed back along +x, and the bounce is
    // elastic: vx reverses, vz stays nil, the kinetic energy comes back.
    const double v0 = 1.0;
    json a = blockModel({0.02, 0.02, 0.02}, {1, 1, 1}, {0.11, -0.01, 0.01});
    a["initial_velocity"] = {{{"nodes", "all"}, {"velocity", {-v0, 0.0, 0.0}}}};
    a["contact"] = {{{"type", "rigid_surface"},
                     {"name", "plate"},
                     {"nodes", "all"},
                     {"surface", {{"shape", "disc"}, {"centre", {0.0, 0.0, 0.0}}, {"normal", {0.0, 0.0, -1.0}},
                                  {"radius", 0.1}, {"thickness", 0.05}}}}};
    fixedStepRun(a, 2e-5, 0.03);
    const auto r = runContact("disc_side", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto active = column(r, "plate.active"), vx = column(r, "xmin.vx[m/s]"), vx2 = column(r, "xmax.vx[m/s]");
    const auto vz = column(r, "xmin.vz[m/s]"), vz2 = column(r, "xmax.vz[m/s]"), error = column(r, "energy_error");
    double peakActive = 0.0, peakVz = 0.0;
    for (std::size_t i = 0; i < active.size(); ++i) {
        peakActive = std::max(peakActive, active[i]);
        peakVz = std::max(peakVz, std::abs(0.5 * (vz[i] + vz2[i])));
    }
    const double vxEnd = 0.5 * (vx.back() + vx2.back());
    MESSAGE("nodes in contact at most " << peakActive << ", rebound vx " << vxEnd << " m/s, largest |vz| " << peakVz);
    CHECK(peakActive > 0.0);        // it did reach the rim ...
    CHECK(active.back() == 0.0);    // ... and left it
    CHECK(vxEnd > 0.9 * v0);        // bounced back along +x, all but the block's vibration
    CHECK(vxEnd < 1.001 * v0);
    CHECK(peakVz < 1e-3 * v0);      // never pushed along the disc's axis
    for (double e : error) CHECK(std::abs(e) < 1e-6);
}

TEST_CASE("a block sliding on a plane stops after v0^2 / (2 mu g) - friction dissipation is never negative")
{
    const double v0 = 1.0, mu = 0.5;
    json a = blockModel({0.1, 0.1, 0.05}, {2, 2, 1}, {0.0, 0.0, 0.0});
    a["loads"] = {gravity()};
    a["initial_velocity"] = {{{"nodes", "all"}, {"velocity", {v0, 0.0, 0.0}}}};
    json c = floorContact();
    c["damping"] = 0.3;
    c["friction"] = {{"static", mu}};
    a["contact"] = {c};
    a["time"] = {{"end", 0.3}};
    a["output"]["history_interval"] = 1e-9;  // every time step
    const auto r = runContact("slide", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const json s = r.summary();
    const double distance = v0 * v0 / (2.0 * mu * g);
    MESSAGE("stopped after " << s["nset_displacement"]["zmin"][0].get<double>() << " m, closed form " << distance);
    CHECK(s["nset_displacement"]["zmin"][0].get<double>() == doctest::Approx(distance).epsilon(2e-3).scale(0));
    CHECK(std::abs(s["nset_velocity"]["zmin"][0].get<double>()) < 2e-3 * v0);
    // Friction took the kinetic energy, 1/2 m v0^2 of the 0.5 kg block.
    const double kinetic = 0.5 * 0.5 * v0 * v0;
    CHECK(s["contact"]["floor"]["friction"].get<double>() == doctest::Approx(kinetic).epsilon(5e-3).scale(0));
    const auto friction = column(r, "floor.friction[J]"), dissipation = column(r, "contact_dissipation[J]");
    REQUIRE(friction.size() > 500);
    int negative = 0;
    for (std::size_t i = 1; i < friction.size(); ++i)
        if (friction[i] < friction[i - 1] || dissipation[i] < dissipation[i - 1]) ++negative;
    CHECK(negative == 0);
    CHECK(std::abs(s["energy"]["balance_error"].get<double>()) < 1e-7);
}

TEST_CASE("a block held on a moving plane: the friction force follows mu_d + (mu_s - mu_d) exp(-d_c v) at two speeds")
{
    const double ms = 0.8, md = 0.5, dc = 1.0, slow = 0.5, fast = 2.0;
    json a = blockModel({0.1, 0.1, 0.05}, {2, 2, 1}, {0.0, 0.0, 0.0});
    a["loads"] = {gravity()};
    a["boundary"] = {{{"nodes", "all"}, {"type", "fixed"}, {"components", {"x", "y"}}}};
    a["curves"] = {{"speed", {{0.0, slow}, {0.1, slow}, {0.12, fast}, {1.0, fast}}}};
    json c = floorContact();
    c["damping"] = 0.5;
    c["friction"] = {{"static", ms}, {"dynamic", md}, {"decay", dc}};
    c["motion"] = {{"velocity", {1.0, 0.0, 0.0}}, {"velocity_curve", "speed"}};
    a["contact"] = {c};
    a["time"] = {{"end", 0.25}};
    const auto r = runContact("decay", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto h = r.history();
    const auto t = h.numbers("time[s]"), fx = h.numbers("floor.fx[N]"), fz = h.numbers("floor.fz[N]");
    auto mu = [&](double t0, double t1) {
        double sx = 0.0, sz = 0.0;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 && t[i] <= t1) {
                sx += fx[i];
                sz += fz[i];
            }
        return sx / sz;  // the plane drags the block along +x: both forces on the plane are negative
    };
    const double exactSlow = md + (ms - md) * std::exp(-dc * slow), exactFast = md + (ms - md) * std::exp(-dc * fast);
    MESSAGE("mu at " << slow << " m/s: " << mu(0.05, 0.1) << " (" << exactSlow << "), at " << fast
                     << " m/s: " << mu(0.2, 0.25) << " (" << exactFast << ")");
    CHECK(mu(0.05, 0.1) == doctest::Approx(exactSlow).epsilon(1e-3).scale(0));
    CHECK(mu(0.2, 0.25) == doctest::Approx(exactFast).epsilon(1e-3).scale(0));
    // The drive of the plane does all the work, friction dissipates it.
    const json s = r.summary();
    CHECK(s["contact"]["floor"]["ux"].get<double>() == doctest::Approx(slow * 0.11 + fast * 0.14).epsilon(1e-2).scale(0));
    CHECK(s["contact"]["floor"]["friction"].get<double>() ==
          doctest::Approx(s["energy"]["external_work"].get<double>()).epsilon(1e-2).scale(0));
    CHECK(std::abs(s["energy"]["balance_error"].get<double>()) < 1e-6);
}

TEST_CASE("a free block on a moving belt takes the belt's speed - friction dissipates half the drive's work")
{
    const double V = 0.5, mu = 0.5, m = 0.5;
    json a = blockModel({0.1, 0.1, 0.05}, {2, 2, 1}, {0.0, 0.0, 0.0});
    a["loads"] = {gravity()};
    json c = floorContact();
    c["damping"] = 0.5;
    c["friction"] = {{"static", mu}};
    c["motion"] = {{"velocity", {V, 0.0, 0.0}}};
    a["contact"] = {c};
    a["time"] = {{"end", 0.25}};  // it catches up after V / (mu g) = 0.1 s
    const auto r = runContact("belt", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const json s = r.summary();
    CHECK(s["nset_velocity"]["zmax"][0].get<double>() == doctest::Approx(V).epsilon(2e-3).scale(0));
    // Relative to the belt the block slid V^2 / (2 mu g) to a stop: m V^2 / 2 dissipated; the
    // drive put in m V^2 (the other half is the block's kinetic energy).
    CHECK(s["contact"]["floor"]["friction"].get<double>() == doctest::Approx(0.5 * m * V * V).epsilon(1e-2).scale(0));
    const double gravityWork = m * g * -s["nset_displacement"]["zmin"][2].get<double>();
    CHECK(s["energy"]["external_work"].get<double>() - gravityWork == doctest::Approx(m * V * V).epsilon(1e-2).scale(0));
    CHECK(std::abs(s["energy"]["balance_error"].get<double>()) < 1e-6);
}

TEST_CASE("a block held on a spinning drum: weight, friction mu m g and moment mu m g R about the axis")
{
    const double R = 0.5, mu = 0.4, m = 0.5, w = 2.0;
    json a = blockModel({0.1, 0.1, 0.05}, {2, 2, 1}, {-0.05, -0.05, 0.0});
    a["loads"] = {gravity()};
    a["boundary"] = {{{"nodes", "all"}, {"type", "fixed"}, {"components", {"x", "y"}}}};
    json c = {{"type", "rigid_surface"},
              {"name", "drum"},
              {"nodes", "zmin"},
              {"surface", {{"shape", "cylinder"}, {"centre", {0.0, 0.0, -R}}, {"axis", {0.0, 1.0, 0.0}}, {"radius", R}}},
              {"motion", {{"angular_velocity", w}}},
              {"friction", {{"static", mu}}},
              {"damping", 0.5}};
    a["contact"] = {c};
    a["time"] = {{"end", 0.2}};
    const auto r = runContact("drum", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const json summary = r.summary();
    const json& d = summary["contact"]["drum"];
    // At the top the drum's surface moves along +x (w y x R z): it drags the block along +x.
    CHECK(d["fz"].get<double>() == doctest::Approx(-m * g).epsilon(2e-3).scale(0));
    CHECK(d["fx"].get<double>() == doctest::Approx(-mu * m * g).epsilon(2e-3).scale(0));
    CHECK(d["my"].get<double>() == doctest::Approx(-mu * m * g * R).epsilon(2e-3).scale(0));
    CHECK(d["rotation"].get<double>() == doctest::Approx(w * summary["end_time"].get<double>()).epsilon(1e-12).scale(0));
    // Only the nodes on the drum's top line touch it (the others are 2.5 mm above its surface).
    CHECK(d["active"].get<double>() == 3.0);
}

TEST_CASE("a block resting on a drum's cleat sits the cleat's height up, and comes down as the cleat turns away")
{
    const double R = 0.5, rc = 0.01, h = 0.008;
    // 2 cm block, its middle nodes on the cleat's top (the cleat at +z, angle 0), the others beside it; the drum turns
    // from t = 0.2 s on, and after 0.1 rad the cleat is 5 cm away.
    json a = blockModel({0.02, 0.02, 0.02}, {2, 1, 1}, {-0.01, -0.01, h});
    a["loads"] = {gravity()};
    a["boundary"] = {{{"nodes", "all"}, {"type", "fixed"}, {"components", {"x", "y"}}}};
    a["curves"] = {{"start", {{0.0, 0.0}, {0.2, 0.0}, {0.21, 1.0}}}};
    json c = {{"type", "rigid_surface"},
              {"name", "drum"},
              {"nodes", "zmin"},
              {"surface",
               {{"shape", "cylinder"}, {"centre", {0.0, 0.0, -R}}, {"axis", {0.0, 1.0, 0.0}}, {"radius", R},
                {"cleat", {{"radius", rc}, {"height", h}, {"direction", {0.0, 0.0, 1.0}}}}}},
              {"motion", {{"angular_velocity", 0.2}, {"angular_velocity_curve", "start"}}},
              {"damping", 0.5}};
    a["contact"] = {c};
    a["damping"] = {{{"fraction", 0.5}, {"frequency_hz", 20.0}}};
    a["time"] = {{"end", 1.0}};
    const auto r = runContact("cleat", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto t = column(r, "time[s]"), uz = column(r, "zmin.uz[m]"), active = column(r, "drum.active");
    double onCleat = 1.0, activeOnCleat = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] <= 0.2) {
            onCleat = uz[i];
            activeOnCleat = active[i];
        }
    MESSAGE("on the cleat " << onCleat << " m, on the drum " << last(uz) << " m");
    CHECK(std::abs(onCleat) < 2e-4);  // the penetration under the weight only
    CHECK(activeOnCleat == 2.0);               // the two middle nodes
    // On the drum: down by the cleat's height, on the middle nodes again (the side nodes hang
    // above the drum's curved surface).
    CHECK(last(uz) == doctest::Approx(-h).epsilon(1e-2).scale(0));
    CHECK(last(active) == 2.0);
}

TEST_CASE("a stiff penalty shortens the time step as 1/dt^2 = 1/dt_e^2 + 1/dt_c^2, and the run stays stable")
{
    // One element: every node has the basis m / dt_e^2, so the scaled spring's limit is
    // dt_c = 2 dt_e / sqrt(s) and the step dt_e / sqrt(1 + s / 4) times the safety factor.
    const double s = 100.0;
    json a = blockModel({0.1, 0.1, 0.1}, {1, 1, 1}, {0.0, 0.0, 0.0});
    a["loads"] = {gravity()};
    a["time"] = {{"end", 0.05}};
    const auto free = runContact("no_contact", a);
    REQUIRE_MESSAGE(free.code == 0, free.output);
    json c = floorContact();
    c["penalty_scale"] = s;
    a["contact"] = {c};
    const auto r = runContact("stiff", a);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const double dtFree = column(free, "dt[s]").front(), dt = column(r, "dt[s]").front();
    CHECK(dt == doctest::Approx(dtFree / std::sqrt(1.0 + s / 4.0)).epsilon(1e-12).scale(0));
    for (double e : column(r, "energy_error")) CHECK(std::abs(e) < 1e-6);
    CHECK(maxOf(column(r, "kinetic[J]")) < 1e-3);

    // Penetration under the weight: 2 g dt_e^2 / s with the default basis (four nodes of
    // m / 8 each), 2 g dt0^2 / s with "soft" (dt0 the first time step).
    const double dtElement = dtFree / 0.9;
    for (const bool soft : {false, true}) {
        CAPTURE(soft);
        json b = a;
        b["contact"][0]["penalty_scale"] = 0.1;
        b["contact"][0]["soft"] = soft;
        b["contact"][0]["damping"] = 0.5;
        b["damping"] = {{{"fraction", 0.5}, {"frequency_hz", 20.0}}};
        b["time"]["end"] = 0.3;
        const auto p = runContact(soft ? "soft" : "penalty", b);
        REQUIRE_MESSAGE(p.code == 0, p.output);
        const double dtk = soft ? dtFree : dtElement;
        CHECK(-p.summary()["nset_displacement"]["zmin"][2].get<double>() ==
              doctest::Approx(2.0 * g * dtk * dtk / 0.1).epsilon(1e-3).scale(0));
    }
}

TEST_CASE("penetrations at the start are reported and pushed out over the ramp")
{
    json a = blockModel({0.1, 0.1, 0.05}, {2, 2, 1}, {0.0, 0.0, -0.002});
    json c = floorContact();
    c["damping"] = 0.5;
    c["penetration_ramp"] = 0.05;
    a["contact"] = {c};
    a["damping"] = {{{"fraction", 0.5}, {"frequency_hz", 20.0}}};
    a["time"] = {{"end", 0.2}};
    const auto r = runContact("penetration", a, "");
    REQUIRE_MESSAGE(r.code == 0, r.output);
    CHECK(r.output.find("contact 'floor': 9 nodes penetrate at the start, the deepest by 0.002 m") != std::string::npos);
    CHECK(r.output.find("pushed out over 0.05 s") != std::string::npos);
    // No weight: pushed out along a smooth ramp (no velocity jump at either end), at rest on
    // the surface afterwards; the kinetic energy stays that of the push, 1/2 m (1.5 p0 / T)^2.
    const auto uz = column(r, "zmin.uz[m]");
    // Out of the plane by at least the overlap, and by less than 10 % more (7 % found: the
    // push's momentum and the penalty springs' release).
    CHECK(last(uz) >= 0.002);
    CHECK(last(uz) < 0.002 * 1.1);
    const double push = 1.5 * 0.002 / 0.05;
    const double m = 0.5;
    CHECK(maxOf(column(r, "kinetic[J]")) < 0.5 * m * push * push * 1.2);
    CHECK(last(column(r, "kinetic[J]")) < 1e-3 * 0.5 * m * push * push);
    CHECK(column(r, "floor.fz[N]").front() == 0.0);
}

TEST_CASE("bad contacts exit 2 naming the path")
{
    struct Case {
        const char* name;
        std::function<void(json&)> edit;
        const char* message;
    };
    const Case cases[] = {
        {"unknown_set", [](json& c) { c["faces"] = "zmim"; },
         "/analysis/contact/0/faces: no face set 'zmim' in the mesh (did you mean 'zmin'?)"},
        {"both_sides", [](json& c) { c["nodes"] = "zmin"; }, "/analysis/contact/0: give \"nodes\" (a node set) or \"faces\""},
        {"unknown_type", [](json& c) { c["type"] = "rigid_surfce"; },
         "/analysis/contact/0/type: unknown contact 'rigid_surfce' (did you mean 'rigid_surface'?)"},
        {"typo", [](json& c) { c["penalty_scael"] = 1.0; },
         "/analysis/contact/0: unknown key 'penalty_scael' (did you mean 'penalty_scale'?)"},
        {"shape", [](json& c) { c["surface"]["shape"] = "sphere"; }, "/analysis/contact/0/surface/shape"},
        {"plane_radius", [](json& c) { c["surface"]["radius"] = 1.0; },
         "/analysis/contact/0/surface/radius: a plane takes point, normal"},
        {"no_normal", [](json& c) { c["surface"].erase("normal"); }, "/analysis/contact/0/surface: a plane needs \"normal\""},
        {"zero_normal", [](json& c) { c["surface"]["normal"] = {0.0, 0.0, 0.0}; },
         "/analysis/contact/0/surface/normal: expected a non-zero direction"},
        {"curve", [](json& c) { c["motion"] = {{"velocity", {1.0, 0.0, 0.0}}, {"velocity_curve", "rampp"}}; },
         "/analysis/contact/0/motion/velocity_curve: no curve 'rampp' in \"curves\""},
        {"negative_friction", [](json& c) { c["friction"] = {{"static", -0.1}}; }, "/analysis/contact/0/friction/static"},
        {"cleat_on_plane", [](json& c) { c["surface"]["cleat"] = {{"radius", 0.01}, {"direction", {1.0, 0.0, 0.0}}}; },
         "/analysis/contact/0/surface/cleat: a plane takes point, normal"},
        {"tall_cleat",
         [](json& c) {
             c["surface"] = {{"shape", "cylinder"}, {"centre", {0.0, 0.0, -1.0}}, {"axis", {0.0, 1.0, 0.0}}, {"radius", 1.0},
                             {"cleat", {{"radius", 0.01}, {"height", 0.03}, {"direction", {0.0, 0.0, 1.0}}}}};
         },
         "/analysis/contact/0/surface/cleat/height: a cleat of radius"},
        {"cleat_direction",
         [](json& c) {
             c["surface"] = {{"shape", "cylinder"}, {"centre", {0.0, 0.0, -1.0}}, {"axis", {0.0, 1.0, 0.0}}, {"radius", 1.0},
                             {"cleat", {{"radius", 0.01}, {"direction", {0.0, 2.0, 0.0}}}}};
         },
         "/analysis/contact/0/surface/cleat/direction: the direction of angle 0 must not be parallel to the axis"},
        {"patch", [](json& c) { c["patch_directions"] = {{1.0, 0.0, 0.0}}; },
         "/analysis/contact/0/patch_directions: expected two directions"},
    };
    for (const auto& cs : cases) {
        json a = blockModel({0.1, 0.1, 0.1}, {1, 1, 1}, {0.0, 0.0, 0.0});
        a["time"] = {{"end", 1e-3}};
        json c = floorContact();
        cs.edit(c);
        a["contact"] = {c};
        const auto r = runContact(std::string("bad_") + cs.name, a);
        INFO(cs.name << ": " << r.output);
        CHECK(r.code == 2);
        CHECK(r.output.find(cs.message) != std::string::npos);
    }
    // Two contacts of one name.
    json a = blockModel({0.1, 0.1, 0.1}, {1, 1, 1}, {0.0, 0.0, 0.0});
    a["time"] = {{"end", 1e-3}};
    a["contact"] = {floorContact(), floorContact()};
    const auto r = runContact("bad_twice", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/contact/1: a second contact named 'floor'") != std::string::npos);
}

TEST_CASE("a run stopped mid-contact and resumed gives the same result bit for bit")
{
    // Sliding with friction (the tangential springs carry history), on a moving plane.
    json a = blockModel({0.1, 0.1, 0.05}, {2, 2, 1}, {0.0, 0.0, 0.0});
    a["loads"] = {gravity()};
    a["initial_velocity"] = {{{"nodes", "all"}, {"velocity", {1.0, 0.0, 0.0}}}};
    json c = floorContact();
    c["damping"] = 0.3;
    c["friction"] = {{"static", 0.6}, {"dynamic", 0.4}, {"decay", 0.5}};
    c["motion"] = {{"velocity", {0.0, 0.2, 0.0}}};
    a["contact"] = {c};
    a["time"] = {{"end", 0.1}};
    a["output"]["field_interval"] = 0.03;
    a["output"]["checkpoint_interval"] = 0.02;
    const auto whole = runContact("restart_whole", a);
    REQUIRE_MESSAGE(whole.code == 0, whole.output);

    json limited = a;
    limited["time"]["max_steps"] = 100;  // mid-slide
    const auto stopped = runContact("restart_split", limited);
    REQUIRE(stopped.code == 3);
    const auto resumed = runCli("run " + stopped.config().string() + " --resume " + stopped.dir.string() +
                                " --set analysis.time.max_steps=0 --quiet");
    REQUIRE_MESSAGE(resumed.code == 0, resumed.output);
    CHECK(fileText(stopped.dir / "history.csv") == fileText(whole.dir / "history.csv"));
    CHECK(fileText(stopped.dir / "fields.pvd") == fileText(whole.dir / "fields.pvd"));
    const json s1 = whole.summary(), s2 = stopped.summary();
    CHECK(s1["energy"] == s2["energy"]);
    CHECK(s1["contact"] == s2["contact"]);
    CHECK(s1["time_steps"] == s2["time_steps"]);
}
