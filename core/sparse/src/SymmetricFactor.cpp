#include "tyrelab/numerics/sparse/SymmetricFactor.hpp"

#include "DiagonalPivotLdlt.hpp"
#include "SuiteSparseSupport.hpp"

#include "tyrelab/Format.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace tyrelab::numerics {

FactorisationError::FactorisationError(const std::string& message, int column, int dof, double pivot)
    : NumericalError(message), column_(column), dof_(dof), pivot_(pivot)
{
}

FactorisationError::~FactorisationError() = default;

using detail::Clock;
using detail::secondsSince;

namespace {

using Long = SuiteSparse_long;

std::string orderingName(int ordering)
{
    switch (ordering) {
    case CHOLMOD_NATURAL: return "natural ordering";
    case CHOLMOD_GIVEN: return "given ordering";
    case CHOLMOD_AMD: return "AMD ordering";
    case CHOLMOD_METIS: return "METIS nested-dissection ordering";
    case CHOLMOD_NESDIS: return "CHOLMOD nested-dissection ordering";
    case CHOLMOD_COLAMD: return "AMD/COLAMD ordering";
    case CHOLMOD_POSTORDERED: return "natural ordering, postordered";
    default: return "ordering " + std::to_string(ordering);
    }
}

void requireStatus(cholmod_common* c, const char* step)
{
    // CHOLMOD_NOT_POSDEF is a warning (> 0): the pivots say what it means.
    if (c->status < CHOLMOD_OK)
        throw NumericalError(std::string("sparse Cholesky (CHOLMOD): ") + step + " failed with status " +
                             std::to_string(c->status) + (c->status == CHOLMOD_OUT_OF_MEMORY ? " (out of memory)" : ""));
}

// d_k = L_kk² of a supernodal LLᵀ factor for the steps k < end, in elimination order.
void lltPivots(const cholmod_factor& l, Long end, std::vector<double>& d)
{
    const auto* super = static_cast<const Long*>(l.super);
    const auto* pi = static_cast<const Long*>(l.pi);
    const auto* px = static_cast<const Long*>(l.px);
    const auto* x = static_cast<const double*>(l.x);
    for (std::size_t s = 0; s < l.nsuper; ++s) {
        const Long first = super[s];
        const Long rows = pi[s + 1] - pi[s];
        for (Long k = first; k < std::min(super[s + 1], end); ++k) {
            const double lkk = x[px[s] + (k - first) * (rows + 1)];
            d[static_cast<std::size_t>(k)] = lkk * lkk;
        }
    }
}

// The pivot at which a supernodal LLᵀ stopped (step `minor`, column j = Perm[minor]): the
// Schur complement d = a_jj − ‖L₁₁⁻¹ a₁‖², with a₁ the entries of column j in the rows
// eliminated before it and L₁₁ the part of the factor that CHOLMOD completed. Only on this
// failure path: one pass over A and one forward solve (the columns past the failure are zero
// and turn the solution's later entries into NaN, which are not read).
double failedPivot(const SparseSymmetric& a, cholmod_factor* l, cholmod_common* c)
{
    const Long minor = static_cast<Long>(l->minor);
    const auto* perm = static_cast<const Long*>(l->Perm);
    const Long j = perm[minor];
    std::vector<Long> step(static_cast<std::size_t>(a.size()));
    for (Long k = 0; k < a.size(); ++k) step[static_cast<std::size_t>(perm[k])] = k;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(a.size());
    double ajj = 0.0;
    const auto starts = a.pattern().columnStarts();
    const auto rows = a.pattern().rowIndices();
    for (Long col = 0; col < a.size(); ++col)
        for (auto p = starts[static_cast<std::size_t>(col)]; p < starts[static_cast<std::size_t>(col) + 1]; ++p) {
            const Long row = rows[static_cast<std::size_t>(p)];
            const double v = a.values()[static_cast<std::size_t>(p)];
            const Long other = row == j ? col : (col == j ? row : -1);  // the entry's partner of j, if any
            if (other == j) ajj = v;
            else if (other >= 0 && step[static_cast<std::size_t>(other)] < minor) b[step[static_cast<std::size_t>(other)]] = v;
        }
    if (minor == 0) return ajj;
    cholmod_dense rhs = detail::denseView(b.data(), a.size(), 1);
    cholmod_dense* y = cholmod_l_solve(CHOLMOD_L, l, &rhs, c);
    requireStatus(c, "the pivot of a failed factorisation");
    const Eigen::Map<const Eigen::VectorXd> solution(static_cast<const double*>(y->x), minor);
    const double pivot = ajj - solution.squaredNorm();
    cholmod_l_free_dense(&y, c);
    return pivot;
}

bool isZeroPivot(double pivot, double diagonalEntry, const FactorOptions& o)
{
    return !(std::abs(pivot) > o.zero_pivot_tolerance * std::abs(diagonalEntry));
}

FactorisationError singularMatrix(const SparseSymmetric& a, int column, double pivot, double diagonalEntry)
{
    const int dof = a.pattern().dofMap().full(column);
    return FactorisationError("sparse Cholesky (CHOLMOD): singular matrix at column " + std::to_string(column) +
                                  " (model dof " + std::to_string(dof) + "): pivot " + formatNumber(pivot) +
                                  " against diagonal entry " + formatNumber(diagonalEntry) +
                                  " (a free rigid-body mode, a mechanism or an unsupported dof)",
                              column, dof, pivot);
}

FactorisationError notPositiveDefinite(const SparseSymmetric& a, int column, double pivot, double diagonalEntry)
{
    const int dof = a.pattern().dofMap().full(column);
    return FactorisationError("sparse Cholesky (CHOLMOD): not positive definite at column " + std::to_string(column) +
                                  " (model dof " + std::to_string(dof) + "): pivot " + formatNumber(pivot) +
                                  " (diagonal entry " + formatNumber(diagonalEntry) + ")",
                              column, dof, pivot);
}

// The pivots of steps 0 .. count−1 in elimination order: the first zero one (always) or
// negative one (unless allowed) is thrown, reported by its column in the matrix's own
// numbering and as a model dof; otherwise their inertia.
Inertia checkPivots(const SparseSymmetric& a, const Eigen::VectorXd& diagonal, const Long* perm, const std::vector<double>& d,
                    Long count, bool allowNegative, const FactorOptions& o)
{
    Inertia inertia;
    for (Long k = 0; k < count; ++k) {
        const int column = static_cast<int>(perm[k]);
        const double pivot = d[static_cast<std::size_t>(k)];
        if (isZeroPivot(pivot, diagonal[column], o)) throw singularMatrix(a, column, pivot, diagonal[column]);
        if (pivot < 0.0 && !allowNegative) throw notPositiveDefinite(a, column, pivot, diagonal[column]);
        ++(pivot < 0.0 ? inertia.negative : inertia.positive);
    }
    return inertia;
}

}  // namespace

// Two factors (docs/solvers.md, "Back ends"):
//   * CHOLMOD's supernodal LLᵀ, the fast path (dense BLAS blocks), for every matrix that is
//     positive definite; it stops at the first pivot <= 0;
//   * an LDLᵀ without pivoting by UMFPACK's multifrontal LU on diagonal pivots
//     (DiagonalPivotLdlt.hpp), for the matrices that are allowed to be indefinite and are
//     (Sturm counts, tangents past a limit point): its D gives the inertia. Made on first use:
//     it holds the matrix's both triangles.
// A factorisation that may be indefinite tries LLᵀ first, unless it is expected to be
// indefinite: LLᵀ is cheaper than LDLᵀ, but stopping late it can cost almost as much.
struct SymmetricFactor::Impl {
    enum class Factor { None, Llt, Ldlt };
    detail::CholmodCommon common;
    std::shared_ptr<const SparsityPattern> pattern;  // the analysed one (kept alive, compared by identity)
    std::unique_ptr<detail::LongIndexPattern> indices;
    detail::CholmodFactor llt{nullptr, {common.get()}};
    std::unique_ptr<detail::DiagonalPivotLdlt> ldlt;
    Factor current = Factor::None;                   // the factor of the last successful factorisation
    std::string ordering;
    std::vector<double> pivots;                      // d_k in elimination order, per pattern
    std::vector<Long> order;                         // LDLᵀ: the column of each elimination step
    std::unique_ptr<SparseSymmetric> shifted;        // K − σM, allocated once per pattern
    FactorStatistics stats;
    Inertia inertia;

    // Releases the numeric values of a factor that is not current (its symbolic part stays).
    void release(cholmod_factor* f)
    {
        if (f->xtype != CHOLMOD_PATTERN)
            cholmod_l_change_factor(CHOLMOD_PATTERN, f->is_ll, f->is_super, true, true, f, common.get());
    }

    // Supernodal LLᵀ. True if a is positive definite; false if it is not but may be (the LDLᵀ
    // is then needed); throws for a zero pivot, and for a negative one when definiteness is
    // required.
    bool factoriseLlt(const SparseSymmetric& a, const Eigen::VectorXd& diagonal, const FactorOptions& o)
    {
        cholmod_common* c = common.get();
        cholmod_sparse view = detail::upperTriangleView(*indices, a.values());
        cholmod_l_factorize(&view, llt.get(), c);
        requireStatus(c, "supernodal factorisation");
        const auto n = static_cast<Long>(a.size());
        const auto minor = static_cast<Long>(llt->minor);  // the step LLᵀ stopped at, n if it did not
        const auto* perm = static_cast<const Long*>(llt->Perm);
        lltPivots(*llt, minor, pivots);
        if (minor == n) {
            inertia = checkPivots(a, diagonal, perm, pivots, n, false, o);
            if (ldlt) ldlt->release();
            recordLlt();
            return true;
        }
        const double pivot = failedPivot(a, llt.get(), c);
        pivots[static_cast<std::size_t>(minor)] = pivot;
        const int column = static_cast<int>(perm[minor]);
        if (!o.require_positive_definite && !isZeroPivot(pivot, diagonal[column], o)) return false;
        checkPivots(a, diagonal, perm, pivots, minor + 1, false, o);
        // The Schur complement rounded to > 0 where the dense Cholesky found <= 0.
        throw notPositiveDefinite(a, column, pivot, diagonal[column]);
    }

    // LDLᵀ: every pivot, hence the inertia; throws for a zero pivot, also where UMFPACK had to
    // leave the diagonal (a pivot that is exactly zero at its step).
    void factoriseLdlt(const SparseSymmetric& a, const Eigen::VectorXd& diagonal, const FactorOptions& o)
    {
        release(llt.get());
        if (!ldlt) {
            ldlt = std::make_unique<detail::DiagonalPivotLdlt>(a.pattern());
            order.assign(static_cast<std::size_t>(a.size()), 0);
        }
        const detail::DiagonalPivotLdlt::Outcome outcome = ldlt->factorise(a.values(), pivots, order);
        if (!outcome.diagonal) {
            const int column = static_cast<int>(order[static_cast<std::size_t>(outcome.step)]);
            checkPivots(a, diagonal, order.data(), pivots, outcome.step, true, o);
            throw singularMatrix(a, column, 0.0, diagonal[column]);
        }
        inertia = checkPivots(a, diagonal, order.data(), pivots, a.size(), true, o);
        current = Factor::Ldlt;
        stats.method = "UMFPACK LDLT (multifrontal, diagonal pivots), " + ldlt->ordering();
        stats.factor_nonzeros = ldlt->factorNonzeros();
        stats.factor_bytes = ldlt->factorBytes();
    }

    void finish(Clock::time_point start)
    {
        stats.factorise_seconds = secondsSince(start);
        ++stats.factorisations;
    }

    void recordLlt()
    {
        const cholmod_factor* f = llt.get();
        current = Factor::Llt;
        stats.method = "CHOLMOD supernodal LLT, " + ordering;
        const auto* counts = static_cast<const Long*>(f->ColCount);
        stats.factor_nonzeros = 0;
        for (std::size_t k = 0; k < f->n; ++k) stats.factor_nonzeros += counts[k];
        stats.factor_bytes = f->xsize * sizeof(double) + f->ssize * sizeof(Long) + 3 * f->nsuper * sizeof(Long) +
                             2 * f->n * sizeof(Long);  // + Perm, ColCount
    }
};

SymmetricFactor::SymmetricFactor(FactorOptions options) : options_(options), impl_(std::make_unique<Impl>())
{
    impl_->stats.method = "CHOLMOD (not analysed yet)";
}

SymmetricFactor::~SymmetricFactor() = default;
SymmetricFactor::SymmetricFactor(SymmetricFactor&&) noexcept = default;
SymmetricFactor& SymmetricFactor::operator=(SymmetricFactor&&) noexcept = default;

void SymmetricFactor::analyse(const SparseSymmetric& a)
{
    const auto start = Clock::now();
    Impl& f = *impl_;
    cholmod_common* c = f.common.get();
    f.current = Impl::Factor::None;
    f.llt.reset();
    f.ldlt.reset();
    f.indices = std::make_unique<detail::LongIndexPattern>(a.pattern());
    cholmod_sparse view = detail::upperTriangleView(*f.indices, a.values());
    // CHOLMOD's own choice of ordering (nmethods = 0): AMD, and METIS as well when AMD's fill
    // is high (3-D meshes); the one with less fill is kept.
    c->nmethods = 0;
    c->supernodal = CHOLMOD_SUPERNODAL;
    f.llt.reset(cholmod_l_analyze(&view, c));
    requireStatus(c, "symbolic analysis");
    f.ordering = orderingName(c->method[c->selected].ordering);
    f.pattern = a.sharedPattern();
    f.pivots.assign(static_cast<std::size_t>(a.size()), 0.0);
    f.shifted.reset();
    f.stats.size = a.size();
    f.stats.matrix_nonzeros = a.pattern().nonZeros();
    f.stats.analyse_seconds = secondsSince(start);
    ++f.stats.analyses;
}

void SymmetricFactor::factorise(const SparseSymmetric& a)
{
    Impl& f = *impl_;
    if (f.pattern != a.sharedPattern()) analyse(a);
    const auto start = Clock::now();
    f.current = Impl::Factor::None;
    const Eigen::VectorXd diagonal = a.diagonal();
    try {
        if ((options_.require_positive_definite || !options_.expect_indefinite) && f.factoriseLlt(a, diagonal, options_)) {
            f.finish(start);
            return;
        }
        f.factoriseLdlt(a, diagonal, options_);
    } catch (...) {
        f.finish(start);  // a failed attempt costs as much as any other
        throw;
    }
    f.finish(start);
}

void SymmetricFactor::factoriseShifted(const SparseSymmetric& k, double sigma, const SparseSymmetric& m)
{
    Impl& f = *impl_;
    if (k.sharedPattern() != m.sharedPattern())
        throw InputError::at("shifted factorisation", "K and M", "matrices on the same pattern object (assemble both from one connectivity)",
                             "different patterns");
    if (!f.shifted || f.shifted->sharedPattern() != k.sharedPattern()) {
        auto scratch = std::make_unique<SparseSymmetric>(k.sharedPattern());
        if (f.pattern != k.sharedPattern()) analyse(k);
        f.shifted = std::move(scratch);
    }
    std::copy(k.values().begin(), k.values().end(), f.shifted->values().begin());
    f.shifted->addScaled(-sigma, m);
    factorise(*f.shifted);
}

bool SymmetricFactor::factorised() const
{
    return impl_->current != Impl::Factor::None;
}

// X = A⁻¹ B for B of `columns` columns (column-major, n rows): CHOLMOD reads B in place, and
// its X is copied out once; UMFPACK solves column by column.
void SymmetricFactor::solveInto(const double* b, int columns, double* x) const
{
    Impl& f = *impl_;
    const auto n = static_cast<std::size_t>(f.stats.size);
    if (f.current == Impl::Factor::Ldlt) {
        for (int j = 0; j < columns; ++j) f.ldlt->solve(b + j * n, x + j * n);
        return;
    }
    cholmod_common* c = f.common.get();
    cholmod_dense rhs = detail::denseView(const_cast<double*>(b), f.stats.size, columns);
    cholmod_dense* solution = cholmod_l_solve(CHOLMOD_A, f.llt.get(), &rhs, c);
    requireStatus(c, "solve");
    std::copy_n(static_cast<const double*>(solution->x), n * columns, x);
    cholmod_l_free_dense(&solution, c);
}

Eigen::VectorXd SymmetricFactor::solve(const Eigen::VectorXd& b) const
{
    if (!factorised()) throw NumericalError("sparse Cholesky (CHOLMOD): solve before a successful factorisation");
    if (b.size() != impl_->stats.size)
        throw InputError::at("sparse Cholesky solve", "right-hand side", std::to_string(impl_->stats.size) + " entries",
                             std::to_string(b.size()));
    Eigen::VectorXd x(b.size());
    solveInto(b.data(), 1, x.data());
    return x;
}

Eigen::MatrixXd SymmetricFactor::solveMany(const Eigen::MatrixXd& b) const
{
    if (!factorised()) throw NumericalError("sparse Cholesky (CHOLMOD): solve before a successful factorisation");
    if (b.rows() != impl_->stats.size)
        throw InputError::at("sparse Cholesky solve", "right-hand sides", std::to_string(impl_->stats.size) + " rows",
                             std::to_string(b.rows()));
    Eigen::MatrixXd x(b.rows(), b.cols());
    solveInto(b.data(), static_cast<int>(b.cols()), x.data());
    return x;
}

Inertia SymmetricFactor::inertia() const
{
    return impl_->inertia;
}

const FactorStatistics& SymmetricFactor::statistics() const
{
    return impl_->stats;
}

}  // namespace tyrelab::numerics
