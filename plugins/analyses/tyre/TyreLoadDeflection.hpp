#pragma once
// Analysis "tyre.load_deflection": the inflated tyre pressed on the rigid road, its rim held,
// the road raised by given deflections in turn, each a static step (dynamic relaxation: a
// displacement-controlled step has no free rigid-body mode, so it converges in a few thousand
// iterations). Two engine runs: the inflation alone (engine_inflation/), which gives the
// inflated radius, then inflation and loading with the road starting at that radius (engine/),
// so the deflection is the road's rise. Per deflection: the road's force, the contact patch's
// length, width and area, mean and peak contact pressure, the footprint
// (engine/footprint_road_deflection_N.csv).
//
// "deflections" gives the steps; "loads" (default 10 ... 45 kN) places one step at the
// reference tyre's published deflection for each load and one beyond the largest, then reads
// each load's deflection and patch off the computed curve (monotone cubic in the force). The
// published polynomial only places the steps; the results are the model's.
//
// summary.json: points[] (per load or deflection), steps[] (the computed states),
// vertical_stiffness (secant at the nominal 26.7 kN or the point nearest it);
// load_deflection.csv beside the published curve at the same pressure, and its plot.
#include "TyreInflation.hpp"
#include "TyreTest.hpp"

namespace tyrelab::tyre {

// The published static load-deflection polynomial of the 295/75R22.5 reference tyre at
// pressure p [Pa] (Chae 2006, docs/tyre.md "Sources"): F_z [N] at deflection d [m] (valid
// 345-1172 kPa), and its inverse.
double publishedLoad(double pressure, double deflection);
double publishedDeflection(double pressure, double load);

class TyreLoadDeflection : public Analysis {
public:
    TyreLoadDeflection(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();

private:
    TyreMeshSource source_;
    TyreDimensions initial_;
    double pressure_;
    std::vector<double> loads_;        // requested loads (empty: deflections given)
    std::vector<double> deflections_;  // the steps' deflections
    ConfigNode node_;
    std::optional<EngineRun> inflation_;
    TyreTestConfig loading_;  // its road is placed once the inflated radius is known
};

}  // namespace tyrelab::tyre
