#include "TyreInflation.hpp"

#include "TyreInspection.hpp"

#include "tyrelab/Csv.hpp"

#include <fstream>

namespace tyrelab::tyre {

ParamSet TyreInflation::params()
{
    ParamSet p;
    addTyreTestParams(p);
    return p;
}

TyreInflation::TyreInflation(const ConfigNode& node, const Registry& registry) : source_(node["tyre"])
{
    initial_ = unloadedDimensions(source_.build(), source_.options().model, source_.shape());
    TyreTestConfig c = tyreTestConfig(source_, node["tyre"].value(), node, source_.size().outerRadius() + kRoadClearance);
    engine_.emplace(node, registry, std::move(c.analysis), std::move(c.plugins));
}

InflatedShape inflatedShape(const CsvTable& h, std::size_t row, const TyreDimensions& initial)
{
    // The crown probes sit on the tread centre at the bottom (outwards = -z) and the top (+z).
    const double bottom = -h.numbers("probe_crown_bottom.uz[m]")[row], top = h.numbers("probe_crown_top.uz[m]")[row];
    InflatedShape s;
    s.radialGrowth = 0.5 * (bottom + top);
    s.widthGrowth = h.numbers("probe_side_right.uy[m]")[row] - h.numbers("probe_side_left.uy[m]")[row];
    s.outerRadius = initial.outerRadius + s.radialGrowth;
    s.sectionWidth = initial.sectionWidth + s.widthGrowth;
    return s;
}

void TyreInflation::run(RunContext& ctx)
{
    const auto dir = engine_->run(ctx, "engine");
    const CsvTable history = CsvTable::read(dir / "history.csv");
    const InflatedShape s = inflatedShape(history, history.rows() - 1, initial_);
    const json engine = json::parse(std::ifstream(dir / "summary.json"));
    ctx.summary["outer_radius"] = s.outerRadius;
    ctx.summary["section_width"] = s.sectionWidth;
    ctx.summary["radial_growth"] = s.radialGrowth;
    ctx.summary["width_growth"] = s.widthGrowth;
    ctx.summary["unloaded_outer_radius"] = initial_.outerRadius;
    ctx.summary["unloaded_section_width"] = initial_.sectionWidth;
    ctx.summary["engine"] = engine;
    ctx.log.info("inflated: outer radius " + std::to_string(s.outerRadius) + " m (+" + std::to_string(1e3 * s.radialGrowth) +
                 " mm), section width " + std::to_string(s.sectionWidth) + " m (+" + std::to_string(1e3 * s.widthGrowth) + " mm)");
}

}  // namespace tyrelab::tyre
