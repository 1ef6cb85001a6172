#include "AnalyticSurface.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>

namespace tyrelab::contact {

namespace {

Vector3d vectorOf(const ConfigNode& node, const std::string& key)
{
    const auto v = node.vector3(key);
    return {v[0], v[1], v[2]};
}

Vector3d unitOf(const ConfigNode& node, const std::string& key)
{
    const Vector3d v = vectorOf(node, key);
    if (!(v.norm() > 0.0)) throw node[key].error("a non-zero direction");
    return v.normalized();
}

}  // namespace

ParamSet AnalyticSurface::params()
{
    ParamSet cleat;
    cleat.number("radius", "radius of the cleat's circular section").inUnit("m").positive().required();
    cleat.number("height", "height of its top above the drum surface (default: its radius, a semicircle)")
        .inUnit("m")
        .positive();
    cleat.number("angle_deg", "angular position at the start, about the axis from `direction`").withDefault(0.0);
    cleat.add("direction", ParamType::Array, "direction from the axis of angle 0 (perpendicular to the axis)")
        .required();

    ParamSet p;
    p.string("shape", "plane (point, normal), cylinder (centre, axis, radius, length, cleat) or disc (centre, "
                      "normal, radius, thickness)")
        .oneOf({"plane", "cylinder", "disc"})
        .required();
    p.add("point", ParamType::Array, "a point of the plane").inUnit("m");
    p.add("normal", ParamType::Array, "outward normal of the plane or of the disc's contact face (towards the "
                                      "deformable side)");
    p.add("centre", ParamType::Array, "cylinder: a point on the axis, mid-length; disc: its centre").inUnit("m");
    p.add("axis", ParamType::Array, "cylinder axis direction");
    p.number("radius", "cylinder or disc radius").inUnit("m").positive();
    p.number("length", "cylinder length (default: unbounded)").inUnit("m").positive();
    p.number("thickness", "disc: depth behind its face within which it catches nodes (default: its radius)")
        .inUnit("m")
        .positive();
    p.object("cleat", "cylinder: a cleat across the drum (a circular ridge parallel to the axis)", cleat);
    return p;
}

AnalyticSurface::AnalyticSurface(const ConfigNode& node)
{
    const std::string shape = node.string("shape");
    auto only = [&](std::initializer_list<const char*> allowed) {
        for (const auto& [key, _] : node.value().items()) {
            if (key == "shape") continue;
            bool ok = false;
            for (const char* a : allowed) ok = ok || key == a;
            if (ok) continue;
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            throw node[key].fail("a " + shape + " takes " + list);
        }
        for (const char* a : allowed) {
            const bool optional = std::string(a) == "length" || std::string(a) == "cleat" || std::string(a) == "thickness";
            if (!optional && !node.has(a)) throw node.fail("a " + shape + " needs \"" + a + "\"");
        }
    };
    if (shape == "plane") {
        only({"point", "normal"});
        shape_ = Shape::Plane;
        point_ = vectorOf(node, "point");
        axis_ = unitOf(node, "normal");
    } else if (shape == "cylinder") {
        only({"centre", "axis", "radius", "length", "cleat"});
        shape_ = Shape::Cylinder;
        point_ = vectorOf(node, "centre");
        axis_ = unitOf(node, "axis");
        radius_ = node.number("radius");
        halfLength_ = node.has("length") ? 0.5 * node.number("length") : std::numeric_limits<double>::infinity();
        if (node.has("cleat")) {
            const ConfigNode c = node["cleat"];
            cleat_ = true;
            cleatRadius_ = c.number("radius");
            cleatHeight_ = c.has("height") ? c.number("height") : cleatRadius_;
            if (cleatHeight_ > 2.0 * cleatRadius_)
                throw c["height"].fail("a cleat of radius " + std::to_string(cleatRadius_) +
                                       " m is at most twice its radius high");
            cleatAngle_ = c.number("angle_deg") * std::numbers::pi / 180.0;
            const Vector3d d = vectorOf(c, "direction");
            const Vector3d perpendicular = d - d.dot(axis_) * axis_;
            if (!(perpendicular.norm() > 1e-9 * std::max(d.norm(), 1e-300)))
                throw c["direction"].fail("the direction of angle 0 must not be parallel to the axis");
            cleatDirection_ = perpendicular.normalized();
            cleatBinormal_ = axis_.cross(cleatDirection_);
        }
    } else {
        only({"centre", "normal", "radius", "thickness"});
        shape_ = Shape::Disc;
        point_ = vectorOf(node, "centre");
        axis_ = unitOf(node, "normal");
        radius_ = node.number("radius");
        thickness_ = node.has("thickness") ? node.number("thickness") : radius_;
    }
}

SurfaceQuery AnalyticSurface::query(const Vector3d& x, const Vector3d& shift, double angle,
                                    SurfaceFeature feature) const
{
    SurfaceQuery q;
    const Vector3d r = x - (point_ + shift);
    switch (shape_) {
    case Shape::Plane:
        q.inRange = true;
        q.gap = r.dot(axis_);
        q.normal = axis_;
        break;
    case Shape::Disc: {
        const double h = r.dot(axis_);
        const Vector3d inPlane = r - h * axis_;
        const double d = inPlane.norm();
        q.beside = d > radius_;
        if (feature == SurfaceFeature::Face) {
            q.inRange = !q.beside && h > -thickness_;
            q.gap = h;
            q.normal = axis_;
        } else {
            q.inRange = h < 0.0 && h > -thickness_ && d > 0.0;
            if (!q.inRange) break;
            q.gap = d - radius_;
            q.normal = inPlane / d;
        }
        break;
    }
    case Shape::Cylinder: {
        const double along = r.dot(axis_);
        const Vector3d radial = r - along * axis_;
        const double d = radial.norm();
        q.inRange = std::abs(along) <= halfLength_ && d > 0.0;
        if (!q.inRange) break;
        q.gap = d - radius_;
        q.normal = radial / d;
        if (cleat_) {
            // The cleat's section: a circle whose centre turns with the drum; the union of the
            // drum and the cleat is the solid, so the smaller of the two gaps holds.
            const double theta = cleatAngle_ + angle;
            const Vector3d centre =
                (radius_ + cleatHeight_ - cleatRadius_) * (std::cos(theta) * cleatDirection_ + std::sin(theta) * cleatBinormal_);
            const Vector3d rel = radial - centre;
            const double dc = rel.norm();
            if (dc > 0.0 && dc - cleatRadius_ < q.gap) {
                q.gap = dc - cleatRadius_;
                q.normal = rel / dc;
            }
        }
        break;
    }
    }
    return q;
}

}  // namespace tyrelab::contact
