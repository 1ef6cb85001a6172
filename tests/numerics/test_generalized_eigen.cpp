// Shift-invert Lanczos for K φ = ω² M φ: the axial bar with consistent mass against its
// closed-form discrete spectrum and the continuum, rigid-body modes of free bodies (1 in 1-D,
// 6 in 3-D), M-orthonormality, shifts inside the spectrum, repeated eigenvalues and refusals.
#include <doctest/doctest.h>

#include "SparseTestSupport.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/numerics/sparse/GeneralizedEigen.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

using namespace tyrelab;
using namespace tyrelab::numerics;
using namespace tyrelab::test;

namespace {

std::vector<bool> fixedEnds(int elements)
{
    std::vector<bool> f(static_cast<std::size_t>(elements) + 1, false);
    f.front() = f.back() = true;
    return f;
}

double orthonormalityError(const EigenModes& modes, const SparseSymmetric& m)
{
    const Eigen::MatrixXd g = modes.vectors.transpose() * m.multiply(modes.vectors);
    return (g - Eigen::MatrixXd::Identity(g.rows(), g.cols())).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("fixed-fixed bar: the lowest modes equal the closed-form discrete eigenvalues")
{
    // ω_k² = (6/h²)(E/ρ)(1 − cos kπ/n)/(2 + cos kπ/n), from u_j = sin(jkπ/n) in the interior
    // node equation (EA/h)(−u_{j−1} + 2u_j − u_{j+1}) = ω²(ρAh/6)(u_{j−1} + 4u_j + u_{j+1}).
    const int n = 200;
    const double length = 2.0, youngs = 210e9, density = 7850.0;
    const AssembledModel bar = assembleBar(n, length, youngs, density, 1e-4, fixedEnds(n));
    const EigenModes modes = GeneralizedEigen({.modes = 12}).solve(bar.k, bar.m);
    REQUIRE(modes.eigenvalues.size() == 12);
    for (int k = 1; k <= 12; ++k) {
        const double exact = barEigenvalue(k, n, length, youngs, density);
        CHECK(modes.eigenvalues[k - 1] == doctest::Approx(exact).epsilon(1e-10));
        CHECK(modes.omega[k - 1] == doctest::Approx(std::sqrt(exact)).epsilon(1e-10));
        CHECK(modes.frequency_hz[k - 1] == doctest::Approx(std::sqrt(exact) / (2 * std::numbers::pi)).epsilon(1e-10));
    }
    CHECK(orthonormalityError(modes, bar.m) <= 1e-10);
    CHECK(modes.info.max_relative_residual <= 1e-10);
    CHECK(modes.info.sturm_count == 12);
    CHECK(modes.info.passes == 1);
    CHECK(modes.info.shift < 0.0);
    CHECK(modes.info.method.find("Lanczos") != std::string::npos);
    // Mode 1 is the half sine: same sign everywhere (normalised with its largest entry > 0).
    CHECK(modes.vectors.col(0).minCoeff() > 0.0);
}

TEST_CASE("bar frequencies converge to the continuum kπc/L from above, at O(h²)")
{
    // Consistent mass overestimates: ω_h = ω (1 + (kπh/L)²/24 + ...).
    const double length = 1.0, youngs = 70e9, density = 2700.0, c = std::sqrt(youngs / density);
    double previous = 0.0;
    for (int n : {20, 40, 80, 160}) {
        const AssembledModel bar = assembleBar(n, length, youngs, density, 1e-4, fixedEnds(n));
        const EigenModes modes = GeneralizedEigen({.modes = 3}).solve(bar.k, bar.m);
        const double continuum = 3 * std::numbers::pi * c / length;
        const double error = modes.omega[2] / continuum - 1.0;
        const double h = length / n;
        CHECK(error > 0.0);
        CHECK(error == doctest::Approx(std::pow(3 * std::numbers::pi * h / length, 2) / 24.0).epsilon(0.02));
        if (previous > 0.0) CHECK(previous / error == doctest::Approx(4.0).epsilon(0.02));
        previous = error;
    }
}

TEST_CASE("free-free bar: exactly one zero mode, the rest as in closed form, M-orthonormal")
{
    const int n = 120;
    const double length = 3.0, youngs = 1e7, density = 1100.0;
    const AssembledModel bar = assembleBar(n, length, youngs, density, 0.01, std::vector<bool>(n + 1, false));
    const EigenModes modes = GeneralizedEigen({.modes = 8}).solve(bar.k, bar.m);
    const double first = std::sqrt(barEigenvalue(1, n, length, youngs, density));
    CHECK(std::abs(modes.omega[0]) <= 1e-6 * first);
    int zeros = 0;
    for (Eigen::Index i = 0; i < modes.omega.size(); ++i) zeros += std::abs(modes.omega[i]) <= 1e-3 * first ? 1 : 0;
    CHECK(zeros == 1);
    for (int k = 1; k < 8; ++k)
        CHECK(modes.eigenvalues[k] == doctest::Approx(barEigenvalue(k, n, length, youngs, density)).epsilon(1e-10));
    CHECK(orthonormalityError(modes, bar.m) <= 1e-10);
    // The zero mode is the rigid translation: constant, with Φᵀ M Φ = 1 → value 1/√(ρAL).
    const double rigid = 1.0 / std::sqrt(density * 0.01 * length);
    CHECK((modes.vectors.col(0).array() - rigid).abs().maxCoeff() <= 1e-8 * rigid);
}

TEST_CASE("free 3-D elastic block: exactly six rigid-body modes, found despite their multiplicity")
{
    const int nx = 4, ny = 2, nz = 2;
    const int dofs = boxDofCount(nx, ny, nz);
    const AssembledModel box = assembleBox(nx, ny, nz, 0.1, 0.1, 0.1, 5e6, 0.3, 1200.0, std::vector<bool>(dofs, false));
    for (int block : {1, 3}) {
        CAPTURE(block);
        const EigenModes modes = GeneralizedEigen({.modes = 10, .block_size = block}).solve(box.k, box.m);
        const double flexible = modes.omega[6];
        CHECK(flexible > 0.0);
        for (int i = 0; i < 6; ++i) CHECK(std::abs(modes.omega[i]) <= 1e-5 * flexible);
        CHECK(modes.info.sturm_count == 10);
        CHECK(orthonormalityError(modes, box.m) <= 1e-10);
        // A Ritz pair with ‖Ay − θy‖_M <= τ|θ| (τ = 1e-10) has the backward error
        // ‖(K − λM)y‖ / ((‖K‖_F + |λ|‖M‖_F)‖y‖) <= τ √κ(M) ‖K − σM‖₂ / ‖K‖_F <= τ √κ(M).
        const Eigen::VectorXd mass = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(box.m.toDense()).eigenvalues();
        CHECK(modes.info.max_relative_residual <= 1e-10 * std::sqrt(mass.maxCoeff() / mass.minCoeff()));
        // The rigid modes span the three translations: a unit x translation lies in their span.
        Eigen::VectorXd tx = Eigen::VectorXd::Zero(dofs);
        for (int node = 0; node < dofs / 3; ++node) tx[3 * node] = 1.0;
        const Eigen::MatrixXd rigid = modes.vectors.leftCols(6);
        const Eigen::VectorXd projected = rigid * (rigid.transpose() * (box.m * tx));
        CHECK((projected - tx).norm() <= 1e-8 * tx.norm());
    }
}

TEST_CASE("repeated eigenvalues of a square membrane are all found, with single vectors and blocks")
{
    // 5-point Laplacian on a q × q grid (Dirichlet), M = h² I: λ_ij = (4/h²)(sin²(iπ/2(q+1)) + sin²(jπ/2(q+1))),
    // with λ_ij = λ_ji: pairs (1,2)/(2,1), (1,3)/(3,1), ...
    const int q = 30;
    const double h = 1.0 / (q + 1);
    std::vector<Eigen::Triplet<double>> k;
    const auto id = [&](int i, int j) { return i + q * j; };
    for (int j = 0; j < q; ++j)
        for (int i = 0; i < q; ++i) {
            k.emplace_back(id(i, j), id(i, j), 4.0);
            if (i + 1 < q) k.emplace_back(id(i, j), id(i + 1, j), -1.0);
            if (j + 1 < q) k.emplace_back(id(i, j), id(i, j + 1), -1.0);
        }
    const SparseSymmetric kk = SparseSymmetric::fromTriplets(q * q, k);
    SparseSymmetric mm(kk.sharedPattern());  // M on K's pattern, as K − σM needs
    for (int d = 0; d < q * q; ++d) mm.add(d, d, h * h);
    std::vector<double> exact;
    for (int i = 1; i <= 8; ++i)
        for (int j = 1; j <= 8; ++j) {
            const double si = std::sin(i * std::numbers::pi / (2 * (q + 1))), sj = std::sin(j * std::numbers::pi / (2 * (q + 1)));
            exact.push_back(4.0 / (h * h) * (si * si + sj * sj));
        }
    std::sort(exact.begin(), exact.end());
    for (int block : {1, 2}) {
        CAPTURE(block);
        const EigenModes modes = GeneralizedEigen({.modes = 9, .block_size = block}).solve(kk, mm);
        for (int i = 0; i < 9; ++i) CHECK(modes.eigenvalues[i] == doctest::Approx(exact[static_cast<std::size_t>(i)]).epsilon(1e-9));
        CHECK(orthonormalityError(modes, mm) <= 1e-10);
        // The 9th is one of the pair (1,4)/(4,1): the count covers both.
        CHECK(modes.info.sturm_count == 10);
    }
}

TEST_CASE("modes nearest a shift inside the spectrum")
{
    const int n = 150;
    const AssembledModel bar = assembleBar(n, 1.0, 1.0, 1.0, 1.0, fixedEnds(n));
    // Target between modes 40 and 41, nearer 40: the 4 nearest are 39, 40, 41, 42 (or 38).
    const double l40 = barEigenvalue(40, n, 1.0, 1.0, 1.0), l41 = barEigenvalue(41, n, 1.0, 1.0, 1.0);
    const double sigma = l40 + 0.3 * (l41 - l40);
    const EigenModes modes =
        GeneralizedEigen({.modes = 4, .target = EigenOptions::Target::NearestShift, .shift = sigma}).solve(bar.k, bar.m);
    std::vector<std::pair<double, int>> distance;
    for (int k = 1; k < n; ++k) distance.emplace_back(std::abs(barEigenvalue(k, n, 1.0, 1.0, 1.0) - sigma), k);
    std::sort(distance.begin(), distance.end());
    std::vector<int> nearest;
    for (int i = 0; i < 4; ++i) nearest.push_back(distance[static_cast<std::size_t>(i)].second);
    std::sort(nearest.begin(), nearest.end());
    for (int i = 0; i < 4; ++i)
        CHECK(modes.eigenvalues[i] == doctest::Approx(barEigenvalue(nearest[static_cast<std::size_t>(i)], n, 1.0, 1.0, 1.0)).epsilon(1e-10));
    CHECK(modes.info.shift == sigma);
    CHECK(modes.info.sturm_count == 4);
    CHECK(orthonormalityError(modes, bar.m) <= 1e-10);
}

TEST_CASE("small problems are solved densely with the same results")
{
    const int n = 12;
    const AssembledModel bar = assembleBar(n, 1.0, 1.0, 1.0, 1.0, fixedEnds(n));
    const EigenModes modes = GeneralizedEigen({.modes = 5}).solve(bar.k, bar.m);
    CHECK(modes.info.method.find("dense") != std::string::npos);
    for (int k = 1; k <= 5; ++k) CHECK(modes.eigenvalues[k - 1] == doctest::Approx(barEigenvalue(k, n, 1.0, 1.0, 1.0)).epsilon(1e-12));
    CHECK(orthonormalityError(modes, bar.m) <= 1e-12);
}

TEST_CASE("bad requests: N >= n, no shift to be near, a shift above the lowest mode, unrelated matrices")
{
    const int n = 60;
    const AssembledModel bar = assembleBar(n, 1.0, 1.0, 1.0, 1.0, fixedEnds(n));
    CHECK_THROWS_WITH_AS(GeneralizedEigen({.modes = n - 1}).solve(bar.k, bar.m), doctest::Contains("1 <= N < n = 59"), InputError);
    CHECK_THROWS_AS(GeneralizedEigen({.modes = 0}).solve(bar.k, bar.m), InputError);
    CHECK_THROWS_AS(GeneralizedEigen({.modes = 3, .target = EigenOptions::Target::NearestShift}).solve(bar.k, bar.m), InputError);
    CHECK_THROWS_WITH_AS(GeneralizedEigen({.modes = 3, .shift = 2.0 * barEigenvalue(1, n, 1.0, 1.0, 1.0)}).solve(bar.k, bar.m),
                         doctest::Contains("not below the lowest eigenvalue"), NumericalError);
    const AssembledModel other = assembleBar(n, 1.0, 1.0, 1.0, 1.0, fixedEnds(n));
    CHECK_THROWS_AS(GeneralizedEigen({.modes = 3}).solve(bar.k, other.m), InputError);
    CHECK_THROWS_WITH_AS(GeneralizedEigen({.modes = 20, .max_restarts = 0, .sturm_check = false}).solve(bar.k, bar.m),
                         doctest::Contains("converged"), NumericalError);
}

TEST_CASE("two identical uncoupled bars: the Sturm check recovers the copies a start vector cannot reach")
{
    // Every eigenvalue is double, with eigenvectors on one bar or the other. A start vector on
    // bar 1 only keeps the whole Krylov space there (K, M and the factor are block diagonal, so
    // bar 2 stays exactly zero): the first pass finds the modes of bar 1 only, the inertia
    // count says half are missing, and a second pass, orthogonal to them, finds bar 2's.
    const int n = 100;
    ElementDofs c;
    for (int e = 0; e < n; ++e) c.add({e, e + 1});
    for (int e = 0; e < n; ++e) c.add({n + 1 + e, n + 2 + e});
    std::vector<bool> fixed(2 * (n + 1), false);
    fixed[0] = fixed[n + 1] = true;
    auto pattern = std::make_shared<const SparsityPattern>(c, std::make_shared<const DofMap>(DofMap::eliminating(fixed)),
                                                           SparsityPattern::Storage::Upper);
    SparseSymmetric k(pattern), m(pattern);
    const double h = 1.0 / n;
    Eigen::Matrix2d ke, me;
    ke << 1 / h, -1 / h, -1 / h, 1 / h;
    me << h / 3, h / 6, h / 6, h / 3;
    for (int e = 0; e < 2 * n; ++e) {
        k.addElement(e, ke);
        m.addElement(e, me);
    }
    // Fixed-free bar: θ_j = (j − ½)π/n in the closed form.
    const auto exact = [&](int j) {
        const double theta = (j - 0.5) * std::numbers::pi / n;
        return 6.0 / (h * h) * (1 - std::cos(theta)) / (2 + std::cos(theta));
    };
    Eigen::VectorXd start = Eigen::VectorXd::Zero(2 * n);
    start.head(n).setOnes();  // reduced dofs 0..n−1 are bar 1
    const EigenModes checked = GeneralizedEigen({.modes = 6, .start_vector = start}).solve(k, m);
    for (int i = 0; i < 6; ++i) CHECK(checked.eigenvalues[i] == doctest::Approx(exact(1 + i / 2)).epsilon(1e-10));
    CHECK(checked.info.passes == 2);
    CHECK(checked.info.sturm_count == 6);
    CHECK(orthonormalityError(checked, m) <= 1e-10);
    // Without the check the copies are silently missing: modes 1, 2, 3, ... of bar 1 only.
    const EigenModes unchecked = GeneralizedEigen({.modes = 6, .sturm_check = false, .start_vector = start}).solve(k, m);
    CHECK(unchecked.eigenvalues[1] == doctest::Approx(exact(2)).epsilon(1e-10));
    CHECK(unchecked.vectors.bottomRows(n).cwiseAbs().maxCoeff() == 0.0);
    // A random start finds both copies in one pass here: round-off seeds the second quickly.
    CHECK(GeneralizedEigen({.modes = 6}).solve(k, m).info.passes == 1);
}
