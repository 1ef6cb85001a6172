#pragma once
// Newton's method for the nonlinear equilibrium F(u) = 0 of an implicit static step, driven by
// SUNDIALS KINSOL (docs/solvers.md, "Newton"): full Newton (KINSetMaxSetupCalls(1): a fresh
// tangent every iteration, so the quadratic convergence of a consistent tangent is what an
// analysis checks and logs) with KINSOL's line search KIN_LINESEARCH on ½‖D_F F‖² (Armijo
// condition α = 1e-4 with quadratic, then cubic backtracking, and the β = 0.9 condition that
// lengthens too short a step).
//
// The unknowns u are the reduced vector of a DofMap; the residual callback expands them
// (with prescribed values) to evaluate the model. KINSOL's linear solver is our own: the
// tangent callback adds into a zeroed matrix on the pattern given at construction, so
// assembly reuses the scatter maps and the factorisation its symbolic analysis. Symmetric
// tangents use SymmetricFactor's LDLᵀ (indefinite allowed: past a limit point the negative
// pivots are reported, not fatal), unsymmetric ones (follower loads) UnsymmetricFactor's LU.
// The header needs no SUNDIALS: it is linked privately by tyrelab_sparse.
//
// Failure (iteration limit, line search that cannot reduce the residual, stagnation, a
// non-finite residual, a singular tangent) is a NumericalError whose message carries the
// iteration history and KINSOL's return flag.
#include "tyrelab/numerics/sparse/SparseSymmetric.hpp"
#include "tyrelab/numerics/sparse/SparseUnsymmetric.hpp"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace tyrelab::numerics {

struct NewtonIteration {
    int iteration = 0;           // 0: the starting point
    double residual_norm = 0.0;  // ‖D_F F(u)‖₂ at the end of the iteration
    double step_norm = 0.0;      // ‖D_u λ δu‖₂ of the accepted step
    double step_length = 0.0;    // λ accepted by the line search (1: the full Newton step)
    int backtracks = 0;          // KINSOL's line-search trials after the first one, and non-finite trials
    int negative_pivots = 0;     // of a symmetric tangent: > 0 past a limit or bifurcation point
    // ‖F_k‖ / ‖F_{k−1}‖²: bounded (≈ ‖J⁻¹‖‖F''‖/2) under quadratic convergence, growing without
    // bound under linear convergence. NaN for iteration 0.
    double quadratic_ratio = std::numeric_limits<double>::quiet_NaN();
};

struct NewtonOptions {
    // Converged when ‖D_F F‖₂ <= tolerance = max(absolute_tolerance, relative_tolerance ·
    // ‖D_F F(u₀)‖₂). (KINSOL tests the max norm; it is resumed until this holds.)
    double absolute_tolerance = 1e-10;
    double relative_tolerance = 1e-10;
    int max_iterations = 25;
    // Stagnation (KINSOL's scaled step tolerance): a step with max_i |δu_i| / (1/D_u,i + |u_i|)
    // <= step_tolerance that leaves the residual above tolerance (usually a tolerance below
    // round-off) is a failure; so is a line search that cannot find a step that long.
    double step_tolerance = 1e-14;
    bool line_search = true;  // KIN_LINESEARCH; false: KIN_NONE, the full Newton step
    // Residual evaluations per iteration beyond the first before the line search is given up.
    int max_backtracks = 12;
    // Positive diagonal scalings D_F, D_u (empty: ones; KINSOL's fscale and uscale), to
    // balance forces against moments and displacements against rotations in the norms.
    Eigen::VectorXd residual_scale;
    Eigen::VectorXd unknown_scale;
    // Called after every iteration (and for the starting point), e.g. to log convergence.
    std::function<void(const NewtonIteration&)> on_iteration;
};

struct NewtonResult {
    Eigen::VectorXd u;
    int iterations = 0;
    double residual_norm = 0.0;
    std::vector<NewtonIteration> history;
};

// The history as a table, for logs and error messages.
std::string formatNewtonHistory(const std::vector<NewtonIteration>& history);

class NewtonSolver {
public:
    // r = F(u), sized by the callee. Non-finite entries at the first trial point of an
    // iteration halve the step (KINSOL's recoverable failure, up to 4 times); at a later
    // backtrack or after the fifth they are a failure.
    using Residual = std::function<void(const Eigen::VectorXd& u, Eigen::VectorXd& r)>;
    // Adds ∂F/∂u at u into k (zeroed before the call).
    using SymmetricTangent = std::function<void(const Eigen::VectorXd& u, SparseSymmetric& k)>;
    using UnsymmetricTangent = std::function<void(const Eigen::VectorXd& u, SparseUnsymmetric& k)>;

    NewtonSolver(std::shared_ptr<const SparsityPattern> pattern, Residual residual, SymmetricTangent tangent,
                 NewtonOptions options = {});
    NewtonSolver(std::shared_ptr<const SparsityPattern> pattern, Residual residual, UnsymmetricTangent tangent,
                 NewtonOptions options = {});
    ~NewtonSolver();
    NewtonSolver(NewtonSolver&&) noexcept;
    NewtonSolver& operator=(NewtonSolver&&) noexcept;

    const NewtonOptions& options() const { return options_; }
    NewtonOptions& options() { return options_; }

    // Solves from u0 (reduced unknowns). Throws NumericalError with the history on failure.
    NewtonResult solve(Eigen::VectorXd u0);

    struct Linear;  // the tangent and its factorisation, KINSOL's linear solver (implementation detail)

private:
    Residual residual_;
    NewtonOptions options_;
    std::unique_ptr<Linear> linear_;
};

}  // namespace tyrelab::numerics
