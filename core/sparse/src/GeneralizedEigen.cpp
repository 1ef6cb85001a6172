#include "tyrelab/numerics/sparse/GeneralizedEigen.hpp"

#include "ShiftInvertLanczos.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/Format.hpp"
#include "tyrelab/numerics/sparse/SymmetricFactor.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

namespace tyrelab::numerics {

namespace {

using Target = EigenOptions::Target;

void checkOptions(const EigenOptions& o, int n)
{
    const std::string where = "generalised eigen-solve";
    if (o.start_vector.size() != 0 && (o.start_vector.size() != n || !o.start_vector.allFinite() || o.start_vector.norm() == 0.0))
        throw InputError::at(where, "start_vector", "empty or " + std::to_string(n) + " finite entries, not all zero",
                             std::to_string(o.start_vector.size()) + " entries");
    if (o.modes < 1 || o.modes >= n)
        throw InputError::at(where, "modes", "1 <= N < n = " + std::to_string(n) +
                                                 " (a model with n unknowns has n modes; ask for fewer)",
                             std::to_string(o.modes));
    if (o.target == Target::NearestShift && !o.shift)
        throw InputError::at(where, "shift", "a shift σ for the modes nearest it", "none");
    if (o.shift && !std::isfinite(*o.shift)) throw InputError::at(where, "shift", "a finite σ", formatNumber(*o.shift));
    if (!(o.tolerance > 0.0 && o.tolerance < 1.0))
        throw InputError::at(where, "tolerance", "0 < tolerance < 1", formatNumber(o.tolerance));
    if (o.block_size < 1) throw InputError::at(where, "block_size", ">= 1", std::to_string(o.block_size));
    if (o.subspace < 0) throw InputError::at(where, "subspace", ">= 0 (0: automatic)", std::to_string(o.subspace));
    if (!(o.default_shift_fraction > 0.0))
        throw InputError::at(where, "default_shift_fraction", "> 0", formatNumber(o.default_shift_fraction));
}

// Modes found so far, as Ritz values θ of (K − σM)⁻¹M and M-orthonormal vectors.
struct Found {
    std::vector<double> lambda;
    Eigen::MatrixXd x;

    void append(const Eigen::VectorXd& theta, const Eigen::MatrixXd& vectors, double sigma)
    {
        for (Eigen::Index i = 0; i < theta.size(); ++i) lambda.push_back(sigma + 1.0 / theta[i]);
        Eigen::MatrixXd merged(vectors.rows(), x.cols() + vectors.cols());
        merged << x, vectors;
        x = std::move(merged);
    }
};

// The N wanted of the found modes, by ascending λ.
std::vector<Eigen::Index> selectWanted(const Found& found, const EigenOptions& o, double sigma)
{
    std::vector<Eigen::Index> order(found.lambda.size());
    std::iota(order.begin(), order.end(), 0);
    const auto& l = found.lambda;
    if (o.target == Target::Lowest)
        std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return l[a] < l[b]; });
    else
        std::stable_sort(order.begin(), order.end(),
                         [&](auto a, auto b) { return std::abs(l[a] - sigma) < std::abs(l[b] - sigma); });
    order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(o.modes)));
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return l[a] < l[b]; });
    return order;
}

// Number of eigenvalues below x: the negative pivots of K − xM. An x that happens to be an
// eigenvalue (singular K − xM) is nudged.
int countBelow(SymmetricFactor& factor, const SparseSymmetric& k, const SparseSymmetric& m, double x, double nudge)
{
    const FactorOptions kept = factor.options();
    FactorOptions indefinite = kept;
    indefinite.require_positive_definite = false;
    indefinite.expect_indefinite = true;
    factor.setOptions(indefinite);
    for (int attempt = 0;; ++attempt) {
        try {
            factor.factoriseShifted(k, x, m);
            factor.setOptions(kept);
            return factor.inertia().negative;
        } catch (const FactorisationError&) {
            if (attempt == 3) {
                factor.setOptions(kept);
                throw;
            }
            x += nudge;
        }
    }
}

// ‖A‖_F from the stored upper triangle (off-diagonal entries count twice).
double frobeniusNorm(const SparseSymmetric& a)
{
    double sum = 0.0;
    const auto starts = a.pattern().columnStarts();
    const auto rows = a.pattern().rowIndices();
    for (int j = 0; j < a.size(); ++j)
        for (auto p = starts[static_cast<std::size_t>(j)]; p < starts[static_cast<std::size_t>(j) + 1]; ++p) {
            const double v = a.values()[static_cast<std::size_t>(p)];
            sum += (rows[static_cast<std::size_t>(p)] == j ? 1.0 : 2.0) * v * v;
        }
    return std::sqrt(sum);
}

EigenModes finish(const SparseSymmetric& k, const SparseSymmetric& m, std::vector<double> lambda, Eigen::MatrixXd x,
                  EigenInfo info)
{
    EigenModes modes;
    const auto count = static_cast<Eigen::Index>(lambda.size());
    modes.eigenvalues = Eigen::Map<const Eigen::VectorXd>(lambda.data(), count);
    modes.omega.resize(count);
    modes.frequency_hz.resize(count);
    for (Eigen::Index i = 0; i < count; ++i) {
        const double l = modes.eigenvalues[i];
        modes.omega[i] = std::copysign(std::sqrt(std::abs(l)), l);
        modes.frequency_hz[i] = modes.omega[i] / (2.0 * std::numbers::pi);
        // Deterministic sign: the largest component positive.
        Eigen::Index largest = 0;
        x.col(i).cwiseAbs().maxCoeff(&largest);
        if (x(largest, i) < 0.0) x.col(i) = -x.col(i);
    }
    const Eigen::MatrixXd kx = k.multiply(x);
    const Eigen::MatrixXd mx = m.multiply(x);
    const double normK = frobeniusNorm(k);
    const double normM = frobeniusNorm(m);
    info.max_relative_residual = 0.0;
    for (Eigen::Index i = 0; i < count; ++i) {
        const double l = modes.eigenvalues[i];
        const double r = (kx.col(i) - l * mx.col(i)).norm() / ((normK + std::abs(l) * normM) * x.col(i).norm());
        info.max_relative_residual = std::max(info.max_relative_residual, r);
    }
    modes.vectors = std::move(x);
    modes.info = std::move(info);
    return modes;
}

EigenModes solveDense(const SparseSymmetric& k, const SparseSymmetric& m, const EigenOptions& o, double sigma,
                      EigenInfo info)
{
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(k.toDense(), m.toDense());
    if (dense.info() != Eigen::Success)
        throw NumericalError("generalised eigen-solve (dense): failed; is the mass matrix positive definite?");
    Found all;
    all.lambda.assign(dense.eigenvalues().data(), dense.eigenvalues().data() + dense.eigenvalues().size());
    all.x = dense.eigenvectors();
    const auto wanted = selectWanted(all, o, sigma);
    std::vector<double> lambda;
    Eigen::MatrixXd x(k.size(), static_cast<Eigen::Index>(wanted.size()));
    for (std::size_t i = 0; i < wanted.size(); ++i) {
        lambda.push_back(all.lambda[static_cast<std::size_t>(wanted[i])]);
        x.col(static_cast<Eigen::Index>(i)) = all.x.col(wanted[i]);
    }
    info.method = "dense (small problem)";
    info.passes = 1;
    info.factorisations = 0;
    return finish(k, m, std::move(lambda), std::move(x), std::move(info));
}

}  // namespace

GeneralizedEigen::GeneralizedEigen(EigenOptions options) : options_(std::move(options))
{
}

EigenModes GeneralizedEigen::solve(const SparseSymmetric& k, const SparseSymmetric& m) const
{
    const auto start = std::chrono::steady_clock::now();
    const EigenOptions& o = options_;
    const int n = k.size();
    if (k.sharedPattern() != m.sharedPattern())
        throw InputError::at("generalised eigen-solve", "K and M",
                             "matrices on the same pattern object (assemble both from one connectivity)", "different patterns");
    checkOptions(o, n);
    const Eigen::VectorXd dk = k.diagonal();
    const Eigen::VectorXd dm = m.diagonal();
    if (!(dm.minCoeff() > 0.0))
        throw InputError::at("generalised eigen-solve", "mass matrix",
                             "a positive diagonal (every unknown carries mass)", "a diagonal entry " + formatNumber(dm.minCoeff()));
    // λ scale of the model: ~ the highest element eigenvalue, far above the wanted modes.
    const double scale = std::abs(dk.mean()) / dm.mean();
    double sigma = o.shift ? *o.shift : -o.default_shift_fraction * scale;

    EigenInfo info;
    info.shift = sigma;
    const int b = o.block_size;
    int subspace = o.subspace > 0 ? o.subspace : std::max(2 * o.modes, o.modes + 20);
    subspace = std::max(subspace, o.modes + 2 * b);
    subspace = (subspace + b - 1) / b * b;
    if (subspace + b > n) return solveDense(k, m, o, sigma, std::move(info));

    SymmetricFactor factor(FactorOptions{.require_positive_definite = o.target == Target::Lowest});
    const auto factoriseAtShift = [&] {
        try {
            factor.factoriseShifted(k, sigma, m);
        } catch (const FactorisationError& e) {
            if (o.target != Target::Lowest) throw;
            throw NumericalError("generalised eigen-solve: the shift σ = " + formatNumber(sigma) +
                                 " is not below the lowest eigenvalue (K − σM: " + e.what() +
                                 "); the pre-stressed structure may be unstable: give a lower shift or target the modes "
                                 "nearest a shift");
        }
        ++info.factorisations;
    };
    // Without a given shift, a first factorisation that is not definite means eigenvalues below
    // the default shift: the near-zero rigid-body modes of a free pre-stressed body (slightly
    // negative with a symmetrised load stiffness), or a real instability. The shift is lowered
    // 100-fold, up to three times (to 1e-2 of the λ scale), so that such modes are found and
    // reported with their negative λ rather than refused.
    bool factorised = false;
    for (int lowered = 0; !o.shift && o.target == Target::Lowest && lowered < 3 && !factorised; ++lowered) {
        try {
            factor.factoriseShifted(k, sigma, m);
            factorised = true;
        } catch (const FactorisationError&) {
            sigma *= 100.0;
            info.shift = sigma;
        }
        ++info.factorisations;
    }
    if (!factorised) factoriseAtShift();  // a given shift, or the last lowered one (its error says why)
    info.factor = factor.statistics();

    detail::LanczosProblem problem;
    problem.size = n;
    problem.applyM = [&](const Eigen::MatrixXd& x) { return m.multiply(x); };
    problem.applyA = [&](const Eigen::MatrixXd& x) { return factor.solveMany(m.multiply(x)); };
    std::mt19937_64 random(o.seed);

    Found found;
    found.x.resize(n, 0);
    int wanted = o.modes;
    for (info.passes = 1;; ++info.passes) {
        detail::LanczosSettings settings{.wanted = wanted, .subspace = subspace, .block = b,
                                         .tolerance = o.tolerance, .max_restarts = o.max_restarts,
                                         .start = info.passes == 1 ? o.start_vector : Eigen::VectorXd()};
        const Eigen::Index room = n - found.x.cols();
        if (settings.subspace + b > room) settings.subspace = static_cast<int>((room - b) / b * b);
        if (settings.subspace < wanted + 2 * b)
            throw NumericalError("generalised eigen-solve: pass " + std::to_string(info.passes) +
                                 " has no room left for a Lanczos basis (" + std::to_string(found.x.cols()) +
                                 " modes locked of n = " + std::to_string(n) + ")");
        const auto run = detail::shiftInvertLanczos(problem, found.x, settings, random);
        info.restarts += run.restarts;
        info.operator_applications += run.applications;
        if (!run.converged)
            throw NumericalError("generalised eigen-solve: shift-invert Lanczos converged " + std::to_string(run.converged_count) +
                                 " of " + std::to_string(wanted) + " modes in " + std::to_string(run.restarts) +
                                 " restarts (worst relative residual " + formatNumber(run.worst_residual) + ", tolerance " +
                                 formatNumber(o.tolerance) + "); raise max_restarts or subspace, or move the shift nearer the modes");
        found.append(run.theta, run.x, sigma);
        if (!o.sturm_check) break;

        // Sturm check over the range of the wanted modes found.
        const auto selected = selectWanted(found, o, sigma);
        double lower = 0.0;
        double upper = 0.0;
        int expected = 0;
        int counted = 0;
        if (o.target == Target::Lowest) {
            const double top = found.lambda[static_cast<std::size_t>(selected.back())];
            lower = sigma;
            upper = top + 1e-6 * std::abs(top - sigma);
            counted = countBelow(factor, k, m, upper, 1e-9 * std::abs(top - sigma));
        } else {
            double radius = 0.0;
            for (auto i : selected) radius = std::max(radius, std::abs(found.lambda[static_cast<std::size_t>(i)] - sigma));
            radius *= 1.0 + 1e-6;
            radius = std::max(radius, 1e-12 * scale);
            lower = sigma - radius;
            upper = sigma + radius;
            counted = countBelow(factor, k, m, upper, 1e-9 * radius) - countBelow(factor, k, m, lower, -1e-9 * radius);
            info.factorisations += 1;
        }
        info.factorisations += 1;
        for (double l : found.lambda) expected += (l >= lower && l <= upper) ? 1 : 0;
        info.sturm_count = counted;
        info.sturm_lower = lower;
        info.sturm_upper = upper;
        if (counted == expected) break;
        if (counted < expected)
            throw NumericalError("generalised eigen-solve: Sturm check counts " + std::to_string(counted) + " eigenvalues in [" +
                                 formatNumber(lower) + ", " + formatNumber(upper) + "] but " + std::to_string(expected) +
                                 " modes were found there (inaccurate modes: tighten the tolerance)");
        if (info.passes >= o.max_passes)
            throw NumericalError("generalised eigen-solve: " + std::to_string(counted - expected) + " of " +
                                 std::to_string(counted) + " eigenvalues in [" + formatNumber(lower) + ", " +
                                 formatNumber(upper) + "] still missed after " + std::to_string(info.passes) +
                                 " Lanczos passes (repeated eigenvalues: raise block_size or max_passes)");
        // Missed copies of repeated eigenvalues: another pass, orthogonal to the found modes.
        wanted = counted - expected;
        factoriseAtShift();
    }

    const auto selected = selectWanted(found, o, sigma);
    std::vector<double> lambda;
    Eigen::MatrixXd x(n, static_cast<Eigen::Index>(selected.size()));
    for (std::size_t i = 0; i < selected.size(); ++i) {
        lambda.push_back(found.lambda[static_cast<std::size_t>(selected[i])]);
        x.col(static_cast<Eigen::Index>(i)) = found.x.col(selected[i]);
    }
    info.method = "shift-invert Lanczos (block " + std::to_string(b) + ", basis " + std::to_string(subspace) + ")";
    info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return finish(k, m, std::move(lambda), std::move(x), std::move(info));
}

}  // namespace tyrelab::numerics
