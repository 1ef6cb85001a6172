#include "Mitc4.hpp"

#include "ChunkLoop.hpp"
#include "Drilling.hpp"
#include "SectionUpdate.hpp"
#include "ShellNodes.hpp"

#include <cmath>

namespace tyrelab::elements::shells {

namespace {

constexpr double kXi[4] = {-1.0, 1.0, 1.0, -1.0}, kEta[4] = {-1.0, -1.0, 1.0, 1.0};

// The bilinear interpolation of the flat element at its Gauss points and mid-side tying points.
struct Bilinear {
    // Gauss point k: dN/dx, dN/dy, det J, and J^-1 (rows: d xi/dx.., [xi_x eta_x; xi_y eta_y]).
    double nx[4][4], ny[4][4], det[4], inv[4][2][2];
    double xiG[4], etaG[4];
    // Tying points A, C (gamma_xi) and D, B (gamma_eta): N, dN/d(xi or eta), x and y derivatives.
    double tyN[4][4], tyD[4][4], tyX[4], tyY[4];

    bool compute(const QuadFrame& f)
    {
        const double g = 1.0 / std::sqrt(3.0);
        for (int k = 0; k < 4; ++k) {
            const double xi = g * kXi[k], eta = g * kEta[k];
            xiG[k] = xi;
            etaG[k] = eta;
            double dxi[4], deta[4], J[2][2] = {{0, 0}, {0, 0}};
            for (int a = 0; a < 4; ++a) {
                dxi[a] = 0.25 * kXi[a] * (1.0 + kEta[a] * eta);
                deta[a] = 0.25 * kEta[a] * (1.0 + kXi[a] * xi);
                J[0][0] += dxi[a] * f.x[a];
                J[0][1] += dxi[a] * f.y[a];
                J[1][0] += deta[a] * f.x[a];
                J[1][1] += deta[a] * f.y[a];
            }
            det[k] = J[0][0] * J[1][1] - J[0][1] * J[1][0];
            if (!(det[k] > 0.0)) return false;
            // [d/dx; d/dy] = J^-1 [d/dxi; d/deta]
            inv[k][0][0] = J[1][1] / det[k];
            inv[k][0][1] = -J[0][1] / det[k];
            inv[k][1][0] = -J[1][0] / det[k];
            inv[k][1][1] = J[0][0] / det[k];
            for (int a = 0; a < 4; ++a) {
                nx[k][a] = inv[k][0][0] * dxi[a] + inv[k][0][1] * deta[a];
                ny[k][a] = inv[k][1][0] * dxi[a] + inv[k][1][1] * deta[a];
            }
        }
        // A (0,-1), C (0,1): derivatives along xi; D (-1,0), B (1,0): along eta.
        const double tp[4][2] = {{0.0, -1.0}, {0.0, 1.0}, {-1.0, 0.0}, {1.0, 0.0}};
        for (int m = 0; m < 4; ++m) {
            const double xi = tp[m][0], eta = tp[m][1];
            tyX[m] = tyY[m] = 0.0;
            for (int a = 0; a < 4; ++a) {
                tyN[m][a] = 0.25 * (1.0 + kXi[a] * xi) * (1.0 + kEta[a] * eta);
                tyD[m][a] = m < 2 ? 0.25 * kXi[a] * (1.0 + kEta[a] * eta) : 0.25 * kEta[a] * (1.0 + kXi[a] * xi);
                tyX[m] += tyD[m][a] * f.x[a];
                tyY[m] += tyD[m][a] * f.y[a];
            }
        }
        return true;
    }

    // Weights of the tying points A, C, D, B in the covariant shear at Gauss point k.
    void tyingWeights(int k, double (&w)[4]) const
    {
        w[0] = 0.5 * (1.0 - etaG[k]);
        w[1] = 0.5 * (1.0 + etaG[k]);
        w[2] = 0.5 * (1.0 - xiG[k]);
        w[3] = 0.5 * (1.0 + xiG[k]);
    }
};

}  // namespace

Mitc4::Mitc4(const ConfigNode& config, const Registry& registry) : ShellFormulation(config, registry, 4) {}

ParamSet Mitc4::params()
{
    ParamSet p;
    ShellSection::declare(p);
    return p;
}

fe::BlockStepResult Mitc4::internalForces(const fe::BlockStep& step) const
{
    checkRotations(step);
    const SectionLayout layout(*this, step.material);
    const SectionStiffness& s = layout.stiffness;
    return forEachChunk(step.block.size(), kChunk, [&](std::size_t first, int n) {
        ChunkSection chunk;
        ChunkResult result;
        ElementNodes nodes[kChunk];
        bool valid[kChunk];
        double drilling[kChunk][4];  // drilling rates of the nodes (Drilling.hpp)
        for (int c = 0; c < n; ++c) {
            const std::size_t e = first + static_cast<std::size_t>(c);
            ElementNodes& en = nodes[c];
            en.gather(step, e);
            QuadFrame f;
            Bilinear b;
            valid[c] = f.compute(en.mid) && b.compute(f);
            for (int k = 0; k < 4; ++k) std::fill(chunk.rate[c][k], chunk.rate[c][k] + 8, 0.0);
            if (!valid[c]) continue;
            double v[4][3], w[4][3];
            localVelocities(f, en.v, en.w, v, w);
            drillingRates(f, v, w, drilling[c]);
            double gamma[4] = {0.0, 0.0, 0.0, 0.0};  // covariant shear rates at A, C, D, B
            for (int m = 0; m < 4; ++m)
                for (int a = 0; a < 4; ++a)
                    gamma[m] += b.tyD[m][a] * v[a][2] + b.tyN[m][a] * (b.tyX[m] * w[a][1] - b.tyY[m] * w[a][0]);
            // In-plane shear rate at the centre for all four points (selective reduced
            // integration of the membrane shear: no parasitic shear in in-plane bending).
            double shear = 0.0;
            for (int a = 0; a < 4; ++a) shear += f.b2[a] * v[a][0] + f.b1[a] * v[a][1];
            for (int k = 0; k < 4; ++k) {
                double* r = chunk.rate[c][k];
                r[2] = shear;
                for (int a = 0; a < 4; ++a) {
                    const double bx = b.nx[k][a], by = b.ny[k][a];
                    r[0] += bx * v[a][0];
                    r[1] += by * v[a][1];
                    r[3] += bx * w[a][1];
                    r[4] -= by * w[a][0];
                    r[5] += by * w[a][1] - bx * w[a][0];
                }
                double tw[4];
                b.tyingWeights(k, tw);
                const double gxi = tw[0] * gamma[0] + tw[1] * gamma[1], geta = tw[2] * gamma[2] + tw[3] * gamma[3];
                r[6] = b.inv[k][0][0] * gxi + b.inv[k][0][1] * geta;
                r[7] = b.inv[k][1][0] * gxi + b.inv[k][1][1] * geta;
            }
        }
        updateSection(step, layout, first, n, chunk);
        for (int c = 0; c < n; ++c) {
            const std::size_t e = first + static_cast<std::size_t>(c);
            double* force = step.elementForces.data() + 12 * e;
            double* moment = step.elementMoments.data() + 12 * e;
            QuadFrame f;
            Bilinear b;
            if (!valid[c] || !f.compute(nodes[c].x) || !b.compute(f)) {
                result.noteInverted(static_cast<std::int64_t>(e));
                std::fill(force, force + 12, 0.0);
                std::fill(moment, moment + 12, 0.0);
                continue;
            }
            double fl[4][3] = {}, ml[4][3] = {}, tying[4] = {0.0, 0.0, 0.0, 0.0}, shear = 0.0;
            for (int k = 0; k < 4; ++k) {
                const double* N = chunk.resultant[c][k];
                const double dA = b.det[k];
                shear += dA * N[2];
                for (int a = 0; a < 4; ++a) {
                    const double bx = b.nx[k][a], by = b.ny[k][a];
                    fl[a][0] += dA * bx * N[0];
                    fl[a][1] += dA * by * N[1];
                    ml[a][0] += dA * (-by * N[4] - bx * N[5]);
                    ml[a][1] += dA * (bx * N[3] + by * N[5]);
                }
                // The shear's power, Q . J^-1 gamma_cov dA, onto the tying points.
                const double qxi = dA * (b.inv[k][0][0] * N[6] + b.inv[k][1][0] * N[7]);
                const double qeta = dA * (b.inv[k][0][1] * N[6] + b.inv[k][1][1] * N[7]);
                double tw[4];
                b.tyingWeights(k, tw);
                tying[0] += tw[0] * qxi;
                tying[1] += tw[1] * qxi;
                tying[2] += tw[2] * qeta;
                tying[3] += tw[3] * qeta;
            }
            for (int a = 0; a < 4; ++a) {
                fl[a][0] += shear * f.b2[a];
                fl[a][1] += shear * f.b1[a];
            }
            for (int m = 0; m < 4; ++m)
                for (int a = 0; a < 4; ++a) {
                    fl[a][2] += tying[m] * b.tyD[m][a];
                    ml[a][1] += tying[m] * b.tyN[m][a] * b.tyX[m];
                    ml[a][0] -= tying[m] * b.tyN[m][a] * b.tyY[m];
                }
            result.hourglassWork +=
                finishElement(step, e, f, s, drilling[c], chunk.waveRatio, fl, ml, result.stableTimeStep);
        }
        return result;
    }, kParallelElements / 8);  // about ten times a one-point hexahedron per element (5 plies, 4 points)
}

}  // namespace tyrelab::elements::shells
