// Sparse Cholesky (CHOLMOD supernodal LLT; UMFPACK's diagonal-pivot LDLT for indefinite matrices) and LU:
// solves against dense Eigen factorisations, definiteness and singularity reported by column
// and model dof, shifts K − σM, inertia, pattern reuse.
#include <doctest/doctest.h>

#include "SparseTestSupport.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/numerics/sparse/SymmetricFactor.hpp"
#include "tyrelab/numerics/sparse/UnsymmetricFactor.hpp"

#include <random>
#include <string>

using namespace tyrelab;
using namespace tyrelab::numerics;
using namespace tyrelab::test;

namespace {

// A = B Bᵀ + I with B sparse random: symmetric positive definite, with a random pattern.
SparseSymmetric randomSpd(int n, int perColumn, std::uint64_t seed)
{
    std::mt19937_64 random(seed);
    std::uniform_int_distribution<int> row(0, n - 1);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    Eigen::SparseMatrix<double> b(n, n);
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < perColumn; ++k) t.emplace_back(row(random), j, value(random));
    b.setFromTriplets(t.begin(), t.end());
    Eigen::SparseMatrix<double> a = b * b.transpose();
    std::vector<Eigen::Triplet<double>> upper;
    for (int j = 0; j < n; ++j) {
        upper.emplace_back(j, j, 1.0);
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it)
            if (it.row() <= j) upper.emplace_back(static_cast<int>(it.row()), j, it.value());
    }
    return SparseSymmetric::fromTriplets(n, upper);
}

}  // namespace

TEST_CASE("Cholesky solves a random sparse SPD system as dense Cholesky does, to 1e-12")
{
    const int n = 300;
    const SparseSymmetric a = randomSpd(n, 3, 7);
    const Eigen::MatrixXd dense = a.toDense();
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0).array().sin();
    SymmetricFactor factor;
    factor.factorise(a);
    const Eigen::VectorXd x = factor.solve(b);
    const Eigen::VectorXd reference = dense.llt().solve(b);
    CHECK((x - reference).norm() <= 1e-12 * reference.norm());
    CHECK((a * x - b).norm() <= 1e-13 * b.norm());
    CHECK(factor.inertia().positive == n);
    CHECK(factor.inertia().negative == 0);
    const auto& s = factor.statistics();
    CHECK(s.size == n);
    CHECK(s.factor_nonzeros >= a.pattern().nonZeros());
    CHECK(s.factor_bytes > 0);
    CHECK(s.method.find("CHOLMOD supernodal LLT") != std::string::npos);
    // Several right-hand sides at once.
    Eigen::MatrixXd bb(n, 2);
    bb << b, 2.0 * b;
    CHECK((factor.solveMany(bb).col(1) - 2.0 * reference).norm() <= 1e-12 * reference.norm());
}

TEST_CASE("new values on the same pattern: one analysis, a factorisation each")
{
    AssembledModel bar = assembleBar(50, 1.0, 1.0, 1.0, 1.0, [] {
        std::vector<bool> f(51, false);
        f[0] = true;
        return f;
    }());
    SymmetricFactor factor;
    factor.factorise(bar.k);
    const Eigen::VectorXd load = Eigen::VectorXd::Ones(50);
    const Eigen::VectorXd x1 = factor.solve(load);
    for (double& v : bar.k.values()) v *= 2.0;
    factor.factorise(bar.k);
    CHECK((factor.solve(load) - 0.5 * x1).norm() <= 1e-12 * x1.norm());
    CHECK(factor.statistics().analyses == 1);
    CHECK(factor.statistics().factorisations == 2);
    // Cantilever bar (EA = 1, L = 1) under a unit load per node: tip displacement Σ.
    // u(x) exactly at the nodes for distributed nodal loads: u_n = Σ_i x_i · 1 = ...
    const double h = 1.0 / 50;
    double tip = 0.0;
    for (int i = 1; i <= 50; ++i) tip += i * h;  // each nodal load P_i at x_i stretches [0, x_i]
    CHECK(x1[49] == doctest::Approx(tip).epsilon(1e-12));
}

TEST_CASE("not positive definite: reported at the column and model dof where the pivot fails")
{
    // Diagonal blocks: the block of dof 5 (column 3 after fixing dofs 1 and 2) is negative.
    std::vector<bool> fixed(8, false);
    fixed[1] = fixed[2] = true;
    auto dofs = std::make_shared<const DofMap>(DofMap::eliminating(fixed));
    ElementDofs c;
    for (int d = 0; d < 8; ++d) c.add({d});
    auto pattern = std::make_shared<const SparsityPattern>(c, dofs, SparsityPattern::Storage::Upper);
    SparseSymmetric a(pattern);
    for (int d = 0; d < 8; ++d) a.addElement(d, Eigen::Matrix<double, 1, 1>(d == 5 ? -2.0 : 1.0 + d));
    SymmetricFactor factor;
    try {
        factor.factorise(a);
        FAIL("expected a FactorisationError");
    } catch (const FactorisationError& e) {
        CHECK(e.column() == 3);
        CHECK(e.dof() == 5);
        CHECK(e.pivot() == -2.0);
        CHECK(std::string(e.what()).find("not positive definite at column 3 (model dof 5)") != std::string::npos);
    }
    CHECK_FALSE(factor.factorised());
    CHECK_THROWS_AS(factor.solve(Eigen::VectorXd::Ones(6)), NumericalError);
    // Indefinite allowed: the inertia counts the negative pivot.
    factor.setOptions({.require_positive_definite = false});
    factor.factorise(a);
    CHECK(factor.inertia().negative == 1);
    CHECK(factor.inertia().positive == 5);
    CHECK(factor.solve(Eigen::VectorXd::Ones(6))[3] == doctest::Approx(-0.5));
    CHECK(factor.statistics().method.find("LDLT") != std::string::npos);
    // Definite values on the same pattern go back to the supernodal LLT.
    a.values()[static_cast<std::size_t>(pattern->position(3, 3))] = 2.0;
    factor.factorise(a);
    CHECK(factor.inertia().negative == 0);
    CHECK(factor.statistics().method.find("supernodal LLT") != std::string::npos);
    CHECK(factor.solve(Eigen::VectorXd::Ones(6))[3] == doctest::Approx(0.5));
    CHECK(factor.statistics().analyses == 1);

    // Indefinite through elimination, not on the diagonal: [[1, 2], [2, 1]].
    // The supernodal LLT stops at the second pivot; the reported one is its Schur complement
    // 1 − 2·2/1 = −3, whichever of the two is eliminated first.
    const std::vector<Eigen::Triplet<double>> t{{0, 0, 1.0}, {0, 1, 2.0}, {1, 1, 1.0}};
    SymmetricFactor strict;
    try {
        strict.factorise(SparseSymmetric::fromTriplets(2, t));
        FAIL("expected a FactorisationError");
    } catch (const FactorisationError& e) {
        CHECK(e.pivot() == doctest::Approx(-3.0).epsilon(1e-14));
    }
}

TEST_CASE("the failing column is reported in the matrix's numbering, not in the fill-reducing ordering")
{
    // A hub dof 0 coupled to all others (the ordering moves it last) and 2 × 2 blocks, one of
    // them indefinite: [[1, 2], [2, 1]] at dofs 21, 22. Its second pivot fails, whichever of the
    // two the ordering takes first.
    const int n = 41;
    std::vector<Eigen::Triplet<double>> t{{0, 0, 100.0}};
    for (int d = 1; d < n; ++d) t.emplace_back(0, d, 0.01);
    for (int d = 1; d + 1 < n; d += 2) {
        const bool indefinite = d == 21;
        t.emplace_back(d, d, indefinite ? 1.0 : 4.0);
        t.emplace_back(d, d + 1, indefinite ? 2.0 : 1.0);
        t.emplace_back(d + 1, d + 1, indefinite ? 1.0 : 4.0);
    }
    const SparseSymmetric a = SparseSymmetric::fromTriplets(n, t);
    SymmetricFactor factor;
    try {
        factor.factorise(a);
        FAIL("expected a FactorisationError");
    } catch (const FactorisationError& e) {
        CHECK((e.column() == 21 || e.column() == 22));
        CHECK(e.dof() == e.column());
        CHECK(e.pivot() < 0.0);
    }
}

TEST_CASE("a free rigid-body mode is a singular matrix, named as such")
{
    const AssembledModel bar = assembleBar(30, 1.0, 1.0, 1.0, 1.0, std::vector<bool>(31, false));
    SymmetricFactor factor({.require_positive_definite = false});
    try {
        factor.factorise(bar.k);
        FAIL("expected a FactorisationError");
    } catch (const FactorisationError& e) {
        CHECK(std::string(e.what()).find("singular matrix at column") != std::string::npos);
        CHECK(std::string(e.what()).find("rigid-body mode") != std::string::npos);
    }
}

TEST_CASE("an indefinite matrix with a zero pivot is singular for the LDLT without pivoting")
{
    // [[0, 1, 0], [1, 0, 0], [0, 0, 1]]: eigenvalues -1, 1, 1 (not singular), but every
    // symmetric elimination order meets a zero pivot first in the 2 x 2 block; UMFPACK has to
    // leave the diagonal there, and the inertia of an LDLT without pivoting does not exist.
    const std::vector<Eigen::Triplet<double>> t{{0, 0, 0.0}, {0, 1, 1.0}, {1, 1, 0.0}, {2, 2, 1.0}};
    SymmetricFactor factor({.require_positive_definite = false, .expect_indefinite = true});
    try {
        factor.factorise(SparseSymmetric::fromTriplets(3, t));
        FAIL("expected a FactorisationError");
    } catch (const FactorisationError& e) {
        CHECK(std::string(e.what()).find("singular matrix at column") != std::string::npos);
        CHECK(e.column() <= 1);
    }
    CHECK(factor.statistics().factorisations == 1);  // the failed attempt is counted
    // Shifted by 1/2 on the diagonal it factorises: eigenvalues -1/2, 3/2, 3/2.
    const std::vector<Eigen::Triplet<double>> shifted{{0, 0, 0.5}, {0, 1, 1.0}, {1, 1, 0.5}, {2, 2, 1.5}};
    factor.factorise(SparseSymmetric::fromTriplets(3, shifted));
    CHECK(factor.statistics().factorisations == 2);
    CHECK(factor.inertia().negative == 1);
    CHECK(factor.inertia().positive == 2);
    CHECK(factor.solve(Eigen::Vector3d(1.5, 1.5, 1.5)).isApprox(Eigen::Vector3d(1.0, 1.0, 1.0), 1e-12));
}

TEST_CASE("K − σM: solves against dense, inertia = eigenvalues below σ (Sturm count)")
{
    const int n = 40;
    std::vector<bool> fixed(n + 1, false);
    fixed[0] = fixed[n] = true;
    const AssembledModel bar = assembleBar(n, 1.0, 1.0, 1.0, 1.0, fixed);
    // σ between the 5th and 6th closed-form eigenvalues.
    const double sigma = 0.5 * (barEigenvalue(5, n, 1.0, 1.0, 1.0) + barEigenvalue(6, n, 1.0, 1.0, 1.0));
    SymmetricFactor factor({.require_positive_definite = false});
    factor.factoriseShifted(bar.k, sigma, bar.m);
    CHECK(factor.inertia().negative == 5);
    CHECK(factor.inertia().positive == n - 1 - 5);
    const Eigen::MatrixXd shifted = bar.k.toDense() - sigma * bar.m.toDense();
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n - 1, 0.0, 1.0);
    const Eigen::VectorXd reference = shifted.lu().solve(b);
    CHECK((factor.solve(b) - reference).norm() <= 1e-11 * reference.norm());
    // Positive definiteness required: the same shift fails.
    SymmetricFactor strict;
    CHECK_THROWS_AS(strict.factoriseShifted(bar.k, sigma, bar.m), FactorisationError);
    // K and M of different patterns cannot be combined.
    const AssembledModel other = assembleBar(n, 1.0, 1.0, 1.0, 1.0, fixed);
    CHECK_THROWS_AS(factor.factoriseShifted(bar.k, sigma, other.m), InputError);
}

TEST_CASE("LU solves a random unsymmetric system as dense LU does, and refuses a singular one")
{
    const int n = 200;
    std::mt19937_64 random(3);
    std::uniform_int_distribution<int> row(0, n - 1);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < n; ++j) {
        t.emplace_back(j, j, 4.0 + value(random));
        for (int k = 0; k < 3; ++k) t.emplace_back(row(random), j, value(random));
    }
    const SparseUnsymmetric a = SparseUnsymmetric::fromTriplets(n, t);
    UnsymmetricFactor lu;
    lu.factorise(a);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    const Eigen::VectorXd reference = a.toDense().partialPivLu().solve(b);
    CHECK((lu.solve(b) - reference).norm() <= 1e-12 * reference.norm());
    CHECK(lu.statistics().factor_nonzeros >= n);

    const std::vector<Eigen::Triplet<double>> singular{{0, 0, 1.0}, {1, 0, 1.0}, {0, 1, 2.0}, {1, 1, 2.0}, {2, 2, 1.0}};
    UnsymmetricFactor bad;
    CHECK_THROWS_AS(bad.factorise(SparseUnsymmetric::fromTriplets(3, singular)), NumericalError);
    CHECK(bad.statistics().factorisations == 1);
}
