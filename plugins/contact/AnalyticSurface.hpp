#pragma once
// Rigid analytic surfaces for contact: a plane, a cylinder (a drum, contact on its outside,
// optionally of finite length and with a semicircular cleat across it) and a disc (a plate,
// e.g. a bevameter's). Each has a reference point and an axis (the cylinder's axis; the
// normal of a plane or disc) about which it may spin; its pose is the translation of the
// reference point and the angle turned about the axis. A query gives the signed gap of a point
// (> 0 outside the solid) and the outward normal there.
//
// The disc is a solid cylinder of its radius, `thickness` deep behind its face, with two
// features a point can touch: the face (normal = the disc's axis) and the rim (radial normal).
// Which one holds a point inside the solid depends on where it came from, not on where it is:
// a point that entered through the face is pushed back out along the axis however far it is
// from the rim, one that entered from the side is pushed out radially. The caller keeps that
// history (RigidSurfaceContact: the point's side of the face and of the rim in the last step).
// Catching a side-entering point by the face instead gave it a penetration of about the
// sinkage at once, and the penalty force then threw the soil away (docs/soil-tests.md, the
// FE plate drops on soil_and_foam).
#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Parameters.hpp"

#include <Eigen/Core>

namespace tyrelab::contact {

using Eigen::Vector3d;

// The feature of the disc that holds a point (Face for the other shapes).
enum class SurfaceFeature { Face, Rim };

struct SurfaceQuery {
    bool inRange = false;  // the point is where the surface can touch it (disc radius, cylinder length)
    bool beside = false;   // disc: the point lies outside the rim (in-plane radius > the disc's)
    double gap = 0.0;      // signed distance along the normal [m], < 0: penetration
    Vector3d normal = Vector3d::Zero();  // outward unit normal of the rigid solid at the closest point
};

class AnalyticSurface {
public:
    enum class Shape { Plane, Cylinder, Disc };

    static ParamSet params();
    explicit AnalyticSurface(const ConfigNode& node);

    Shape shape() const { return shape_; }
    const Vector3d& referencePoint() const { return point_; }  // at pose zero
    const Vector3d& axis() const { return axis_; }
    // The point x against the surface translated by `shift` and turned by `angle` about its axis,
    // held by `feature` (the disc's; the other shapes have the face only).
    SurfaceQuery query(const Vector3d& x, const Vector3d& shift, double angle,
                       SurfaceFeature feature = SurfaceFeature::Face) const;

private:
    Shape shape_ = Shape::Plane;
    Vector3d point_ = Vector3d::Zero();  // plane point, cylinder centre (mid-length on the axis), disc centre
    Vector3d axis_ = Vector3d::UnitZ();  // unit: plane/disc normal, cylinder axis
    double radius_ = 0.0;                // cylinder or disc radius
    double halfLength_ = 0.0;            // cylinder: half its length (+inf: unbounded)
    double thickness_ = 0.0;             // disc: depth behind its face within which it catches points
    // Cleat on the cylinder: a circular ridge of radius cleatRadius_ along the axis, its top
    // cleatHeight_ above the drum surface, at angle cleatAngle_ from cleatDirection_ at pose 0.
    bool cleat_ = false;
    double cleatRadius_ = 0.0, cleatHeight_ = 0.0, cleatAngle_ = 0.0;
    Vector3d cleatDirection_ = Vector3d::Zero(), cleatBinormal_ = Vector3d::Zero();
};

}  // namespace tyrelab::contact
