// Benchmark of the sparse solvers (library tyrelab_sparse) on a box of trilinear hexahedra,
// linear elastic with consistent mass (tests/numerics/SparseTestSupport.hpp), clamped on the
// face x = 0: pattern from the connectivity, assembly of K and M, symbolic analysis, numeric
// factorisation of K − σM (time, entries of L, memory), one solve, and the 20 lowest modes
// with the Sturm check, then the Sturm check's indefinite factorisation on its own (the
// supernodal LLT that stops, and the LDLT that counts). The target: 20
// lowest modes of a 300 000-dof solid model in under 60 s. Peak memory is the process's
// maximum resident set (getrusage).
// Usage: bench_sparse [nx ny nz [modes]]; without arguments a ladder of sizes of a tyre-like
// slab (long, wide, 3 elements thick) up to ~300 000 dofs and of a cube (docs/solvers.md has
// the figures).
#include "SparseTestSupport.hpp"

#include "tyrelab/numerics/sparse/GeneralizedEigen.hpp"
#include "tyrelab/numerics/sparse/SymmetricFactor.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace tyrelab;
using namespace tyrelab::numerics;
using namespace tyrelab::test;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t)
{
    return std::chrono::duration<double>(Clock::now() - t).count();
}

double peakMiB()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void run(int nx, int ny, int nz, int modes)
{
    const double h = 0.01;
    const int nodes = (nx + 1) * (ny + 1) * (nz + 1);
    std::vector<bool> fixed(static_cast<std::size_t>(3 * nodes), false);
    for (int l = 0; l <= nz; ++l)
        for (int j = 0; j <= ny; ++j)
            for (int d = 0; d < 3; ++d) fixed[static_cast<std::size_t>(3 * (0 + (nx + 1) * (j + (ny + 1) * l)) + d)] = true;

    auto t = Clock::now();
    const ElementDofs connectivity = boxConnectivity(nx, ny, nz);
    auto dofs = std::make_shared<const DofMap>(DofMap::eliminating(fixed));
    auto pattern = std::make_shared<const SparsityPattern>(connectivity, dofs, SparsityPattern::Storage::Upper);
    const double patternSeconds = since(t);
    SparseSymmetric k(pattern), m(pattern);
    const Hex8Matrices e = hex8Elastic(h, h, h, 5e6, 0.45, 1100.0);  // rubber-like
    t = Clock::now();
    for (int el = 0; el < pattern->elementCount(); ++el) {
        k.addElement(el, e.k);
        m.addElement(el, e.m);
    }
    const double assemblySeconds = since(t);

    std::printf("\nbox %d x %d x %d hex8: %d dofs, %lld stored entries of K (upper), pattern %.2f s (%.0f MiB with scatter maps),"
                " assembly of K and M %.2f s\n",
                nx, ny, nz, pattern->size(), static_cast<long long>(pattern->nonZeros()), patternSeconds,
                static_cast<double>(pattern->bytes()) / 1048576.0, assemblySeconds);

    {
        SymmetricFactor factor;  // released before the eigen-solve factorises on its own
        const double sigma = -1e-8 * k.diagonal().mean() / m.diagonal().mean();  // the default shift of GeneralizedEigen
        factor.factoriseShifted(k, sigma, m);
        const auto& s = factor.statistics();
        t = Clock::now();
        const Eigen::VectorXd x = factor.solve(Eigen::VectorXd::Ones(pattern->size()));
        const double solveSeconds = since(t);
        std::printf("  %s: analysis %.2f s, factorisation %.2f s, L %lld entries (fill %.1f x), %.0f MiB; one solve %.3f s\n",
                    s.method.c_str(), s.analyse_seconds, s.factorise_seconds, static_cast<long long>(s.factor_nonzeros),
                    static_cast<double>(s.factor_nonzeros) / static_cast<double>(pattern->nonZeros()),
                    static_cast<double>(s.factor_bytes) / 1048576.0, solveSeconds);
        if (!x.allFinite()) std::printf("  solve: non-finite result\n");
        std::fflush(stdout);
    }

    if (modes <= 0) return;
    t = Clock::now();
    const EigenModes result = GeneralizedEigen({.modes = modes}).solve(k, m);
    const double eigenSeconds = since(t);
    std::printf("  %d lowest modes: %.2f s (%s, %d passes, %d restarts, %d solves, %d factorisations incl. Sturm check),"
                " f = %.2f ... %.2f Hz, backward error %.1e, peak memory %.0f MiB\n",
                modes, eigenSeconds, result.info.method.c_str(), result.info.passes, result.info.restarts,
                result.info.operator_applications, result.info.factorisations, result.frequency_hz[0],
                result.frequency_hz[result.frequency_hz.size() - 1], result.info.max_relative_residual, peakMiB());

    // The same solve without the Sturm check (the option a user trades the missed-mode guard
    // for): the inertia factorisation is what separates the two.
    t = Clock::now();
    const EigenModes unchecked = GeneralizedEigen({.modes = modes, .sturm_check = false}).solve(k, m);
    std::printf("  %d lowest modes without the Sturm check: %.2f s (%d solves, %d factorisations),"
                " largest frequency difference to the checked solve %.1e\n",
                modes, since(t), unchecked.info.operator_applications, unchecked.info.factorisations,
                (unchecked.frequency_hz - result.frequency_hz).cwiseAbs().maxCoeff() / result.frequency_hz.cwiseAbs().maxCoeff());

    // The Sturm check of the solve, on its own: K − βM with β just above the highest mode is
    // indefinite. The supernodal LLT stops at its first negative pivot; LDLT then counts them.
    const double top = result.eigenvalues[result.eigenvalues.size() - 1];
    const double beta = top + 1e-6 * std::abs(top - result.info.shift);
    SymmetricFactor sturm({.require_positive_definite = false, .expect_indefinite = true});
    sturm.analyse(k);
    SymmetricFactor strict;
    strict.analyse(k);
    t = Clock::now();
    try {
        strict.factoriseShifted(k, beta, m);
    } catch (const FactorisationError&) {
    }
    const double stoppedSeconds = since(t);
    sturm.factoriseShifted(k, beta, m);
    const auto& s = sturm.statistics();
    std::printf("  Sturm check at 1.000001 x the highest mode: %d eigenvalues below; %s %.2f s (the supernodal LLT stops"
                " after %.2f s); L %lld entries, %.0f MiB\n",
                sturm.inertia().negative, s.method.c_str(), s.factorise_seconds, stoppedSeconds,
                static_cast<long long>(s.factor_nonzeros), static_cast<double>(s.factor_bytes) / 1048576.0);
}

}  // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time, also into a log file
    std::printf("load average: ");
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
        char line[128] = {};
        if (std::fgets(line, sizeof line, f)) std::printf("%s", line);
        std::fclose(f);
    }
    if (argc >= 4) {
        run(std::atoi(argv[1]), std::atoi(argv[2]), std::atoi(argv[3]), argc >= 5 ? std::atoi(argv[4]) : 20);
        return 0;
    }
    // Tyre-like slab: a tread band developed flat, 3 elements through the thickness.
    for (int scale : {1, 2, 4}) run(100 * scale, 15 * scale, 3, 20);
    // Solid cube: the worst case for fill.
    for (int n : {10, 16, 22}) run(n, n, n, 20);
    return 0;
}
