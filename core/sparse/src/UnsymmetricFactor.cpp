#include "tyrelab/numerics/sparse/UnsymmetricFactor.hpp"

#include "SuiteSparseSupport.hpp"

#include "tyrelab/Format.hpp"

#include <umfpack.h>

#include <array>
#include <string>

namespace tyrelab::numerics {

using detail::Clock;
using detail::secondsSince;

// UMFPACK's multifrontal LU (dense BLAS-3 fronts) rather than KLU: on FE tangents it factorises
// 3–13× faster (docs/solvers.md, "Back ends"); KLU is made for the nearly block-triangular
// matrices of circuit simulation.
struct UnsymmetricFactor::Impl {
    std::shared_ptr<const SparsityPattern> pattern;
    std::unique_ptr<detail::LongIndexPattern> indices;
    detail::UmfpackSymbolic symbolic;
    detail::UmfpackNumeric numeric;
    std::array<double, UMFPACK_CONTROL> control{};
    std::array<double, UMFPACK_INFO> info{};
    FactorStatistics stats;

    Impl()
    {
        umfpack_dl_defaults(control.data());
        // AMD, and METIS when AMD's fill is high (3-D meshes), as CHOLMOD chooses.
        control[UMFPACK_ORDERING] = UMFPACK_ORDERING_CHOLMOD;
        // No iterative refinement: it needs A at solve time, which a Newton loop has already
        // overwritten, and the other factorisations do without it too.
        control[UMFPACK_IRSTEP] = 0;
    }

    void require(int status, const char* step) const
    {
        if (status == UMFPACK_OK) return;
        if (status == UMFPACK_WARNING_singular_matrix)
            throw NumericalError(std::string("sparse LU (UMFPACK): singular matrix (a zero pivot; reciprocal condition estimate ") +
                                 formatNumber(info[UMFPACK_RCOND]) +
                                 "): a free rigid-body mode, a mechanism or an unsupported dof");
        throw NumericalError(std::string("sparse LU (UMFPACK): ") + step + " failed with status " + std::to_string(status) +
                             (status == UMFPACK_ERROR_out_of_memory ? " (out of memory)" : ""));
    }
};

UnsymmetricFactor::UnsymmetricFactor() : impl_(std::make_unique<Impl>())
{
    impl_->stats.method = "UMFPACK (not analysed yet)";
}

UnsymmetricFactor::~UnsymmetricFactor() = default;
UnsymmetricFactor::UnsymmetricFactor(UnsymmetricFactor&&) noexcept = default;
UnsymmetricFactor& UnsymmetricFactor::operator=(UnsymmetricFactor&&) noexcept = default;

void UnsymmetricFactor::analyse(const SparseUnsymmetric& a)
{
    const auto start = Clock::now();
    Impl& f = *impl_;
    f.numeric.reset();
    f.symbolic.reset();
    f.indices = std::make_unique<detail::LongIndexPattern>(a.pattern());
    void* symbolic = nullptr;
    const int status = umfpack_dl_symbolic(a.size(), a.size(), f.indices->starts.data(), f.indices->rows.data(),
                                           a.values().data(), &symbolic, f.control.data(), f.info.data());
    f.symbolic.reset(symbolic);
    f.require(status, "symbolic analysis");
    f.pattern = a.sharedPattern();
    f.stats.size = a.size();
    f.stats.matrix_nonzeros = a.pattern().nonZeros();
    f.stats.analyse_seconds = secondsSince(start);
    ++f.stats.analyses;
}

void UnsymmetricFactor::factorise(const SparseUnsymmetric& a)
{
    Impl& f = *impl_;
    if (f.pattern != a.sharedPattern()) analyse(a);
    const auto start = Clock::now();
    f.numeric.reset();
    void* numeric = nullptr;
    const int status = umfpack_dl_numeric(f.indices->starts.data(), f.indices->rows.data(), a.values().data(), f.symbolic.get(),
                                          &numeric, f.control.data(), f.info.data());
    f.numeric.reset(numeric);
    f.stats.factorise_seconds = secondsSince(start);
    ++f.stats.factorisations;
    if (status != UMFPACK_OK) f.numeric.reset();
    f.require(status, "numeric factorisation");
    f.stats.method = "UMFPACK multifrontal LU, " + detail::umfpackOrderingName(f.info[UMFPACK_ORDERING_USED]);
    f.stats.factor_nonzeros = static_cast<std::int64_t>(f.info[UMFPACK_LNZ] + f.info[UMFPACK_UNZ]);
    f.stats.factor_bytes = static_cast<std::size_t>(f.info[UMFPACK_NUMERIC_SIZE] * f.info[UMFPACK_SIZE_OF_UNIT]);
}

bool UnsymmetricFactor::factorised() const
{
    return impl_->numeric != nullptr;
}

Eigen::VectorXd UnsymmetricFactor::solve(const Eigen::VectorXd& b) const
{
    Impl& f = *impl_;
    if (!f.numeric) throw NumericalError("sparse LU (UMFPACK): solve before a successful factorisation");
    if (b.size() != f.stats.size)
        throw InputError::at("sparse LU solve", "right-hand side", std::to_string(f.stats.size) + " entries",
                             std::to_string(b.size()));
    Eigen::VectorXd x(b.size());
    // Without refinement UMFPACK does not read A (null arrays).
    const int status = umfpack_dl_solve(UMFPACK_A, nullptr, nullptr, nullptr, x.data(), b.data(), f.numeric.get(),
                                        f.control.data(), f.info.data());
    f.require(status, "solve");
    return x;
}

const FactorStatistics& UnsymmetricFactor::statistics() const
{
    return impl_->stats;
}

}  // namespace tyrelab::numerics
