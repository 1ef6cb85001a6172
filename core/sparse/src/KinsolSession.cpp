#include "KinsolSession.hpp"

#include "tyrelab/Errors.hpp"

#include <kinsol/kinsol_ls.h>
#include <nvector/nvector_serial.h>

#include <cstdlib>

namespace tyrelab::numerics {

namespace {

using System = KinsolSession::System;

System& systemOf(void* data) { return *static_cast<System*>(data); }

int residualFunction(N_Vector u, N_Vector f, void* data)
{
    return systemOf(data).residual(N_VGetArrayPointer(u), N_VGetArrayPointer(f));
}

// KINSOL's Jacobian function: u is the current iterate (KINSOL's uu, our own vector).
int jacobianFunction(N_Vector u, N_Vector, SUNMatrix, void* data, N_Vector, N_Vector)
{
    return systemOf(data).assembleTangent(N_VGetArrayPointer(u));
}

// The opaque matrix: KINSOL only zeroes it (SUNMatZero, direct solvers) before the Jacobian
// function; its values live in the System's tangent.
SUNMatrix_ID matrixId(SUNMatrix) { return SUNMATRIX_CUSTOM; }
int matrixZero(SUNMatrix a) { return systemOf(a->content).zeroTangent(); }

SUNLinearSolver_Type solverType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID solverId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int solverSetup(SUNLinearSolver s, SUNMatrix) { return systemOf(s->content).factoriseTangent(); }
int solverSolve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype)
{
    return systemOf(s->content).solveTangent(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
}
// The content is the System, owned elsewhere: free only the SUNDIALS shell.
int solverFree(SUNLinearSolver s)
{
    s->content = nullptr;
    SUNLinSolFreeEmpty(s);
    return 0;
}

// KINSOL's own error printing to stderr is replaced by the caller's messages, which the
// return flags carry.
void silentErrorHandler(int, const char*, const char*, char*, void*) {}

void check(bool ok, const char* what)
{
    if (!ok) throw NumericalError(std::string("KINSOL: ") + what + " failed");
}

N_Vector copyOf(const Eigen::VectorXd& v, SUNContext context)
{
    N_Vector out = N_VNew_Serial(v.size(), context);
    check(out != nullptr, "N_VNew_Serial");
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(out), v.size()) = v;
    return out;
}

}  // namespace

KinsolSession::KinsolSession(System& system, Eigen::VectorXd& u, const Eigen::VectorXd& unknownScale,
                             const Eigen::VectorXd& residualScale)
{
    try {
        check(SUNContext_Create(nullptr, &context_) == 0, "SUNContext_Create");
        u_ = N_VMake_Serial(u.size(), u.data(), context_);
        check(u_ != nullptr, "N_VMake_Serial");
        unknownScale_ = copyOf(unknownScale, context_);
        residualScale_ = copyOf(residualScale, context_);

        tangent_ = SUNMatNewEmpty(context_);
        check(tangent_ != nullptr, "SUNMatNewEmpty");
        tangent_->content = &system;
        tangent_->ops->getid = matrixId;
        tangent_->ops->zero = matrixZero;
        tangent_->ops->destroy = SUNMatFreeEmpty;

        linearSolver_ = SUNLinSolNewEmpty(context_);
        check(linearSolver_ != nullptr, "SUNLinSolNewEmpty");
        linearSolver_->content = &system;
        linearSolver_->ops->gettype = solverType;
        linearSolver_->ops->getid = solverId;
        linearSolver_->ops->setup = solverSetup;
        linearSolver_->ops->solve = solverSolve;
        linearSolver_->ops->free = solverFree;

        memory_ = KINCreate(context_);
        check(memory_ != nullptr, "KINCreate");
        check(KINSetErrHandlerFn(memory_, silentErrorHandler, nullptr) == KIN_SUCCESS, "KINSetErrHandlerFn");
        check(KINInit(memory_, residualFunction, u_) == KIN_SUCCESS, "KINInit");
        check(KINSetUserData(memory_, &system) == KIN_SUCCESS, "KINSetUserData");
        check(KINSetLinearSolver(memory_, linearSolver_, tangent_) == KINLS_SUCCESS, "KINSetLinearSolver");
        check(KINSetJacFn(memory_, jacobianFunction) == KINLS_SUCCESS, "KINSetJacFn");
    } catch (...) {
        release();
        throw;
    }
}

KinsolSession::~KinsolSession() { release(); }

void KinsolSession::release() noexcept
{
    if (memory_) KINFree(&memory_);
    if (linearSolver_) SUNLinSolFree(linearSolver_);
    if (tangent_) SUNMatDestroy(tangent_);
    if (residualScale_) N_VDestroy(residualScale_);
    if (unknownScale_) N_VDestroy(unknownScale_);
    if (u_) N_VDestroy(u_);
    if (context_) SUNContext_Free(&context_);
    memory_ = nullptr;
    linearSolver_ = nullptr;
    tangent_ = nullptr;
    residualScale_ = unknownScale_ = u_ = nullptr;
}

int KinsolSession::solve(int strategy) { return KINSol(memory_, u_, strategy, unknownScale_, residualScale_); }

std::string KinsolSession::flagName(int flag)
{
    // KINGetReturnFlagName of SUNDIALS 6.4 answers "NONE" for the system-function flags.
    switch (flag) {
    case KIN_SYSFUNC_FAIL: return "KIN_SYSFUNC_FAIL";
    case KIN_FIRST_SYSFUNC_ERR: return "KIN_FIRST_SYSFUNC_ERR";
    case KIN_REPTD_SYSFUNC_ERR: return "KIN_REPTD_SYSFUNC_ERR";
    default: break;
    }
    char* name = KINGetReturnFlagName(flag);
    std::string out = name ? name : "flag " + std::to_string(flag);
    std::free(name);
    return out;
}

}  // namespace tyrelab::numerics
