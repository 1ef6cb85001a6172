#include "SphSolver.hpp"

#include "CubeRoot.hpp"
#include "OrderedSum.hpp"
#include "PairPasses.hpp"

#include "tyrelab/Cayley.hpp"
#include "tyrelab/Errors.hpp"
#include "tyrelab/Format.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>

namespace tyrelab::sph {

namespace {

constexpr std::size_t chunkSize = 256;  // particles per material batch

// sigma : D (D symmetric), the stress power per unit volume.
inline double contract(const Vec6& s, const Mat3& D)
{
    return s[0] * D(0, 0) + s[1] * D(1, 1) + s[2] * D(2, 2) + 2.0 * (s[3] * D(0, 1) + s[4] * D(1, 2) + s[5] * D(2, 0));
}

template <class T>
void permute(std::vector<T>& values, std::size_t begin, const std::vector<std::size_t>& order, std::size_t stride = 1,
             std::size_t base = 0)
{
    if (values.empty()) return;
    std::vector<T> copy(order.size() * stride);
    for (std::size_t k = 0; k < order.size(); ++k)
        for (std::size_t q = 0; q < stride; ++q) copy[k * stride + q] = values[(begin - base + order[k]) * stride + q];
    std::copy(copy.begin(), copy.end(), values.begin() + std::ptrdiff_t((begin - base) * stride));
}

// Runs body(i) for i in [0, n) on the OpenMP threads, in one contiguous block of items each (an
// item is a chunk of chunkSize particles). A thread then updates about the particles its pair
// loops just visited, still in its cache: interleaved chunks (dynamic, 1) cost 6 % of a 10^5
// step, and dynamic blocks of 64 left a 10^4-particle run's 42 chunks to one thread. The first
// exception (a material's numerical error) is rethrown on the calling thread once the loop is
// done.
template <class Fn>
void parallelFor(std::size_t n, Fn&& body)
{
    std::exception_ptr failure;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        try {
            body(i);
        } catch (...) {
#pragma omp critical(tyrelab_sph_failure)
            if (!failure) failure = std::current_exception();
        }
    }
    if (failure) std::rethrow_exception(failure);
}

// H = CSLH s (rho0/rho)^(1/3) within HMIN s and HMAX s (docs/sph.md). The bounds are applied to
// the density ratio, so the cube root, from the last step's H, is always of a value in range.
void adaptSmoothingLengths(double* __restrict h, const double* __restrict spacing, const double* __restrict rho0,
                           const double* __restrict rho, std::size_t n, const SphSettings& s)
{
    const double lo = s.hmin / s.cslh, hi = s.hmax / s.cslh, lo3 = lo * lo * lo, hi3 = hi * hi * hi;
#pragma omp simd
    for (std::size_t q = 0; q < n; ++q) {
        const double ratio = std::clamp(rho0[q] / rho[q], lo3, hi3), scale = s.cslh * spacing[q];
        h[q] = scale * std::clamp(cubeRootNear(ratio, h[q] / scale), lo, hi);
    }
}

}  // namespace

SphSolver::SphSolver(SphModel& model) : m_(model)
{
    for (std::size_t b = 0; b < m_.bodies.size(); ++b)
        for (std::size_t i = m_.bodies[b].begin; i < m_.bodies[b].end; i += chunkSize)
            chunks_.push_back({b, i, std::min(i + chunkSize, m_.bodies[b].end)});
    chunkWaveSpeed_.assign(chunks_.size(), 0.0);
    ParticleSet& p = m_.particles;
    parallelFor(chunks_.size(), [&](std::size_t c) {
        const Chunk& k = chunks_[c];
        Body& b = m_.bodies[k.body];
        const std::size_t n = k.end - k.begin;
        const MaterialBatch batch{0.0,
                                  {p.F.data() + k.begin, n},
                                  {p.L.data() + k.begin, n},
                                  {p.stress.data() + k.begin, n},
                                  {b.history.data() + (k.begin - b.begin) * b.historySize, n * b.historySize}};
        chunkWaveSpeed_[c] = b.material->waveSpeed(batch);
    });
    spreadWaveSpeeds();
    rebuild();
    nextTimeStep();
    for (std::size_t i = 0; i < p.real; ++i) energies_.kinetic += 0.5 * p.mass[i] * p.v[i].squaredNorm();
}

// Spatial sort of each body's particles by cell, ghosts of the symmetry planes, lists.
void SphSolver::rebuild()
{
    ParticleSet& p = m_.particles;
    const double maxH = *std::max_element(p.h.begin(), p.h.begin() + std::ptrdiff_t(p.real));
    const double cutoff = 2.0 * maxH + m_.settings.skin;
    for (Body& b : m_.bodies) {
        const auto order = cellOrder(std::span<const Vec3>(p.x.data() + b.begin, b.end - b.begin), cutoff);
        for (auto* v : {&p.x, &p.v, &p.x0, &p.a}) permute(*v, b.begin, order);
        for (auto* v : {&p.mass, &p.rho, &p.h, &p.soundSpeed, &p.rho0, &p.spacing, &p.energy, &p.viscousHeat,
                        &p.viscousPower, &p.densityDiffusion})
            permute(*v, b.begin, order);
        permute(p.stress, b.begin, order);
        permute(p.artificialStress, b.begin, order);
        permute(p.F, b.begin, order);
        permute(p.L, b.begin, order);
        permute(p.body, b.begin, order);
        permute(p.id, b.begin, order);
        permute(p.neighbours, b.begin, order);
        permute(b.history, b.begin, order, b.historySize, b.begin);
    }
    makeGhosts(p, m_.symmetry, cutoff);
    list_.build(p.x, p.real, cutoff, listLanes);
    support_.invalidate();
    builtAt_.assign(p.x.begin(), p.x.begin() + std::ptrdiff_t(p.real));
    schedule_.plan(list_, p.real, omp_get_max_threads());
    ++stats_.rebuilds;
}

// Valid while no pair within the kernel support can be missing: two particles each moved at
// most maxMove, and the support grew to 2 max H.
bool SphSolver::listStillValid() const
{
    const ParticleSet& p = m_.particles;
    double move2 = 0.0, maxH = 0.0;
#pragma omp parallel for schedule(static) reduction(max : move2, maxH)
    for (std::size_t i = 0; i < p.real; ++i) {
        move2 = std::max(move2, (p.x[i] - builtAt_[i]).squaredNorm());
        maxH = std::max(maxH, p.h[i]);
    }
    return 2.0 * maxH + 2.0 * std::sqrt(move2) <= list_.cutoff();
}

void SphSolver::forces()
{
    ParticleSet& p = m_.particles;
    if (schedule_.slots() != omp_get_max_threads()) schedule_.plan(list_, p.real, omp_get_max_threads());
    forceRecords_.pack(p);
    const ForceRecords& q = forceRecords_;
    compactLists({q.x.data(), q.y.data(), q.z.data(), q.h.data()});
    stats_.interactions += forcePass(p, q, support_, schedule_, forceSums_, m_.settings);
}

void SphSolver::rates()
{
    ParticleSet& p = m_.particles;
    rateRecords_.pack(p, dt_);
    const RateRecords& q = rateRecords_;
    compactLists({q.x.data(), q.y.data(), q.z.data(), q.h.data()});
    ratePass(p, q, support_, schedule_, rateSums_, m_.settings);
}

void SphSolver::compactLists(PairPoints at)
{
    const double support = withKernel(m_.settings.kernel, [](auto kernel) { return decltype(kernel)::support; });
    if (support_.refresh(list_, at, m_.particles.real, support, m_.settings.supportMargin)) ++stats_.compactions;
}

// Continuity, deformation gradient, smoothing length and the material, chunk by chunk: one
// virtual call per batch of chunkSize particles of one body.
void SphSolver::updateMaterials()
{
    ParticleSet& p = m_.particles;
    const SphSettings& s = m_.settings;
    const double dt = dt_;
    parallelFor(chunks_.size(), [&](std::size_t c) {
        const Chunk& k = chunks_[c];
        Body& b = m_.bodies[k.body];
        const std::size_t n = k.end - k.begin;
        // Per particle of the chunk: the new density and sigma : D at the start of the update.
        std::array<double, chunkSize> rhoNew, powerBefore;
        for (std::size_t q = 0; q < n; ++q) {
            const std::size_t i = k.begin + q;
            const Mat3 Ldt = dt * p.L[i];
            powerBefore[q] = contract(p.stress[i], 0.5 * (p.L[i] + p.L[i].transpose()));
            rhoNew[q] = p.rho[i] * std::exp(-Ldt.trace()) + dt * p.densityDiffusion[i];
            // Cayley form of exp(L dt): second order, and invertible for any step.
            Mat3 F = cayley(0.5 * Ldt) * p.F[i];
            const double J = F.determinant();
            if (!(J > 0.0) || !(rhoNew[q] > 0.0) || !std::isfinite(rhoNew[q]))
                throw NumericalError("SPH: particle " + std::to_string(p.id[i]) + " of body '" + b.name +
                                     "' inverted or its density is not finite (det F = " + formatNumber(J) + ")");
            // det F = rho0/rho exactly. F was rescaled last step and exp(-tr L dt) and det cay(L dt)
            // agree to third order in L dt, so the factor is 1 to round-off in a normal step.
            const double a = p.rho0[i] / rhoNew[q] / J;
            p.F[i] = (std::abs(a - 1.0) < 0.1 ? cubeRootNear(a, 1.0) : std::cbrt(a)) * F;
        }
        const MaterialBatch batch{dt,
                                  {p.F.data() + k.begin, n},
                                  {p.L.data() + k.begin, n},
                                  {p.stress.data() + k.begin, n},
                                  {b.history.data() + (k.begin - b.begin) * b.historySize, n * b.historySize}};
        b.material->updateStress(batch);
        chunkWaveSpeed_[c] = b.material->waveSpeed(batch);
        adaptSmoothingLengths(p.h.data() + k.begin, p.spacing.data() + k.begin, p.rho0.data() + k.begin, rhoNew.data(), n, s);
        for (std::size_t q = 0; q < n; ++q) {
            const std::size_t i = k.begin + q;
            const double power = contract(p.stress[i], 0.5 * (p.L[i] + p.L[i].transpose()));
            p.energy[i] += dt * (powerBefore[q] + power) / (p.rho[i] + rhoNew[q]);
            p.rho[i] = rhoNew[q];
            if (s.artificialStress) {
                // R = -eps sum over tensile principal stresses sigma_a n_a (x) n_a, over rho^2.
                Mat3 t;
                const Vec6& v = p.stress[i];
                t << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
                Eigen::SelfAdjointEigenSolver<Mat3> es;
                es.computeDirect(t);
                const Eigen::Vector3d tensile = es.eigenvalues().cwiseMax(0.0);
                const Mat3 R = -s.artificialStressEpsilon / (rhoNew[q] * rhoNew[q]) * es.eigenvectors() *
                               tensile.asDiagonal() * es.eigenvectors().transpose();
                p.artificialStress[i] << R(0, 0), R(1, 1), R(2, 2), R(0, 1), R(1, 2), R(2, 0);
            }
        }
    });
    spreadWaveSpeeds();
}

// Each body's wave speed, the largest of its chunks', given to all its particles (the time step
// and the viscosity read it per particle).
void SphSolver::spreadWaveSpeeds()
{
    for (Body& b : m_.bodies) b.waveSpeed = 0.0;
    for (std::size_t c = 0; c < chunks_.size(); ++c)
        m_.bodies[chunks_[c].body].waveSpeed = std::max(m_.bodies[chunks_[c].body].waveSpeed, chunkWaveSpeed_[c]);
    ParticleSet& p = m_.particles;
    for (const Body& b : m_.bodies) {
        const double c = b.waveSpeed;
#pragma omp parallel for schedule(static)
        for (std::size_t i = b.begin; i < b.end; ++i) p.soundSpeed[i] = c;
    }
}

void SphSolver::nextTimeStep()
{
    const ParticleSet& p = m_.particles;
    double dt = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : dt)
    for (std::size_t i = 0; i < p.real; ++i) dt = std::min(dt, p.h[i] / (p.soundSpeed[i] + p.v[i].norm()));
    // A free rigid body on its contact springs: one radian of its oscillation per cfl
    // (half the central-difference limit 2/omega at cfl = 1).
    for (const ContactSurface& c : m_.surfaces)
        if (c.motion.anyFree() && c.stiffness > 0.0) dt = std::min(dt, std::sqrt(c.motion.mass / c.stiffness));
    dt *= m_.settings.cfl;
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw NumericalError("SPH: time step " + formatNumber(dt) + " s at t = " + formatNumber(time_) +
                             " s (speeds or smoothing lengths are no longer finite)");
    dt_ = dt;
}

void SphSolver::step()
{
    ParticleSet& p = m_.particles;
    const SphSettings& s = m_.settings;
    forces();
    const Vec3 g = s.gravityRamp > 0.0 ? std::min(1.0, time_ / s.gravityRamp) * s.gravity : s.gravity;
    const double contactPower = applyContacts(m_.surfaces, p, time_);

    // Velocities: central difference, mass-weighted damping implicit in v (stable for any alpha dt).
    const double dtMid = steps_ == 0 ? 0.5 * dt_ : 0.5 * (dtPrevious_ + dt_);
    const double alpha = time_ < s.dampingUntil ? s.dampingAlpha : 0.0;
    const double keep = 1.0 - 0.5 * alpha * dtMid, scale = 1.0 / (1.0 + 0.5 * alpha * dtMid);
    // Velocities, positions and the powers of damping and gravity at the mid-step velocity in
    // one parallel loop: one barrier less per step, which counts when a core is shared with
    // other work (a late thread holds every barrier).
    const auto power = orderedSum<2>(p.real, [&](std::size_t i) {
        const Vec3 vOld = p.v[i];
        p.a[i] += g;
        p.v[i] = (keep * vOld + dtMid * p.a[i]) * scale;
        p.viscousHeat[i] += dtMid * p.viscousPower[i];
        p.x[i] += dt_ * p.v[i];
        const Vec3 vAvg = 0.5 * (vOld + p.v[i]);
        return std::array<double, 2>{alpha * p.mass[i] * vAvg.squaredNorm(), p.mass[i] * g.dot(vAvg)};
    });
    energies_.damping += power[0] * dtMid;
    energies_.external += (power[1] + contactPower) * dtMid;

    reflectCrossings(p, m_.symmetry);
    // Rigid bodies: the free components take the particles' reaction at t_n (c.force) with the
    // same central difference and damping as the particles.
    for (ContactSurface& c : m_.surfaces) c.motion.advance(time_, dt_, dtMid, c.force, g, alpha);
    refreshGhosts(p);
    if (!listStillValid()) rebuild();

    rates();
    updateMaterials();
    refreshGhosts(p);

    time_ += dt_;
    ++steps_;
    stats_.particleSteps += double(p.real);
    dtPrevious_ = dt_;
    nextTimeStep();
    const auto e = orderedSum<3>(p.real, [&](std::size_t i) {
        return std::array<double, 3>{0.5 * p.mass[i] * p.v[i].squaredNorm(), p.mass[i] * p.energy[i], p.mass[i] * p.viscousHeat[i]};
    });
    energies_.kinetic = e[0], energies_.internal = e[1], energies_.viscous = e[2];
}

}  // namespace tyrelab::sph
