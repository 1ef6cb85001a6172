#pragma once
// Analysis "soil.block_eigen" (soil.md, "Global mass-weighted damping"; issue 5, test 5): the
// fundamental frequency f of the soil box of the virtual tests, from an eigen-analysis of the FE
// box at rest (explicit.dynamics frequency step: base held, frictionless side walls; the soil's
// elastic moduli at rest, since small vibrations do not yield it), and the
// mass-weighted damping that gives the fraction zeta of critical at it, alpha = 4 pi zeta f —
// the "damping" the other tests and user runs take ({"alpha": ...}). The summary also gives the
// one-dimensional estimate c / (4 H) the tests use by default, for comparison.
#include "SoilEngines.hpp"
#include "tyrelab/EngineRun.hpp"

#include "tyrelab/Parameters.hpp"

#include <optional>

namespace tyrelab::soiltest {

class BlockEigen : public Analysis {
public:
    BlockEigen(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();

private:
    double fraction_, layerFrequency_, shearModulus_ = 0.0, bulkModulus_ = 0.0;
    std::optional<EngineRun> engine_;
};

}  // namespace tyrelab::soiltest
