#pragma once
// Analysis "soil.identify" (soil.md, virtual test 4; terramechanics.md "Identification"): runs
// the plate-sinkage test at several radii and the shear box at several normal pressures on one
// soil, identifies Bekker n, k_c, k_phi (identify.bekker) and Mohr–Coulomb/Janosi c, φ, K0,
// K_slope (identify.shear) from their tables, writes the identified soil in the terramechanics
// "soil" shape (soil.json, ready for "soil": {"from": [...]}) and a report that compares the
// fitted curves with the simulated points and c, φ with the law's own shear strength at the
// tested pressures (SoilMaterial.hpp, shearStrength). An optional second plate-sinkage test
// (compare_sinkage, e.g. FE beside SPH) is identified and reported beside the first.
#include "SoilEngines.hpp"
#include "tyrelab/EngineRun.hpp"
#include "SoilMaterial.hpp"

#include "tyrelab/Parameters.hpp"

#include <memory>
#include <vector>

namespace tyrelab::soiltest {

class SoilIdentify : public Analysis {
public:
    SoilIdentify(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();

private:
    std::string source_;
    std::shared_ptr<Analysis> sinkage_, shear_, compare_;  // compare_: the optional second sinkage test
    SoilMaterial soil_;
    std::vector<double> pressures_;
    json shearOptions_;  // the user's identify_shear keys
};

}  // namespace tyrelab::soiltest
