#pragma once
// Sparse Cholesky factorisation (LLᵀ, or LDLᵀ for an indefinite matrix) of a symmetric matrix:
// symbolic analysis (fill-reducing ordering, elimination tree) once per pattern, numeric
// factorisation per set of values, solves.
//
// One factorisation serves the three uses of the implicit and modal analyses:
//   * Newton tangents K (positive definite once the rigid-body modes are constrained);
//   * shift-invert eigen-solves with K − σM, positive definite for σ below the spectrum and
//     indefinite for a shift inside it (LDLᵀ needs no definiteness);
//   * Sturm-sequence counts: by Sylvester's law of inertia the number of negative pivots of
//     K − σM is the number of eigenvalues below σ, which proves that no mode was missed.
//
// Back end: SuiteSparse (int64 interfaces). Positive definite matrices take CHOLMOD's
// supernodal LLᵀ with the ordering CHOLMOD chooses (METIS nested dissection on 3-D meshes); a
// matrix allowed to be indefinite that is indefinite is factorised again as an LDLᵀ without
// pivoting, UMFPACK's multifrontal LU on diagonal pivots, whose D gives the inertia
// (docs/solvers.md, "Back ends", has the costs).
// statistics().method names the factor used. The back end stays behind a pimpl: callers and
// the installed headers never see CHOLMOD.
//
// Solves on one object are not thread-safe (CHOLMOD's workspace is per object).
#include "tyrelab/Errors.hpp"
#include "tyrelab/numerics/sparse/FactorStatistics.hpp"
#include "tyrelab/numerics/sparse/SparseSymmetric.hpp"

#include <Eigen/Core>

#include <memory>

namespace tyrelab::numerics {

struct FactorOptions {
    // A pivot <= 0 is a FactorisationError ("not positive definite at column k"). Off for
    // shifts inside the spectrum and for inertia counts.
    bool require_positive_definite = true;
    // Without require_positive_definite: go straight to the LDLᵀ, skipping the supernodal LLᵀ
    // that would stop at the first negative pivot (Sturm counts above the lowest eigenvalue,
    // which are indefinite by construction).
    bool expect_indefinite = false;
    // A pivot with |d_k| <= zero_pivot_tolerance · |a_kk| counts as zero: the matrix is
    // singular to working precision (a rigid-body mode left free, a mechanism) and solving
    // with it would return round-off; always a FactorisationError. Round-off pivots of a
    // singular FE matrix are ~1e-15 |a_kk|; ill-conditioned definite ones stay far above.
    double zero_pivot_tolerance = 1e-12;
};

// Counts of positive and negative pivots: the inertia of the matrix (a zero pivot is a
// FactorisationError, never counted).
struct Inertia {
    int positive = 0;
    int negative = 0;
};

// A failed factorisation, with the offending column for a report by node and direction.
class FactorisationError : public NumericalError {
public:
    FactorisationError(const std::string& message, int column, int dof, double pivot);
    ~FactorisationError() override;
    int column() const { return column_; }  // reduced numbering (the matrix's own)
    int dof() const { return dof_; }        // full numbering of the pattern's DofMap
    double pivot() const { return pivot_; }

private:
    int column_;
    int dof_;
    double pivot_;
};

class SymmetricFactor {
public:
    explicit SymmetricFactor(FactorOptions options = {});
    ~SymmetricFactor();
    SymmetricFactor(SymmetricFactor&&) noexcept;
    SymmetricFactor& operator=(SymmetricFactor&&) noexcept;

    const FactorOptions& options() const { return options_; }
    void setOptions(const FactorOptions& options) { options_ = options; }

    // Symbolic analysis of a's pattern. factorise() calls it when it meets a new pattern,
    // so calling it directly only moves the cost.
    void analyse(const SparseSymmetric& a);
    // Numeric factorisation of a. Throws FactorisationError (see FactorOptions).
    void factorise(const SparseSymmetric& a);
    // Numeric factorisation of K − σM; K and M on the same pattern object.
    void factoriseShifted(const SparseSymmetric& k, double sigma, const SparseSymmetric& m);

    bool factorised() const;
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    Eigen::MatrixXd solveMany(const Eigen::MatrixXd& b) const;  // one right-hand side per column
    // Inertia of the last factorised matrix.
    Inertia inertia() const;
    const FactorStatistics& statistics() const;

private:
    struct Impl;
    void solveInto(const double* b, int columns, double* x) const;
    FactorOptions options_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace tyrelab::numerics
