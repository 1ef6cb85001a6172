#pragma once
// Sums over the particles on the OpenMP threads with a result that depends on the thread count
// only, not on timing: each thread sums a static block, and the blocks' sums are added in thread
// order (OpenMP's reduction clause adds them in whatever order the threads arrive). The step's
// energy, power and contact-force sums were serial loops: on 2 threads, serial work at the
// memory's speed costs what the pair loops gain (docs/sph.md, "Performance").
#include <omp.h>

#include <array>
#include <cstddef>

namespace tyrelab::sph {

// sum over i in [0, n) of term(i), an std::array<double, N>; term may also update particle i.
template <std::size_t N, class Term>
std::array<double, N> orderedSum(std::size_t n, Term&& term)
{
    std::array<double, N> total{};
#pragma omp parallel
    {
        std::array<double, N> block{};
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            const std::array<double, N> t = term(i);
            for (std::size_t c = 0; c < N; ++c) block[c] += t[c];
        }
        const int threads = omp_get_num_threads();
#pragma omp for ordered schedule(static, 1)
        for (int thread = 0; thread < threads; ++thread) {
#pragma omp ordered
            for (std::size_t c = 0; c < N; ++c) total[c] += block[c];
        }
    }
    return total;
}

}  // namespace tyrelab::sph
