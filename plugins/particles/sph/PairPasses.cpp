#include "PairPasses.hpp"

#include <Eigen/LU>

#include <omp.h>

#include <cmath>

// The pair loops are compiled for AVX-512 and AVX2 as well as the generic x86-64 of the build,
// and the loader picks the best the CPU has (GCC function multi-versioning): the project's
// flags stay generic, the hot loops get the wide vectors. Loops written for the vectoriser: no
// branch on a pair (selects and masks), one reciprocal per pair, contiguous scratch stores.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TYRELAB_SPH_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TYRELAB_SPH_CLONES
#endif

namespace tyrelab::sph {

namespace {

// The lists are padded to whole vectors (NeighbourList::build with listLanes, and so are their
// compacted subsets); saying so in the trip count lets the compiler drop the scalar remainder.
// The loops also say `simdlen(listLanes)`: left to itself GCC takes 16 lanes for AVX-512 (a
// vector of 32-bit indices), and the last 8 entries of every list of 8, 24, 40, ... entries
// ran in its scalar remainder loop (a fifth of the velocity-gradient pass in the profile).
inline int wholeVectors(std::size_t entries)
{
    return int(entries / listLanes * listLanes);
}

struct PairGeometry {
    double h, r2, rl, ih, hOverR;
};

// H_ij = (H_i + H_j)/2; 1/h and h/r from one reciprocal (r kept off zero for a coincident
// pair, where only the inner kernel piece, which needs no h/r, applies).
inline PairGeometry geometry(double rx, double ry, double rz, double hi, double hj)
{
    const double r2 = rx * rx + ry * ry + rz * rz, h = 0.5 * (hi + hj);
    const double rl = std::sqrt(r2), rs = std::max(rl, 1e-12 * h), invHr = 1.0 / (h * rs);
    return {h, r2, rl, rs * invHr, h * h * invHr};
}

// Momentum (Monaghan 1992, 2005) for the pairs of slot s's particles:
//   a_i = sum_j m_j [sigma_i/rho_i^2 + sigma_j/rho_j^2 + f_ij^n (R_i + R_j) - Pi_ij I] . grad_i W_ij
// The bracket T_ij is symmetric in i and j, so the pair force t = T_ij . grad_i W_ij gives
// a_i += m_j t and a_j -= m_i t. Monaghan's viscosity Pi_ij = (-alpha c_ij mu_ij + beta
// mu_ij^2)/rho_ij for approaching pairs, mu_ij = h_ij v_ij.x_ij/(r^2 + 0.01 h_ij^2); its heating
// (1/2) m_j Pi_ij v_ij . grad_i W_ij on either side; the artificial stress of Gray, Monaghan &
// Swift (2001), f_ij = W(r)/W(dp), dp = h_ij/CSLH, a template argument (pow does not vectorise;
// the plain loop carries none of it). Components of the sums: a (3), heat, neighbour count.
template <class K, bool WithR>
TYRELAB_SPH_CLONES void forceSlot(ParticleSet& p, const ForceRecords& q, const SupportList& list,
                                  const PairSchedule::Slot& slot, SlotSums& sums, int s, const SphSettings& set)
{
    const double alpha = set.viscosityAlpha, beta = set.viscosityBeta, support2 = K::support * K::support;
    const std::size_t real = p.real, lo = slot.lo, sink = sums.sink(s);
    const double *__restrict X = q.x.data(), *__restrict Y = q.y.data(), *__restrict Z = q.z.data();
    const double *__restrict U = q.u.data(), *__restrict V = q.v.data(), *__restrict W = q.w.data();
    const double *__restrict H = q.h.data(), *__restrict RHO = q.rho.data(), *__restrict M = q.mass.data();
    const double *__restrict C = q.c.data();
    const double *__restrict S0 = q.s[0].data(), *__restrict S1 = q.s[1].data(), *__restrict S2 = q.s[2].data();
    const double *__restrict S3 = q.s[3].data(), *__restrict S4 = q.s[4].data(), *__restrict S5 = q.s[5].data();
    const Vec6* R = p.artificialStress.data();
    double* __restrict win = sums.window(s);
    double *__restrict tx = sums.scratch(s, 0), *__restrict ty = sums.scratch(s, 1), *__restrict tz = sums.scratch(s, 2);
    double *__restrict th = sums.scratch(s, 3), *__restrict tc = sums.scratch(s, 4);
    for (std::size_t i = slot.begin; i < slot.end; ++i) {
        const auto l = list.of(i);
        const std::int32_t* __restrict nb = l.data();
        const int n = wholeVectors(l.size());
        const double xi = X[i], yi = Y[i], zi = Z[i], ui = U[i], vi = V[i], wi = W[i], hi = H[i], ci = C[i], rhoi = RHO[i];
        const double s0 = S0[i], s1 = S1[i], s2 = S2[i], s3 = S3[i], s4 = S4[i], s5 = S5[i];
        double ax = 0.0, ay = 0.0, az = 0.0, heat = 0.0, count = 0.0;
#pragma omp simd simdlen(listLanes) reduction(+ : ax, ay, az, heat, count)
        for (int k = 0; k < n; ++k) {
            const std::int32_t j = nb[k];
            const double rx = xi - X[j], ry = yi - Y[j], rz = zi - Z[j];
            const PairGeometry g = geometry(rx, ry, rz, hi, H[j]);
            const double inside = g.r2 < support2 * g.h * g.h ? 1.0 : 0.0;
            const double F = K::gradientFactor(g.rl * g.ih, g.ih, g.hOverR);  // 0 outside the support
            const double gx = F * rx, gy = F * ry, gz = F * rz;
            const double vr = (ui - U[j]) * rx + (vi - V[j]) * ry + (wi - W[j]) * rz;
            // Evaluated for every pair and masked (a division under a branch does not vectorise).
            const double approaching = vr < 0.0 ? 1.0 : 0.0, mu = g.h * vr / (g.r2 + 0.01 * g.h * g.h);
            const double Pi = approaching * (-alpha * 0.5 * (ci + C[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + RHO[j]));
            double t0 = s0 + S0[j] - Pi, t1 = s1 + S1[j] - Pi, t2 = s2 + S2[j] - Pi;
            double t3 = s3 + S3[j], t4 = s4 + S4[j], t5 = s5 + S5[j];
            if constexpr (WithR) {
                const double f = std::pow(K::W(g.rl, g.h) / K::W(g.h / set.cslh, g.h), set.artificialStressExponent);
                const Vec6 Rij = f * (R[i] + R[j]);
                t0 += Rij[0], t1 += Rij[1], t2 += Rij[2], t3 += Rij[3], t4 += Rij[4], t5 += Rij[5];
            }
            const double fx = t0 * gx + t3 * gy + t5 * gz, fy = t3 * gx + t1 * gy + t4 * gz, fz = t5 * gx + t4 * gy + t2 * gz;
            const double hp = 0.5 * Pi * F * vr, mj = M[j];
            ax += mj * fx, ay += mj * fy, az += mj * fz, heat += mj * hp, count += inside;
            tx[k] = fx, ty[k] = fy, tz[k] = fz, th[k] = hp, tc[k] = inside;
        }
        double* own = win + (i - lo) * 5;
        own[0] += ax, own[1] += ay, own[2] += az, own[3] += heat, own[4] += count;
        // One particle's sums are contiguous: a scalar loop over the entries beats a vector
        // scatter per component. Ghosts and padding go to the sink (never read).
        const double mi = M[i];
        for (int k = 0; k < n; ++k) {
            const std::size_t j = std::size_t(nb[k]);
            double* to = win + (j < real ? j - lo : sink) * 5;
            to[0] -= mi * tx[k], to[1] -= mi * ty[k], to[2] -= mi * tz[k], to[3] += mi * th[k], to[4] += tc[k];
        }
    }
}

// Velocity gradient L_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij (V_j = m_j/rho_j) on the
// mid-step positions; the pair term P = (v_j - v_i) (x) grad_i W_ij is the same for j
// (both factors change sign), so L_j += V_i P. With the gradient correction also
// A_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij (Randles & Libersky 1996), whose pair term is
// likewise shared; with density diffusion the delta-SPH sum (Molteni & Colagrossi 2009)
// sum_j V_j 2 (rho_i - rho_j) (x_i - x_j) . grad_i W_ij / r^2, antisymmetric in the pair.
// Components: G (9, row-major), then A (9) if Correct, then the diffusion sum if Diffuse. The
// scratch rows keep the factors of the outer products (v_j - v_i, grad_i W_ij, x_i - x_j), not
// their nine terms: fewer stores and loads per entry, the products are formed in the
// neighbours' loop.
template <class K, bool Correct, bool Diffuse>
TYRELAB_SPH_CLONES void rateSlot(const ParticleSet& p, const RateRecords& q, const SupportList& list,
                                 const PairSchedule::Slot& slot, SlotSums& sums, int s)
{
    constexpr int nc = 9 + (Correct ? 9 : 0) + (Diffuse ? 1 : 0), diffusion = nc - 1;
    constexpr int factors = 6 + (Correct ? 3 : 0) + (Diffuse ? 1 : 0);  // scratch rows: dv, grad W, r, diffusion
    const std::size_t real = p.real, lo = slot.lo, sink = sums.sink(s);
    const double *__restrict X = q.x.data(), *__restrict Y = q.y.data(), *__restrict Z = q.z.data();
    const double *__restrict U = q.u.data(), *__restrict V = q.v.data(), *__restrict W = q.w.data();
    const double *__restrict H = q.h.data(), *__restrict VOL = q.volume.data(), *__restrict RHO = q.rho.data();
    double* __restrict win = sums.window(s);
    double* t[factors];
    for (int c = 0; c < factors; ++c) t[c] = sums.scratch(s, c);
    for (std::size_t i = slot.begin; i < slot.end; ++i) {
        const auto l = list.of(i);
        const std::int32_t* __restrict nb = l.data();
        const int n = wholeVectors(l.size());
        const double xi = X[i], yi = Y[i], zi = Z[i], ui = U[i], vi = V[i], wi = W[i], hi = H[i], rhoi = RHO[i];
        double g0 = 0, g1 = 0, g2 = 0, g3 = 0, g4 = 0, g5 = 0, g6 = 0, g7 = 0, g8 = 0;
        double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0, a6 = 0, a7 = 0, a8 = 0, lap = 0;
#pragma omp simd simdlen(listLanes) reduction(+ : g0, g1, g2, g3, g4, g5, g6, g7, g8, a0, a1, a2, a3, a4, a5, a6, a7, a8, lap)
        for (int k = 0; k < n; ++k) {
            const std::int32_t j = nb[k];
            const double rx = xi - X[j], ry = yi - Y[j], rz = zi - Z[j];
            const PairGeometry g = geometry(rx, ry, rz, hi, H[j]);
            const double F = K::gradientFactor(g.rl * g.ih, g.ih, g.hOverR);  // 0 outside the support
            const double gx = F * rx, gy = F * ry, gz = F * rz, vj = VOL[j];
            const double du = U[j] - ui, dv = V[j] - vi, dw = W[j] - wi;
            const double P[9] = {du * gx, du * gy, du * gz, dv * gx, dv * gy, dv * gz, dw * gx, dw * gy, dw * gz};
            g0 += vj * P[0], g1 += vj * P[1], g2 += vj * P[2], g3 += vj * P[3], g4 += vj * P[4];
            g5 += vj * P[5], g6 += vj * P[6], g7 += vj * P[7], g8 += vj * P[8];
            t[0][k] = du, t[1][k] = dv, t[2][k] = dw, t[3][k] = gx, t[4][k] = gy, t[5][k] = gz;
            if constexpr (Correct) {
                const double Q[9] = {-rx * gx, -rx * gy, -rx * gz, -ry * gx, -ry * gy, -ry * gz, -rz * gx, -rz * gy, -rz * gz};
                a0 += vj * Q[0], a1 += vj * Q[1], a2 += vj * Q[2], a3 += vj * Q[3], a4 += vj * Q[4];
                a5 += vj * Q[5], a6 += vj * Q[6], a7 += vj * Q[7], a8 += vj * Q[8];
                t[6][k] = rx, t[7][k] = ry, t[8][k] = rz;
            }
            if constexpr (Diffuse) {
                const double d = 2.0 * (rhoi - RHO[j]) * F;  // r . grad W / r^2 = F
                lap += vj * d;
                t[factors - 1][k] = d;
            }
        }
        const double own[19] = {g0, g1, g2, g3, g4, g5, g6, g7, g8, a0, a1, a2, a3, a4, a5, a6, a7, a8, lap};
        double* mine = win + (i - lo) * nc;
        for (int c = 0; c < 9; ++c) mine[c] += own[c];
        if constexpr (Correct)
            for (int c = 9; c < 18; ++c) mine[c] += own[c];
        if constexpr (Diffuse) mine[diffusion] += lap;
        const double volumeI = VOL[i];
        for (int k = 0; k < n; ++k) {  // as in forceSlot
            const std::size_t j = std::size_t(nb[k]);
            double* to = win + (j < real ? j - lo : sink) * nc;
            const double dv[3] = {volumeI * t[0][k], volumeI * t[1][k], volumeI * t[2][k]}, gw[3] = {t[3][k], t[4][k], t[5][k]};
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) to[3 * a + b] += dv[a] * gw[b];
            if constexpr (Correct) {
                const double r[3] = {-volumeI * t[6][k], -volumeI * t[7][k], -volumeI * t[8][k]};
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b) to[9 + 3 * a + b] += r[a] * gw[b];
            }
            if constexpr (Diffuse) to[diffusion] -= volumeI * t[factors - 1][k];
        }
    }
}

// Runs slot(s) for every slot on the OpenMP threads (a thread takes slots t, t + threads, ...),
// then finish(i) for every particle once all windows are filled.
template <class SlotFn, class FinishFn>
void runSlots(const PairSchedule& schedule, std::size_t real, SlotFn&& slot, FinishFn&& finish)
{
    const int slots = schedule.slots();
#pragma omp parallel num_threads(slots)
    {
        for (int s = omp_get_thread_num(); s < slots; s += omp_get_num_threads()) slot(s);
#pragma omp barrier
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < real; ++i) finish(i);
    }
}

}  // namespace

double forcePass(ParticleSet& p, const ForceRecords& q, const SupportList& list, const PairSchedule& schedule,
                 SlotSums& sums, const SphSettings& set)
{
    sums.reset(schedule, 5);
    withKernel(set.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        runSlots(
            schedule, p.real,
            [&](int s) {
                sums.clear(s);
                if (set.artificialStress)
                    forceSlot<K, true>(p, q, list, schedule[s], sums, s, set);
                else
                    forceSlot<K, false>(p, q, list, schedule[s], sums, s, set);
            },
            [&](std::size_t i) {
                p.a[i] = Vec3(sums.total(0, i), sums.total(1, i), sums.total(2, i));
                p.viscousPower[i] = sums.total(3, i);
                p.neighbours[i] = std::int32_t(sums.total(4, i));
            });
    });
    // An integer sum: the same in any order.
    long long interactions = 0;
#pragma omp parallel for schedule(static) reduction(+ : interactions)
    for (std::size_t i = 0; i < p.real; ++i) interactions += p.neighbours[i];
    return double(interactions);
}

void ratePass(ParticleSet& p, const RateRecords& q, const SupportList& list, const PairSchedule& schedule,
              SlotSums& sums, const SphSettings& set)
{
    const bool correct = set.gradientCorrection, diffuse = set.densityDiffusion > 0.0;
    const int diffusion = 9 + (correct ? 9 : 0);
    sums.reset(schedule, diffusion + (diffuse ? 1 : 0));
    withKernel(set.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        runSlots(
            schedule, p.real,
            [&](int s) {
                sums.clear(s);
                if (correct && diffuse)
                    rateSlot<K, true, true>(p, q, list, schedule[s], sums, s);
                else if (correct)
                    rateSlot<K, true, false>(p, q, list, schedule[s], sums, s);
                else if (diffuse)
                    rateSlot<K, false, true>(p, q, list, schedule[s], sums, s);
                else
                    rateSlot<K, false, false>(p, q, list, schedule[s], sums, s);
            },
            [&](std::size_t i) {
                Mat3 G, A;
                for (int c = 0; c < 9; ++c) G(c / 3, c % 3) = sums.total(c, i);
                p.L[i] = G;
                if (correct) {
                    for (int c = 0; c < 9; ++c) A(c / 3, c % 3) = sums.total(9 + c, i);
                    // A nearly singular A (a particle with few neighbours) keeps the plain sum.
                    if (std::abs(A.determinant()) > 1e-3) p.L[i] = G * A.inverse();
                }
                if (diffuse) p.densityDiffusion[i] = set.densityDiffusion * p.h[i] * p.soundSpeed[i] * sums.total(diffusion, i);
            });
    });
}

}  // namespace tyrelab::sph
