#pragma once
// x^(1/3) from a nearby guess, in arithmetic only: no libm call, so a loop of them vectorises.
// The SPH step takes two cube roots per particle (the smoothing length from the density, the
// rescaling of F to det F = rho0/rho); glibc's cbrt and its frexp/scalbn were 6 % of a step of
// the soil law (docs/sph.md, "Performance"). Both have a guess at hand: the previous smoothing
// length, and 1 for the rescaling factor.
namespace tyrelab::sph {

// Three steps of Halley's iteration y <- y (y^3 + 2x) / (2y^3 + x) for y^3 = x (x > 0, guess
// > 0). Its relative error goes from e to about 0.67 e^3 near the root: a guess within 10 % gives
// x^(1/3) to 3 ulps and one within 30 % to 5e-15, but one at half the root only to 1.5e-8. A
// step's density change moves the smoothing length by far less than 1 %.
inline double cubeRootNear(double x, double guess)
{
    double y = guess;
    for (int k = 0; k < 3; ++k) {
        const double y3 = y * y * y;
        y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
    }
    return y;
}

}  // namespace tyrelab::sph
