// Newton with line search (SUNDIALS KINSOL) on sparse tangents: a chain of nonlinear springs
// with a closed-form equilibrium, quadratic convergence (and the linear convergence of a wrong
// tangent), the line search at work (Armijo and KINSOL's β condition, checked on closed-form
// residuals), a non-finite trial residual, prescribed displacements through a DofMap, an
// unsymmetric tangent, and the failures an analysis must report.
#include <doctest/doctest.h>

#include "SparseTestSupport.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/numerics/sparse/NewtonSolver.hpp"
#include "tyrelab/numerics/sparse/SparseUnsymmetric.hpp"

#include <cmath>
#include <limits>

using namespace tyrelab;
using namespace tyrelab::numerics;
using namespace tyrelab::test;

namespace {

// n springs in series, node 0 fixed, a load P at node n; spring force f(e) = k e + c e³
// (c < 0 softens). Every spring carries P, so all strains solve k e + c e³ = P: u_j = j e.
// Beyond the strain `limit` the force is NaN (a law outside its domain).
struct SpringChain {
    int springs = 10;
    double k = 1.0;
    double c = 1.0;
    double load = 2.0;
    double limit = std::numeric_limits<double>::infinity();
    std::shared_ptr<const DofMap> dofs;
    std::shared_ptr<const SparsityPattern> pattern;
    Eigen::VectorXd prescribed;  // full vector: values of the fixed dofs

    explicit SpringChain(int n, std::vector<bool> fixed = {}) : springs(n)
    {
        if (fixed.empty()) {
            fixed.assign(static_cast<std::size_t>(n) + 1, false);
            fixed[0] = true;
        }
        dofs = std::make_shared<const DofMap>(DofMap::eliminating(fixed));
        pattern = std::make_shared<const SparsityPattern>(barConnectivity(n), dofs, SparsityPattern::Storage::Upper);
        prescribed = Eigen::VectorXd::Zero(n + 1);
    }
    double force(double e) const { return std::abs(e) > limit ? std::nan("") : k * e + c * e * e * e; }
    double stiffness(double e) const { return k + 3.0 * c * e * e; }

    void residual(const Eigen::VectorXd& q, Eigen::VectorXd& r) const
    {
        const Eigen::VectorXd u = dofs->expand(q, prescribed);
        Eigen::VectorXd full = Eigen::VectorXd::Zero(springs + 1);
        for (int e = 0; e < springs; ++e) {
            const double f = force(u[e + 1] - u[e]);
            full[e] -= f;
            full[e + 1] += f;
        }
        full[springs] -= load;
        r = dofs->restrict(full);
    }
    void tangent(const Eigen::VectorXd& q, SparseSymmetric& t) const
    {
        const Eigen::VectorXd u = dofs->expand(q, prescribed);
        for (int e = 0; e < springs; ++e) {
            const double s = stiffness(u[e + 1] - u[e]);
            Eigen::Matrix2d ke;
            ke << s, -s, -s, s;
            t.addElement(e, ke);
        }
    }
    NewtonSolver solver(NewtonOptions options = {}) const
    {
        return NewtonSolver(
            pattern, [this](const Eigen::VectorXd& q, Eigen::VectorXd& r) { residual(q, r); },
            NewtonSolver::SymmetricTangent([this](const Eigen::VectorXd& q, SparseSymmetric& t) { tangent(q, t); }),
            std::move(options));
    }
};

}  // namespace

TEST_CASE("hardening spring chain: the closed-form equilibrium, with quadratic convergence")
{
    SpringChain chain(40);  // k = c = 1, P = 2: e³ + e − 2 = 0, e = 1
    std::vector<NewtonIteration> logged;
    NewtonOptions options;
    options.on_iteration = [&](const NewtonIteration& h) { logged.push_back(h); };
    const NewtonResult result = chain.solver(options).solve(Eigen::VectorXd::Zero(40));
    for (int j = 1; j <= 40; ++j) CHECK(result.u[j - 1] == doctest::Approx(j * 1.0).epsilon(1e-12));
    CHECK(result.residual_norm <= 1e-10 * 2.0);
    REQUIRE(logged.size() == result.history.size());
    CHECK(logged.front().iteration == 0);
    CHECK(logged.front().residual_norm == doctest::Approx(2.0));
    CHECK(result.iterations <= 10);
    // Quadratic convergence: once in the basin (r < 0.1 r₀) r_k / r_{k−1}² stays bounded
    // (here ≈ 0.18) until r reaches round-off (~1e-14 for forces of order 1).
    int quadratic = 0;
    for (std::size_t i = 1; i < result.history.size(); ++i) {
        const auto& h = result.history[i];
        CHECK(h.negative_pivots == 0);
        if (result.history[i - 1].residual_norm < 0.2 && h.residual_norm > 1e-12) {
            CHECK(h.quadratic_ratio < 0.5);
            ++quadratic;
        }
    }
    CHECK(quadratic >= 2);
    MESSAGE(formatNewtonHistory(result.history));
}

TEST_CASE("a tangent that is not the derivative converges only linearly (the ratio grows)")
{
    SpringChain chain(10);
    // The initial stiffness k in place of k + 3ce²: a modified Newton.
    NewtonSolver solver(
        chain.pattern, [&](const Eigen::VectorXd& q, Eigen::VectorXd& r) { chain.residual(q, r); },
        NewtonSolver::SymmetricTangent([&](const Eigen::VectorXd&, SparseSymmetric& t) {
            Eigen::Matrix2d ke;
            ke << 4.0, -4.0, -4.0, 4.0;  // k + 3c at e = 1: right at the solution only
            for (int e = 0; e < 10; ++e) t.addElement(e, ke * 1.3);
        }),
        NewtonOptions{.max_iterations = 200});
    const NewtonResult result = solver.solve(Eigen::VectorXd::Zero(10));
    CHECK(result.u[9] == doctest::Approx(10.0).epsilon(1e-9));
    CHECK(result.iterations > 12);
    CHECK(result.history.back().quadratic_ratio > 1e3);
}

TEST_CASE("the line search shortens an overshooting Newton step")
{
    SpringChain chain(8);
    chain.load = 1000.0;  // e³ + e = 1000: e ≈ 9.96667; the first full step gives e = 1000
    const NewtonResult result = chain.solver().solve(Eigen::VectorXd::Zero(8));
    double e = 10.0;
    for (int i = 0; i < 60; ++i) e -= (e * e * e + e - 1000.0) / (3 * e * e + 1);
    // Converged to 1e-10 of the load: r <= 1e-7 over a stiffness 3e² + 1 ≈ 300 moves e by < 1e-9.
    CHECK(result.u[7] == doctest::Approx(8 * e).epsilon(1e-10));
    int backtracks = 0;
    for (const auto& h : result.history) backtracks += h.backtracks;
    CHECK(backtracks > 0);
    CHECK(result.history[1].step_length < 1.0);
    // Without the line search the full steps still get there here, but take more iterations.
    NewtonOptions plain;
    plain.line_search = false;
    plain.max_iterations = 100;
    const NewtonResult full = chain.solver(plain).solve(Eigen::VectorXd::Zero(8));
    CHECK(full.u[7] == doctest::Approx(8 * e).epsilon(1e-12));
}

TEST_CASE("KINSOL's line search: a step that satisfies Armijo but is too short is lengthened (beta condition)")
{
    // One spring, e³ + e = P from e = 0: the Newton step is p = P, F(λP) = (λP)³ + λP − P in
    // closed form, f(λ) = ½F², f(0) = ½P² and f'(0) = −P². For P = 1.5 the full step fails
    // the Armijo condition f(λ) <= f(0) + α λ f'(0) (α = 1e-4) and the quadratic backtrack
    // λ_q = 1/(P⁴ + 1) ≈ 0.165 meets it but decreases f by more than β = 0.9 of the linear
    // model: KINSOL (Dennis and Schnabel, algorithm A6.3.1mod) then lengthens the step until
    // f(λ) >= f(0) + β λ f'(0) too. A pure backtracking search would stop at λ_q.
    SpringChain chain(1);
    const double P = 1.5;
    chain.load = P;
    const NewtonResult result = chain.solver().solve(Eigen::VectorXd::Zero(1));
    const double lambda = result.history.at(1).step_length;
    const auto f = [&](double l) { return 0.5 * std::pow(std::pow(l * P, 3) + l * P - P, 2); };
    const double f0 = f(0.0), slope = -P * P;
    MESSAGE(formatNewtonHistory(result.history));
    CHECK(f(1.0) > f0 + 1e-4 * slope);  // the full step is rejected ...
    CHECK(lambda < 1.0);
    CHECK(f(lambda) <= f0 + 1e-4 * lambda * slope);  // ... the accepted one meets Armijo
    CHECK(f(lambda) >= f0 + 0.9 * lambda * slope);   // and the beta condition
    const double quadratic = 1.0 / (std::pow(P, 4) + 1.0);
    CHECK(f(quadratic) < f0 + 0.9 * quadratic * slope);  // which the backtrack alone violates
    CHECK(lambda > quadratic);
    CHECK(result.history.at(1).backtracks >= 2);  // the backtrack and the lengthening
    CHECK(result.history.at(1).residual_norm == doctest::Approx(std::sqrt(2.0 * f(lambda))).epsilon(1e-12));
    double e = 1.0;
    for (int i = 0; i < 60; ++i) e -= (e * e * e + e - P) / (3 * e * e + 1);
    CHECK(result.u[0] == doctest::Approx(e).epsilon(1e-12));
}

TEST_CASE("a residual that is not finite at the full step: the step is halved until it is")
{
    // e³ + e = 20 (e ≈ 2.59) with the law undefined beyond e = 3: from e = 0 the Newton step
    // reaches e = 20, and 10 and 5 are outside too; KINSOL's recoverable-failure halving stops
    // at e = 2.5, i.e. λ = 1/8, with three non-finite trials rejected.
    SpringChain chain(4);
    chain.load = 20.0;
    chain.limit = 3.0;
    const NewtonResult result = chain.solver().solve(Eigen::VectorXd::Zero(4));
    MESSAGE(formatNewtonHistory(result.history));
    CHECK(result.history.at(1).step_length == doctest::Approx(0.125).epsilon(1e-12));
    CHECK(result.history.at(1).backtracks >= 3);
    double e = 2.5;
    for (int i = 0; i < 60; ++i) e -= (e * e * e + e - 20.0) / (3 * e * e + 1);
    CHECK(result.u[3] == doctest::Approx(4 * e).epsilon(1e-10));  // r <= 1e-9 over a stiffness of 21
    // Without a finite point within four halvings (e = 100 from the start), it is a failure.
    chain.load = 100.0;
    CHECK_THROWS_WITH_AS(chain.solver().solve(Eigen::VectorXd::Zero(4)), doctest::Contains("iteration 1: the residual is not finite"),
                         NumericalError);
}

TEST_CASE("convergence is decided on the 2-norm: the solve stops at the first iterate that meets it")
{
    // Independent equations u_i + u_i³ = b_i with b_i from 1 to 3: each converges at its own
    // pace, so the residual is spread and its max norm is below its 2-norm. With the tolerance
    // between the two norms of iterate 2, KINSOL's max-norm test alone would stop there; the
    // solve must go on to iterate 3.
    const int n = 50;
    auto dofs = std::make_shared<const DofMap>(DofMap::unconstrained(n));
    auto pattern = std::make_shared<const SparsityPattern>(barConnectivity(n - 1), dofs, SparsityPattern::Storage::Full);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 3.0);
    Eigen::VectorXd last;
    std::vector<double> maxNorms;
    const auto solve = [&](double tolerance) {
        NewtonOptions options{.absolute_tolerance = tolerance, .relative_tolerance = 0.0};
        // Called when the next iteration starts: the last residual evaluated is the accepted one.
        options.on_iteration = [&](const NewtonIteration&) { maxNorms.push_back(last.lpNorm<Eigen::Infinity>()); };
        return NewtonSolver(
                   pattern,
                   [&](const Eigen::VectorXd& u, Eigen::VectorXd& r) {
                       r = u + u.array().cube().matrix() - b;
                       last = r;
                   },
                   NewtonSolver::UnsymmetricTangent([&](const Eigen::VectorXd& u, SparseUnsymmetric& t) {
                       for (int i = 0; i < n; ++i) t.add(i, i, 1.0 + 3.0 * u[i] * u[i]);
                   }),
                   options)
            .solve(Eigen::VectorXd::Zero(n));
    };
    const NewtonResult free = solve(1e-12);
    REQUIRE(free.iterations >= 4);
    const double two = free.history[2].residual_norm, max = maxNorms[2];
    REQUIRE(max < 0.5 * two);
    const double tolerance = 0.5 * (max + two);
    const NewtonResult result = solve(tolerance);
    CHECK(result.iterations == 3);
    CHECK(result.residual_norm <= tolerance);
    CHECK(result.history[2].residual_norm > tolerance);
    CHECK(result.residual_norm == doctest::Approx(free.history[3].residual_norm).epsilon(1e-12));
}

TEST_CASE("prescribed displacement through the dof map: the residual sees the full vector")
{
    std::vector<bool> fixed(13, false);
    fixed[0] = fixed[12] = true;
    SpringChain chain(12, fixed);
    chain.load = 0.0;
    chain.prescribed[12] = 3.0;  // stretch the chain to 3: every spring at e = 0.25
    const NewtonResult result = chain.solver({.absolute_tolerance = 1e-12, .relative_tolerance = 0.0}).solve(Eigen::VectorXd::Zero(11));
    const Eigen::VectorXd u = chain.dofs->expand(result.u, chain.prescribed);
    for (int j = 0; j <= 12; ++j) CHECK(u[j] == doctest::Approx(0.25 * j).epsilon(1e-10));
}

TEST_CASE("unsymmetric tangent: LU inside Newton finds the known root")
{
    // F(u) = A u + u³ − b with A unsymmetric tridiagonal, b chosen so that u* is the root.
    const int n = 30;
    ElementDofs c = barConnectivity(n - 1);
    auto dofs = std::make_shared<const DofMap>(DofMap::unconstrained(n));
    auto pattern = std::make_shared<const SparsityPattern>(c, dofs, SparsityPattern::Storage::Full);
    SparseUnsymmetric a(pattern);
    Eigen::Matrix2d e;
    e << 2.0, -1.0, -2.0, 2.0;
    for (int el = 0; el < n - 1; ++el) a.addElement(el, e);
    const Eigen::VectorXd exact = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const Eigen::VectorXd b = a * exact + exact.array().cube().matrix();
    NewtonSolver solver(
        pattern, [&](const Eigen::VectorXd& u, Eigen::VectorXd& r) { r = a * u + u.array().cube().matrix() - b; },
        NewtonSolver::UnsymmetricTangent([&](const Eigen::VectorXd& u, SparseUnsymmetric& t) {
            for (int el = 0; el < n - 1; ++el) t.addElement(el, e);
            for (int i = 0; i < n; ++i) t.add(i, i, 3.0 * u[i] * u[i]);
        }));
    const NewtonResult result = solver.solve(Eigen::VectorXd::Zero(n));
    CHECK((result.u - exact).norm() <= 1e-10 * exact.norm());
}

TEST_CASE("no equilibrium (softening chain beyond its limit load): NumericalError with the history")
{
    SpringChain chain(6);
    chain.c = -1.0;     // f = e − e³, largest force 2/(3√3) ≈ 0.385 at e = 1/√3
    chain.load = 0.5;   // beyond it
    try {
        chain.solver({.max_iterations = 15}).solve(Eigen::VectorXd::Zero(6));
        FAIL("expected a NumericalError");
    } catch (const NumericalError& e) {
        const std::string what = e.what();
        CHECK(what.find("Newton: ") == 0);
        CHECK(what.find("iteration   residual") != std::string::npos);
        CHECK(what.find("\n          0  ") != std::string::npos);
    }
    // A tolerance below round-off stagnates rather than running out of iterations silently.
    SpringChain tight(5);
    tight.load = 2.5;
    CHECK_THROWS_WITH_AS(tight.solver({.absolute_tolerance = 1e-300, .relative_tolerance = 0.0}).solve(Eigen::VectorXd::Zero(5)),
                         doctest::Contains("stagnated"), NumericalError);
    // A non-finite residual at the start and a wrong-sized start vector.
    SpringChain chain2(4);
    CHECK_THROWS_AS(chain2.solver().solve(Eigen::VectorXd::Constant(4, std::nan(""))), NumericalError);
    CHECK_THROWS_AS(chain2.solver().solve(Eigen::VectorXd::Zero(3)), InputError);
}

TEST_CASE("an unconstrained chain has a singular tangent: reported with the iteration")
{
    SpringChain chain(5, std::vector<bool>(6, false));
    CHECK_THROWS_WITH_AS(chain.solver().solve(Eigen::VectorXd::Zero(6)), doctest::Contains("iteration 1: the tangent cannot be factorised"),
                         NumericalError);
}
