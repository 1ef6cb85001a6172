#pragma once
// Analysis "soil.plate_sinkage" (soil.md, virtual test 2, the bevameter): a quarter model of a
// soil box (symmetry planes x = 0 and y = 0, frictionless rigid walls on the far sides and the
// bottom, free top) into which a rigid circular plate of radius b centred on the symmetry axis
// is pushed by a prescribed sinkage ramp. FE: one-point hexahedra graded in depth and a
// `rigid_surface` disc contact; SPH: a particle lattice and a disc rigid body. Pressure is the
// plate force over the full plate area π b² (four times the quarter's force). Several radii
// give the `plate_radius,sinkage,pressure` table `identify.bekker` reads.
#include "SoilEngines.hpp"
#include "tyrelab/EngineRun.hpp"
#include "SoilMaterial.hpp"

#include "tyrelab/Parameters.hpp"

#include <string>
#include <vector>

namespace tyrelab::soiltest {

class PlateSinkage : public Analysis {
public:
    PlateSinkage(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();

private:
    struct Plate {
        double radius;
        EngineRun engine;
    };
    std::string method_;
    double duration_, settle_;
    std::vector<Plate> plates_;
};

}  // namespace tyrelab::soiltest
