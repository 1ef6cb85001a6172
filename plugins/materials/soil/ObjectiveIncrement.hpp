#pragma once
// The objective (Jaumann) stress increment of one step, shared by the soil laws: the
// Hughes-Winget scheme of docs/materials.md ("hypoelastic"). From the mid-step velocity gradient
// L of MaterialBatch, Q = (I - dt W/2)^-1 (I + dt W/2) (the Cayley transform of the spin,
// orthogonal to round-off) and the strain increment dt D. The elastic increment belongs to the
// mid-step: half of it is rotated with the stress, half added after (second order), so a rigid
// rotation rotates the stress exactly and keeps its invariants (docs/soil-materials.md).
#include "Kinematics.hpp"

#include "tyrelab/Cayley.hpp"

namespace tyrelab::soil {

using materials::tensorOf;
using materials::voigtOf;

struct ObjectiveIncrement {
    Mat3 rotation;  // Q
    Mat3 strain;    // dt D

    ObjectiveIncrement(const Mat3& velocityGradient, double dt)
    {
        const Mat3 Ldt = dt * velocityGradient;
        rotation = cayley(0.25 * (Ldt - Ldt.transpose()));
        strain = 0.5 * (Ldt + Ldt.transpose());
    }

    // Q (A + dA/2) Q^T + dA/2: A carried through the step with the elastic increment dA.
    Mat3 advance(const Mat3& A, const Mat3& increment) const
    {
        const Mat3 half = 0.5 * increment;
        return rotation * (A + half) * rotation.transpose() + half;
    }

    Mat3 deviatoricStrain() const { return strain - strain.trace() / 3.0 * Mat3::Identity(); }
};

inline Mat3 deviatorOf(const Mat3& s)
{
    return s - s.trace() / 3.0 * Mat3::Identity();
}

// J2' = s_ij s_ij / 2 (soil.md).
inline double secondInvariant(const Mat3& deviator)
{
    return 0.5 * deviator.squaredNorm();
}

// A history span shorter than the batch needs is a caller bug, not bad input.
inline void requireHistory(const MaterialBatch& b, std::size_t perPoint, const char* material)
{
    if (b.history.size() < b.stress.size() * perPoint)
        throw std::invalid_argument(std::string(material) + ": batch of " + std::to_string(b.stress.size()) +
                                    " points with " + std::to_string(b.history.size()) + " history values (" +
                                    std::to_string(perPoint) + " per point)");
}

}  // namespace tyrelab::soil
