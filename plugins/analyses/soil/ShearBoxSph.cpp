// soil.shear_box by SPH (docs/soil-tests.md "soil.shear_box"; soil.md virtual test 3: "half
// model (symmetry), 400 × 200 × 240 mm block (40 × 20 × 24 particles) in a rigid box of a top
// plate, a fixed upper half and a moving lower half").
#include "ShearBoxModels.hpp"

#include "QuasiStatic.hpp"

#include <cmath>
#include <string>

namespace tyrelab::soiltest {

namespace {

json box(std::array<double, 3> lo, std::array<double, 3> hi) { return {{"box", {{"min", lo}, {"max", hi}}}}; }

}  // namespace

ShearBoxModel sphShearBox(const ShearBoxSetup& b, double s)
{
    const double L = b.length, W = b.width, H = b.height, mid = 0.5 * H;
    // Frame parts are boxes one spacing thick, across the slab and past its symmetry planes.
    // The upper and lower end walls stop s/4 short of the split plane: the particle layers next
    // to it (centres s/2 from it, contact radius s/2) touch only their own half's walls, and
    // a gap of s/2 separates the halves' frames as in a real box. The upper walls reach 2s
    // above the soil so the settling plate stays between them.
    const double t = s, gap = 0.25 * s;
    // Constant area: the lower half reaches `back` behind the upper one, the travel in whole
    // spacings (the lattices of both halves then line up), so soil of the lower half lies under
    // all of the upper half from the first step to the last.
    const double back = b.constantArea ? s * std::ceil(b.shearDisplacement / s - 1e-9) : 0.0;
    const auto fixed = [&](const char* name, std::array<double, 3> lo, std::array<double, 3> hi) {
        return json{{"name", name}, {"shape", box(lo, hi)}, {"velocity", {0.0, 0.0, 0.0}}};
    };
    const auto moving = [&](const char* name, std::array<double, 3> lo, std::array<double, 3> hi) {
        return json{{"name", name},
                    {"shape", box(lo, hi)},
                    {"velocity", {1.0, 0.0, 0.0}},
                    {"curve", rampSpeed(b.shearDisplacement, b.duration, b.duration)}};
    };
    // The top plate, free in z only, carries the normal force along the consolidation ramp and
    // holds it. Its mass is that of one particle layer under it: the plate on the contact springs
    // of that layer then vibrates at c/s like a particle, which the particles' time step
    // integrates stably, and its inertia stays negligible.
    json plate = {{"name", "top_plate"},
                  {"shape", box({0.0, -t, H}, {L, W + t, H + t})},
                  {"velocity", {0.0, 0.0, 0.0}},
                  {"free", {"z"}},
                  {"mass", b.density * L * W * s},
                  {"force", {0.0, 0.0, -b.normalPressure * L * W}},
                  {"force_curve", smoothRamp(b.duration)},
                  {"gravity", false}};
    json bodies = {fixed("upper_xmin", {-t, -t, mid + gap}, {0.0, W + t, H + 2.0 * t}),
                   fixed("upper_xmax", {L, -t, mid + gap}, {L + t, W + t, H + 2.0 * t}),
                   moving(lowerFrame[0], {-back - t, -t, -t}, {-back, W + t, mid - gap}),
                   moving(lowerFrame[1], {L, -t, -t}, {L + t, W + t, mid - gap}),
                   moving(lowerFrame[2], {-back - t, -t, -t}, {L + t, W + t, 0.0}),
                   plate};
    // One body, or with the longer lower half two of the same soil (their particles interact as
    // one continuum).
    const auto soilBody = [&](const char* name, std::array<double, 3> lo, std::array<double, 3> hi) {
        return json{{"name", name}, {"region", box(lo, hi)}, {"spacing", s}, {"material", b.material}};
    };
    json soil = b.constantArea ? json{soilBody("soil", {0.0, 0.0, mid}, {L, W, H}), soilBody("soil_lower", {-back, 0.0, 0.0}, {L, W, mid})}
                               : json{soilBody("soil", {0.0, 0.0, 0.0}, {L, W, H})};
    std::vector<std::string> fixedHalf = {"upper_xmin", "upper_xmax", "top_plate"};
    if (b.constantArea) {
        // The flanges, fixed parts of the upper frame at its walls' level, cover the lower half's
        // top beyond the upper half, with the lower frame's end walls passing under them all the
        // travel. Frictionless (the contact law's default), they hold that soil down without
        // dragging it.
        bodies.push_back(fixed("flange_xmin", {-back - 2.0 * t, -t, mid + gap}, {0.0, W + t, mid + gap + t}));
        bodies.push_back(fixed("flange_xmax", {L, -t, mid + gap}, {L + back + 2.0 * t, W + t, mid + gap + t}));
        fixedHalf.insert(fixedHalf.end(), {"flange_xmin", "flange_xmax"});
    }
    json analysis = {
        {"type", "sph.dynamics"},
        {"bodies", soil},
        // The half model's symmetry plane y = 0 and the box's side wall y = W, frictionless: a
        // mirror plane has no kernel deficiency, a wall would soften the particles next to it.
        {"symmetry_planes", {{{"point", {0, 0, 0}}, {"normal", {0, 1, 0}}}, {{"point", {0.0, W, 0.0}}, {"normal", {0, -1, 0}}}}},
        {"rigid_bodies", bodies},
        {"damping", {{"fraction", b.dampingFraction}, {"frequency_hz", b.f1}}},
        {"time", {{"end", 2.0 * b.duration}}},
        {"output", {{"history_interval", b.duration / static_cast<double>(b.points)}, {"fields", false}}}};
    return {std::move(analysis), std::move(fixedHalf)};
}

}  // namespace tyrelab::soiltest
