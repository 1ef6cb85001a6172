#pragma once
// Analysis "soil.confined_compression" (soil.md, virtual test 1): a soil column on frictionless
// rigid walls (rollers on the sides and the bottom) under a pressure ramped on its top face, by
// one-point hexahedra on the explicit engine; or (method sph) a column of 2 × 2 particles across
// between four symmetry planes on a floor wall, compressed by a rigid plate driven to the strain
// at which the law reaches the pressure (the top pressure is then the plate force over the
// section). Uniaxial strain: ΔV/V0 = −u_top / H (FE), 1 − (z_max − z_min)/(z_max0 − z_min0)
// over the particle centres (SPH, free of the contact offsets). With a0 = a1 = a2 = 0 the soil carries no
// deviator and the curve must be the material's own loading curve p(ln(1 − ΔV/V0)).
#include "SoilEngines.hpp"
#include "tyrelab/EngineRun.hpp"
#include "SoilMaterial.hpp"

#include "tyrelab/Parameters.hpp"

#include <optional>
#include <string>

namespace tyrelab::soiltest {

class ConfinedCompression : public Analysis {
public:
    ConfinedCompression(const ConfigNode& node, const Registry& registry);
    void run(RunContext& ctx) override;
    static ParamSet params();

private:
    std::string method_;
    double height_, pressure_, duration_, section_;
    std::optional<EngineRun> engine_;
};

}  // namespace tyrelab::soiltest
