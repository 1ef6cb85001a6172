// The pieces of plugin contact on their own (tyrelab_contact_lib):
// - analytic surfaces: gaps and normals of a plane, a drum with a cleat that turns with it, a
//   disc of finite radius and depth;
// - the penalty/friction point law: stick below mu f_n, slip at mu f_n with the decayed
//   coefficient, dissipation never negative and the tangential spring never storing more than
//   it had plus the work done on it (random increments).
#include "AnalyticSurface.hpp"
#include "PenaltyFriction.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

using nlohmann::json;
using namespace tyrelab::contact;

namespace {

tyrelab::ConfigNode nodeOf(const json& j)
{
    return tyrelab::ConfigNode(std::make_shared<const json>(j), "test");
}

}  // namespace

TEST_CASE("a plane and a disc: signed gap along the normal - the disc only within its radius and depth")
{
    const AnalyticSurface plane(nodeOf({{"shape", "plane"}, {"point", {0.0, 0.0, 1.0}}, {"normal", {0.0, 0.0, 2.0}}}));
    auto q = plane.query({5.0, -3.0, 0.75}, Vector3d::Zero(), 0.0);
    CHECK(q.inRange);
    CHECK(q.gap == doctest::Approx(-0.25));
    CHECK(q.normal.isApprox(Vector3d::UnitZ()));
    q = plane.query({5.0, -3.0, 0.75}, Vector3d(0.0, 0.0, -0.5), 0.0);  // moved down by 0.5
    CHECK(q.gap == doctest::Approx(0.25));

    const AnalyticSurface disc(nodeOf({{"shape", "disc"}, {"centre", {0.0, 0.0, 0.0}}, {"normal", {0.0, 0.0, -1.0}},
                                       {"radius", 0.1}, {"thickness", 0.05}}));
    CHECK(disc.query({0.05, 0.05, 0.01}, Vector3d::Zero(), 0.0).inRange);  // 1 cm into the plate's face
    CHECK(disc.query({0.05, 0.05, 0.01}, Vector3d::Zero(), 0.0).gap == doctest::Approx(-0.01));
    CHECK_FALSE(disc.query({0.08, 0.08, 0.01}, Vector3d::Zero(), 0.0).inRange);  // outside the radius
    CHECK_FALSE(disc.query({0.0, 0.0, 0.06}, Vector3d::Zero(), 0.0).inRange);    // behind the plate
    CHECK(disc.query({0.08, 0.08, 0.01}, Vector3d::Zero(), 0.0).beside);
    CHECK_FALSE(disc.query({0.05, 0.05, 0.01}, Vector3d::Zero(), 0.0).beside);
}

TEST_CASE("a disc's rim holds a point radially, only behind the face and within the depth")
{
    const AnalyticSurface disc(nodeOf({{"shape", "disc"}, {"centre", {0.0, 0.0, 0.0}}, {"normal", {0.0, 0.0, -1.0}},
                                       {"radius", 0.1}, {"thickness", 0.05}}));
    const auto rim = SurfaceFeature::Rim;
    // 2 mm inside the rim, 20 mm behind the face: the rim's gap is -2 mm, radial (the face's -20 mm).
    auto q = disc.query({0.098, 0.0, 0.02}, Vector3d::Zero(), 0.0, rim);
    CHECK(q.inRange);
    CHECK(q.gap == doctest::Approx(-0.002));
    CHECK(q.normal.isApprox(Vector3d::UnitX()));
    CHECK(disc.query({0.098, 0.0, 0.02}, Vector3d::Zero(), 0.0).gap == doctest::Approx(-0.02));
    q = disc.query({0.0, 0.11, 0.02}, Vector3d(0.0, 0.0, 0.0), 0.0, rim);  // outside the rim: a positive gap
    CHECK(q.inRange);
    CHECK(q.gap == doctest::Approx(0.01));
    CHECK(q.normal.isApprox(Vector3d::UnitY()));
    CHECK_FALSE(disc.query({0.098, 0.0, -0.01}, Vector3d::Zero(), 0.0, rim).inRange);  // in front of the face
    CHECK_FALSE(disc.query({0.098, 0.0, 0.06}, Vector3d::Zero(), 0.0, rim).inRange);   // beyond its depth
    // The rim moves with the disc: shifted 0.05 in x, the point is 52 mm inside it.
    CHECK(disc.query({0.098, 0.0, 0.02}, Vector3d(0.05, 0.0, 0.0), 0.0, rim).gap == doctest::Approx(0.048 - 0.1));
}

TEST_CASE("a drum with a semicircular cleat: the cleat turns with the drum - gaps and normals of the union")
{
    const double R = 1.5, rc = 0.01;
    const AnalyticSurface drum(nodeOf({{"shape", "cylinder"}, {"centre", {0.0, 0.0, 0.0}}, {"axis", {0.0, 1.0, 0.0}},
                                       {"radius", R}, {"length", 0.4},
                                       {"cleat", {{"radius", rc}, {"angle_deg", 90.0}, {"direction", {0.0, 0.0, 1.0}}}}}));
    // Angle 90 deg about +y from +z: the cleat sits at +x.
    auto q = drum.query({R + 0.02, 0.0, 0.0}, Vector3d::Zero(), 0.0);
    CHECK(q.gap == doctest::Approx(0.02 - rc));  // above the cleat's top
    CHECK(q.normal.isApprox(Vector3d::UnitX()));
    q = drum.query({0.0, 0.1, R + 0.02}, Vector3d::Zero(), 0.0);  // on top of the drum: no cleat there
    CHECK(q.gap == doctest::Approx(0.02));
    CHECK(q.normal.isApprox(Vector3d::UnitZ()));
    // Turned by -90 deg the cleat is on top.
    q = drum.query({0.0, 0.1, R + 0.02}, Vector3d::Zero(), -std::numbers::pi / 2);
    CHECK(q.gap == doctest::Approx(0.02 - rc));
    // Beside the cleat's centre on the drum surface: the cleat's circle decides, its normal radial from its centre.
    const double s = 0.005;
    q = drum.query({s, 0.0, R + 0.002}, Vector3d::Zero(), -std::numbers::pi / 2);
    const Vector3d rel(s, 0.0, 0.002);
    CHECK(q.gap == doctest::Approx(rel.norm() - rc));
    CHECK(q.normal.isApprox(rel.normalized()));
    // Beyond the drum's length nothing touches.
    CHECK_FALSE(drum.query({0.0, 0.25, R - 0.01}, Vector3d::Zero(), 0.0).inRange);
    // A translated drum.
    q = drum.query({0.0, 0.0, R + 1.0}, Vector3d(0.0, 0.0, 1.0), 0.0);
    CHECK(q.gap == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("the point law: stick below mu f_n, slip at the decayed mu f_n, dissipation never negative")
{
    FrictionLaw law{.muStatic = 0.8, .muDynamic = 0.5, .decay = 0.5};
    const double k = 1000.0, dt = 1e-3, p = 0.01;  // f_n = 10 N
    const Vector3d n = Vector3d::UnitZ();
    Vector3d ft = Vector3d::Zero();
    // A small tangential step sticks: the spring takes k du.
    auto r = pointForce(law, p, n, Vector3d(1e-3, 0.0, 0.0), dt, k, 0.0, ft);
    CHECK(r.status == Stick);
    CHECK(r.normalForce == doctest::Approx(10.0));
    CHECK(ft.isApprox(Vector3d(-1.0, 0.0, 0.0)));
    CHECK(r.friction == 0.0);
    // A large one slips at mu(v) f_n, v = du / dt = 8 m/s.
    r = pointForce(law, p, n, Vector3d(8e-3, 0.0, 0.0), dt, k, 0.0, ft);
    const double mu = 0.5 + 0.3 * std::exp(-0.5 * 8.0);
    CHECK(r.status == Slip);
    CHECK(ft.isApprox(Vector3d(-mu * 10.0, 0.0, 0.0)));
    // Trial -1 - 8 = -9 N, cut to mu f_n: the plastic slip (9 - mu f_n) / k times mu f_n.
    CHECK(r.friction == doctest::Approx(mu * 10.0 * (9.0 - mu * 10.0) / k));

    // Random increments: dissipation >= 0 every step, |ft| <= mu f_n, and no energy generation:
    // the return mapping gives dE + D <= -f_new . du_t (the work of the relative motion on the
    // spring with the updated force; projecting the old force on a turned tangent plane only
    // lowers E).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ft.setZero();
    int violations = 0;
    for (int i = 0; i < 10000; ++i) {
        const Vector3d normal = Vector3d(0.2 * u(rng), 0.2 * u(rng), 1.0).normalized();
        const Vector3d du(2e-3 * u(rng), 2e-3 * u(rng), 1e-4 * u(rng));
        const double depth = 0.01 * (1.0 + 0.5 * u(rng));
        const double stored = 0.5 * ft.squaredNorm() / k;
        const Vector3d dut = du - du.dot(normal) * normal;
        const auto f = pointForce(law, depth, normal, du, dt, k, 5.0, ft);
        const double now = 0.5 * ft.squaredNorm() / k;
        if (!(f.friction >= 0.0 && f.damping >= 0.0 && f.normalForce >= 0.0)) ++violations;
        if (ft.norm() > law.coefficient(dut.norm() / dt) * f.normalForce * (1.0 + 1e-12)) ++violations;
        if (now - stored + f.friction > -ft.dot(dut) + 1e-15) ++violations;
    }
    CHECK(violations == 0);
}
