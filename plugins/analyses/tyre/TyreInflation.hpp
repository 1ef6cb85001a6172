#pragma once
// Analysis "tyre.inflation": the tyre on its held rim inflated to "pressure" by a follower load
// on the cavity wall, solved as a static step (dynamic relaxation). summary.json: outer_radius,
// section_width (inflated), radial_growth, width_growth; the engine's run in engine/ (its
// config.json re-runs it by hand: tyrelab run engine/config.json).
#include "TyreInspection.hpp"
#include "TyreMeshSource.hpp"
#include "TyreTest.hpp"

#include "tyrelab/Analysis.hpp"
#include "tyrelab/Csv.hpp"
#include "tyrelab/EngineRun.hpp"
#include "tyrelab/Registry.hpp"

#include <optional>

namespace tyrelab::tyre {

// Rim-to-probe measures of a tyre at one row of an engine history.
struct InflatedShape {
    double outerRadius = 0.0, sectionWidth = 0.0, radialGrowth = 0.0, widthGrowth = 0.0;
};
// From the probes' displacements in `row` of history.csv and the undeformed dimensions.
InflatedShape inflatedShape(const CsvTable& history, std::size_t row, const TyreDimensions& initial);

class TyreInflation : public Analysis {
public:
    TyreInflation(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();

private:
    TyreMeshSource source_;
    TyreDimensions initial_;
    std::optional<EngineRun> engine_;
};

}  // namespace tyrelab::tyre
