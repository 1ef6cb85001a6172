#pragma once
// The parallel loop over the chunks of a block, with results that do not depend on the
// number of threads: each chunk writes only its own elements' slots, and the block totals
// are reduced in a fixed order. Chunks are split into kGroups contiguous groups (a partition
// fixed by the block size alone); a group's chunks run in order on one thread and its sum
// goes to its own entry of a stack array, which is then added up in group order. So the
// floating-point hourglass work is the same for 1, 2 or 64 threads, and nothing is allocated.
// Exceptions (a material refusing a state) are carried out of the parallel region.
#include "tyrelab/fe/ElementFormulation.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <exception>
#include <limits>

namespace tyrelab::elements {

struct ChunkResult {
    double stableTimeStep = std::numeric_limits<double>::infinity();
    double hourglassWork = 0.0;
    std::int64_t invertedElement = -1;  // smallest index of an inverted element of the chunk

    void noteInverted(std::int64_t e)
    {
        if (invertedElement < 0 || e < invertedElement) invertedElement = e;
    }
};

// Blocks below this many elements run on one thread: waking a team costs more than their
// elements (and far more on a loaded machine). Kernels far dearer per element than a one-point
// hexahedron (shells with layered sections, solid-shells) pass a smaller count.
constexpr std::size_t kParallelElements = 2048;

// kernel(first element, element count) -> ChunkResult, for chunks of `width` elements.
template <class Kernel>
fe::BlockStepResult forEachChunk(std::size_t elements, int width, Kernel&& kernel,
                                 std::size_t parallelElements = kParallelElements)
{
    constexpr std::int64_t kGroups = 256;
    const auto chunks = static_cast<std::int64_t>((elements + width - 1) / width);
    std::array<double, kGroups> work{};
    double dt = std::numeric_limits<double>::infinity();
    std::int64_t inverted = std::numeric_limits<std::int64_t>::max();
    std::exception_ptr failure;
    // The partition is the same on one thread or many, so are the results.
#pragma omp parallel for schedule(static) reduction(min : dt, inverted) if (elements >= parallelElements)
    for (std::int64_t g = 0; g < kGroups; ++g) {
        double w = 0.0;
        try {
            for (std::int64_t k = chunks * g / kGroups; k < chunks * (g + 1) / kGroups; ++k) {
                const auto first = static_cast<std::size_t>(k) * static_cast<std::size_t>(width);
                const ChunkResult r = kernel(first, static_cast<int>(std::min<std::size_t>(width, elements - first)));
                dt = std::min(dt, r.stableTimeStep);
                if (r.invertedElement >= 0) inverted = std::min(inverted, r.invertedElement);
                w += r.hourglassWork;
            }
        } catch (...) {
#pragma omp critical(tyrelab_solid_elements_failure)
            if (!failure) failure = std::current_exception();
        }
        work[g] = w;
    }
    if (failure) std::rethrow_exception(failure);
    fe::BlockStepResult result;
    result.stableTimeStep = dt;
    for (double w : work) result.hourglassWork += w;
    if (inverted != std::numeric_limits<std::int64_t>::max()) result.invertedElement = inverted;
    return result;
}

}  // namespace tyrelab::elements
