#pragma once
// Where a model's mesh comes from: a structured generator (block, cylinder/ring), an imported
// file (Gmsh), or a deck. Configured by its own declared parameters, named by "type".
#include "tyrelab/Component.hpp"
#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/fe/Mesh.hpp"

namespace tyrelab::fe {

class MeshSource : public Component {
public:
    ~MeshSource() override;
    virtual Mesh build() const = 0;
    // The parts of an explicit.dynamics model the source defines for its own element sets, as
    // config JSON: {"parts": [...], "rigid_bodies": [...]} (a generated tyre knows its materials,
    // sections and rim). A config that gives no "parts" (or "rigid_bodies") takes these. Default:
    // none (an empty object).
    virtual json defaultModel() const;
};

}  // namespace tyrelab::fe
