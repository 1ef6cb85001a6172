// sph.dynamics through the CLI (docs/sph.md, "Verification"): a water column at rest against
// the weight of the water above each particle, the P-wave speed of a confined elastic column
// against sqrt((K + 4G/3)/rho), friction on a wall against mu g, a rigid body carrying the
// weight, the dam break against Koshizuka & Oka (1996), determinism, bad input.
#include "SphRun.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace tyrelab;
using namespace tyrelab::test;
using nlohmann::json;

namespace {

constexpr double g = 9.81;

// A column of water H high, 2 x 2 particles across between four symmetry planes.
json waterColumn(double H, double dx, const json& floor)
{
    const double w = 2 * dx;
    json a = {{"type", "sph.dynamics"},
              {"bodies", {{{"name", "water"}, {"region", box({0, 0, 0}, {w, w, H})}, {"spacing", dx}, {"material", water(40.0)}}}},
              {"artificial_viscosity", {{"alpha", 0.1}, {"beta", 0.0}}},
              {"density_diffusion", 0.1},
              {"gravity", {0, 0, -g}},
              {"damping", {{"fraction", 1.0}, {"frequency_hz", 40.0 / (4 * H)}}},
              {"symmetry_planes", {plane({0, 0, 0}, {1, 0, 0}), plane({w, 0, 0}, {-1, 0, 0}), plane({0, 0, 0}, {0, 1, 0}),
                                   plane({0, w, 0}, {0, -1, 0})}},
              {"time", {{"end", 1.5}}},
              {"output", {{"history_interval", 0.01}, {"fields", false}, {"particles_csv", true}}}};
    a.update(floor);
    return a;
}

std::string fileText(const std::filesystem::path& f)
{
    std::stringstream s;
    s << std::ifstream(f, std::ios::binary).rdbuf();
    return s.str();
}

// The dam break of Koshizuka & Oka (1996): water 1 m wide and 2 m high at the closed end of a
// 4 m tank (here a slab two particles thick between symmetry planes, the closed end a
// symmetry plane, floor and far end penalty walls).
json damBreak(double dx, double end, bool fields)
{
    const double t = 2 * dx;
    return {{"type", "sph.dynamics"},
            {"bodies", {{{"name", "water"}, {"region", box({0, 0, 0}, {1, t, 2})}, {"spacing", dx}, {"material", water(50.0)}}}},
            {"artificial_viscosity", {{"alpha", 0.05}, {"beta", 0.0}}},
            {"density_diffusion", 0.1},
            {"gravity", {0, 0, -g}},
            {"symmetry_planes", {plane({0, 0, 0}, {1, 0, 0}), plane({0, 0, 0}, {0, 1, 0}), plane({0, t, 0}, {0, -1, 0})}},
            {"walls",
             {{{"name", "floor"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}},
              {{"name", "end_wall"}, {"point", {4, 0, 0}}, {"normal", {-1, 0, 0}}}}},
            {"time", {{"end", end}}},
            {"output", {{"history_interval", 0.005}, {"fields", fields}}}};
}

}  // namespace

TEST_CASE("sph water column at rest: pressure = rho0 g depth within 2 %, the floor carries the weight")
{
    const double H = 2.0, dx = 0.05;
    const json floor = {{"walls", {{{"name", "floor"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}}}};
    const auto run = runSph("hydrostatic", waterColumn(H, dx, floor));
    REQUIRE_MESSAGE(run.code == 0, run.output);
    const auto table = run.particles();
    const auto z0 = table.numbers("z0[m]"), p = table.numbers("pressure[Pa]");
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        worst = std::max(worst, std::abs(p[i] - 1000.0 * g * (H - z0[i])) / (1000.0 * g * H));
    MESSAGE("largest pressure error " << worst << " of rho0 g H");
    CHECK(worst < 0.02);
    const auto s = run.summary();
    const double weight = 1000.0 * (2 * dx) * (2 * dx) * H * g;
    CHECK(std::abs(-s["walls"]["floor"]["force"][2].get<double>() / weight - 1.0) < 0.01);
    CHECK(s["energy"]["kinetic"].get<double>() < 1e-6 * s["energy"]["internal"].get<double>() + 1e-4);
}

TEST_CASE("sph confined elastic column: P-wave speed within 4 % of sqrt((K + 4G/3)/rho) in compression, 5 % in tension")
{
    // A 1 m column hits a symmetry plane (a rigid frictionless wall) at 0.1 m/s, confined
    // laterally by four more: uniaxial strain. The kinetic energy is all gone when the
    // compression front reaches the free end, at t = L/c.
    const double E = 1e7, nu = 0.3, rho = 1000.0, L = 1.0, dx = 0.025, w = 2 * dx;
    const double c = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
    // Variants: the two elastic formulations in compression; the corrected gradient with the
    // Wendland kernel; the artificial stress, which acts on tensile principal stresses only and
    // so must leave a compression wave alone; a tension wave (the column pulls away from the
    // plane), a little slower on the lattice (the tensile instability), within 5 %.
    // Energy: with the plain gradient the pair forces are the exact counterpart of the strain
    // rate, and the balance holds to the half step between the kinetic energy (velocities at
    // n + 1/2) and the stress work (at n + 1), < 1 %; the corrected gradient in the strain rate
    // alone gives that up (measured 1.9 %).
    struct Variant {
        std::string name, formulation;
        double v0, tolerance, energyTolerance;
        json extra;
    };
    const Variant variants[] = {
        {"hypoelastic", "hypoelastic", -0.1, 0.04, 0.01, json::object()},
        {"st_venant_kirchhoff", "st_venant_kirchhoff", -0.1, 0.04, 0.01, json::object()},
        {"corrected_wendland", "hypoelastic", -0.1, 0.04, 0.03,
         {{"kernel", "wendland_c2"}, {"smoothing", {{"gradient_correction", true}}}}},
        {"compression_artificial_stress", "hypoelastic", -0.1, 0.04, 0.01, {{"artificial_stress", json::object()}}},
        {"tension", "hypoelastic", 0.1, 0.05, 0.01, json::object()}};
    for (const Variant& variant : variants) {
        const std::string& formulation = variant.formulation;
        CAPTURE(variant.name);
        json a = {
            {"type", "sph.dynamics"},
            {"bodies",
             {{{"name", "bar"},
               {"region", box({0, 0, 0}, {w, w, L})},
               {"spacing", dx},
               {"material",
                {{"type", "elastic"}, {"formulation", formulation}, {"density", rho}, {"youngs_modulus", E}, {"poisson_ratio", nu}}},
               {"initial_velocity", {0, 0, variant.v0}}}}},
            {"artificial_viscosity", {{"alpha", 0.2}, {"beta", 0.0}}},
            {"symmetry_planes", {plane({0, 0, 0}, {1, 0, 0}), plane({w, 0, 0}, {-1, 0, 0}), plane({0, 0, 0}, {0, 1, 0}),
                                 plane({0, w, 0}, {0, -1, 0}), plane({0, 0, 0}, {0, 0, 1})}},
            {"time", {{"end", 1.5 * L / c}}},
            {"output", {{"history_interval", 1e-5}, {"fields", false}}}};
        a.update(variant.extra);
        const auto run = runSph("wave_" + variant.name, a);
        REQUIRE_MESSAGE(run.code == 0, run.output);
        const auto h = run.history();
        const auto t = h.numbers("time[s]"), k = h.numbers("kinetic[J]");
        const std::size_t at = std::size_t(std::min_element(k.begin(), k.end()) - k.begin());
        const double cSph = L / t[at];
        MESSAGE(variant.name << ": c_SPH = " << cSph << " m/s, closed form " << c << " m/s, kinetic energy left "
                            << k[at] / k[0]);
        CHECK(std::abs(cSph - c) < variant.tolerance * c);
        CHECK(k[at] < 0.02 * k[0]);
        // No external work: kinetic + stress work + viscous heat stay the initial kinetic energy.
        const auto internal = h.numbers("internal[J]"), viscous = h.numbers("viscous[J]");
        double drift = 0.0;
        for (std::size_t r = 0; r < k.size(); ++r) drift = std::max(drift, std::abs(k[r] + internal[r] + viscous[r] - k[0]));
        MESSAGE(variant.name << ": largest energy balance error " << drift / k[0] << " of the initial kinetic energy");
        CHECK(drift < variant.energyTolerance * k[0]);
    }
}

TEST_CASE("sph friction on a wall: a sliding block stops after v^2/(2 mu g), a rigid body carries the weight")
{
    const double mu = 0.3, v0 = 1.0, dx = 0.025;
    const json block = {{"type", "elastic"}, {"density", 1000.0}, {"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}};
    json a = {{"type", "sph.dynamics"},
              {"bodies",
               {{{"name", "block"}, {"region", box({0, 0, 0}, {0.2, 0.2, 0.1})}, {"spacing", dx}, {"material", block},
                 {"initial_velocity", {v0, 0, 0}}}}},
              {"gravity", {0, 0, -g}},
              {"walls", {{{"name", "floor"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"friction", mu}}}},
              {"time", {{"end", 0.5}}},
              {"output", {{"history_interval", 0.005}, {"fields", false}}}};
    const auto run = runSph("friction", a);
    REQUIRE_MESSAGE(run.code == 0, run.output);
    const auto h = run.history();
    const auto x = h.numbers("block.x_min[m]");
    const double slid = x.back() - x.front();
    MESSAGE("slid " << slid << " m, closed form " << v0 * v0 / (2 * mu * g) << " m");
    CHECK(std::abs(slid / (v0 * v0 / (2 * mu * g)) - 1.0) < 0.05);

    // The same block at rest on a rigid box (a rigid body at rest), damped: its reaction is m g.
    a["bodies"][0]["initial_velocity"] = {0, 0, 0};
    a["walls"] = json::array();
    a["rigid_bodies"] = {{{"name", "table"}, {"shape", box({-0.1, -0.1, -0.05}, {0.3, 0.3, 0.0})}}};
    a["damping"] = {{"fraction", 1.0}, {"frequency_hz", 100.0}};
    a["time"]["end"] = 0.2;
    const auto rest = runSph("rigid_table", a);
    REQUIRE_MESSAGE(rest.code == 0, rest.output);
    const double weight = 1000.0 * 0.2 * 0.2 * 0.1 * g;
    auto s = rest.summary();
    CHECK(std::abs(-s["rigid_bodies"]["table"]["force"][2].get<double>() / weight - 1.0) < 0.01);
    // The moment about the box centre (0.1, 0.1, -0.025) of a load centred over it is zero.
    for (int k = 0; k < 3; ++k) CHECK(std::abs(s["rigid_bodies"]["table"]["moment"][k].get<double>()) < 1e-6 * weight);
    // The same with the repulsive (power-law) contact.
    a["rigid_bodies"][0]["formulation"] = "repulsive";
    const auto repulsive = runSph("rigid_table_repulsive", a);
    REQUIRE_MESSAGE(repulsive.code == 0, repulsive.output);
    s = repulsive.summary();
    CHECK(std::abs(-s["rigid_bodies"]["table"]["force"][2].get<double>() / weight - 1.0) < 0.01);
}

TEST_CASE("sph rigid plate in prescribed motion compresses a confined column: force of the column and contact springs")
{
    // A 0.2 m elastic column between symmetry planes (uniaxial strain), pushed 2 mm by a rigid
    // box moving down on a velocity ramp, then held while the damping settles it. Static
    // closed form: the column M A / H in series with the contact springs of its N top
    // particles, k = rho0 c^2 s = M s each (docs/sph.md): F = d / (H / (M A) + 1 / (N M s)).
    const double E = 1e6, nu = 0.3, rho = 1000.0, dx = 0.025, w = 0.1, H = 0.2, v = 0.05;
    const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    const json a = {
        {"type", "sph.dynamics"},
        {"bodies", {{{"name", "column"}, {"region", box({0, 0, 0}, {w, w, H})}, {"spacing", dx},
                     {"material", {{"type", "elastic"}, {"density", rho}, {"youngs_modulus", E}, {"poisson_ratio", nu}}}}}},
        {"symmetry_planes", {plane({0, 0, 0}, {1, 0, 0}), plane({w, 0, 0}, {-1, 0, 0}), plane({0, 0, 0}, {0, 1, 0}),
                             plane({0, w, 0}, {0, -1, 0}), plane({0, 0, 0}, {0, 0, 1})}},
        {"rigid_bodies", {{{"name", "plate"}, {"shape", box({-0.05, -0.05, H}, {w + 0.05, w + 0.05, H + 0.05})},
                           {"velocity", {0, 0, -v}}, {"curve", {{0, 0}, {0.01, 1}, {0.04, 1}, {0.05, 0}}}}}},
        {"damping", {{"fraction", 1.0}, {"frequency_hz", std::sqrt(M / rho) / (4 * H)}}},
        {"time", {{"end", 0.15}}},
        {"output", {{"history_interval", 0.001}, {"fields", false}}}};
    const auto run = runSph("plate", a);
    REQUIRE_MESSAGE(run.code == 0, run.output);
    const auto s = run.summary();
    const double d = v * 0.04, N = (w / dx) * (w / dx);
    const double expected = d / (H / (M * w * w) + 1.0 / (N * M * dx));
    const double force = s["rigid_bodies"]["plate"]["force"][2].get<double>();
    MESSAGE("plate force " << force << " N, closed form " << expected << " N");
    CHECK(s["rigid_bodies"]["plate"]["displacement"][2].get<double>() == doctest::Approx(-d).epsilon(1e-6));
    CHECK(std::abs(force / expected - 1.0) < 0.05);
    const auto h = run.history();
    CHECK(h.numbers("plate.uz[m]").back() == doctest::Approx(-d).epsilon(1e-6));
}

TEST_CASE("sph free bodies from a sphere and a cylinder: the centre of mass falls g t^2 / 2 and drifts v t")
{
    // No boundary: internal forces cancel in pairs, so the mean position of the particles
    // follows the body force and the initial velocity exactly, whatever the stresses do.
    const json elastic = {{"type", "elastic"}, {"density", 2000.0}, {"youngs_modulus", 1e7}, {"poisson_ratio", 0.25}};
    const json a = {
        {"type", "sph.dynamics"},
        {"bodies",
         {{{"name", "ball"}, {"region", {{"sphere", {{"center", {0, 0, 0}}, {"radius", 0.1}}}}}, {"spacing", 0.02},
           {"material", elastic}},
          {{"name", "drum"}, {"region", {{"cylinder", {{"base", {1, 0, 0}}, {"axis", {0, 1, 0}}, {"radius", 0.1}, {"length", 0.2}}}}},
           {"spacing", 0.02}, {"material", water(30.0)}, {"initial_velocity", {0.5, 0, 0}}}}},
        {"gravity", {0, 0, -g}},
        {"time", {{"end", 0.05}}},
        {"output", {{"history_interval", 0.05}, {"fields", false}, {"particles_csv", true}}}};
    const auto run = runSph("free_fall", a);
    REQUIRE_MESSAGE(run.code == 0, run.output);
    const auto s = run.summary();
    const double t = s["end_time"].get<double>();
    const auto table = run.particles();
    const auto body = table.numbers("body"), x = table.numbers("x[m]"), x0 = table.numbers("x0[m]");
    const auto z = table.numbers("z[m]"), z0 = table.numbers("z0[m]");
    double dz[2] = {0, 0}, dx[2] = {0, 0}, count[2] = {0, 0};
    for (std::size_t i = 0; i < body.size(); ++i) {
        const int b = int(body[i]);
        dz[b] += z[i] - z0[i];
        dx[b] += x[i] - x0[i];
        count[b] += 1;
    }
    for (int b = 0; b < 2; ++b) {
        CHECK(dz[b] / count[b] == doctest::Approx(-0.5 * g * t * t).epsilon(1e-9));
        CHECK(dx[b] / count[b] == doctest::Approx(b == 0 ? 0.0 : 0.5 * t).epsilon(1e-9));
    }
    // The lattice volumes at only 5 spacings to the radius: 4/3 pi r^3 and pi r^2 L within 6 %
    // (the library test checks 1 % at 25 spacings).
    CHECK(std::abs(s["bodies"]["ball"]["mass"].get<double>() / (2000.0 * 4.0 / 3.0 * M_PI * 1e-3) - 1.0) < 0.06);
    CHECK(std::abs(s["bodies"]["drum"]["mass"].get<double>() / (1000.0 * M_PI * 0.01 * 0.2) - 1.0) < 0.06);
}

TEST_CASE("sph smoothing length follows the density: a column squeezed by 20 % keeps its neighbour count")
{
    // A fluid column (Tait with gamma = 1) confined by five symmetry planes, squeezed 20 % by a
    // rigid plate. Uniaxial compression to 0.8 puts 1/0.8 = 1.25 times the lattice points in a
    // sphere of fixed radius; H = CSLH s (rho0/rho)^(1/3) shrinks the sphere by 0.8^(1/3), so the
    // count stays the initial one. HMIN pinned at 1.19 s (just below CSLH) stops that: the count
    // grows about 25 %. Initial count: the lattice points within 2 CSLH spacings.
    const double dx = 0.025, w = 0.1, H = 0.4, d = 0.08;
    int initial = 0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int k = -3; k <= 3; ++k)
                if ((i || j || k) && i * i + j * j + k * k < 2.4 * 2.4) ++initial;
    json a = {{"type", "sph.dynamics"},
              {"bodies", {{{"name", "water"}, {"region", box({0, 0, 0}, {w, w, H})}, {"spacing", dx},
                           {"material", {{"type", "fluid.tait"}, {"density", 1000.0}, {"sound_speed", 20.0}, {"gamma", 1.0}}}}}},
              {"artificial_viscosity", {{"alpha", 0.5}, {"beta", 0.0}}},
              {"symmetry_planes", {plane({0, 0, 0}, {1, 0, 0}), plane({w, 0, 0}, {-1, 0, 0}), plane({0, 0, 0}, {0, 1, 0}),
                                   plane({0, w, 0}, {0, -1, 0}), plane({0, 0, 0}, {0, 0, 1})}},
              {"rigid_bodies", {{{"name", "plate"}, {"shape", box({-0.05, -0.05, H}, {w + 0.05, w + 0.05, H + 0.05})},
                                 {"velocity", {0, 0, -0.2}}, {"curve", {{0, 0}, {0.05, 1}, {0.4, 1}, {0.45, 0}}},
                                 {"penalty_scale", 10.0}}}},
              {"damping", {{"fraction", 1.0}, {"frequency_hz", 20.0 / (4 * H)}}},
              {"time", {{"end", 0.5}}},
              {"output", {{"history_interval", 0.01}, {"fields", false}, {"particles_csv", true}}}};
    auto meanCount = [&](const SphRun& run) {
        const auto table = run.particles();
        const auto z0 = table.numbers("z0[m]"), n = table.numbers("neighbours");
        double sum = 0.0, count = 0.0;
        for (std::size_t i = 0; i < n.size(); ++i)
            if (z0[i] < H - 3 * dx) {  // away from the plate, which has no images
                sum += n[i];
                count += 1;
            }
        return sum / count;
    };
    const auto adapted = runSph("smoothing_adapted", a);
    REQUIRE_MESSAGE(adapted.code == 0, adapted.output);
    const double squeeze = 1.0 - d / H;
    CHECK(adapted.summary()["rigid_bodies"]["plate"]["displacement"][2].get<double>() == doctest::Approx(-d).epsilon(1e-6));
    a["smoothing"] = {{"hmin", 1.19}};
    const auto pinned = runSph("smoothing_pinned", a);
    REQUIRE_MESSAGE(pinned.code == 0, pinned.output);
    const double nAdapted = meanCount(adapted), nPinned = meanCount(pinned);
    MESSAGE("initial " << initial << " neighbours; squeezed to " << squeeze << ": adapted H " << nAdapted << ", H >= 1.19 s "
                       << nPinned);
    CHECK(std::abs(nAdapted / initial - 1.0) < 0.08);
    CHECK(nPinned / initial > 1.15);
}

TEST_CASE("sph dam break: surge front within 15 % of Koshizuka and Oka 1996")
{
    const double dx = 0.0625;
    const auto run = runSph("dam_break", damBreak(dx, 0.72, false));
    REQUIRE_MESSAGE(run.code == 0, run.output);
    const auto h = run.history();
    const auto t = h.numbers("time[s]"), x = h.numbers("water.x_max[m]");
    const double measured[][2] = {{0.191, 1.244}, {0.322, 1.695}, {0.414, 2.123}, {0.496, 2.584},
                                  {0.565, 3.034}, {0.637, 3.462}, {0.702, 3.900}};
    for (const auto& [tr, xr] : measured) {
        const std::size_t i = std::size_t(std::lower_bound(t.begin(), t.end(), tr) - t.begin());
        REQUIRE(i > 0);
        REQUIRE(i < t.size());
        // The front is the edge of the leading particle: its centre plus half a spacing.
        const double front = x[i - 1] + (x[i] - x[i - 1]) * (tr - t[i - 1]) / (t[i] - t[i - 1]) + 0.5 * dx;
        MESSAGE("t = " << tr << " s: front " << front << " m, experiment " << xr << " m, " << 100 * (front - xr) / xr << " %");
        CHECK(std::abs(front - xr) < 0.15 * xr);
    }
}

// The largest difference over a column, relative to the column's largest magnitude (columns
// such as a wall force pass through zero).
double columnDifference(const CsvTable& a, const CsvTable& b, const std::string& column)
{
    const auto u = a.numbers(column), w = b.numbers(column);
    REQUIRE(u.size() == w.size());
    double scale = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k) {
        scale = std::max(scale, std::abs(u[k]));
        diff = std::max(diff, std::abs(u[k] - w[k]));
    }
    return scale > 0.0 ? diff / scale : diff;
}

// The half pair lists sum each particle's terms per thread and then over the threads in a
// fixed order: bit for bit the same on the same thread count; on another thread count the same
// terms summed in another order, so rounding (1e-16 per sum) grown over the run's steps.
TEST_CASE("sph determinism: two runs on two threads are identical, one thread agrees to rounding")
{
    json a = damBreak(0.1, 0.08, true);
    a["output"]["particles_csv"] = true;
    const auto r1 = runSph("determinism_1", a, 2);
    const auto r2 = runSph("determinism_2", a, 2);
    const auto r3 = runSph("determinism_3", a, 1);
    REQUIRE_MESSAGE(r1.code == 0, r1.output);
    REQUIRE(r2.code == 0);
    REQUIRE(r3.code == 0);
    for (const char* f : {"history.csv", "particles_00001.vtp", "particles.csv"}) {
        CAPTURE(f);
        const std::string a1 = fileText(r1.dir / f);
        CHECK(!a1.empty());
        CHECK(a1 == fileText(r2.dir / f));
    }
    const auto h2 = r1.history(), h1 = r3.history();
    REQUIRE(h1.rows() == h2.rows());
    double worst = 0.0;
    for (const std::string& c : h2.header()) worst = std::max(worst, columnDifference(h1, h2, c));
    const auto p2 = r1.particles(), p1 = r3.particles();
    for (const char* c : {"x[m]", "z[m]", "vx[m/s]", "vz[m/s]", "pressure[Pa]", "density[kg/m^3]"})
        worst = std::max(worst, columnDifference(p1, p2, c));
    MESSAGE("1 against 2 threads: largest relative difference " << worst);
    CHECK(worst < 1e-10);
}

TEST_CASE("sph bad input: spacing larger than the body, unknown kernel, plate larger than the box, a negative support margin exit 2 with the path")
{
    json a = damBreak(0.1, 0.1, false);
    a["bodies"][0]["spacing"] = 1.5;
    auto r = runSph("bad_spacing", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/bodies/0/spacing") != std::string::npos);
    CHECK(r.output.find("smallest extent") != std::string::npos);
    CHECK(!std::filesystem::exists(r.dir));

    a = damBreak(0.1, 0.1, false);
    a["kernel"] = "gaussian";
    r = runSph("bad_kernel", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/kernel") != std::string::npos);
    CHECK(r.output.find("wendland_c2") != std::string::npos);
    CHECK(!std::filesystem::exists(r.dir));

    // A quarter model of a 0.6 m box (two symmetry planes): a plate of radius 0.15 m fits, one
    // of 0.7 m does not.
    json soil = {{"type", "sph.dynamics"},
                 {"bodies", {{{"name", "soil"}, {"region", box({0, 0, 0}, {0.3, 0.3, 0.3})}, {"spacing", 0.05},
                              {"material", {{"type", "elastic"}, {"density", 1500}, {"youngs_modulus", 1e7}, {"poisson_ratio", 0.3}}}}}},
                 {"symmetry_planes", {plane({0, 0, 0}, {1, 0, 0}), plane({0, 0, 0}, {0, 1, 0})}},
                 {"rigid_bodies", {{{"name", "plate"}, {"shape", {{"disc", {{"center", {0, 0, 0.32}}, {"radius", 0.7}, {"thickness", 0.02}}}}},
                                    {"velocity", {0, 0, -0.1}}}}},
                 {"time", {{"end", 1e-4}}},
                 {"output", {{"history_interval", 1e-4}, {"fields", false}}}};
    r = runSph("bad_plate", soil);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/rigid_bodies/0/shape/disc/radius") != std::string::npos);
    CHECK(!std::filesystem::exists(r.dir));
    soil["rigid_bodies"][0]["shape"]["disc"]["radius"] = 0.15;
    r = runSph("good_plate", soil);
    CHECK_MESSAGE(r.code == 0, r.output);

    a = damBreak(0.1, 0.1, false);
    a["smoothing"] = {{"hmin", 1.5}};
    r = runSph("bad_smoothing", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/smoothing") != std::string::npos);

    a = damBreak(0.1, 0.1, false);
    a["neighbour_search"] = {{"support_margin", -0.01}};
    r = runSph("bad_support_margin", a);
    CHECK(r.code == 2);
    CHECK(r.output.find("/analysis/neighbour_search/support_margin") != std::string::npos);
    CHECK(!std::filesystem::exists(r.dir));
}

TEST_CASE("a dry-sand column of aspect ratio 1 collapses to the run-out of Lube et al. 2005, (L - L0)/L0 = 1.2 a")
{
    // examples/sph/granular_collapse.json on a coarser lattice (10 x 2 x 10 particles instead of
    // 20 x 2 x 20), to 0.5 s (the front stops at about 0.4 s). Measured: 0.97 at this spacing,
    // 1.26 at the example's 5 mm; the front is the farthest x_max + s/2.
    const double s = 0.01, L0 = 0.1, a = 1.0;
    const auto d = tyrelab::test::scratchDir("sph_granular_collapse");
    const auto config = std::filesystem::path(TYRELAB_SOURCE_DIR) / "examples" / "sph" / "granular_collapse.json";
    const auto r = runCli("run " + config.string() + " --out " + (d / "out").string() +
                              " --quiet --no-plots --set analysis.bodies.0.spacing=0.01"
                              " --set analysis.bodies.0.region.box.max=[0.1,0.02,0.1]"
                              " --set analysis.symmetry_planes.1.point=[0,0.02,0] --set analysis.time.end=0.5",
                          "OMP_NUM_THREADS=1");
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto front = tyrelab::CsvTable::read(d / "out" / "history.csv").numbers("sand.x_max[m]");
    const double reach = *std::max_element(front.begin(), front.end());
    const double runOut = (reach + 0.5 * s - L0) / L0;
    CAPTURE(runOut);
    CHECK(runOut == doctest::Approx(1.2 * a).epsilon(0.25));
    // The deposit stays where the front stopped (within a spacing) to the end.
    CHECK(reach - front.back() < s);
}
