#include "tyrelab/numerics/sparse/NewtonSolver.hpp"

#include "KinsolSession.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/Format.hpp"
#include "tyrelab/numerics/sparse/SymmetricFactor.hpp"
#include "tyrelab/numerics/sparse/UnsymmetricFactor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

namespace tyrelab::numerics {

std::string formatNewtonHistory(const std::vector<NewtonIteration>& history)
{
    std::string table = "  iteration   residual    step        length  backtracks  neg.pivots  r_k/r_(k-1)^2\n";
    char line[160];
    for (const auto& h : history) {
        if (h.iteration == 0)
            std::snprintf(line, sizeof line, "  %9d  %10.3e\n", h.iteration, h.residual_norm);
        else
            std::snprintf(line, sizeof line, "  %9d  %10.3e  %10.3e  %6.3g  %10d  %10d  %12.3e\n", h.iteration,
                          h.residual_norm, h.step_norm, h.step_length, h.backtracks, h.negative_pivots, h.quadratic_ratio);
        table += line;
    }
    return table;
}

// The tangent of either symmetry and its factorisation, in the steps KINSOL's direct linear
// solver interface takes them (KinsolSession.hpp).
struct NewtonSolver::Linear {
    virtual ~Linear() = default;
    virtual void zero() = 0;
    virtual void assemble(const Eigen::VectorXd& u) = 0;
    // Factorises the assembled tangent; returns its negative pivots (0 for LU, which has no inertia).
    virtual int factorise() = 0;
    virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) const = 0;
    virtual int size() const = 0;
};

namespace {

int negativePivots(const SymmetricFactor& f) { return f.inertia().negative; }
int negativePivots(const UnsymmetricFactor&) { return 0; }

template <class Matrix, class Factor, class Tangent>
struct TangentSystem final : NewtonSolver::Linear {
    TangentSystem(std::shared_ptr<const SparsityPattern> pattern, Tangent t, Factor f)
        : tangent(std::move(t)), k(std::move(pattern)), factor(std::move(f))
    {
    }
    void zero() override { k.setZero(); }
    void assemble(const Eigen::VectorXd& u) override { tangent(u, k); }
    int factorise() override
    {
        factor.factorise(k);
        return negativePivots(factor);
    }
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const override { return factor.solve(b); }
    int size() const override { return k.size(); }

    Tangent tangent;
    Matrix k;
    Factor factor;
};

Eigen::VectorXd scaleOrOnes(const Eigen::VectorXd& scale, int n) { return scale.size() ? scale : Eigen::VectorXd::Ones(n); }

// One solve: KINSOL's callbacks and the bookkeeping that turns them into NewtonIterations.
// KINSOL has no per-iteration hook; an iteration ends where the next one assembles its
// tangent at the accepted iterate (or KINSol returns), and its residual norm and backtracking
// count are KINSOL's own (KINGetFuncNorm, KINGetNumBacktrackOps).
class NewtonRun final : public KinsolSession::System {
public:
    NewtonRun(NewtonSolver::Linear& linear, const NewtonSolver::Residual& residual, const NewtonOptions& options, int n)
        : linear_(linear), residualFn_(residual), o_(options), n_(n),
          unknownScale_(scaleOrOnes(o_.unknown_scale, n)), residualScale_(scaleOrOnes(o_.residual_scale, n)), point_(n),
          start_(n), rhs_(n)
    {
    }

    NewtonResult run(Eigen::VectorXd u);

    int residual(const double* u, double* f) noexcept override;
    int zeroTangent() noexcept override
    {
        return guarded([&] {
            linear_.zero();
            return 0;
        });
    }
    int assembleTangent(const double* u) noexcept override;
    int factoriseTangent() noexcept override;
    int solveTangent(const double* b, double* x) noexcept override;

private:
    // SUNDIALS calls through C: exceptions are parked here and rethrown after KINSol.
    template <class F>
    int guarded(F&& f) noexcept
    {
        try {
            return f();
        } catch (...) {
            pending_ = std::current_exception();
            return -1;
        }
    }
    // ‖D_F F(at)‖₂ into r_, or infinity if F is not finite.
    double evaluate(const Eigen::VectorXd& at);
    void report(const NewtonIteration& h);
    // Ends the current iteration at the iterate KINSOL accepted.
    void endIteration(const Eigen::VectorXd& accepted);
    [[noreturn]] void fail(const std::string& why, int flag = 0) const;
    [[noreturn]] void stagnated(double step, int flag) const;
    [[noreturn]] void notConverged(int flag) const;
    std::string lineSearchFailure(const std::string& how) const;

    NewtonSolver::Linear& linear_;
    const NewtonSolver::Residual& residualFn_;
    const NewtonOptions& o_;
    const int n_;
    const Eigen::VectorXd unknownScale_;
    const Eigen::VectorXd residualScale_;
    void* kinsol_ = nullptr;
    NewtonResult result_;
    double tolerance_ = 0.0;
    Eigen::VectorXd r_;      // the last residual
    Eigen::VectorXd point_;  // KINSOL's vector copied for the callbacks, which take Eigen vectors
    Eigen::VectorXd start_;  // the iterate the current iteration started from
    Eigen::VectorXd rhs_;
    bool startServed_ = false;
    // The current iteration.
    int iteration_ = 0;
    bool open_ = false;  // begun (tangent assembled) and not yet reported
    double startNorm_ = 0.0;
    long backtracksBefore_ = 0;
    int evaluations_ = 0;  // trial residuals
    int nonFinite_ = 0;    // of them, rejected as not finite
    double lastTrialLength_ = 1.0;
    int negativePivots_ = 0;
    double newtonStepNorm_ = 0.0;      // ‖D_u p‖₂ of the Newton step p
    double newtonStepRelative_ = 0.0;  // max_i |p_i| / (1/D_u,i + |u_i|), KINSOL's measure
    // Why KINSOL was stopped from a callback.
    bool outOfBacktracks_ = false;
    std::string tangentFailure_;
    std::exception_ptr pending_;
};

double NewtonRun::evaluate(const Eigen::VectorXd& at)
{
    residualFn_(at, r_);
    if (r_.size() != n_) throw InputError::at("Newton", "residual", std::to_string(n_) + " entries", std::to_string(r_.size()));
    return r_.allFinite() ? r_.cwiseProduct(residualScale_).norm() : std::numeric_limits<double>::infinity();
}

void NewtonRun::report(const NewtonIteration& h)
{
    result_.history.push_back(h);
    if (o_.on_iteration) o_.on_iteration(h);
}

void NewtonRun::fail(const std::string& why, int flag) const
{
    const std::string kinsol = flag != 0 ? " [KINSOL: " + KinsolSession::flagName(flag) + "]" : "";
    throw NumericalError("Newton: " + why + kinsol + "\n" + formatNewtonHistory(result_.history));
}

int NewtonRun::residual(const double* u, double* f) noexcept
{
    return guarded([&] {
        Eigen::Map<Eigen::VectorXd> out(f, n_);
        if (!startServed_) {  // KINSolInit's evaluation at its start, made already
            startServed_ = true;
            out = r_;
            return 0;
        }
        if (o_.line_search && evaluations_ > o_.max_backtracks) {
            outOfBacktracks_ = true;
            return -1;
        }
        ++evaluations_;
        point_ = Eigen::Map<const Eigen::VectorXd>(u, n_);
        lastTrialLength_ = newtonStepNorm_ > 0.0 ? (point_ - start_).cwiseProduct(unknownScale_).norm() / newtonStepNorm_ : 0.0;
        if (!std::isfinite(evaluate(point_))) {
            ++nonFinite_;
            return 1;
        }
        out = r_;
        return 0;
    });
}

int NewtonRun::assembleTangent(const double* u) noexcept
{
    return guarded([&] {
        point_ = Eigen::Map<const Eigen::VectorXd>(u, n_);
        if (open_) endIteration(point_);
        ++iteration_;
        open_ = true;
        evaluations_ = nonFinite_ = 0;
        KINGetNumBacktrackOps(kinsol_, &backtracksBefore_);
        KINGetFuncNorm(kinsol_, &startNorm_);
        start_ = point_;
        linear_.assemble(point_);
        return 0;
    });
}

int NewtonRun::factoriseTangent() noexcept
{
    return guarded([&] {
        try {
            negativePivots_ = linear_.factorise();
            return 0;
        } catch (const NumericalError& e) {
            tangentFailure_ = e.what();
            return -1;
        }
    });
}

int NewtonRun::solveTangent(const double* b, double* x) noexcept
{
    return guarded([&] {
        rhs_ = Eigen::Map<const Eigen::VectorXd>(b, n_);
        Eigen::Map<Eigen::VectorXd> step(x, n_);
        step = linear_.solve(rhs_);
        newtonStepNorm_ = step.cwiseProduct(unknownScale_).norm();
        newtonStepRelative_ = (step.array().abs() / (unknownScale_.array().inverse() + start_.array().abs())).maxCoeff();
        return 0;
    });
}

void NewtonRun::endIteration(const Eigen::VectorXd& accepted)
{
    NewtonIteration h{.iteration = iteration_, .negative_pivots = negativePivots_};
    KINGetFuncNorm(kinsol_, &h.residual_norm);
    h.step_norm = (accepted - start_).cwiseProduct(unknownScale_).norm();
    h.step_length = newtonStepNorm_ > 0.0 ? h.step_norm / newtonStepNorm_ : 0.0;
    long backtracks = 0;
    KINGetNumBacktrackOps(kinsol_, &backtracks);
    h.backtracks = static_cast<int>(backtracks - backtracksBefore_) + nonFinite_;
    h.quadratic_ratio = h.residual_norm / (startNorm_ * startNorm_);
    result_.iterations = iteration_;
    result_.residual_norm = h.residual_norm;
    open_ = false;
    report(h);
}

void NewtonRun::stagnated(double step, int flag) const
{
    fail("stagnated at iteration " + std::to_string(iteration_) + ": step " + formatNumber(step) + " with residual " +
             formatNumber(result_.residual_norm) + " > tolerance " + formatNumber(tolerance_) + " (a tolerance below round-off?)",
         flag);
}

void NewtonRun::notConverged(int flag) const
{
    fail("not converged in " + std::to_string(o_.max_iterations) + " iterations: residual " + formatNumber(result_.residual_norm) +
             " > tolerance " + formatNumber(tolerance_),
         flag);
}

std::string NewtonRun::lineSearchFailure(const std::string& how) const
{
    return "iteration " + std::to_string(iteration_) + ": the line search could not reduce the residual " +
           formatNumber(startNorm_) + " in " + std::to_string(std::max(evaluations_ - 1, 0)) +
           " backtracks (step length down to " + formatNumber(lastTrialLength_) + how +
           "): the tangent may not match the residual, or there is no equilibrium near (a limit load passed?)";
}

NewtonResult NewtonRun::run(Eigen::VectorXd u)
{
    const double norm = evaluate(u);
    report({.iteration = 0, .residual_norm = norm});
    if (!std::isfinite(norm)) fail("the residual at the starting point is not finite");
    tolerance_ = std::max(o_.absolute_tolerance, o_.relative_tolerance * norm);
    result_.residual_norm = norm;
    if (norm > tolerance_) {
        KinsolSession kinsol(*this, u, unknownScale_, residualScale_);
        kinsol_ = kinsol.memory();
        const auto set = [](int flag, const char* what) {
            if (flag != KIN_SUCCESS) throw NumericalError(std::string("KINSOL: ") + what + " failed");
        };
        const double tiny = std::numeric_limits<double>::min();  // KINSOL reads 0 as "its default"
        set(KINSetMaxSetupCalls(kinsol_, 1), "KINSetMaxSetupCalls");  // full Newton
        set(KINSetScaledStepTol(kinsol_, std::max(o_.step_tolerance, tiny)), "KINSetScaledStepTol");
        // No cap on the Newton step (KINSOL's default, 1000 ‖D_u u₀‖, is 1 from u₀ = 0 and would
        // stop the first step of a load increment): the line search alone globalises.
        set(KINSetMaxNewtonStep(kinsol_, std::sqrt(std::numeric_limits<double>::max())), "KINSetMaxNewtonStep");

        // KINSOL stops on the max norm, ‖D_F F‖∞ <= fnormtol, which ‖D_F F‖₂ <= tolerance
        // implies: with fnormtol = tolerance it stops at the first iterate that meets our test
        // or earlier; while the 2-norm is still above, KINSol is resumed from there with the
        // iterations left (its tolerance kept below 100 ‖D_F F‖∞, which KINSolInit would take
        // for a converged start). The iterates are those of one uninterrupted solve.
        const int strategy = o_.line_search ? KIN_LINESEARCH : KIN_NONE;
        int flag = KIN_SUCCESS;
        for (;;) {
            const double maxNorm = r_.cwiseProduct(residualScale_).lpNorm<Eigen::Infinity>();
            set(KINSetFuncNormTol(kinsol_, std::max(std::min(tolerance_, 99.0 * maxNorm), tiny)), "KINSetFuncNormTol");
            set(KINSetNumMaxIters(kinsol_, o_.max_iterations - iteration_), "KINSetNumMaxIters");
            startServed_ = false;
            flag = kinsol.solve(strategy);
            if (pending_) std::rethrow_exception(pending_);
            if (flag != KIN_SUCCESS) break;
            endIteration(u);
            if (result_.residual_norm <= tolerance_) break;
            if (iteration_ >= o_.max_iterations) notConverged(KIN_MAXITER_REACHED);
        }
        const std::string at = "iteration " + std::to_string(iteration_) + ": ";
        switch (flag) {
        case KIN_SUCCESS: break;
        case KIN_MAXITER_REACHED: endIteration(u); notConverged(flag);
        case KIN_STEP_LT_STPTOL: endIteration(u); stagnated(result_.history.back().step_norm, flag);
        case KIN_LINESEARCH_NONCONV:
            // A Newton step already below the step tolerance leaves the line search no room.
            if (newtonStepRelative_ <= o_.step_tolerance) stagnated(newtonStepNorm_, flag);
            fail(lineSearchFailure(", below the step tolerance"), flag);
        case KIN_LINESEARCH_BCFAIL: fail(lineSearchFailure(", the β condition failing repeatedly"), flag);
        case KIN_LSETUP_FAIL: fail(at + "the tangent cannot be factorised: " + tangentFailure_, flag);
        case KIN_SYSFUNC_FAIL:
        case KIN_REPTD_SYSFUNC_ERR:
            if (outOfBacktracks_) fail(lineSearchFailure(""));  // stopped by max_backtracks, not by KINSOL
            fail(at + "the residual is not finite", flag);
        default: fail(at + "KINSOL failed", flag);
        }
    }
    result_.u = std::move(u);
    return std::move(result_);
}

}  // namespace

NewtonSolver::NewtonSolver(std::shared_ptr<const SparsityPattern> pattern, Residual residual, SymmetricTangent tangent,
                           NewtonOptions options)
    : residual_(std::move(residual)), options_(std::move(options)),
      linear_(std::make_unique<TangentSystem<SparseSymmetric, SymmetricFactor, SymmetricTangent>>(
          std::move(pattern), std::move(tangent), SymmetricFactor(FactorOptions{.require_positive_definite = false})))
{
}

NewtonSolver::NewtonSolver(std::shared_ptr<const SparsityPattern> pattern, Residual residual, UnsymmetricTangent tangent,
                           NewtonOptions options)
    : residual_(std::move(residual)), options_(std::move(options)),
      linear_(std::make_unique<TangentSystem<SparseUnsymmetric, UnsymmetricFactor, UnsymmetricTangent>>(
          std::move(pattern), std::move(tangent), UnsymmetricFactor()))
{
}

NewtonSolver::~NewtonSolver() = default;
NewtonSolver::NewtonSolver(NewtonSolver&&) noexcept = default;
NewtonSolver& NewtonSolver::operator=(NewtonSolver&&) noexcept = default;

NewtonResult NewtonSolver::solve(Eigen::VectorXd u)
{
    const NewtonOptions& o = options_;
    const int n = linear_->size();
    const std::string where = "Newton";
    if (u.size() != n) throw InputError::at(where, "start vector", std::to_string(n) + " unknowns", std::to_string(u.size()));
    const auto checkScale = [&](const Eigen::VectorXd& scale, const char* name) {
        if (scale.size() != 0 && scale.size() != n)
            throw InputError::at(where, name, std::to_string(n) + " entries or none", std::to_string(scale.size()));
        if (scale.size() != 0 && !(scale.array() > 0.0).all()) throw InputError::at(where, name, "positive entries");
    };
    checkScale(o.residual_scale, "residual_scale");
    checkScale(o.unknown_scale, "unknown_scale");
    if (o.max_iterations < 1) throw InputError::at(where, "max_iterations", ">= 1", std::to_string(o.max_iterations));
    if (o.max_backtracks < 0) throw InputError::at(where, "max_backtracks", ">= 0", std::to_string(o.max_backtracks));
    if (!(o.absolute_tolerance >= 0.0) || !(o.relative_tolerance >= 0.0) || !(o.step_tolerance >= 0.0))
        throw InputError::at(where, "tolerances", ">= 0");
    return NewtonRun(*linear_, residual_, o, n).run(std::move(u));
}

}  // namespace tyrelab::numerics
