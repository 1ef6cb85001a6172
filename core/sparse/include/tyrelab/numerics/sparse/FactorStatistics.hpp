#pragma once
// What a sparse factorisation cost: for logs, benchmarks and the memory a user must budget.
#include <cstdint>
#include <string>

namespace tyrelab::numerics {

struct FactorStatistics {
    std::string method;                 // back end and ordering, e.g. "CHOLMOD supernodal LLT, METIS"
    int size = 0;                       // n
    std::int64_t matrix_nonzeros = 0;   // stored entries of A
    std::int64_t factor_nonzeros = 0;   // stored entries of the factors (L, or L and U)
    std::size_t factor_bytes = 0;       // memory held by the factors
    double analyse_seconds = 0.0;       // last symbolic analysis
    double factorise_seconds = 0.0;     // last numeric factorisation
    int analyses = 0;
    int factorisations = 0;             // attempted, the failed ones too (a singular matrix)
};

}  // namespace tyrelab::numerics
