#pragma once
// Analysis "soil.shear_box" (soil.md, virtual test 3): half model (symmetry plane y = 0) of a
// soil block in a rigid split box. A rigid top plate carries the normal force and is free
// vertically; the upper half of the box is fixed, the lower half (its end walls and floor)
// moves horizontally. FE (one-point hexahedra, the walls as boundary conditions) or SPH (a
// particle lattice, the walls as rigid bodies), ShearBoxModels.hpp. Two phases per normal
// pressure: consolidation (force ramped), then shear (lower half displaced). Shear stress = the
// fixed half's horizontal force over the block's cross-section L × W.
#include "SoilEngines.hpp"
#include "tyrelab/EngineRun.hpp"
#include "SoilMaterial.hpp"

#include "tyrelab/Parameters.hpp"

#include <string>
#include <vector>

namespace tyrelab::soiltest {

class ShearBox : public Analysis {
public:
    ShearBox(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();
    std::vector<double> normalPressures() const;

private:
    struct Test {
        double normalPressure;
        EngineRun engine;
    };
    std::string method_;
    bool constantArea_ = false;
    double area_, duration_, travel_;
    std::vector<Test> tests_;
    std::vector<std::string> fixedHalf_;  // parts whose x forces sum to the shear force (the same box for every pressure)
};

}  // namespace tyrelab::soiltest
