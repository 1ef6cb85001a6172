#include "TyreParts.hpp"

namespace tyrelab::tyre {

namespace {

ParamSet rubber(double e, double nu, double density)
{
    ParamSet p;
    p.number("E", "Young's modulus").inUnit("Pa").positive().withDefault(e);
    p.number("nu", "Poisson's ratio").min(0.0).max(0.5, true).withDefault(nu);
    p.number("density", "density").inUnit("kg/m^3").positive().withDefault(density);
    return p;
}

ParamSet cord(double e, double nu, double g, double density, double diameter)
{
    ParamSet p;
    p.number("E", "Young's modulus of the cord").inUnit("Pa").positive().withDefault(e);
    p.number("nu", "Poisson's ratio of the cord").min(0.0).max(0.5, true).withDefault(nu);
    p.number("G", "shear modulus of the cord").inUnit("Pa").positive().withDefault(g);
    p.number("density", "density of the cord").inUnit("kg/m^3").positive().withDefault(density);
    p.number("diameter", "cord diameter").inUnit("m").positive().withDefault(diameter);
    return p;
}

ParamSet ply(double thickness, double ends)
{
    ParamSet p;
    p.number("thickness", "ply thickness the cord volume fraction refers to").inUnit("m").positive().withDefault(thickness);
    p.number("ends_per_m", "cord end count per unit width").inUnit("1/m").positive().withDefault(ends);
    return p;
}

ParamSet mooneyRivlin(double density, double c10, double c01)
{
    ParamSet p;
    p.number("density", "density").inUnit("kg/m^3").positive().withDefault(density);
    p.number("C10", "Mooney-Rivlin C10").inUnit("Pa").min(0.0).withDefault(c10);
    p.number("C01", "Mooney-Rivlin C01").inUnit("Pa").min(0.0).withDefault(c01);
    p.number("poisson_ratio", "initial Poisson's ratio (sets the bulk modulus)").min(0.0).max(0.5, true).withDefault(0.499);
    return p;
}

json elastic(const json& m)
{
    return {{"type", "elastic"},
            {"density", m["density"]},
            {"youngs_modulus", m["E"]},
            {"poisson_ratio", m["nu"]}};
}

// A cord-rubber ply from its constituents (plugin composite, Halpin-Tsai and the rule of mixtures).
json cordPly(const json& cordM, const json& rubberM, const json& plyM)
{
    const double e = rubberM["E"].get<double>(), nu = rubberM["nu"].get<double>();
    return {{"type", "orthotropic_elastic"},
            {"constituents",
             {{"cord", cordM},
              {"rubber", {{"E", e}, {"nu", nu}, {"G", e / (2.0 * (1.0 + nu))}, {"density", rubberM["density"]}}},
              {"ply", plyM}}}};
}

json mooney(const json& m)
{
    json j = m;
    j["type"] = "mooney_rivlin";
    return j;
}

json withSection(json element, json plies)
{
    element["section"] = {{"plies", std::move(plies)}};
    return element;
}

}  // namespace

ParamSet tyreMaterialParams()
{
    ParamSet p;
    auto object = [&](const char* name, const char* doc, ParamSet fields) {
        p.object(name, doc, std::move(fields)).withDefault(json::object());
    };
    object("carcass_rubber", "carcass rubber (matrix of the carcass plies)", rubber(11.032e6, 0.49, 1190));
    object("belt_rubber", "belt rubber (matrix of the belt plies)", rubber(13.79e6, 0.49, 1190));
    object("carcass_cord", "carcass cord", cord(63.6e9, 0.3, 45.54e9, 6677, 0.6e-3));
    object("belt_cord", "belt cord", cord(106e9, 0.3, 75.9e9, 6563, 0.8e-3));
    object("carcass_ply", "carcass cord-rubber ply", ply(1.0e-3, 400));
    object("belt_ply", "belt cord-rubber ply", ply(1.5e-3, 400));
    object("bead_filler_1", "bead filler, inner layer", mooneyRivlin(882, 0.392e6, 1.268e6));
    object("bead_filler", "bead filler, outer layer", mooneyRivlin(881, 0.392e6, 1.268e6));
    object("tread_base_1", "tread base over the shoulder (region 9)", mooneyRivlin(869, 0.41e6, 1.44e6));
    object("tread_base", "tread base over the crown (regions 10-14)", mooneyRivlin(596, 0.51e6, 1.86e6));
    object("tread_cap_1", "tread cap over the shoulder (region 9)", mooneyRivlin(693, 0.67e6, 2.46e6));
    object("tread_cap", "tread cap over the crown (regions 10-14)", mooneyRivlin(693, 0.67e6, 2.46e6));
    object("rim", "rim steel (a rigid body: density for mass and inertia, modulus for the contact stiffness)",
             rubber(200e9, 0.3, 7860));
    return p;
}

ParamSet tyreFormulationParams()
{
    ParamSet p;
    // Objects of any keys: the element's own parameters are checked by its plugin.
    // The solid-shell inverts in the crown's inner layer under inflation in this stack (between the
    // radial ply and the -22 deg belt); the fully integrated hexahedron holds.
    p.add("matrix", ParamType::Object, "rubber matrix layers of the comprehensive model")
        .withDefault(json{{"type", "hex8_full"}});
    p.add("cord_shell", ParamType::Object, "cord shells of the comprehensive model (fully integrated)")
        .withDefault(json{{"type", "shell_full"}});
    p.add("laminate_shell", ParamType::Object, "layered composite shells of the simplified model")
        .withDefault(json{{"type", "shell_full"}});
    p.add("solid", ParamType::Object, "tread, bead fillers and rim (one-point, stiffness hourglass control)")
        .withDefault(json{{"type", "hex8_reduced"}});
    return p;
}

std::vector<std::string> tyrePartPlugins()
{
    return {"materials", "composite", "solid_elements", "solid_shell", "shell_elements"};
}

json tyreParts(TyreModel model, const TyreShape& s, const json& m, const json& f)
{
    const json carcassPly = cordPly(m["carcass_cord"], m["carcass_rubber"], m["carcass_ply"]);
    const json beltPly = cordPly(m["belt_cord"], m["belt_rubber"], m["belt_ply"]);
    const json carcassRubber = elastic(m["carcass_rubber"]), beltRubber = elastic(m["belt_rubber"]);
    auto cordLayer = [](double thickness, double angle, const json& material, int points) {
        return json{{"thickness", thickness}, {"angle_deg", angle}, {"material", material}, {"points", points}};
    };
    auto part = [](const std::string& name, json material, json element) {
        return json{{"name", name}, {"elements", name}, {"material", std::move(material)}, {"element", std::move(element)}};
    };
    json parts = json::array();
    if (model == TyreModel::Comprehensive) {
        // One ply per cord shell, two points through it (some bending stiffness for its rotations).
        parts.push_back(part("carcass_rubber", carcassRubber, f["matrix"]));
        parts.push_back(part("belt_rubber", beltRubber, f["matrix"]));
        parts.push_back(part("sidewall_cords", carcassRubber,
                             withSection(f["cord_shell"], {cordLayer(s.sidewallCord, 90, carcassPly, 2)})));
        parts.push_back(part("crown_cords", carcassRubber,
                             withSection(f["cord_shell"], {cordLayer(s.crownCord, 90, carcassPly, 2)})));
        parts.push_back(part("belt_minus", beltRubber,
                             withSection(f["cord_shell"], {cordLayer(s.beltCord, -s.beltAngleDeg, beltPly, 2)})));
        parts.push_back(part("belt_plus", beltRubber,
                             withSection(f["cord_shell"], {cordLayer(s.beltCord, s.beltAngleDeg, beltPly, 2)})));
    } else {
        // Plies from the shell's bottom (outer) face up to the cavity; one point each at its mid-thickness.
        auto rubberLayer = [](double thickness, const json& material) {
            return json{{"thickness", thickness}, {"material", material}};
        };
        parts.push_back(part("sidewall_laminate", carcassRubber,
                             withSection(f["laminate_shell"],
                                         {cordLayer(s.sidewallCord, 90, carcassPly, 1), rubberLayer(s.sidewallRubber, carcassRubber),
                                          cordLayer(s.sidewallCord, 90, carcassPly, 1), rubberLayer(s.sidewallRubber, carcassRubber),
                                          cordLayer(s.sidewallCord, 90, carcassPly, 1)})));
        parts.push_back(part("crown_laminate", carcassRubber,
                             withSection(f["laminate_shell"],
                                         {cordLayer(s.beltCord, s.beltAngleDeg, beltPly, 1), rubberLayer(s.crownBeltRubber, beltRubber),
                                          cordLayer(s.beltCord, -s.beltAngleDeg, beltPly, 1),
                                          rubberLayer(s.crownCarcassRubber, carcassRubber),
                                          cordLayer(s.crownCord, 90, carcassPly, 1)})));
    }
    // A cap cut away by grooves over all its regions leaves no part.
    const bool shoulderCap = hasCap(s, 9);
    bool crownCap = false;
    for (int region = 10; region <= kRegions; ++region) crownCap = crownCap || hasCap(s, region);
    for (const char* name : {"tread_base_1", "tread_base", "tread_cap_1", "tread_cap", "bead_filler_1", "bead_filler"})
        if ((name != std::string("tread_cap_1") || shoulderCap) && (name != std::string("tread_cap") || crownCap)) {
            json material = mooney(m[name]);
            // The simplified model's tread base and fillers stand on the shell's mid-surface, so they
            // overlap the outer half of the stack, whose mass the laminate already has: their density
            // is scaled to the comprehensive model's thickness over theirs (same mass, same outer shape).
            if (model == TyreModel::Simplified) {
                const std::string n = name;
                const double treadBaseTop = 0.5 * s.crownStack() + s.treadBase;
                const double fillerTop = 0.5 * s.sidewallStack() + s.beadFillerThickness;
                const double scale = n == "tread_base"     ? (treadBaseTop - s.crownBeltRubber) / treadBaseTop
                                     : n == "tread_base_1" ? (treadBaseTop - s.sidewallRubber) / treadBaseTop
                                     : n.rfind("bead_filler", 0) == 0 ? (fillerTop - s.sidewallRubber) / fillerTop
                                                                      : 1.0;
                material["density"] = material["density"].get<double>() * scale;
            }
            parts.push_back(part(name, material, f["solid"]));
        }
    json rim = part("rim", elastic(m["rim"]), f["solid"]);
    rim["rigid"] = true;
    parts.push_back(rim);
    const json bodies = json::array({{{"name", "rim"},
                                      {"parts", {"rim"}},
                                      {"nodes", "rim"},
                                      {"reference_point", {0.0, 0.0, 0.0}},
                                      {"rotation_axis", {0.0, 1.0, 0.0}}}});
    return {{"parts", parts}, {"rigid_bodies", bodies}};
}

}  // namespace tyrelab::tyre
