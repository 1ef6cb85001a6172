#include "TyreShape.hpp"

#include "tyrelab/Format.hpp"

#include <algorithm>

namespace tyrelab::tyre {

ParamSet TyreShape::params()
{
    ParamSet p;
    p.number("rim_width", "rim width between the flanges (default 0.71 x section width)").inUnit("m").positive();
    p.number("bead_height", "radial height of the carcass's end above the rim seat (default 0.11 x section height)")
        .inUnit("m")
        .positive();
    p.number("bead_inset", "lateral inset of the carcass's end from the rim flange").inUnit("m").min(0.0).withDefault(0.012);
    p.number("bead_angle_deg", "lean of the carcass at the bead from radial, towards the tyre's centre plane")
        .inUnit("deg")
        .min(-45.0)
        .max(60.0)
        .withDefault(15.0);
    p.number("max_width_height", "height of the maximum section width above the rim, fraction of the section height")
        .min(0.2)
        .max(0.8)
        .withDefault(0.5);
    p.number("sidewall_curvature", "tangent length of the sidewall curves at their ends, fraction of their chord "
                                   "(larger: a fuller, rounder sidewall)")
        .min(0.2)
        .max(2.0)
        .withDefault(1.0);
    p.number("crown_radius", "transverse radius of the crown's mid-surface (default 2 x section width)").inUnit("m").positive();
    p.number("crown_width", "lateral width of the crown (belt) regions 10-14 (default 0.75 x section width)")
        .inUnit("m")
        .positive();
    p.number("shoulder_length", "meridional length of the shoulder region 9 (default 0.12 x section width)")
        .inUnit("m")
        .positive();
    p.number("tread_depth", "tread cap thickness, the groove depth").inUnit("m").positive().withDefault(0.022);
    p.number("tread_base", "tread base thickness over the stack").inUnit("m").positive().withDefault(0.011);
    p.number("shoulder_tread", "tread thickness where the shoulder (region 9) meets the sidewall, fraction of the "
                               "full tread: the tread tapers over the shoulder")
        .min(0.05)
        .max(1.0)
        .withDefault(0.35);
    p.add("grooves", ParamType::Array, "crown regions (9-14) whose tread cap is cut by a circumferential groove, on "
                                       "each side ([] for a slick tread)")
        .withDefault(json::array({11, 13}))
        .eachItem(ParamSpec::of("region", ParamType::Integer, "a region 9-14").min(9).max(14));
    p.number("groove_width", "meridional width of a groove").inUnit("m").positive().withDefault(0.012);
    p.number("bead_filler_height", "meridional length of region 1, which the bead filler covers").inUnit("m").positive().withDefault(0.045);
    p.number("bead_filler_thickness", "thickness of the bead filler over the carcass").inUnit("m").positive().withDefault(0.035);
    p.number("sidewall_rubber", "thickness of each of the two carcass-rubber layers of the sidewall").inUnit("m").positive().withDefault(0.004);
    p.number("crown_carcass_rubber", "thickness of the carcass rubber under the belt").inUnit("m").positive().withDefault(0.004);
    p.number("crown_belt_rubber", "thickness of the belt rubber between the belt plies").inUnit("m").positive().withDefault(0.004);
    p.number("sidewall_cord", "thickness of each of the three radial cord layers of the sidewall").inUnit("m").positive().withDefault(0.00033);
    p.number("crown_cord", "thickness of the radial cord layer under the belt").inUnit("m").positive().withDefault(0.001);
    p.number("belt_cord", "thickness of each of the two belt plies (+22 and -22 deg)").inUnit("m").positive().withDefault(0.0015);
    p.number("belt_angle_deg", "cord angle of the belt plies from the circumferential line (the upper ply +, the "
                               "lower -)")
        .inUnit("deg")
        .min(0.0)
        .max(90.0)
        .withDefault(22.0);
    return p;
}

TyreShape TyreShape::from(const ConfigNode& n, const TyreSize& size)
{
    const double w = size.sectionWidth, h = size.sectionHeight();
    auto orDefault = [&](const char* key, double value) { return n.has(key) ? n.number(key) : value; };
    TyreShape s;
    s.rimWidth = orDefault("rim_width", 0.71 * w);
    s.beadHeight = orDefault("bead_height", 0.11 * h);
    s.beadInset = n.number("bead_inset");
    s.beadAngleDeg = n.number("bead_angle_deg");
    s.maxWidthHeight = n.number("max_width_height");
    s.sidewallCurvature = n.number("sidewall_curvature");
    s.crownRadius = orDefault("crown_radius", 2.0 * w);
    s.crownWidth = orDefault("crown_width", 0.75 * w);
    s.shoulderLength = orDefault("shoulder_length", 0.12 * w);
    s.treadDepth = n.number("tread_depth");
    s.treadBase = n.number("tread_base");
    s.shoulderTread = n.number("shoulder_tread");
    for (const auto& g : n["grooves"].value()) s.grooves.push_back(g.get<int>());
    std::sort(s.grooves.begin(), s.grooves.end());
    if (std::adjacent_find(s.grooves.begin(), s.grooves.end()) != s.grooves.end())
        throw n["grooves"].fail("a region is named twice");
    s.grooveWidth = n.number("groove_width");
    s.beadFillerHeight = n.number("bead_filler_height");
    s.beadFillerThickness = n.number("bead_filler_thickness");
    s.sidewallRubber = n.number("sidewall_rubber");
    s.crownCarcassRubber = n.number("crown_carcass_rubber");
    s.crownBeltRubber = n.number("crown_belt_rubber");
    s.sidewallCord = n.number("sidewall_cord");
    s.crownCord = n.number("crown_cord");
    s.beltCord = n.number("belt_cord");
    s.beltAngleDeg = n.number("belt_angle_deg");

    // A check fails at its key when the user gave it, else at "shape" (a default from the size).
    auto at = [&](const char* key) { return n.has(key) ? n[key] : n; };
    if (!(s.rimWidth < w))
        throw at("rim_width").fail("the rim width " + formatNumber(s.rimWidth) + " m must be below the section width " +
                                   formatNumber(w) + " m");
    if (!(s.crownWidth < w))
        throw at("crown_width").fail("the crown width " + formatNumber(s.crownWidth) +
                                     " m must be below the section width " + formatNumber(w) + " m");
    if (!(s.crownRadius > 0.5 * s.crownWidth))
        throw at("crown_radius").fail("the crown radius " + formatNumber(s.crownRadius) + " m must exceed half the crown width");
    if (!(s.beadHeight < 0.4 * h))
        throw at("bead_height").fail("the bead height " + formatNumber(s.beadHeight) + " m must be below 0.4 x the section height");
    if (!(s.beadInset < 0.5 * s.rimWidth)) throw at("bead_inset").fail("the bead inset must be below half the rim width");
    const double tread = s.treadDepth + s.treadBase + 0.5 * s.crownStack();
    if (!(tread < 0.5 * h)) throw n.fail("tread and crown stack (" + formatNumber(tread) + " m) leave no sidewall");
    return s;
}

}  // namespace tyrelab::tyre
