#include "BelytschkoTsay.hpp"

#include "ChunkLoop.hpp"
#include "Drilling.hpp"
#include "SectionUpdate.hpp"
#include "ShellNodes.hpp"

namespace tyrelab::elements::shells {

namespace {

struct ElementWork {
    double hourglassRate[5];  // gamma . (vx, vy, wx, wy, vz - (y wx - x wy) / 2)
    double scale[5];          // hourglass resultant per unit rate (stiffness) [1/s]
    double drilling[4];       // drilling rates of the nodes (Drilling.hpp)
};

}  // namespace

BelytschkoTsay::BelytschkoTsay(const ConfigNode& config, const Registry& registry)
    : ShellFormulation(config, registry, 1),
      viscous_(config["hourglass"].string("form") == "viscous"),
      coefficient_(config["hourglass"].number("coefficient"))
{
}

ParamSet BelytschkoTsay::params()
{
    ParamSet p;
    ShellSection::declare(p);
    ParamSet hourglass;
    hourglass.string("form", "viscous (resists hourglass rates) or stiffness (accumulated hourglass resultants)")
        .oneOf({"viscous", "stiffness"})
        .withDefault("stiffness");
    hourglass.number("coefficient", "hourglass coefficient r on the membrane, bending and warping scales")
        .min(0.0)
        .max(1.0)
        .withDefault(0.1);
    p.object("hourglass", "hourglass control", hourglass).withDefault({{"form", "stiffness"}, {"coefficient", 0.1}});
    return p;
}

fe::BlockStepResult BelytschkoTsay::internalForces(const fe::BlockStep& step) const
{
    checkRotations(step);
    const SectionLayout layout(*this, step.material);
    const SectionStiffness& s = layout.stiffness;
    const auto D = static_cast<std::size_t>(elementDataSize());
    const double dt = step.dt, t = section().thickness();
    return forEachChunk(step.block.size(), kChunk, [&](std::size_t first, int n) {
        ChunkSection chunk;
        ElementWork work[kChunk];
        ChunkResult result;
        ElementNodes nodes[kChunk];
        bool valid[kChunk];
        for (int c = 0; c < n; ++c) {
            const std::size_t e = first + static_cast<std::size_t>(c);
            ElementNodes& en = nodes[c];
            en.gather(step, e);
            QuadFrame f;
            valid[c] = f.compute(en.mid);
            double* r = chunk.rate[c][0];
            if (!valid[c]) {
                std::fill(r, r + 8, 0.0);
                continue;
            }
            double v[4][3], w[4][3], g[4];
            localVelocities(f, en.v, en.w, v, w);
            f.hourglassVector(g);
            std::fill(r, r + 8, 0.0);
            double* q = work[c].hourglassRate;
            std::fill(q, q + 5, 0.0);
            double bb = 0.0;
            for (int a = 0; a < 4; ++a) {
                r[0] += f.b1[a] * v[a][0];
                r[1] += f.b2[a] * v[a][1];
                r[2] += f.b2[a] * v[a][0] + f.b1[a] * v[a][1];
                r[3] += f.b1[a] * w[a][1];
                r[4] -= f.b2[a] * w[a][0];
                r[5] += f.b2[a] * w[a][1] - f.b1[a] * w[a][0];
                r[6] += f.b1[a] * v[a][2] + 0.25 * w[a][1];
                r[7] += f.b2[a] * v[a][2] - 0.25 * w[a][0];
                q[0] += g[a] * v[a][0];
                q[1] += g[a] * v[a][1];
                q[2] += g[a] * w[a][0];
                q[3] += g[a] * w[a][1];
                q[4] += g[a] * (v[a][2] - 0.5 * (f.y[a] * w[a][0] - f.x[a] * w[a][1]));
                bb += f.b1[a] * f.b1[a] + f.b2[a] * f.b2[a];
            }
            const double membrane = coefficient_ * s.membrane * f.area * bb / 8.0;
            const double bending = coefficient_ * s.bending * f.area * bb / 16.0;
            const double warping = coefficient_ * s.transverseShear * t * t * bb / 12.0;
            const double scale[5] = {membrane, membrane, bending, bending, warping};
            std::copy(scale, scale + 5, work[c].scale);
            drillingRates(f, v, w, work[c].drilling);
        }
        updateSection(step, layout, first, n, chunk);
        for (int c = 0; c < n; ++c) {
            const std::size_t e = first + static_cast<std::size_t>(c);
            double* force = step.elementForces.data() + 12 * e;
            double* moment = step.elementMoments.data() + 12 * e;
            QuadFrame f;
            if (!valid[c] || !f.compute(nodes[c].x)) {
                result.noteInverted(static_cast<std::int64_t>(e));
                std::fill(force, force + 12, 0.0);
                std::fill(moment, moment + 12, 0.0);
                continue;
            }
            // Hourglass resultants: stiffness form accumulates them (local components, which
            // turn with the frame); viscous form is proportional to the rate, scaled by the
            // element's time scale L / c.
            double* Q = step.state.elementData.data() + e * D + kHourglass;
            const double time = f.area / f.longestSide() / s.waveSpeed;
            for (int m = 0; m < 5; ++m) {
                const double rate = work[c].hourglassRate[m];
                if (viscous_) {
                    Q[m] = work[c].scale[m] * time * rate;
                    result.hourglassWork += dt * Q[m] * rate;
                } else {
                    const double old = Q[m];
                    Q[m] += dt * work[c].scale[m] * rate;
                    result.hourglassWork += dt * 0.5 * (old + Q[m]) * rate;
                }
            }
            const double* N = chunk.resultant[c][0];
            double g[4], fl[4][3], ml[4][3];
            f.hourglassVector(g);
            const double A = f.area;
            for (int a = 0; a < 4; ++a) {
                fl[a][0] = A * (f.b1[a] * N[0] + f.b2[a] * N[2]) + g[a] * Q[0];
                fl[a][1] = A * (f.b2[a] * N[1] + f.b1[a] * N[2]) + g[a] * Q[1];
                fl[a][2] = A * (f.b1[a] * N[6] + f.b2[a] * N[7]) + g[a] * Q[4];
                ml[a][0] = A * (-f.b2[a] * N[4] - f.b1[a] * N[5] - 0.25 * N[7]) + g[a] * (Q[2] - 0.5 * f.y[a] * Q[4]);
                ml[a][1] = A * (f.b1[a] * N[3] + f.b2[a] * N[5] + 0.25 * N[6]) + g[a] * (Q[3] + 0.5 * f.x[a] * Q[4]);
                ml[a][2] = 0.0;
            }
            result.hourglassWork +=
                finishElement(step, e, f, s, work[c].drilling, chunk.waveRatio, fl, ml, result.stableTimeStep);
        }
        return result;
    }, kParallelElements / 4);  // about three times a one-point hexahedron per element
}

}  // namespace tyrelab::elements::shells
