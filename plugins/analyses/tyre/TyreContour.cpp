#include "TyreContour.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace tyrelab::tyre {

namespace {

struct P2 {
    double y, r;
};

// Cubic Hermite curve from a (tangent ta) to b (tangent tb), parameter 0..1.
P2 hermite(P2 a, P2 ta, P2 b, P2 tb, double t)
{
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    return {h00 * a.y + h10 * ta.y + h01 * b.y + h11 * tb.y, h00 * a.r + h10 * ta.r + h01 * b.r + h11 * tb.r};
}

}  // namespace

TyreContour::TyreContour(const TyreSize& size, const TyreShape& s)
{
    const double rc = size.outerRadius() - s.treadDepth - s.treadBase - 0.5 * s.crownStack();
    const double b = 0.5 * s.crownWidth, rho = s.crownRadius;
    const double phi = std::asin(b / rho);
    const P2 crownEdge{b, rc - rho + rho * std::cos(phi)};
    const P2 crownTangent{std::cos(phi), -std::sin(phi)};
    const P2 maxWidth{0.5 * size.sectionWidth - 0.5 * s.sidewallStack(),
                      size.rimRadius() + s.maxWidthHeight * size.sectionHeight()};
    const double beta = s.beadAngleDeg * std::numbers::pi / 180.0;
    const P2 bead{0.5 * s.rimWidth - s.beadInset, size.rimRadius() + s.beadHeight};
    if (!(maxWidth.y > crownEdge.y))
        throw std::invalid_argument("the crown (half width " + std::to_string(b) +
                                    " m) reaches past the maximum section width; reduce crown_width");
    if (!(maxWidth.r < crownEdge.r) || !(bead.r < maxWidth.r))
        throw std::invalid_argument("max_width_height puts the maximum width above the crown edge or below the bead");
    auto chord = [](P2 a, P2 c) { return std::hypot(c.y - a.y, c.r - a.r); };
    const double k1 = s.sidewallCurvature * chord(crownEdge, maxWidth), k2 = s.sidewallCurvature * chord(maxWidth, bead);
    const P2 down{0.0, -1.0};
    const P2 beadTangent{-std::sin(beta), -std::cos(beta)};

    // The whole meridian sampled densely in arc length: crown arc, upper and lower curves.
    constexpr int samples = 4000;
    std::vector<P2> pts;
    for (int i = 0; i <= samples; ++i) {
        const double a = phi * i / samples;
        pts.push_back({rho * std::sin(a), rc - rho + rho * std::cos(a)});
    }
    const std::size_t crownEnd = pts.size() - 1;
    for (int i = 1; i <= samples; ++i)
        pts.push_back(hermite(crownEdge, {k1 * crownTangent.y, k1 * crownTangent.r}, maxWidth, {0.0, -k1}, double(i) / samples));
    for (int i = 1; i <= samples; ++i)
        pts.push_back(hermite(maxWidth, {k2 * down.y, k2 * down.r}, bead, {k2 * beadTangent.y, k2 * beadTangent.r},
                              double(i) / samples));
    std::vector<double> arc(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i) {
        arc[i] = arc[i - 1] + chord(pts[i - 1], pts[i]);
        if (pts[i].r > pts[i - 1].r + 1e-12 && i > crownEnd)
            throw std::invalid_argument("the sidewall rises again below the crown: lower sidewall_curvature or "
                                        "change bead_angle_deg");
    }
    length_ = arc.back();
    const double crownArc = arc[crownEnd];

    // Station arc lengths, centre outwards: crown regions 14 ... 10, then 9, 8 ... 2, 1.
    std::array<double, kRegions + 1> at{};
    int grooved = 0;
    for (int region = 10; region <= 14; ++region)
        grooved += std::count(s.grooves.begin(), s.grooves.end(), region) ? 1 : 0;
    if (grooved == 5) throw std::invalid_argument("grooves cut every crown region: no rib is left to carry the load");
    const double rib = (crownArc - grooved * s.grooveWidth) / (5 - grooved);
    if (!(rib > 0.25 * s.grooveWidth))
        throw std::invalid_argument("the grooves leave the crown ribs too narrow: fewer grooves or a smaller groove_width");
    for (int q = 1; q <= 5; ++q) {
        const int region = 15 - q;
        at[q] = at[q - 1] + (std::count(s.grooves.begin(), s.grooves.end(), region) ? s.grooveWidth : rib);
    }
    at[6] = crownArc + s.shoulderLength;
    at[kRegions] = length_;
    at[kRegions - 1] = length_ - s.beadFillerHeight;
    const double side = (at[kRegions - 1] - at[6]) / 7.0;
    if (!(side > 0.005))
        throw std::invalid_argument("shoulder_length and bead_filler_height leave no room for sidewall regions 2-8 "
                                    "(meridian " + std::to_string(length_) + " m)");
    for (int q = 7; q < kRegions - 1; ++q) at[q] = at[6] + side * (q - 6);

    for (int q = 0; q <= kRegions; ++q) {
        const auto it = std::lower_bound(arc.begin(), arc.end(), at[q]);
        std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - arc.begin()), 1, arc.size() - 1);
        const double f = (at[q] - arc[i - 1]) / std::max(arc[i] - arc[i - 1], 1e-300);
        MeridianPoint& m = stations_[q];
        m.y = pts[i - 1].y + f * (pts[i].y - pts[i - 1].y);
        m.r = pts[i - 1].r + f * (pts[i].r - pts[i - 1].r);
        // Tangent by central differences over neighbouring samples (the curve is C1).
        const std::size_t lo = i >= 2 ? i - 2 : 0, hi = std::min(i + 1, pts.size() - 1);
        const double ty = pts[hi].y - pts[lo].y, tr = pts[hi].r - pts[lo].r, tn = std::hypot(ty, tr);
        m.ny = -tr / tn;
        m.nr = ty / tn;
    }
    stations_[0].y = 0.0;
    stations_[0].ny = 0.0;
    stations_[0].nr = 1.0;
}

}  // namespace tyrelab::tyre
