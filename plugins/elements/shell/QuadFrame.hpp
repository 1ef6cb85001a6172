#pragma once
// The co-rotational frame and flat projection of a 4-node shell element (docs/shell.md,
// "Kinematics"). The frame is LS-DYNA's invariant one: with s1, s2 the unit diagonals
// (x3 - x1, x2 - x4), e1 = (s1 + s2)/|..| bisects them, e2 = (s1 - s2)/|..|, e3 = e1 x e2 the
// normal of the mean plane (right-handed with the node order). It does not change when the
// nodes are renumbered cyclically and turns with the element's mean rotation whatever its
// in-plane distortion. Nodes are projected onto the mean plane (x, y); their heights z off it
// are the warping of the element (+-z_w for the twisted quad), which the elements transfer by
// rigid links from the flat element to the nodes (the warping correction).
#include "tyrelab/Material.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tyrelab::elements::shells {

using Vec3 = Eigen::Vector3d;

struct QuadFrame {
    Mat3 R;                          // rows e1, e2, e3: local = R (x - centre)
    double x[4], y[4], z[4];         // local coordinates of the nodes
    double area = 0.0;               // of the projected quad
    double b1[4], b2[4];             // dN_I/dx, dN_I/dy at the centre (one-point rule)

    // False for a degenerate element (a zero diagonal or a non-positive projected area).
    bool compute(const Vec3 (&p)[4])
    {
        Vec3 s1 = p[2] - p[0], s2 = p[1] - p[3];
        const double l1 = s1.norm(), l2 = s2.norm();
        if (!(l1 > 0.0) || !(l2 > 0.0)) return false;
        s1 /= l1;
        s2 /= l2;
        Vec3 e1 = s1 + s2, e2 = s1 - s2;
        const double n1 = e1.norm(), n2 = e2.norm();
        if (!(n1 > 0.0) || !(n2 > 0.0)) return false;
        e1 /= n1;
        e2 /= n2;
        R.row(0) = e1.transpose();
        R.row(1) = e2.transpose();
        R.row(2) = e1.cross(e2).transpose();
        const Vec3 c = 0.25 * (p[0] + p[1] + p[2] + p[3]);
        for (int a = 0; a < 4; ++a) {
            const Vec3 l = R * (p[a] - c);
            x[a] = l[0];
            y[a] = l[1];
            z[a] = l[2];
        }
        area = 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
        if (!(area > 0.0)) return false;
        const double f = 0.5 / area;
        b1[0] = f * (y[1] - y[3]);
        b1[1] = f * (y[2] - y[0]);
        b1[2] = f * (y[3] - y[1]);
        b1[3] = f * (y[0] - y[2]);
        b2[0] = f * (x[3] - x[1]);
        b2[1] = f * (x[0] - x[2]);
        b2[2] = f * (x[1] - x[3]);
        b2[3] = f * (x[2] - x[0]);
        return true;
    }

    // Longest side (of the projection) [m]. One square root of the largest square (std::hypot,
    // guarding against overflow that element sizes never reach, was 2.5 % of a shell's cycle).
    double longestSide() const
    {
        double l2 = 0.0;
        for (int a = 0; a < 4; ++a) {
            const int b = (a + 1) % 4;
            const double dx = x[b] - x[a], dy = y[b] - y[a];
            l2 = std::max(l2, dx * dx + dy * dy);
        }
        return std::sqrt(l2);
    }

    // Largest warping height over sqrt(area): 0 for a flat element.
    double warping() const
    {
        double w = 0.0;
        for (double h : z) w = std::max(w, std::abs(h));
        return w / std::sqrt(area);
    }

    // True if every corner of the projection turns counter-clockwise (a convex quad).
    bool convex() const
    {
        for (int a = 0; a < 4; ++a) {
            const int b = (a + 1) % 4, d = (a + 3) % 4;
            if (!((x[b] - x[a]) * (y[d] - y[a]) - (y[b] - y[a]) * (x[d] - x[a]) > 0.0)) return false;
        }
        return true;
    }

    // Flanagan-Belytschko hourglass shape vector, gamma_I = h_I - (h . x) b1_I - (h . y) b2_I,
    // h = (1, -1, 1, -1): orthogonal to the linear fields, so it sees only the hourglass mode.
    void hourglassVector(double (&g)[4]) const
    {
        const double h[4] = {1.0, -1.0, 1.0, -1.0};
        double hx = 0.0, hy = 0.0;
        for (int a = 0; a < 4; ++a) {
            hx += h[a] * x[a];
            hy += h[a] * y[a];
        }
        for (int a = 0; a < 4; ++a) g[a] = h[a] - hx * b1[a] - hy * b2[a];
    }
};

// Local velocities of the flat element: v^ = R v, w^ = R w, and the rigid links from the
// nodes to their projections, v_flat = v - w x (z e3): vx -= z wy, vy += z wx.
inline void localVelocities(const QuadFrame& f, const Vec3 (&v)[4], const Vec3 (&w)[4], double (&vl)[4][3],
                            double (&wl)[4][3])
{
    for (int a = 0; a < 4; ++a) {
        const Vec3 lv = f.R * v[a], lw = f.R * w[a];
        for (int i = 0; i < 3; ++i) {
            vl[a][i] = lv[i];
            wl[a][i] = lw[i];
        }
        vl[a][0] -= f.z[a] * wl[a][1];
        vl[a][1] += f.z[a] * wl[a][0];
    }
}

// Local nodal forces and moments of the flat element back to global nodal forces and moments,
// with the moments of the in-plane forces on the rigid links, m += (z fy, -z fx, 0): the power
// of f on v_flat is f . v + w . (z fy, -z fx, 0).
inline void globalForces(const QuadFrame& f, const double (&fl)[4][3], const double (&ml)[4][3], double* force,
                         double* moment)
{
    for (int a = 0; a < 4; ++a) {
        const Vec3 lf(fl[a][0], fl[a][1], fl[a][2]);
        const Vec3 lm(ml[a][0] + f.z[a] * fl[a][1], ml[a][1] - f.z[a] * fl[a][0], ml[a][2]);
        const Vec3 gf = f.R.transpose() * lf, gm = f.R.transpose() * lm;
        for (int i = 0; i < 3; ++i) {
            force[3 * a + i] = gf[i];
            moment[3 * a + i] = gm[i];
        }
    }
}

}  // namespace tyrelab::elements::shells
