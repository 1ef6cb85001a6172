#include "SolidShell.hpp"

#include "ChunkLoop.hpp"
#include "ShellKinematics.hpp"
#include "ShellNodeOrder.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/Log.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace tyrelab::elements {

using namespace shell;

namespace {

// Elements per chunk: one material call covers 8 x 4 n points (64 for the default rule).
constexpr int W = 8;

// What an element carries from its kinematics to its forces within a step.
struct ElementKinematics {
    ShellMetrics cur, start;        // end and start of the step
    Mat3 startF[kMaxPoints];        // assumed F at the start of the step (for L)
    Mat3 basisInverse[kMaxPoints];  // [g_1 g_2 g~_3]^-1 at the end of the step
    double basisDet[kMaxPoints];
    double alpha[kColumns], stiffness[kColumns];
    double length;
    bool inverted;
};

struct Scratch {
    ElementKinematics e[W];
    Mat3 batchF[W * kMaxPoints], batchL[W * kMaxPoints];
    Vec6 savedStress[W * kMaxPoints];
};

Scratch& scratch()
{
    static thread_local Scratch s;
    return s;
}

std::vector<double>& savedHistory()
{
    static thread_local std::vector<double> h;
    return h;
}

void gather(const fe::ElementBlock& block, std::size_t e, const std::array<int, 8>& order,
            std::span<const double> field, Vec3 (&out)[kNodes])
{
    const std::int32_t* nodes = block.connectivity.data() + kNodes * e;
    for (int a = 0; a < kNodes; ++a) {
        const double* p = field.data() + 3 * static_cast<std::size_t>(nodes[order[static_cast<std::size_t>(a)]]);
        out[a] = Vec3(p[0], p[1], p[2]);
    }
}

Mat3 columns(const Vec3& a, const Vec3& b, const Vec3& c)
{
    Mat3 m;
    m.col(0) = a;
    m.col(1) = b;
    m.col(2) = c;
    return m;
}

Mat3 tensorOf(const Vec6& s)
{
    Mat3 m;
    m << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
    return m;
}

// Engineering-shear Voigt vector (11, 22, 33, 2 12, 2 23, 2 31) of sym(a (x) b).
Vec6 strainVoigt(const Vec3& a, const Vec3& b)
{
    Vec6 v;
    v << a[0] * b[0], a[1] * b[1], a[2] * b[2], a[0] * b[1] + a[1] * b[0], a[1] * b[2] + a[2] * b[1],
        a[2] * b[0] + a[0] * b[2];
    return v;
}

// The stored reference data of point p of an element.
struct PointData {
    const double* d;
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> inverse() const
    {
        return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d + SolidShell::kInverse);
    }
    const double* offset() const { return d + SolidShell::kOffset; }
};

PointData pointData(const double* elementData, int p)
{
    return {elementData + SolidShell::kHeader + SolidShell::kPerPoint * p};
}

// The assumed metric (g~_13, g~_23, g~_33) at point p of a configuration: the ANS
// interpolation, shifted by the offsets that make the reference one compatible (so the
// assumed strain vanishes in the reference configuration), and enhanced by 2 zeta alpha
// (E~_33 += zeta alpha).
void targetMetric(const ShellMetrics& M, const ShellRule& rule, int p, const double* offset, double alpha,
                  double (&m)[3])
{
    M.assumed(rule, p, m);
    m[0] += offset[0];
    m[1] += offset[1];
    m[2] += offset[2] + 2.0 * rule.zeta[p % rule.thickness] * alpha;
}

// Characteristic length sqrt(V / (2 S)), S = integral of sum_a |grad N_a|^2 dV by the rule,
// of the compatible trilinear element (the element eigenvalue bound of docs/elements.md):
// sum_a |J^-T dN_a|^2 = (J^T J)^-1 : sum_a dN_a dN_a^T. For a thin element S is dominated by
// the thickness gradients: the thickness-direction wave sets the step.
double characteristicLength(const ShellMetrics& M, const ShellRule& rule, bool& inverted)
{
    double S = 0.0, V = 0.0;
    for (int p = 0; p < rule.points(); ++p) {
        // grad N_a = cof(J) dN_a / det J, so det J |grad N_a|^2 = (cof^T cof) : dN_a dN_a^T / det J.
        const Vec3 c1 = M.g2[p].cross(M.g3[p]), c2 = M.g3[p].cross(M.g1[p]), c3 = M.g1[p].cross(M.g2[p]);
        const double det = M.g1[p].dot(c1);
        if (!(det > 0.0)) {
            inverted = true;
            return 0.0;
        }
        const Vec3 c[3] = {c1, c2, c3};
        double sum = 0.0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) sum += c[i].dot(c[j]) * rule.gradientSquares[p][i][j];
        const double w = rule.weight[p % rule.thickness];
        S += w * sum / det;
        V += w * det;
    }
    return std::sqrt(V / (2.0 * S));
}

// The six assumed covariant metric components (11, 22, 33, 12, 23, 13) at point p, without
// the enhancement.
void fullMetric(const ShellMetrics& M, const ShellRule& rule, int p, const double* offset, double (&m)[6])
{
    double a[3];
    targetMetric(M, rule, p, offset, 0.0, a);
    m[0] = M.g1[p].dot(M.g1[p]);
    m[1] = M.g2[p].dot(M.g2[p]);
    m[2] = a[2];
    m[3] = M.g1[p].dot(M.g2[p]);
    m[4] = a[1];
    m[5] = a[0];
}

ChunkResult shellChunk(const fe::BlockStep& step, const ShellRule& rule, int iterations, std::size_t first, int n)
{
    const fe::ElementBlock& block = step.block;
    const Material& material = step.material;
    const std::size_t hs = material.historySize();
    const int P = rule.points(), nt = rule.thickness;
    const std::size_t dataSize = SolidShell::kHeader + SolidShell::kPerPoint * static_cast<std::size_t>(P);
    const double dt = step.dt;
    Scratch& s = scratch();
    ChunkResult result;

    for (int c = 0; c < n; ++c) {
        const std::size_t e = first + static_cast<std::size_t>(c);
        ElementKinematics& k = s.e[c];
        const double* data = step.state.elementData.data() + dataSize * e;
        const auto& order = nodeOrderPermutation(static_cast<int>(data[SolidShell::kOrder]));
        Vec3 x[kNodes], xs[kNodes];
        gather(block, e, order, step.position, x);
        gather(block, e, order, step.velocity, xs);
        for (int a = 0; a < kNodes; ++a) xs[a] = x[a] - dt * xs[a];  // start of the step
        k.start.compute(Trilinear(xs), rule);
        k.cur.compute(Trilinear(x), rule);
        k.inverted = false;
        k.length = characteristicLength(k.cur, rule, k.inverted);
        // Assumed F at the start of the step, with the enhancement of the last step.
        for (int q = 0; q < kColumns; ++q) k.alpha[q] = data[SolidShell::kAlpha + q];
        Mat3 startBasis[kMaxPoints];
        for (int p = 0; p < P && !k.inverted; ++p) {
            const PointData pd = pointData(data, p);
            double m[3];
            targetMetric(k.start, rule, p, pd.offset(), k.alpha[p / nt], m);
            if (assumedBasis(k.start.g1[p], k.start.g2[p], m, startBasis[p]))
                k.startF[p] = startBasis[p] * pd.inverse();
            else
                k.inverted = true;
        }
        if (iterations == 0 || k.inverted) continue;
        // Enhanced thickness strain: alpha_k makes the thickness-stress moment of its column
        // vanish, R_k = sum_t w_t zeta_t tau^33 = 0 (static condensation). A Newton predictor
        // from the residual the last step left and the strain increment of this one, with the
        // material's reference tangent C0 pushed to the start-of-step basis,
        // dtau^33/dE_kl = det[g~] C0(g~^3, g~^3, g~^k, g~^l): exact for a linear law at small
        // strain; the residual of a nonlinear one is corrected by the next step. The push-forward
        // keeps the estimate within a few per cent of the true stiffness at large stretch (with
        // the reference stiffness itself the correction diverges once lambda3^-4 > 2).
        // The pushed tangent is taken once per column, at its point nearest the mid-surface.
        const Eigen::Map<const Mat6> C0(data + SolidShell::kTangent);
        for (int q = 0; q < kColumns; ++q) {
            const int mid = q * nt + nt / 2;
            const Mat3 dual = startBasis[mid].inverse();  // rows: g~^i
            const double volume = startBasis[mid].determinant();
            const Vec3 g3 = dual.row(2).transpose();
            const Vec6 a = strainVoigt(g3, g3);
            const Vec6 row = C0 * a;  // C0 : g~^3 g~^3, stress-like
            // dtau^33 = volume (dual row dual^T) : dE_covariant.
            Mat3 pushed;
            pushed << row[0], row[3], row[5], row[3], row[1], row[4], row[5], row[4], row[2];
            pushed = volume * dual * pushed * dual.transpose();
            double R = data[SolidShell::kResidual + q], H = 0.0;
            for (int t = 0; t < nt; ++t) {
                const int p = q * nt + t;
                const PointData pd = pointData(data, p);
                double m1[6], m0[6];
                fullMetric(k.cur, rule, p, pd.offset(), m1);
                fullMetric(k.start, rule, p, pd.offset(), m0);
                // Covariant strain increment (11, 22, 33, 12, 23, 13), shears counted twice.
                const double dE = 0.5 * (pushed(0, 0) * (m1[0] - m0[0]) + pushed(1, 1) * (m1[1] - m0[1]) +
                                         pushed(2, 2) * (m1[2] - m0[2])) +
                                  pushed(0, 1) * (m1[3] - m0[3]) + pushed(1, 2) * (m1[4] - m0[4]) +
                                  pushed(0, 2) * (m1[5] - m0[5]);
                R += rule.weight[t] * rule.zeta[t] * dE;
                H += rule.weight[t] * rule.zeta[t] * rule.zeta[t] * volume * row.dot(a);
            }
            k.stiffness[q] = H;
            k.alpha[q] -= R / H;
        }
    }

    // The assumed F (and its rate, L = dF/dt F^-1 at mid-step: exactly skew for a rigid
    // rotation) of every point, for the current enhancement parameters.
    auto kinematics = [&] {
        for (int c = 0; c < n; ++c) {
            ElementKinematics& k = s.e[c];
            const double* data = step.state.elementData.data() + dataSize * (first + static_cast<std::size_t>(c));
            for (int p = 0; p < P; ++p) {
                const int i = c * P + p;
                Mat3 B;
                if (!k.inverted) {
                    const PointData pd = pointData(data, p);
                    double m[3];
                    targetMetric(k.cur, rule, p, pd.offset(), k.alpha[p / nt], m);
                    k.inverted = !assumedBasis(k.cur.g1[p], k.cur.g2[p], m, B);
                    if (!k.inverted) {
                        const Mat3 F = B * pd.inverse();
                        k.basisInverse[p] = B.inverse();
                        k.basisDet[p] = B.determinant();
                        s.batchF[i] = F;
                        s.batchL[i] = dt > 0.0 ? ((2.0 / dt) * (F - k.startF[p]) * (F + k.startF[p]).inverse()).eval()
                                               : Mat3::Zero().eval();
                        continue;
                    }
                }
                s.batchF[i] = Mat3::Identity();
                s.batchL[i] = Mat3::Zero();
            }
        }
    };
    // tau^ij = det[g~] g~^i . sigma g~^j: the contravariant second Piola-Kirchhoff stress times
    // the reference volume element, the work conjugate of the covariant strain components.
    auto contravariantStress = [&](const ElementKinematics& k, int p, const Vec6& sigma) -> Mat3 {
        return k.basisDet[p] * k.basisInverse[p] * tensorOf(sigma) * k.basisInverse[p].transpose();
    };
    auto residual = [&](const ElementKinematics& k, int c, int q, std::span<const Vec6> stress) {
        double R = 0.0;
        for (int t = 0; t < nt; ++t) {
            const int p = q * nt + t;
            R += rule.weight[t] * rule.zeta[t] *
                 contravariantStress(k, p, stress[static_cast<std::size_t>(c * P + p)])(2, 2);
        }
        return R;
    };

    const std::size_t p0 = first * static_cast<std::size_t>(P), np = static_cast<std::size_t>(n * P);
    const std::span<Vec6> stress = std::span(step.state.stress).subspan(p0, np);
    const std::span<double> history = std::span(step.state.history).subspan(p0 * hs, np * hs);
    const MaterialBatch batch{.dt = dt,
                              .F = std::span<const Mat3>(s.batchF, np),
                              .velocityGradient = std::span<const Mat3>(s.batchL, np),
                              .stress = stress,
                              .history = history};
    // Further Newton corrections (iterations > 1), each from the stress and history at the
    // start of the step.
    std::vector<double>& history0 = savedHistory();
    if (iterations > 1) {
        std::copy(stress.begin(), stress.end(), s.savedStress);
        history0.assign(history.begin(), history.end());
    }
    for (int it = 1;; ++it) {
        kinematics();
        material.updateStress(batch);
        if (it >= iterations) break;
        for (int c = 0; c < n; ++c) {
            ElementKinematics& k = s.e[c];
            if (k.inverted) continue;
            for (int q = 0; q < kColumns; ++q) k.alpha[q] -= residual(k, c, q, stress) / k.stiffness[q];
        }
        std::copy(s.savedStress, s.savedStress + np, stress.begin());
        std::copy(history0.begin(), history0.end(), history.begin());
    }
    const double waveSpeed = material.waveSpeed(batch);

    for (int c = 0; c < n; ++c) {
        const std::size_t e = first + static_cast<std::size_t>(c);
        ElementKinematics& k = s.e[c];
        double* data = step.state.elementData.data() + dataSize * e;
        double* out = step.elementForces.data() + 3 * kNodes * e;
        if (k.inverted) {
            result.noteInverted(static_cast<std::int64_t>(e));
            std::fill(out, out + 3 * kNodes, 0.0);
            continue;
        }
        result.stableTimeStep = std::min(result.stableTimeStep, k.length / waveSpeed * timeStepFactor(step, e));

        // Internal force: the variation of sum_p w_p tau^ij E~_ij. In-plane terms at the
        // points; the assumed components through their tying points (the interpolation
        // weights collected into T first).
        const ShellMetrics& M = k.cur;
        Vec3 f[kNodes];
        for (auto& v : f) v.setZero();
        double T13A[kMaxThickness] = {}, T13C[kMaxThickness] = {}, T23D[kMaxThickness] = {}, T23B[kMaxThickness] = {};
        double T33[kColumns] = {}, R[kColumns] = {};
        for (int p = 0; p < P; ++p) {
            const int q = p / nt, t = p % nt;
            const Mat3 tau = rule.weight[t] * contravariantStress(k, p, stress[static_cast<std::size_t>(c * P + p)]);
            R[q] += rule.zeta[t] * tau(2, 2);
            const auto& dN = rule.dN[p];
            for (int a = 0; a < kNodes; ++a)
                f[a] += tau(0, 0) * dN[a][0] * M.g1[p] + tau(1, 1) * dN[a][1] * M.g2[p] +
                        tau(0, 1) * (dN[a][0] * M.g2[p] + dN[a][1] * M.g1[p]);
            const double xi = rule.xi[q], eta = rule.eta[q];
            T13A[t] += tau(0, 2) * (1.0 - eta);
            T13C[t] += tau(0, 2) * (1.0 + eta);
            T23D[t] += tau(1, 2) * (1.0 - xi);
            T23B[t] += tau(1, 2) * (1.0 + xi);
            for (int corner = 0; corner < kColumns; ++corner) T33[corner] += tau(2, 2) * rule.cornerWeight[q][corner];
        }
        for (int t = 0; t < nt; ++t)
            for (int a = 0; a < kNodes; ++a)
                f[a] += 0.5 * (T13A[t] * (rule.dNA[t][a][0] * M.g3A[t] + rule.dNA[t][a][2] * M.g1A[t]) +
                               T13C[t] * (rule.dNC[t][a][0] * M.g3C[t] + rule.dNC[t][a][2] * M.g1C[t]) +
                               T23D[t] * (rule.dND[t][a][1] * M.g3D[t] + rule.dND[t][a][2] * M.g2D[t]) +
                               T23B[t] * (rule.dNB[t][a][1] * M.g3B[t] + rule.dNB[t][a][2] * M.g2B[t]));
        // E~_33 at a corner is g_3c . g_3c / 2 with g_3c = (x_top - x_bottom) / 2.
        for (int corner = 0; corner < kColumns; ++corner) {
            f[corner] -= 0.5 * T33[corner] * M.g3c[corner];
            f[corner + 4] += 0.5 * T33[corner] * M.g3c[corner];
        }
        if (iterations > 0)
            for (int q = 0; q < kColumns; ++q) {
                data[SolidShell::kAlpha + q] = k.alpha[q];
                data[SolidShell::kResidual + q] = R[q];
            }
        const auto& order = nodeOrderPermutation(static_cast<int>(data[SolidShell::kOrder]));
        for (int a = 0; a < kNodes; ++a)
            for (int i = 0; i < 3; ++i) out[3 * order[static_cast<std::size_t>(a)] + i] = f[a][i];
    }
    return result;
}

}  // namespace

SolidShell::SolidShell(const ConfigNode& config)
    : thicknessPoints_(static_cast<int>(config.integer("thickness_points"))),
      enhancementIterations_(static_cast<int>(config.integer("enhancement_iterations"))),
      repairNodeOrder_(config.boolean("repair_node_order"))
{
}

ParamSet SolidShell::params()
{
    ParamSet p;
    p.integer("thickness_points", "Gauss points through the thickness (times 2x2 in the plane)")
        .min(2)
        .max(kMaxThickness)
        .withDefault(2);
    p.integer("enhancement_iterations",
              "enhanced thickness strain against Poisson thickness locking: 1 = Newton predictor per step (one "
              "material call), n > 1 adds n - 1 corrections (a material call each), 0 switches it off")
        .min(0)
        .max(4)
        .withDefault(1);
    p.boolean("repair_node_order",
              "renumber elements whose thinnest direction is not nodes 1-4 -> 5-8 (counted in the log); false: "
              "take the order as given")
        .withDefault(true);
    return p;
}

void SolidShell::initialise(const fe::ElementBlock& block, std::span<const double> reference, const Material& material,
                            fe::ElementBlockState& state) const
{
    ElementFormulation::initialise(block, reference, material, state);
    if (block.size() == 0) return;
    const ShellRule& rule = shellRule(thicknessPoints_);
    const int P = rule.points();
    // The material's reference tangent (Voigt, engineering shear) for the Newton predictor of
    // the enhanced strain.
    const std::size_t hs = material.historySize();
    const Mat3 identity = Mat3::Identity(), zero = Mat3::Zero();
    const MaterialBatch batch{.dt = 0.0,
                              .F = std::span<const Mat3>(&identity, 1),
                              .velocityGradient = std::span<const Mat3>(&zero, 1),
                              .stress = std::span(state.stress).first(1),
                              .history = std::span(state.history).first(hs)};
    const Mat6 C0 = material.tangent(batch, 0);
    if (enhancementIterations_ > 0) {
        const Vec6 e3 = (Vec6() << 0, 0, 1, 0, 0, 0).finished();
        if (!(e3.dot(C0 * e3) > 0.0))
            throw InputError("part '" + block.name +
                             "': the material's reference tangent gives no stiffness in the "
                             "thickness direction (C_3333 <= 0); solid_shell's enhanced strain needs one");
    }

    ShellMetrics M;
    std::size_t repaired = 0;
    for (std::size_t e = 0; e < block.size(); ++e) {
        double given[24];
        const auto nodes = block.nodes(e);
        for (int a = 0; a < kNodes; ++a)
            for (int i = 0; i < 3; ++i) given[3 * a + i] = reference[3 * static_cast<std::size_t>(nodes[a]) + i];
        const NodeOrderCode code = repairNodeOrder_ ? thicknessOrder(std::span<const double, 24>(given)) : 0;
        if (code != 0) ++repaired;
        Vec3 X[kNodes];
        gather(block, e, nodeOrderPermutation(code), reference, X);
        const Trilinear map(X);
        M.compute(map, rule);
        double* data = state.elementData.data() + static_cast<std::size_t>(elementDataSize()) * e;
        data[kOrder] = code;
        bool ok = true;
        for (int p = 0; p < P; ++p) {
            const Mat3 G = columns(M.g1[p], M.g2[p], M.g3[p]);
            const double det = G.determinant();
            ok = ok && det > 0.0;
            const Mat3 inv = G.inverse();
            double* d = data + kHeader + kPerPoint * p;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) d[kInverse + 3 * i + j] = inv(i, j);
            double m[3];
            M.assumed(rule, p, m);
            d[kOffset] = M.g1[p].dot(M.g3[p]) - m[0];
            d[kOffset + 1] = M.g2[p].dot(M.g3[p]) - m[1];
            d[kOffset + 2] = M.g3[p].dot(M.g3[p]) - m[2];
        }
        // The Jacobian at the nodes too: a collapsed edge or face is degenerate there first.
        for (const auto& xi : kNodeXi)
            ok = ok &&
                 columns(map.dxi(xi[1], xi[2]), map.deta(xi[0], xi[2]), map.dzeta(xi[0], xi[1])).determinant() > 0.0;
        if (!ok)
            throw InputError("part '" + block.name + "': solid_shell element " + std::to_string(block.ids[e]) +
                             " is degenerate or inverted (non-positive Jacobian in the reference configuration; "
                             "nodes 1-4 must turn counter-clockwise seen from nodes 5-8)");
        std::copy(C0.data(), C0.data() + 36, data + kTangent);
    }
    if (repaired > 0)
        Log().warn("part '" + block.name + "': " + std::to_string(repaired) + " of " + std::to_string(block.size()) +
                   " solid_shell elements renumbered so that nodes 1-4 -> 5-8 is the thickness (thinnest) direction");
}

void SolidShell::characteristicLengths(const fe::ElementBlock& block, std::span<const double> coordinates,
                                       std::size_t first, int count, double* lengths) const
{
    const ShellRule& rule = shellRule(thicknessPoints_);
    ShellMetrics& M = scratch().e[0].cur;
    for (int c = 0; c < count; ++c) {
        const std::size_t e = first + static_cast<std::size_t>(c);
        double given[24];
        const auto nodes = block.nodes(e);
        for (int a = 0; a < kNodes; ++a)
            for (int i = 0; i < 3; ++i) given[3 * a + i] = coordinates[3 * static_cast<std::size_t>(nodes[a]) + i];
        const NodeOrderCode code = repairNodeOrder_ ? thicknessOrder(std::span<const double, 24>(given)) : 0;
        Vec3 X[kNodes];
        gather(block, e, nodeOrderPermutation(code), coordinates, X);
        M.compute(Trilinear(X), rule);
        bool inverted = false;
        lengths[c] = characteristicLength(M, rule, inverted);
    }
}

fe::BlockStepResult SolidShell::internalForces(const fe::BlockStep& step) const
{
    const ShellRule& rule = shellRule(thicknessPoints_);
    return forEachChunk(step.block.size(), W, [&](std::size_t first, int n) {
        return shellChunk(step, rule, enhancementIterations_, first, n);
    }, kParallelElements / 8);  // about seven times a one-point hexahedron per element
}

}  // namespace tyrelab::elements
