// The step's numerical helpers (plugins/particles/sph): the cube root from a nearby guess
// (CubeRoot.hpp) against libm's cbrt, and the ordered sums over particles (OrderedSum.hpp):
// the serial sum to rounding, every term taken once, the same bits run after run.
#include "CubeRoot.hpp"
#include "OrderedSum.hpp"

#include <doctest/doctest.h>

#include <omp.h>

#include <cmath>
#include <vector>

using namespace tyrelab::sph;

TEST_CASE("sph cube root from a guess: 3 ulps within 10 % of the root, 5e-15 within 30 %, not from half of it")
{
    double worstNear = 0.0, worstWide = 0.0, fromHalf = 0.0;
    for (double x = 1e-3; x < 10.0; x *= 1.0137) {
        const double root = std::cbrt(x);
        const auto error = [&](double off) { return std::abs(cubeRootNear(x, root * (1.0 + off)) / root - 1.0); };
        for (const double off : {-0.1, -0.03, 1e-9, 0.0, 0.05, 0.1}) worstNear = std::max(worstNear, error(off));
        for (const double off : {-0.3, 0.3}) worstWide = std::max(worstWide, error(off));
        fromHalf = std::max(fromHalf, error(-0.5));
    }
    CHECK(worstNear <= 6.7e-16);
    CHECK(worstWide < 5e-15);
    CHECK(fromHalf > 1e-9);  // the documented limit of three steps is real
}

TEST_CASE("sph ordered sums: every term once, the serial sum to rounding, the same bits on every run")
{
    const std::size_t n = 100003;
    std::vector<double> values(n), touched(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) values[i] = std::sin(0.37 * double(i)) * (1.0 + 1e-3 * double(i % 17));
    double serial0 = 0.0, serial1 = 0.0;
    for (std::size_t i = 0; i < n; ++i) serial0 += values[i], serial1 += values[i] * values[i];

    const int saved = omp_get_max_threads();
    omp_set_num_threads(2);
    const auto sum = [&] {
        return orderedSum<2>(n, [&](std::size_t i) {
            touched[i] += 1.0;
            return std::array<double, 2>{values[i], values[i] * values[i]};
        });
    };
    const auto first = sum();
    for (int run = 0; run < 5; ++run) {
        const auto again = sum();
        CHECK(again[0] == first[0]);
        CHECK(again[1] == first[1]);
    }
    omp_set_num_threads(saved);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(touched[i] == 6.0);
    CHECK(first[0] == doctest::Approx(serial0).epsilon(1e-12));
    CHECK(first[1] == doctest::Approx(serial1).epsilon(1e-12));
}
