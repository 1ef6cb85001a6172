#pragma once
// Sparse LU factorisation of an unsymmetric matrix (tangents with the load stiffness of a
// follower pressure), with the interface of SymmetricFactor: symbolic analysis once per
// pattern, numeric factorisation per set of values, solves.
//
// Back end: UMFPACK (SuiteSparse, int64 interface), multifrontal LU with threshold partial
// pivoting and the ordering CHOLMOD chooses (AMD, or METIS on 3-D meshes); behind a pimpl, so
// callers and the installed headers never see it (docs/solvers.md, "Back ends").
#include "tyrelab/Errors.hpp"
#include "tyrelab/numerics/sparse/FactorStatistics.hpp"
#include "tyrelab/numerics/sparse/SparseUnsymmetric.hpp"

#include <Eigen/Core>

#include <memory>

namespace tyrelab::numerics {

class UnsymmetricFactor {
public:
    UnsymmetricFactor();
    ~UnsymmetricFactor();
    UnsymmetricFactor(UnsymmetricFactor&&) noexcept;
    UnsymmetricFactor& operator=(UnsymmetricFactor&&) noexcept;

    void analyse(const SparseUnsymmetric& a);
    // Throws NumericalError for a (structurally or numerically) singular matrix.
    void factorise(const SparseUnsymmetric& a);
    bool factorised() const;
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    const FactorStatistics& statistics() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace tyrelab::numerics
