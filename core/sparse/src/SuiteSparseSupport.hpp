#pragma once
// Internal: what the SuiteSparse back ends of SymmetricFactor (CHOLMOD) and UnsymmetricFactor
// (UMFPACK) share (docs/solvers.md, "Back ends"): a pattern's compressed columns with the
// 64-bit indices of their int64 interfaces (cholmod_l_*, umfpack_dl_*), the lifetime of
// CHOLMOD's common block and factors, and the clock of their statistics.
#include "tyrelab/numerics/sparse/SparsityPattern.hpp"

#include <cholmod.h>

#include <chrono>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace tyrelab::numerics::detail {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Column starts and row indices of a pattern as SuiteSparse_long, copied once per pattern;
// the values are never copied (the back ends read the matrix's own value array).
struct LongIndexPattern {
    explicit LongIndexPattern(const SparsityPattern& pattern);
    int size;
    std::vector<SuiteSparse_long> starts;
    std::vector<SuiteSparse_long> rows;
};

// CHOLMOD's settings and workspace (cholmod_l_start ... cholmod_l_finish). Silent: failures
// are read from the status and turned into tyrelab errors by the caller. One per factor
// object, since the workspace makes calls on one common block not thread-safe.
class CholmodCommon {
public:
    CholmodCommon();
    ~CholmodCommon();
    CholmodCommon(const CholmodCommon&) = delete;
    CholmodCommon& operator=(const CholmodCommon&) = delete;
    cholmod_common* get() { return &common_; }
    cholmod_common* operator->() { return &common_; }

private:
    cholmod_common common_;
};

struct CholmodFactorDeleter {
    cholmod_common* common;
    void operator()(cholmod_factor* factor) const;
};
using CholmodFactor = std::unique_ptr<cholmod_factor, CholmodFactorDeleter>;

// The symmetric matrix with these values on the pattern, stored by its upper triangle
// (CHOLMOD's stype = 1), pointing at the values rather than copying them.
cholmod_sparse upperTriangleView(LongIndexPattern& pattern, std::span<const double> values);
// Columns of a dense column-major block (n × count) as CHOLMOD's dense type, without copying.
cholmod_dense denseView(double* data, int rows, int columns);

// UMFPACK's symbolic and numeric objects, freed by UMFPACK.
struct UmfpackSymbolicDeleter {
    void operator()(void* symbolic) const;
};
struct UmfpackNumericDeleter {
    void operator()(void* numeric) const;
};
using UmfpackSymbolic = std::unique_ptr<void, UmfpackSymbolicDeleter>;
using UmfpackNumeric = std::unique_ptr<void, UmfpackNumericDeleter>;
// The ordering UMFPACK reports it used (Info[UMFPACK_ORDERING_USED]), by name.
std::string umfpackOrderingName(double used);

}  // namespace tyrelab::numerics::detail
