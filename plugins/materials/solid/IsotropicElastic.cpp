#include "IsotropicElastic.hpp"

#include "tyrelab/Cayley.hpp"

#include <Eigen/Eigenvalues>

namespace tyrelab::materials {

ParamSet elasticParams()
{
    ParamSet p;
    p.string("formulation",
             "hypoelastic (Jaumann rate of Cauchy stress = C : D) or st_venant_kirchhoff (S = C : E, total form)")
        .oneOf({"hypoelastic", "st_venant_kirchhoff"})
        .withDefault("hypoelastic");
    p.number("density", "mass density in the reference state").inUnit("kg/m^3").positive().required();
    p.number("youngs_modulus", "Young's modulus E").inUnit("Pa").positive().required();
    // nu -> 0.5 sends lambda and K to infinity; nearly incompressible solids belong to a
    // law with a separate volumetric term (mooney_rivlin), so 0.5 itself is refused here.
    p.number("poisson_ratio", "Poisson's ratio nu (-1 < nu < 0.5)").min(-1.0, true).max(0.5, true).required();
    return p;
}

std::unique_ptr<Material> makeElastic(const ConfigNode& node)
{
    if (node.string("formulation") == "st_venant_kirchhoff") return std::make_unique<StVenantKirchhoff>(node);
    return std::make_unique<HypoelasticJaumann>(node);
}

HypoelasticJaumann::HypoelasticJaumann(const ConfigNode& node)
    : density_(node.number("density")), lame_(lameFrom(node.number("youngs_modulus"), node.number("poisson_ratio")))
{
}

// Hughes & Winget (1980) incrementally objective update. Q = (I - dt W/2)^-1 (I + dt W/2), the
// Cayley transform of the mid-step spin, is orthogonal to round-off, so a rigid rotation keeps
// the stress invariants exactly (no drift over many steps, unlike sigma += dt (W sigma -
// sigma W)); with L = dF F_mid^-1 / dt from a rigid rotation, Q is that rotation exactly. The
// elastic increment C : (dt D) belongs to the mid-step, so half of it is rotated with the
// stress and half added after: second order also when stretching and spin act together
// (adding all of it after the rotation leaves a first-order error, dt^2/2 [W, C : D] per step).
void HypoelasticJaumann::updateStress(const MaterialBatch& b) const
{
    requireSpans(b, false, true, "elastic (hypoelastic)");
    const Mat3 I = Mat3::Identity();
    for (std::size_t i = 0; i < b.stress.size(); ++i) {
        const Mat3 Ldt = b.dt * b.velocityGradient[i];
        const Mat3 Ddt = 0.5 * (Ldt + Ldt.transpose());
        const Mat3 halfWdt = 0.25 * (Ldt - Ldt.transpose());
        const Mat3 Q = cayley(halfWdt);
        const Mat3 halfIncrement = 0.5 * (lame_.lambda * Ddt.trace() * I + 2.0 * lame_.mu * Ddt);
        b.stress[i] = voigtOf(Q * (tensorOf(b.stress[i]) + halfIncrement) * Q.transpose() + halfIncrement);
    }
}

double HypoelasticJaumann::waveSpeed(const MaterialBatch&) const
{
    return std::sqrt((lame_.lambda + 2.0 * lame_.mu) / density_);
}

Mat6 HypoelasticJaumann::tangent(const MaterialBatch&, std::size_t) const
{
    return isotropicStiffness(lame_.lambda, lame_.mu);
}

StVenantKirchhoff::StVenantKirchhoff(const ConfigNode& node)
    : HyperelasticMaterial(node.number("density")),
      lame_(lameFrom(node.number("youngs_modulus"), node.number("poisson_ratio")))
{
}

// tau = F S F^T with S = lambda tr(E) I + 2 mu E.
Mat3 StVenantKirchhoff::kirchhoffStress(const Mat3& F, double) const
{
    const Mat3 I = Mat3::Identity();
    const Mat3 E = 0.5 * (F.transpose() * F - I);
    const Mat3 S = lame_.lambda * E.trace() * I + 2.0 * lame_.mu * E;
    return F * S * F.transpose();
}

// Along a principal direction n of b with eigenvalue l, m = F^T n has m.m = l and
// m.(F^T F) m = n.b^2 n = l^2, so the pushed-forward constant tangent gives
// n (x) n : J c : n (x) n = (lambda + 2 mu) (m.m)^2 = (lambda + 2 mu) l^2, and
// n.tau n = m.S m = lambda tr(E) l + mu (l^2 - l) with tr(E) = (I1 - 3) / 2.
Vec3 StVenantKirchhoff::principalLongitudinalModuli(const Mat3& F, double) const
{
    const Mat3 b = F * F.transpose();
    Eigen::SelfAdjointEigenSolver<Mat3> principal;
    principal.computeDirect(b, Eigen::EigenvaluesOnly);
    const double trE = 0.5 * (b.trace() - 3.0);
    Vec3 m;
    for (int a = 0; a < 3; ++a) {
        const double l = principal.eigenvalues()[a];
        m[a] = (lame_.lambda + 2.0 * lame_.mu) * l * l + lame_.lambda * trE * l + lame_.mu * (l * l - l);
    }
    return m;
}

// The material tangent lambda I (x) I + 2 mu I[.]I is constant; pushed forward,
// I -> b = F F^T, so J c = lambda b (x) b + 2 mu b[.]b.
Mat6 StVenantKirchhoff::kirchhoffTangent(const Mat3& F, double) const
{
    const Mat3 b = F * F.transpose();
    return lame_.lambda * outer(b, b) + 2.0 * lame_.mu * symmetricProduct(b);
}

}  // namespace tyrelab::materials
