#include "DiagonalPivotLdlt.hpp"

#include "tyrelab/Errors.hpp"

namespace tyrelab::numerics::detail {

DiagonalPivotLdlt::DiagonalPivotLdlt(const SparsityPattern& upper) : n_(upper.size())
{
    const auto starts = upper.columnStarts();
    const auto rows = upper.rowIndices();
    // Column c of the full matrix: the upper triangle's column c (rows <= c), then the rows
    // j > c of the upper columns j that hold row c, in ascending j, so that every column's rows
    // ascend, as UMFPACK requires.
    std::vector<SuiteSparse_long> count(static_cast<std::size_t>(n_), 0);
    for (SuiteSparse_long j = 0; j < n_; ++j)
        for (auto p = starts[j]; p < starts[j + 1]; ++p) {
            ++count[static_cast<std::size_t>(j)];
            if (rows[p] != j) ++count[static_cast<std::size_t>(rows[p])];
        }
    starts_.assign(static_cast<std::size_t>(n_) + 1, 0);
    for (SuiteSparse_long c = 0; c < n_; ++c) starts_[c + 1] = starts_[c] + count[static_cast<std::size_t>(c)];
    rows_.resize(static_cast<std::size_t>(starts_.back()));
    fromUpper_.resize(rows_.size());
    std::vector<SuiteSparse_long> next(starts_.begin(), starts_.end() - 1);
    for (SuiteSparse_long j = 0; j < n_; ++j)
        for (auto p = starts[j]; p < starts[j + 1]; ++p) {
            rows_[next[j]] = rows[p];
            fromUpper_[next[j]++] = p;
        }
    for (SuiteSparse_long j = 0; j < n_; ++j)
        for (auto p = starts[j]; p < starts[j + 1]; ++p)
            if (const SuiteSparse_long i = rows[p]; i != j) {
                rows_[next[i]] = j;
                fromUpper_[next[i]++] = p;
            }
    values_.resize(rows_.size());

    umfpack_dl_defaults(control_.data());
    control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    control_[UMFPACK_SYM_PIVOT_TOLERANCE] = 0.0;  // the diagonal whenever it is not zero
    control_[UMFPACK_SCALE] = UMFPACK_SCALE_NONE;  // D in the matrix's own scale
    control_[UMFPACK_ORDERING] = UMFPACK_ORDERING_CHOLMOD;
    control_[UMFPACK_IRSTEP] = 0;  // no refinement: the solves need no A
}

void DiagonalPivotLdlt::require(int status, const char* step) const
{
    if (status == UMFPACK_OK || status == UMFPACK_WARNING_singular_matrix) return;
    throw NumericalError(std::string("sparse LDLT (UMFPACK, diagonal pivots): ") + step + " failed with status " +
                         std::to_string(status) + (status == UMFPACK_ERROR_out_of_memory ? " (out of memory)" : ""));
}

DiagonalPivotLdlt::Outcome DiagonalPivotLdlt::factorise(std::span<const double> upperValues, std::vector<double>& d,
                                                        std::vector<SuiteSparse_long>& order)
{
    for (std::size_t p = 0; p < values_.size(); ++p) values_[p] = upperValues[static_cast<std::size_t>(fromUpper_[p])];
    if (!symbolic_) {
        void* symbolic = nullptr;
        const int status = umfpack_dl_symbolic(n_, n_, starts_.data(), rows_.data(), values_.data(), &symbolic,
                                               control_.data(), info_.data());
        symbolic_.reset(symbolic);
        require(status, "symbolic analysis");
    }
    numeric_.reset();
    void* numeric = nullptr;
    const int status = umfpack_dl_numeric(starts_.data(), rows_.data(), values_.data(), symbolic_.get(), &numeric,
                                          control_.data(), info_.data());
    numeric_.reset(numeric);
    require(status, "numeric factorisation");
    std::vector<SuiteSparse_long> columns(static_cast<std::size_t>(n_));
    SuiteSparse_long reciprocal = 0;
    require(umfpack_dl_get_numeric(nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, order.data(), columns.data(),
                                   d.data(), &reciprocal, nullptr, numeric_.get()),
            "reading the pivots");
    for (SuiteSparse_long k = 0; k < n_; ++k)
        if (order[k] != columns[k]) return {false, k};
    return {};
}

void DiagonalPivotLdlt::solve(const double* b, double* x) const
{
    require(umfpack_dl_solve(UMFPACK_A, nullptr, nullptr, nullptr, x, b, numeric_.get(), control_.data(), info_.data()),
            "solve");
}

std::int64_t DiagonalPivotLdlt::factorNonzeros() const
{
    return static_cast<std::int64_t>(info_[UMFPACK_LNZ] + info_[UMFPACK_UNZ]);
}

std::size_t DiagonalPivotLdlt::factorBytes() const
{
    return static_cast<std::size_t>(info_[UMFPACK_NUMERIC_SIZE] * info_[UMFPACK_SIZE_OF_UNIT]);
}

}  // namespace tyrelab::numerics::detail
