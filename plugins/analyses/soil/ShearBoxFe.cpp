// soil.shear_box by FE (docs/soil-tests.md "soil.shear_box"; soil.md virtual test 3).
#include "ShearBoxModels.hpp"

#include "QuasiStatic.hpp"

#include <algorithm>
#include <cmath>

namespace tyrelab::soiltest {

namespace {

json nodeBox(std::array<double, 3> lo, std::array<double, 3> hi) { return {{"box_min", lo}, {"box_max", hi}}; }

json held(const char* set, const char* component) { return {{"nodes", set}, {"type", "fixed"}, {"components", {component}}}; }

json movedX(const char* set, double d) { return {{"nodes", set}, {"type", "displacement"}, {"components", {"x"}}, {"value", d}, {"curve", "ramp"}}; }

}  // namespace

ShearBoxModel feShearBox(const ShearBoxSetup& b, const std::vector<double>& div)
{
    const double L = b.length, W = b.width, H = b.height, mid = 0.5 * H;
    const double tol = 0.25 * std::min({L / div[0], W / div[1], H / div[2]});
    // The top plate is a rigid body of the top nodes, held in x, y and rotation, free in z: it
    // settles as one plate (soil.md: "free only vertically") rather than a pressure on free nodes,
    // and carries the normal force. The end walls' node sets stop short of the top nodes (they
    // move with the plate) and of the floor's (the floor carries them): each node of the lower
    // frame is in one set only, so the frame's reaction is summed once per node.
    const auto walls = [&](double d) {
        json w = {held("upper_xmin", "x"), held("upper_xmax", "x"), held("side_ymin", "y"), held("side_ymax", "y"),
                  held("zmin", "z"),
                  {{"rigid_body", "top_plate"}, {"type", "fixed"}, {"components", {"x", "y", "rx", "ry", "rz"}}}};
        for (const char* set : lowerFrame) w.push_back(d == 0.0 ? held(set, "x") : movedX(set, d));
        return w;
    };
    const json force = {0.0, 0.0, -b.normalPressure * L * W};
    const json ramped = {{"type", "rigid_body_force"}, {"rigid_body", "top_plate"}, {"force", force}, {"curve", "ramp"}};
    const json kept = {{"type", "rigid_body_force"}, {"rigid_body", "top_plate"}, {"force", force}};
    const json damping = {{{"fraction", b.dampingFraction}, {"frequency_hz", b.f1}}};
    json analysis = {
        {"type", "explicit.dynamics"},
        {"mesh",
         {{"type", "block"},
          {"size", {L, W, H}},
          {"divisions", {std::lround(div[0]), std::lround(div[1]), std::lround(div[2])}}}},
        {"parts",
         {{{"name", "soil"},
           {"elements", "all"},
           {"material", b.material},
           {"element", {{"type", "hex8_reduced"}, {"hourglass", {{"form", "stiffness"}, {"coefficient", 0.1}}}}}}}},
        // Nodes on the split plane z = H/2 belong to neither half (the gap of a real box).
        {"node_sets",
         {{"upper_xmin", nodeBox({-tol, -tol, mid + tol}, {tol, W + tol, H - tol})},
          {"upper_xmax", nodeBox({L - tol, -tol, mid + tol}, {L + tol, W + tol, H - tol})},
          {"lower_xmin", nodeBox({-tol, -tol, tol}, {tol, W + tol, mid - tol})},
          {"lower_xmax", nodeBox({L - tol, -tol, tol}, {L + tol, W + tol, mid - tol})},
          {"side_ymin", nodeBox({-tol, -tol, -tol}, {L + tol, tol, H - tol})},
          {"side_ymax", nodeBox({-tol, W - tol, -tol}, {L + tol, W + tol, H - tol})}}},
        {"rigid_bodies", {{{"name", "top_plate"}, {"nodes", "zmax"}}}},
        {"curves", {{"ramp", smoothRamp(b.duration)}}},
        {"steps",
         {{{"name", "consolidate"}, {"duration", b.duration}, {"boundary", walls(0.0)}, {"loads", {ramped}}, {"damping", damping}},
          {{"name", "shear"}, {"duration", b.duration}, {"boundary", walls(b.shearDisplacement)}, {"loads", {kept}}, {"damping", damping}}}},
        {"time", {{"safety", 0.9}}},
        {"output", {{"history_interval", b.duration / static_cast<double>(b.points)}}}};
    // The plate's x reaction is that of its nodes, the set zmax.
    return {std::move(analysis), {"upper_xmin", "upper_xmax", "zmax"}};
}

}  // namespace tyrelab::soiltest
