// Our shift-invert Krylov–Schur Lanczos (GeneralizedEigen) against an independent eigensolver:
// Spectra's SymGEigsShiftSolver (implicitly restarted Lanczos in shift-invert mode) with a
// shift-invert operator on CHOLMOD directly, not through SymmetricFactor, on a clamped block of
// trilinear hexahedra (SparseTestSupport.hpp) whose three edge lengths differ, so that its
// eigenvalues are simple and mode shapes can be compared one by one.
#include <doctest/doctest.h>

#include "SparseTestSupport.hpp"

#include "tyrelab/numerics/sparse/GeneralizedEigen.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <cholmod.h>

#include <algorithm>
#include <numeric>
#include <vector>

using namespace tyrelab;
using namespace tyrelab::numerics;
using namespace tyrelab::test;

namespace {

// y = (K − σM)⁻¹ x by CHOLMOD's simplicial LDLᵀ, which serves shifts inside the spectrum too.
class CholmodShiftInvert {
public:
    using Scalar = double;

    CholmodShiftInvert(const SparseSymmetric& k, const SparseSymmetric& m)
        : k_(k), m_(m), values_(k.values().size()),
          starts_(k.pattern().columnStarts().begin(), k.pattern().columnStarts().end()),
          rows_(k.pattern().rowIndices().begin(), k.pattern().rowIndices().end())
    {
        cholmod_l_start(&common_);
        common_.supernodal = CHOLMOD_SIMPLICIAL;
        a_.nrow = a_.ncol = static_cast<std::size_t>(k.size());
        a_.nzmax = values_.size();
        a_.p = starts_.data();
        a_.i = rows_.data();
        a_.x = values_.data();
        a_.stype = 1;  // upper triangle
        a_.itype = CHOLMOD_LONG;
        a_.xtype = CHOLMOD_REAL;
        a_.dtype = CHOLMOD_DOUBLE;
        a_.sorted = a_.packed = 1;
        factor_ = cholmod_l_analyze(&a_, &common_);
    }
    ~CholmodShiftInvert()
    {
        cholmod_l_free_factor(&factor_, &common_);
        cholmod_l_finish(&common_);
    }
    CholmodShiftInvert(const CholmodShiftInvert&) = delete;
    CholmodShiftInvert& operator=(const CholmodShiftInvert&) = delete;

    Eigen::Index rows() const { return k_.size(); }
    Eigen::Index cols() const { return k_.size(); }
    void set_shift(double sigma)
    {
        for (std::size_t e = 0; e < values_.size(); ++e) values_[e] = k_.values()[e] - sigma * m_.values()[e];
        cholmod_l_factorize(&a_, factor_, &common_);
        REQUIRE(common_.status == CHOLMOD_OK);
    }
    void perform_op(const double* x, double* y)
    {
        cholmod_dense b{};
        b.nrow = b.d = static_cast<std::size_t>(k_.size());
        b.ncol = 1;
        b.nzmax = b.nrow;
        b.x = const_cast<double*>(x);
        b.xtype = CHOLMOD_REAL;
        b.dtype = CHOLMOD_DOUBLE;
        cholmod_dense* solution = cholmod_l_solve(CHOLMOD_A, factor_, &b, &common_);
        std::copy_n(static_cast<const double*>(solution->x), k_.size(), y);
        cholmod_l_free_dense(&solution, &common_);
    }

private:
    const SparseSymmetric& k_;
    const SparseSymmetric& m_;
    std::vector<double> values_;
    std::vector<SuiteSparse_long> starts_;
    std::vector<SuiteSparse_long> rows_;
    cholmod_common common_{};
    cholmod_sparse a_{};
    cholmod_factor* factor_ = nullptr;
};

struct Spectrum {
    Eigen::VectorXd lambda;  // ascending
    Eigen::MatrixXd phi;     // M-orthonormal
};

// The `count` eigenpairs nearest σ by Spectra, sorted by ascending λ.
Spectrum spectraNearest(const SparseSymmetric& k, const SparseSymmetric& m, int count, double sigma)
{
    CholmodShiftInvert op(k, m);
    const Eigen::SparseMatrix<double> mUpper = m.csc();
    Spectra::SparseSymMatProd<double, Eigen::Upper> mass(mUpper);
    Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double, Eigen::Upper>, Spectra::GEigsMode::ShiftInvert>
        eigs(op, mass, count, 3 * count, sigma);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
    REQUIRE(eigs.info() == Spectra::CompInfo::Successful);
    const Eigen::VectorXd lambda = eigs.eigenvalues();
    const Eigen::MatrixXd phi = eigs.eigenvectors();
    std::vector<Eigen::Index> order(static_cast<std::size_t>(lambda.size()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return lambda[a] < lambda[b]; });
    Spectrum s{Eigen::VectorXd(lambda.size()), Eigen::MatrixXd(phi.rows(), phi.cols())};
    for (std::size_t i = 0; i < order.size(); ++i) {
        s.lambda[static_cast<Eigen::Index>(i)] = lambda[order[i]];
        s.phi.col(static_cast<Eigen::Index>(i)) = phi.col(order[i]);
    }
    return s;
}

// Same eigenvalues to 1e-10, and the same simple mode shapes (|φᵀMψ| = 1 for M-unit vectors).
void requireSameModes(const EigenModes& ours, const Spectrum& theirs, const SparseSymmetric& m)
{
    REQUIRE(ours.eigenvalues.size() == theirs.lambda.size());
    for (Eigen::Index i = 0; i < theirs.lambda.size(); ++i) {
        CAPTURE(i);
        CHECK(ours.eigenvalues[i] == doctest::Approx(theirs.lambda[i]).epsilon(1e-10));
        if (i + 1 < theirs.lambda.size()) CHECK(theirs.lambda[i + 1] > theirs.lambda[i] * (1.0 + 1e-6));  // simple
        const double overlap = std::abs(ours.vectors.col(i).dot(m * theirs.phi.col(i)));
        CHECK(overlap == doctest::Approx(1.0).epsilon(1e-8));
    }
}

AssembledModel clampedBlock()
{
    const int nx = 12, ny = 4, nz = 3;
    std::vector<bool> fixed(static_cast<std::size_t>(boxDofCount(nx, ny, nz)), false);
    for (int l = 0; l <= nz; ++l)
        for (int j = 0; j <= ny; ++j)
            for (int d = 0; d < 3; ++d) fixed[static_cast<std::size_t>(3 * (nx + 1) * (j + (ny + 1) * l) + d)] = true;
    return assembleBox(nx, ny, nz, 0.05, 0.04, 0.03, 5e6, 0.45, 1100.0, fixed);
}

}  // namespace

TEST_CASE("Spectra cross-check: the lowest modes of a clamped hex8 block")
{
    const AssembledModel block = clampedBlock();
    const int count = 12;
    const EigenModes ours = GeneralizedEigen({.modes = count}).solve(block.k, block.m);
    // K is positive definite (clamped): σ = 0 lies below the spectrum.
    requireSameModes(ours, spectraNearest(block.k, block.m, count, 0.0), block.m);
    CHECK(ours.info.sturm_count == count);
}

TEST_CASE("Spectra cross-check: the modes nearest a shift inside the spectrum of a clamped hex8 block")
{
    const AssembledModel block = clampedBlock();
    const Spectrum lowest = spectraNearest(block.k, block.m, 12, 0.0);
    // σ between the 6th and 7th eigenvalues: K − σM is indefinite, with 6 negative pivots.
    const double sigma = 0.5 * (lowest.lambda[5] + lowest.lambda[6]);
    const int count = 6;
    const EigenModes ours =
        GeneralizedEigen({.modes = count, .target = EigenOptions::Target::NearestShift, .shift = sigma}).solve(block.k, block.m);
    requireSameModes(ours, spectraNearest(block.k, block.m, count, sigma), block.m);
}
