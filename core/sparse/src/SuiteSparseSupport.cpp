#include "SuiteSparseSupport.hpp"

#include <umfpack.h>

namespace tyrelab::numerics::detail {

LongIndexPattern::LongIndexPattern(const SparsityPattern& pattern)
    : size(pattern.size()),
      starts(pattern.columnStarts().begin(), pattern.columnStarts().end()),
      rows(pattern.rowIndices().begin(), pattern.rowIndices().end())
{
}

CholmodCommon::CholmodCommon()
{
    cholmod_l_start(&common_);
    common_.print = 0;  // "not positive definite" is an answer here (Sturm counts), not a warning to print
}

CholmodCommon::~CholmodCommon()
{
    cholmod_l_finish(&common_);
}

void CholmodFactorDeleter::operator()(cholmod_factor* factor) const
{
    cholmod_l_free_factor(&factor, common);
}

cholmod_sparse upperTriangleView(LongIndexPattern& pattern, std::span<const double> values)
{
    cholmod_sparse a{};
    a.nrow = a.ncol = static_cast<std::size_t>(pattern.size);
    a.nzmax = values.size();
    a.p = pattern.starts.data();
    a.i = pattern.rows.data();
    a.x = const_cast<double*>(values.data());  // CHOLMOD only reads A
    a.stype = 1;
    a.itype = CHOLMOD_LONG;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    return a;
}

cholmod_dense denseView(double* data, int rows, int columns)
{
    cholmod_dense d{};
    d.nrow = d.d = static_cast<std::size_t>(rows);
    d.ncol = static_cast<std::size_t>(columns);
    d.nzmax = d.nrow * d.ncol;
    d.x = data;
    d.xtype = CHOLMOD_REAL;
    d.dtype = CHOLMOD_DOUBLE;
    return d;
}

void UmfpackSymbolicDeleter::operator()(void* symbolic) const
{
    umfpack_dl_free_symbolic(&symbolic);
}

void UmfpackNumericDeleter::operator()(void* numeric) const
{
    umfpack_dl_free_numeric(&numeric);
}

std::string umfpackOrderingName(double used)
{
    switch (static_cast<int>(used)) {
    case UMFPACK_ORDERING_AMD: return "AMD ordering";
    case UMFPACK_ORDERING_METIS: return "METIS nested-dissection ordering";
    case UMFPACK_ORDERING_NONE: return "natural ordering";
    default: return "ordering " + std::to_string(static_cast<int>(used));
    }
}

}  // namespace tyrelab::numerics::detail
