#pragma once
// The Cayley transform cay(A) = (I - A)^-1 (I + A) of a 3 x 3 matrix: the second-order, always
// invertible approximation of exp(2A) that the explicit updates use for a step's deformation
// gradient (F <- cay(L dt / 2) F: shells, SPH) and rotation (Q = cay(W dt / 2), orthogonal for a
// skew W: the Hughes-Winget stress rotation of the hypoelastic and soil laws). The identity
// cay(A) = 2 (I - A)^-1 - I saves the product but measured 5-8 % slower per shell cycle as
// Eigen compiles it (bench_shell, interleaved), so the product form stays.
#include "tyrelab/Material.hpp"

#include <Eigen/LU>

namespace tyrelab {

inline Mat3 cayley(const Mat3& A)
{
    const Mat3 I = Mat3::Identity();
    return (I - A).inverse() * (I + A);
}

}  // namespace tyrelab
