#pragma once
// One KINSOL solve with a direct linear solver of our own (docs/solvers.md, "Newton"): the
// SUNDIALS objects it needs, created in order and released in reverse, and the C callbacks
// that forward to a System. KINSOL 6.4 rejects SUNLINEARSOLVER_MATRIX_EMBEDDED solvers, so the
// linear solver is SUNLINEARSOLVER_DIRECT on an opaque SUNMatrix: KINSOL's direct interface
// then calls, once per Newton iteration with KINSetMaxSetupCalls(1), SUNMatZero, the Jacobian
// function at the current iterate, SUNLinSolSetup and SUNLinSolSolve, which are the steps
// (zero, assemble, factorise, solve) of a tangent held by the System.
//
// Private to tyrelab_sparse: SUNDIALS headers stay out of the public ones.
#include <kinsol/kinsol.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <Eigen/Core>

#include <string>

namespace tyrelab::numerics {

class KinsolSession {
public:
    // The nonlinear system and its tangent. Return codes follow SUNDIALS: 0 success, > 0 a
    // recoverable failure (a residual: KINSOL halves the first trial step), < 0 stop. The
    // calls come through C code, so they must not throw.
    struct System {
        virtual ~System() = default;
        virtual int residual(const double* u, double* f) noexcept = 0;
        virtual int zeroTangent() noexcept = 0;
        virtual int assembleTangent(const double* u) noexcept = 0;
        virtual int factoriseTangent() noexcept = 0;
        virtual int solveTangent(const double* b, double* x) noexcept = 0;
    };

    // Solves in place in u (KINSOL writes its iterates there), n unknowns. The scales are
    // D_u and D_F, positive.
    KinsolSession(System& system, Eigen::VectorXd& u, const Eigen::VectorXd& unknownScale,
                  const Eigen::VectorXd& residualScale);
    ~KinsolSession();
    KinsolSession(const KinsolSession&) = delete;
    KinsolSession& operator=(const KinsolSession&) = delete;

    // The KINSOL memory, for the KINSet*/KINGet* calls.
    void* memory() const { return memory_; }
    // KINSol with KIN_LINESEARCH or KIN_NONE; returns its flag.
    int solve(int strategy);

    // KINSOL's name of a return flag, e.g. "KIN_LINESEARCH_NONCONV".
    static std::string flagName(int flag);

private:
    void release() noexcept;

    SUNContext context_ = nullptr;
    N_Vector u_ = nullptr;
    N_Vector unknownScale_ = nullptr;
    N_Vector residualScale_ = nullptr;
    SUNMatrix tangent_ = nullptr;
    SUNLinearSolver linearSolver_ = nullptr;
    void* memory_ = nullptr;
};

}  // namespace tyrelab::numerics
