#pragma once
// Mesh source "tyre": a radial tyre generated from its size code and named shape parameters
// (docs/tyre.md), the comprehensive or the simplified model, with its parts and rigid rim
// proposed to the explicit.dynamics config that names it. The same object is the "tyre" of
// every tyre.* analysis.
#include "TyreContour.hpp"
#include "TyreMesh.hpp"
#include "TyreShape.hpp"
#include "TyreSize.hpp"

#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Parameters.hpp"
#include "tyrelab/fe/MeshSource.hpp"

#include <optional>

namespace tyrelab::tyre {

// The "tyre" key of the tyre.* analyses: this source's object (default: the reference tyre).
void addTyreParam(ParamSet& p);

class TyreMeshSource : public fe::MeshSource {
public:
    explicit TyreMeshSource(const ConfigNode& node);
    fe::Mesh build() const override;
    json defaultModel() const override;
    static ParamSet params();

    const TyreSize& size() const { return size_; }
    const TyreShape& shape() const { return shape_; }
    const TyreMeshOptions& options() const { return options_; }
    const TyreContour& contour() const { return *contour_; }

private:
    TyreSize size_;
    TyreShape shape_;
    TyreMeshOptions options_;
    std::optional<TyreContour> contour_;
    json materials_, formulations_;
};

}  // namespace tyrelab::tyre
