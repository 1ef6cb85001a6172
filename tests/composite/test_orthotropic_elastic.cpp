// The material orthotropic_elastic (plugin composite) called directly through a registry of
// its own, against references that do not use its code: the compliance measured by solving for
// the strain under each unit stress (Newton with a finite-difference Jacobian of the stress
// alone), in rotated material axes; objectivity under superposed rotations of a pre-stressed
// point; the tangent against central differences of the Kirchhoff stress; wave speeds from
// closed forms (isotropic, cubic [111], a cord ply along its cords) and the one-dimensional wave
// equation; and the refusals, each naming its JSON path.
#include "CompositeComponents.hpp"

#include "MaterialTestSupport.hpp"

#include "tyrelab/Material.hpp"

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <numbers>
#include <random>

using namespace tyrelab;
using Vec3 = Eigen::Vector3d;

namespace {

using test::cauchy;
using test::engineering;
using test::tangentAt;
using test::tensor;
using test::voigt;
using test::waveSpeedAt;

// The symmetric tensor whose engineering strain vector is v.
Mat3 fromEngineering(const Vec6& v)
{
    Vec6 t = v;
    t.tail<3>() /= 2;
    return tensor(t);
}

const test::MaterialLab& lab()
{
    static const test::MaterialLab instance("composite", composite::registerComposite);
    return instance;
}

// An orthotropic solid with nine distinct constants (stable: checked by the law itself).
struct Constants {
    double E1 = 60e6, E2 = 20e6, E3 = 10e6, nu21 = 0.1, nu31 = 0.05, nu32 = 0.2, G12 = 8e6, G23 = 4e6, G31 = 6e6;
    double rho = 1500;
};
json orthotropic(const Constants& c = {})
{
    return {{"type", "orthotropic_elastic"},
            {"density", c.rho},
            {"E1", c.E1},
            {"E2", c.E2},
            {"E3", c.E3},
            {"nu21", c.nu21},
            {"nu31", c.nu31},
            {"nu32", c.nu32},
            {"G12", c.G12},
            {"G23", c.G23},
            {"G31", c.G31}};
}
json with(json base, const json& patch)
{
    base.update(patch);
    return base;
}
// The carcass ply of spec/tyre.md by its constituents.
json carcassConstituents()
{
    return {{"cord", {{"diameter", 0.6e-3}, {"E", 63.6e9}, {"nu", 0.3}, {"G", 45.54e9}, {"density", 6677}}},
            {"rubber", {{"E", 11.032e6}, {"nu", 0.49}, {"G", 3.702e6}, {"density", 1190}}},
            {"ply", {{"thickness", 1e-3}, {"ends_per_m", 400}}}};
}
json carcassPly()
{
    return {{"type", "orthotropic_elastic"}, {"constituents", carcassConstituents()}};
}

// The compliance the constants define, assembled here (engineering shear, material axes).
Mat6 complianceOf(const Constants& c)
{
    Mat6 S = Mat6::Zero();
    S(0, 0) = 1 / c.E1, S(1, 1) = 1 / c.E2, S(2, 2) = 1 / c.E3;
    S(0, 1) = S(1, 0) = -c.nu21 / c.E2;
    S(0, 2) = S(2, 0) = -c.nu31 / c.E3;
    S(1, 2) = S(2, 1) = -c.nu32 / c.E3;
    S(3, 3) = 1 / c.G12, S(4, 4) = 1 / c.G23, S(5, 5) = 1 / c.G31;
    return S;
}


// The symmetric strain eps (F = I + eps) under which the law carries the Cauchy stress
// `target`: Newton's method on the six strains, Jacobian by central differences of the stress.
Mat3 strainUnder(const Material& m, const Mat3& target)
{
    Vec6 e = Vec6::Zero();
    const Vec6 goal = voigt(target);
    auto stressAt = [&](const Vec6& strain) { return voigt(cauchy(m, Mat3::Identity() + fromEngineering(strain))); };
    for (int iteration = 0; iteration < 20; ++iteration) {
        const Vec6 residual = stressAt(e) - goal;
        if (residual.cwiseAbs().maxCoeff() < 1e-13 * goal.cwiseAbs().maxCoeff()) break;
        Mat6 J;
        for (int k = 0; k < 6; ++k) {
            Vec6 h = Vec6::Zero();
            h[k] = 1e-7;
            J.col(k) = (stressAt(e + h) - stressAt(e - h)) / 2e-7;
        }
        e -= J.partialPivLu().solve(residual);
    }
    return fromEngineering(e);
}

// The compliance measured in material axes Q: column k is the engineering strain (in material
// axes) under the unit stress state k (in material axes, scaled by `stress`).
Mat6 measuredCompliance(const Material& m, const Mat3& Q, double stress)
{
    Mat6 S;
    for (int k = 0; k < 6; ++k) {
        Vec6 unit = Vec6::Zero();
        unit[k] = stress;
        const Mat3 eps = strainUnder(m, Q * tensor(unit) * Q.transpose());
        S.col(k) = engineering(Q.transpose() * eps * Q) / stress;
    }
    return S;
}

Mat3 rotation(double angle, const Vec3& axis)
{
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

double maxAbs(const Mat3& A)
{
    return A.cwiseAbs().maxCoeff();
}

std::vector<Mat3> sampleF(int count, unsigned seed, double size)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-size, size);
    std::vector<Mat3> out;
    while (static_cast<int>(out.size()) < count) {
        Mat3 F = Mat3::Identity();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) F(i, j) += u(gen);
        if (F.determinant() > 0.5) out.push_back(F);
    }
    return out;
}

// The frame of "axes": {"a": [1, 2, 0.5], "b": [0, 1, 1]}, "cord_angle_deg": 30, worked out by hand:
// x = a / |a|, z = a x b / |a x b|, y = z x x, then axes 1, 2 turned by 30 degrees about z.
Mat3 skewFrame()
{
    const Vec3 a(1, 2, 0.5), b(0, 1, 1);
    const Vec3 x = a.normalized(), z = a.cross(b).normalized(), y = z.cross(x);
    const double t = std::numbers::pi / 6;
    Mat3 Q;
    Q.col(0) = std::cos(t) * x + std::sin(t) * y;
    Q.col(1) = -std::sin(t) * x + std::cos(t) * y;
    Q.col(2) = z;
    return Q;
}
const json skewAxes = {{"axes", {{"a", {1, 2, 0.5}}, {"b", {0, 1, 1}}}}, {"cord_angle_deg", 30}};

}  // namespace

TEST_CASE(
    "uniaxial stress along each axis gives E_i and the contractions nu_ij, shear gives G_ij: the measured "
    "compliance is the constants' and symmetric, in rotated axes")
{
    const Constants c;
    const auto m = lab().make(with(orthotropic(c), skewAxes));
    // Stresses of 1e-6 E3: strains about 1e-6, so the finite-strain terms are 1e-6 relative.
    const Mat6 S = measuredCompliance(*m, skewFrame(), 1e-6 * c.E3);
    const Mat6 expected = complianceOf(c);
    const double scale = expected.cwiseAbs().maxCoeff();
    MESSAGE("measured compliance vs the constants': " << (S - expected).cwiseAbs().maxCoeff() / scale
                                                      << " of its largest entry");
    CHECK((S - expected).cwiseAbs().maxCoeff() < 1e-5 * scale);
    CHECK((S - S.transpose()).cwiseAbs().maxCoeff() < 1e-5 * scale);
    // In words: stress along 1 stretches 1 by sigma/E1 and contracts 2 by nu12 = nu21 E1/E2.
    CHECK(1 / S(0, 0) == doctest::Approx(c.E1).epsilon(1e-5));
    CHECK(-S(1, 0) / S(0, 0) == doctest::Approx(c.nu21 * c.E1 / c.E2).epsilon(1e-5));
    CHECK(-S(0, 1) / S(1, 1) == doctest::Approx(c.nu21).epsilon(1e-5));
    CHECK(-S(1, 2) / S(2, 2) == doctest::Approx(c.nu32).epsilon(1e-5));
    CHECK(1 / S(3, 3) == doctest::Approx(c.G12).epsilon(1e-5));
    CHECK(1 / S(4, 4) == doctest::Approx(c.G23).epsilon(1e-5));
    CHECK(1 / S(5, 5) == doctest::Approx(c.G31).epsilon(1e-5));
}

TEST_CASE("the carcass ply by its constituents: the law's compliance is that of composite.halpin_tsai's constants")
{
    // f_v, E1, E2, G12 of the spec's carcass ply (tests/composite/test_micromechanics.cpp).
    const auto m = lab().make(with(carcassPly(), {{"cord_angle_deg", 90}}));
    CHECK(m->density() == doctest::Approx(1810.565080048899).epsilon(1e-14));
    Mat3 Q;  // cords along y, axis 2 along -x
    Q << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    const Mat6 S = measuredCompliance(*m, Q, 1e-6 * 15e6);
    CHECK(1 / S(0, 0) == doctest::Approx(7202774849.853631).epsilon(1e-5));
    CHECK(1 / S(1, 1) == doctest::Approx(15249908.324949138).epsilon(1e-5));
    CHECK(1 / S(3, 3) == doctest::Approx(4645980.910972405).epsilon(1e-5));
    CHECK(1 / S(4, 4) == doctest::Approx(3885121.6655235435).epsilon(1e-5));
    CHECK(-S(1, 0) / S(0, 0) == doctest::Approx(0.4685115062494458).epsilon(1e-5));  // nu12
    CHECK(-S(2, 1) / S(1, 1) == doctest::Approx(0.9626037017420046).epsilon(1e-5));  // nu23
    // Maxwell reciprocity, measured: nu12 / E1 = nu21 / E2.
    CHECK(-S(1, 0) == doctest::Approx(-S(0, 1)).epsilon(1e-5));
}

TEST_CASE("a pre-stressed point rotated rigidly keeps its stress in the body frame: the axes turn with the material")
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), u(-1.0, 1.0);
    for (const json& cfg : {with(orthotropic(), skewAxes), with(carcassPly(), {{"cord_angle_deg", -22}})}) {
        CAPTURE(cfg.dump());
        const auto m = lab().make(cfg);
        double worst = 0;
        for (const Mat3& F0 : sampleF(10, 5, 0.05)) {
            const Mat3 sigma0 = cauchy(*m, F0);
            // A rotation history about a fixed axis, as a spinning body goes through it.
            const Vec3 axis(u(gen), u(gen), u(gen));
            for (int step = 1; step <= 36; ++step) {
                const Mat3 R = rotation(step * std::numbers::pi / 18, axis);
                worst = std::max(worst, maxAbs(R.transpose() * cauchy(*m, R * F0) * R - sigma0) / maxAbs(sigma0));
            }
            const Mat3 Q = rotation(angle(gen), {u(gen), u(gen), u(gen)});
            worst = std::max(worst, maxAbs(Q.transpose() * cauchy(*m, Q * F0) * Q - sigma0) / maxAbs(sigma0));
        }
        MESSAGE("superposed rotations: " << worst);
        CHECK(worst < 1e-12);
    }

    // Turned by 90 degrees about z, the cords of a ply laid along x point along y: a stretch along
    // y then meets E1 and one along x meets E2 (the cords followed the body, not the global axes).
    const auto ply = lab().make(orthotropic());
    const Mat3 R = rotation(std::numbers::pi / 2, Vec3::UnitZ());
    const double eps = 1e-7;
    auto stretchAlong = [&](const Vec3& n) { return Mat3(Mat3::Identity() + eps * n * n.transpose()); };
    const Mat3 alongCords = cauchy(*ply, stretchAlong(Vec3::UnitY()) * R);
    const Mat3 across = cauchy(*ply, stretchAlong(Vec3::UnitX()) * R);
    const Mat6 C = complianceOf({}).inverse();
    CHECK(alongCords(1, 1) / eps == doctest::Approx(C(0, 0)).epsilon(1e-6));
    CHECK(across(0, 0) / eps == doctest::Approx(C(1, 1)).epsilon(1e-6));
}

TEST_CASE("axes and cord_angle_deg place the material: sigma at F with axes Q is Q sigma(Q^T F Q) Q^T of aligned axes")
{
    const auto aligned = lab().make(orthotropic());
    struct Case {
        json axes;
        Mat3 Q;
    };
    Mat3 belt;  // +22 degrees about z
    const double t = 22 * std::numbers::pi / 180;
    belt << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
    Mat3 yz;  // a = y, b = z: x -> y, y -> z, z -> x
    yz << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    const Case cases[] = {{skewAxes, skewFrame()},
                          {{{"cord_angle_deg", 22}}, belt},
                          {{{"axes", {{"a", {0, 3, 0}}, {"b", {0, 0.1, 2}}}}}, yz}};
    for (const Case& c : cases) {
        CAPTURE(c.axes.dump());
        const auto m = lab().make(with(orthotropic(), c.axes));
        for (const Mat3& F : sampleF(5, 9, 0.2)) {
            const Mat3 expected = c.Q * cauchy(*aligned, c.Q.transpose() * F * c.Q) * c.Q.transpose();
            CHECK(maxAbs(cauchy(*m, F) - expected) < 1e-12 * maxAbs(expected));
        }
    }
}

// As for the hyperelastic laws of plugins/materials/solid: along F(eps) = (I + eps Delta) F the
// velocity gradient is Delta, so d tau / d eps - Delta tau - tau Delta^T = J c : sym(Delta).
TEST_CASE("the tangent equals central differences of the Kirchhoff stress (Oldroyd rate), and is symmetric")
{
    const double h = 1e-5;
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const json& cfg : {with(orthotropic(), skewAxes), with(carcassPly(), {{"cord_angle_deg", 22}})}) {
        CAPTURE(cfg.dump());
        const auto m = lab().make(cfg);
        auto tau = [&](const Mat3& F) { return Mat3(F.determinant() * cauchy(*m, F)); };
        double worst = 0;
        for (const Mat3& F : sampleF(6, 3, 0.3)) {
            const Mat6 Jc = F.determinant() * tangentAt(*m, F);
            CHECK((Jc - Jc.transpose()).cwiseAbs().maxCoeff() < 1e-12 * Jc.cwiseAbs().maxCoeff());
            for (int k = 0; k < 4; ++k) {
                Mat3 Delta;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) Delta(i, j) = u(gen);
                const Mat3 I = Mat3::Identity();
                const Mat3 rate = (tau((I + h * Delta) * F) - tau((I - h * Delta) * F)) / (2 * h) - Delta * tau(F) -
                                  tau(F) * Delta.transpose();
                const Vec6 expected = Jc * engineering(0.5 * (Delta + Delta.transpose()));
                worst =
                    std::max(worst, (voigt(rate) - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
            }
        }
        MESSAGE("tangent vs central differences: " << worst);
        CHECK(worst < 1e-6);
    }
}

TEST_CASE("wave speed: the fastest plane wave over all directions, from closed forms")
{
    SUBCASE("isotropic constants: sqrt((lambda + 2 mu) / rho)")
    {
        const double E = 10e6, nu = 0.3, G = E / (2 * (1 + nu)), rho = 1200;
        const Constants c{E, E, E, nu, nu, nu, G, G, G, rho};
        const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
        CHECK(lab().make(orthotropic(c))->waveSpeed(MaterialBatch{}) ==
              doctest::Approx(std::sqrt((lambda + 2 * G) / rho)).epsilon(1e-13));
    }
    SUBCASE("a cubic crystal (copper, C11 = 168, C12 = 121, C44 = 75 GPa) is fastest along [111]")
    {
        const double C11 = 168e9, C12 = 121e9, C44 = 75e9, rho = 8960;
        // Its engineering constants: S11 = (C11 + C12) / ((C11 - C12)(C11 + 2 C12)), S12 = -C12 / (...).
        const double d = (C11 - C12) * (C11 + 2 * C12), E = d / (C11 + C12), nu = C12 / (C11 + C12);
        const Constants c{E, E, E, nu, nu, nu, C44, C44, C44, rho};
        const double v111 = std::sqrt((C11 + 2 * C12 + 4 * C44) / 3 / rho);
        for (const json& axes : {json::object(), skewAxes}) {
            const auto m = lab().make(with(orthotropic(c), axes));
            CHECK(m->waveSpeed(MaterialBatch{}) == doctest::Approx(v111).epsilon(1e-12));
            CHECK(waveSpeedAt(*m, Mat3::Identity()) == doctest::Approx(v111).epsilon(1e-12));
        }
    }
    SUBCASE("the carcass ply: along the cords, sqrt(C11 / rho); stretched along them, the 1-D wave equation")
    {
        const auto m = lab().make(carcassPly());
        const Mat3 I = Mat3::Identity();
        const double C11 = tangentAt(*m, I)(0, 0), rho = m->density();
        CHECK(waveSpeedAt(*m, I) == doctest::Approx(std::sqrt(C11 / rho)).epsilon(1e-12));
        // Uniaxial strain F = diag(l, 1, 1) along the cords: P = C11 l (l^2 - 1) / 2, and the wave
        // along them travels at l sqrt(dP/dl / rho0) = l sqrt(C11 (3 l^2 - 1) / (2 rho0)): the
        // speed itself when stretched, a bound when compressed (the cross directions keep b = 1).
        for (double l : {1.002, 1.05, 0.98}) {
            CAPTURE(l);
            Mat3 F = I;
            F(0, 0) = l;
            CHECK(cauchy(*m, F)(0, 0) == doctest::Approx(C11 * l * (l * l - 1) / 2).epsilon(1e-9));  // P = J sigma / l
            const double wave = l * std::sqrt(C11 * (3 * l * l - 1) / (2 * rho));
            if (l > 1)
                CHECK(waveSpeedAt(*m, F) == doctest::Approx(wave).epsilon(1e-10));
            else
                CHECK(waveSpeedAt(*m, F) >= wave);
        }
    }
    SUBCASE("deformed: never below the fastest wave of the current state, over sampled directions; close above it at ply strains")
    {
        // The speed is the fastest modulus scaled by the largest stretch plus the largest stress,
        // both largest eigenvalues taken as upper bounds (OrthotropicElastic.cpp): never low, and
        // conservative at large strains (measured up to 5.2x at the 30 % strains sampled here, 4.7x
        // with the exact eigenvalues); at strains of 1 %, 1.051 (1.046 with the exact eigenvalues).
        for (const double amplitude : {0.3, 0.01}) {
            CAPTURE(amplitude);
            double worst = 0.0;
            for (const json& cfg : {with(orthotropic(), skewAxes), with(carcassPly(), {{"cord_angle_deg", 22}})}) {
                CAPTURE(cfg.dump());
                const auto m = lab().make(cfg);
                std::mt19937 gen(17);
                std::normal_distribution<double> g;
                for (const Mat3& F : sampleF(8, 13, amplitude)) {
                    const double J = F.determinant();
                    const Mat6 Jc = J * tangentAt(*m, F);
                    const Mat3 tau = J * cauchy(*m, F);
                    double fastest = 0;
                    for (int k = 0; k < 2000; ++k) {
                        const Vec3 n = Vec3(g(gen), g(gen), g(gen)).normalized();
                        // rho0 v^2 for polarisation m: (m (x) n) : J c : (m (x) n) + tau_nn, the largest over m.
                        Mat3 A = Mat3::Zero();
                        for (int i = 0; i < 3; ++i)
                            for (int k2 = 0; k2 < 3; ++k2) {
                                Mat3 Mi = Mat3::Zero(), Mk = Mat3::Zero();
                                Mi.row(i) = n.transpose();
                                Mk.row(k2) = n.transpose();
                                A(i, k2) = engineering(0.5 * (Mi + Mi.transpose()))
                                               .dot(Jc * engineering(0.5 * (Mk + Mk.transpose())));
                            }
                        const Eigen::SelfAdjointEigenSolver<Mat3> e(A + n.dot(tau * n) * Mat3::Identity());
                        fastest = std::max(fastest, e.eigenvalues()[2]);
                    }
                    const double ratio = waveSpeedAt(*m, F) / std::sqrt(fastest / m->density());
                    CHECK(ratio >= 1.0);
                    worst = std::max(worst, ratio);
                }
            }
            MESSAGE("wave speed over the sampled fastest, worst: " << worst);
            CHECK(worst < (amplitude > 0.1 ? 6.0 : 1.06));
        }
    }
}

TEST_CASE("refusals name the JSON path and what was expected")
{
    struct Case {
        json material;
        const char* message;
    };
    json constituentsWithE1 = with(carcassPly(), {{"E1", 1e9}});
    json badRubber = carcassPly();
    badRubber["constituents"]["rubber"]["nu"] = 0.5;
    json crowded = carcassPly();
    crowded["constituents"]["ply"]["ends_per_m"] = 4000;
    json noE3 = orthotropic();
    noE3.erase("E3");
    json noDensity = orthotropic();
    noDensity.erase("density");
    const Case cases[] = {
        {with(orthotropic(), {{"nu21", 0.6}}),
         "test.json: /material/nu21: nu21 = 0.6: expected |nu21| < sqrt(E2/E1) = 0.5773502691896257 "
         "(positive-definite compliance)"},
        {with(orthotropic(), {{"nu21", 0.5}, {"nu31", 0.35}, {"nu32", 0.65}}),
         "test.json: /material: the Poisson's ratios give a compliance that is not positive definite: "
         "1 - nu12 nu21 - nu23 nu32 - nu31 nu13 - 2 nu21 nu32 nu13 = "},
        {with(orthotropic(), {{"G23", -4e6}}), "test.json: /material/G23: expected a number in Pa > 0, found -4000000"},
        {with(orthotropic(), {{"E2", 0}}), "test.json: /material/E2: expected a number in Pa > 0, found 0"},
        {noE3,
         "test.json: /material: missing \"E3\": give E1, E2, E3, nu21, nu31, nu32, G12, G23, G31 and density, "
         "or \"constituents\""},
        {noDensity, "test.json: /material: missing \"density\""},
        {constituentsWithE1, "test.json: /material/E1: \"E1\" given with \"constituents\""},
        {with(carcassPly(), {{"density", 1800}}),
         "test.json: /material/density: \"density\" given with \"constituents\""},
        {badRubber, "test.json: /material/constituents/rubber/nu: expected a number > -1 < 0.5, found 0.5"},
        {crowded, "test.json: /material/constituents/ply: the cords fill f_v = pi d^2 cec / (4 t) = 1.130973355292"},
        {with(orthotropic(), {{"axes", {{"a", {0, 0, 0}}, {"b", {0, 1, 0}}}}}),
         "test.json: /material/axes/a: a zero vector has no direction"},
        {with(orthotropic(), {{"axes", {{"a", {1, 0, 0}}, {"b", {-2, 0, 0}}}}}),
         "test.json: /material/axes/b: parallel to a"},
        {with(orthotropic(), {{"axes", {{"a", {1, 0}}, {"b", {0, 1, 0}}}}}),
         "test.json: /material/axes/a: expected an array of 3 numbers"},
        {with(orthotropic(), {{"cord_angel_deg", 22}}), "did you mean 'cord_angle_deg'?"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.material.dump());
        const std::string message = lab().error(c.material);
        CAPTURE(message);
        CHECK(message.find(c.message) != std::string::npos);
    }
}
