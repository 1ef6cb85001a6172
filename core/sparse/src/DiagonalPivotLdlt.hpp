#pragma once
// LDLᵀ of a symmetric, possibly indefinite matrix by UMFPACK's multifrontal LU with the
// symmetric strategy and diagonal pivots only (docs/solvers.md, "Back ends"). With row and
// column permutations equal, P A Pᵀ = L U and U = D Lᵀ: the diagonal of U is D, whose signs are
// the inertia (Sylvester). That is the inertia path of SymmetricFactor (Sturm counts, tangents
// past a limit point). CHOLMOD 5.12 has only a simplicial (column-by-column) LDLᵀ, which on the
// 292 800-dof slab took 47.5 s against UMFPACK's dense fronts here.
//
// A diagonal pivot is taken whenever it is not exactly zero (pivot tolerance 0), which is an
// LDLᵀ without pivoting, as CHOLMOD's. Where UMFPACK had to pivot off the diagonal (a zero
// diagonal entry at that stage), the factor is not an LDLᵀ: factorise reports the step.
// Private to tyrelab_sparse.
#include "SuiteSparseSupport.hpp"

#include <umfpack.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tyrelab::numerics::detail {

class DiagonalPivotLdlt {
public:
    // The full (both triangles) pattern of an upper-triangle pattern, and where each of its
    // entries is in the upper-triangle value array.
    explicit DiagonalPivotLdlt(const SparsityPattern& upper);

    struct Outcome {
        bool diagonal = true;      // every pivot on the diagonal: d and order are an LDLᵀ's
        SuiteSparse_long step = 0;  // otherwise the first step that pivoted off it
    };
    // Factorises the matrix of these upper-triangle values. d[k] is the pivot of elimination
    // step k and order[k] the column eliminated at step k. Throws NumericalError when UMFPACK
    // fails (out of memory, a structurally singular matrix).
    Outcome factorise(std::span<const double> upperValues, std::vector<double>& d, std::vector<SuiteSparse_long>& order);
    // x = A⁻¹ b of the last factorisation, one column.
    void solve(const double* b, double* x) const;
    void release() { numeric_.reset(); }

    std::int64_t factorNonzeros() const;
    std::size_t factorBytes() const;
    std::string ordering() const { return umfpackOrderingName(info_[UMFPACK_ORDERING_USED]); }

private:
    void require(int status, const char* step) const;

    SuiteSparse_long n_;
    std::vector<SuiteSparse_long> starts_, rows_, fromUpper_;
    std::vector<double> values_;
    UmfpackSymbolic symbolic_;
    UmfpackNumeric numeric_;
    std::array<double, UMFPACK_CONTROL> control_{};
    mutable std::array<double, UMFPACK_INFO> info_{};
};

}  // namespace tyrelab::numerics::detail
