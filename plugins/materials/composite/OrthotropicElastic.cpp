#include "OrthotropicElastic.hpp"

#include "ConstituentsConfig.hpp"
#include "FastestWave.hpp"
#include "MaterialAxes.hpp"


#include <algorithm>
#include <cmath>

namespace tyrelab::composite {

struct OrthotropicDefinition {
    double density;
    OrthotropicConstants constants;
    Mat3 axes;
};

namespace {

using materials::tensorOf;
using materials::voigtI;
using materials::voigtJ;
using materials::voigtOf;

const char* const constantKeys[] = {"E1", "E2", "E3", "nu21", "nu31", "nu32", "G12", "G23", "G31"};

// Engineering strains: the shear slots doubled, so that C times it gives the stress.
Vec6 engineering(const Mat3& E)
{
    Vec6 v = voigtOf(E);
    v.tail<3>() *= 2.0;
    return v;
}

// T(G) with (G S G^T) = T(G) S in Voigt components for symmetric S: T_aA = G_iI G_jJ for a
// normal slot A = II, G_iI G_jJ + G_iJ G_jI for a shear slot A = IJ (S_IJ = S_JI both count).
// Applied on both sides, T C T^T is G_iI G_jJ G_kK G_lL C_IJKL.
Mat6 pushForward(const Mat3& G)
{
    Mat6 T;
    for (int a = 0; a < 6; ++a)
        for (int A = 0; A < 6; ++A) {
            const int i = voigtI[a], j = voigtJ[a], I = voigtI[A], J = voigtJ[A];
            T(a, A) = A < 3 ? G(i, I) * G(j, I) : G(i, I) * G(j, J) + G(i, J) * G(j, I);
        }
    return T;
}

// An upper bound of the largest eigenvalue of a symmetric 3 x 3 matrix: I1/3 plus that of its
// deviator, at most sqrt(2/3) |dev S| (equality when two eigenvalues are equal; for a pure shear
// deviator 15 % above its largest eigenvalue). For the time step: the wave speed never comes out
// low, and the bound costs a few products, where Eigen's closed form (atan2, cos) was 17 % of a
// layered shell's cycle and Newton's method crawls to the triple root of C = I (docs/shell.md).
double largestEigenvalueBound(const Mat3& S)
{
    const double mean = S.trace() / 3.0;
    return mean + std::sqrt(2.0 / 3.0) * (S - mean * Mat3::Identity()).norm();
}

// The constants and density from the node: the nine constants and "density", or
// "constituents" alone. Each refusal names the key to edit.
OrthotropicDefinition definitionOf(const ConfigNode& node)
{
    const Mat3 axes = materialAxes(node);
    if (node.has("constituents")) {
        for (const char* key : constantKeys)
            if (node.has(key))
                throw node[key].fail(std::string("\"") + key +
                                     "\" given with \"constituents\": the constituents define all nine constants");
        if (node.has("density"))
            throw node["density"].fail(
                "\"density\" given with \"constituents\": the constituents define it "
                "(rule of mixtures)");
        const ConfigNode constituents = node["constituents"];
        const PlyProperties ply = plyOf(readConstituents(constituents), constituents);
        return {ply.density, ply.elastic, axes};
    }
    for (const char* key : constantKeys)
        if (!node.has(key))
            throw node.fail(std::string("missing \"") + key +
                            "\": give E1, E2, E3, nu21, nu31, nu32, G12, G23, G31 and density, or \"constituents\"");
    if (!node.has("density")) throw node.fail("missing \"density\" (required with the constants)");
    const OrthotropicConstants c{node.number("E1"),   node.number("E2"),   node.number("E3"),
                                 node.number("nu21"), node.number("nu31"), node.number("nu32"),
                                 node.number("G12"),  node.number("G23"),  node.number("G31")};
    if (const auto bad = instabilityOf(c)) throw(bad->key.empty() ? node : node[bad->key]).fail(bad->reason);
    return {node.number("density"), c, axes};
}

}  // namespace

ParamSet OrthotropicElastic::params()
{
    ParamSet p;
    p.number("density", "reference mass density (with the constants; from the constituents otherwise)")
        .inUnit("kg/m^3")
        .positive();
    for (const char* E : {"E1", "E2", "E3"})
        p.number(E, std::string("Young's modulus along axis ") + E[1]).inUnit("Pa").positive();
    p.number("nu21", "Poisson's ratio -eps_1/eps_2 under stress along 2 (= nu12 E2/E1)");
    p.number("nu31", "Poisson's ratio -eps_1/eps_3 under stress along 3 (= nu13 E3/E1)");
    p.number("nu32", "Poisson's ratio -eps_2/eps_3 under stress along 3 (= nu23 E3/E2)");
    for (const char* G : {"G12", "G23", "G31"})
        p.number(G, std::string("shear modulus in the ") + G[1] + "-" + G[2] + " plane").inUnit("Pa").positive();
    ParamSet constituents;
    declareConstituents(constituents);
    p.object("constituents",
             "instead of the constants and density: the ply's cord, rubber and geometry "
             "(cord-rubber micromechanics, as composite.halpin_tsai)",
             std::move(constituents));
    declareMaterialAxes(p);
    return p;
}

OrthotropicElastic::OrthotropicElastic(const ConfigNode& node) : OrthotropicElastic(definitionOf(node)) {}

OrthotropicElastic::OrthotropicElastic(const OrthotropicDefinition& d)
    : HyperelasticMaterial(d.density),
      axes_(d.axes),
      stiffness_(d.constants.stiffness()),
      fastestModulus_(fastestWaveModulus(stiffness_))
{
}

Mat3 OrthotropicElastic::secondPiola(const Mat3& rightCauchyGreen) const
{
    return tensorOf(stiffness_ * engineering(0.5 * (rightCauchyGreen - Mat3::Identity())));
}

Mat3 OrthotropicElastic::kirchhoffStress(const Mat3& F, double) const
{
    const Mat3 G = F * axes_;
    return G * secondPiola(G.transpose() * G) * G.transpose();
}

Mat6 OrthotropicElastic::kirchhoffTangent(const Mat3& F, double) const
{
    const Mat6 T = pushForward(F * axes_);
    return T * stiffness_ * T.transpose();
}

// rho0 v^2 = max over unit n, m of (m (x) n) : J c : (m (x) n) + n . tau n (Kinematics.hpp). With
// J c the push-forward of C by G and tau = G S G^T,
//   (m (x) n) : J c : (m (x) n) = (G^T m (x) G^T n) : C : (G^T m (x) G^T n) <= Lambda |G^T m|^2 |G^T n|^2,
//   n . tau n = (G^T n) . S (G^T n) <= max(s_max, 0) |G^T n|^2,
// and |G^T n|^2 <= b_max, the largest eigenvalue of b = G G^T = F F^T (that of C = G^T G):
//   rho0 v^2 <= b_max (b_max Lambda + max(s_max, 0)),
// Lambda the reference-state modulus (FastestWave.hpp), s_max the largest principal S. Equal to
// Lambda at F = I, and exact for uniaxial strain stretching the fastest axis. Like St Venant-
// Kirchhoff the law softens in strong compression; the bound does not detect that.
double OrthotropicElastic::waveSpeed(const MaterialBatch& b) const
{
    if (b.F.empty()) return std::sqrt(fastestModulus_ / density());
    double modulus = 0.0;
    for (std::size_t i = 0; i < b.F.size(); ++i) {
        materials::checkedJacobian(b.F[i], i, name);
        const Mat3 G = b.F[i] * axes_;
        const Mat3 C = G.transpose() * G;
        const double stretch = largestEigenvalueBound(C);
        modulus =
            std::max(modulus, stretch * (stretch * fastestModulus_ + std::max(largestEigenvalueBound(secondPiola(C)), 0.0)));
    }
    return std::sqrt(modulus / density());
}

}  // namespace tyrelab::composite
