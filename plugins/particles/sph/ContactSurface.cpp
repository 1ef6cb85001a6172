#include "ContactSurface.hpp"

#include "OrderedSum.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace tyrelab::sph {

// Parallel over particles, each surface in turn; the reaction sums come out in a fixed order
// for a given thread count (OrderedSum.hpp).
double applyContacts(std::vector<ContactSurface>& surfaces, ParticleSet& p, double time)
{
    double power = 0.0;
    for (ContactSurface& s : surfaces) {
        const Vec3 vs = s.motion.velocityAt(time);
        const Vec3 ref = s.referencePoint();
        // Per particle: stiffness, the force on the surface (3), its moment about ref (3), power.
        const auto sums = orderedSum<8>(p.real, [&](std::size_t i) {
            std::array<double, 8> out{};
            const double r = 0.5 * p.spacing[i];
            Vec3 n;
            const double d = s.shape.distance(p.x[i] - s.motion.displacement, n);
            if (d >= r) return out;
            const double m = p.mass[i];
            const double k = s.penaltyScale * p.rho0[i] * p.soundSpeed[i] * p.soundSpeed[i] * p.spacing[i];
            double fn = 0.0;
            if (s.formulation == ContactSurface::Formulation::Penalty) {
                fn = k * (r - d);
                out[0] = k;
            } else {
                const double q = r / std::max(d, 0.25 * r);
                fn = 0.25 * k * r * (q * q * q * q - 1.0);
                out[0] = k * q * q * q * q * q;
            }
            const Vec3 vrel = p.v[i] - vs;
            const double vn = vrel.dot(n);
            const double stick = 2.0 * std::sqrt(k * m);
            fn = std::max(fn - s.damping * stick * vn, 0.0);
            Vec3 f = fn * n;
            const Vec3 vt = vrel - vn * n;
            const double slip = vt.norm();
            if (s.friction > 0.0 && slip > 0.0) f -= std::min(s.friction * fn, stick * slip) / slip * vt;
            p.a[i] += f / m;
            const Vec3 contactPoint = p.x[i] - d * n;
            const Vec3 moment = (contactPoint - ref).cross(f);
            out = {out[0], -f[0], -f[1], -f[2], -moment[0], -moment[1], -moment[2], f.dot(p.v[i])};
            return out;
        });
        s.stiffness = sums[0];
        s.force = Vec3(sums[1], sums[2], sums[3]);
        s.moment = Vec3(sums[4], sums[5], sums[6]);
        power += sums[7];
    }
    return power;
}

}  // namespace tyrelab::sph
