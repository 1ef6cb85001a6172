#include "TyreMeshSource.hpp"

#include "TyreParts.hpp"

#include "tyrelab/Format.hpp"

#include <cmath>
#include <stdexcept>

namespace tyrelab::tyre {

ParamSet TyreMeshSource::params()
{
    ParamSet p;
    p.string("size", "tyre size code: metric W/AA R D (295/75R22.5, LT265/70R17) or flotation OD x W R D (31x10.50R15)")
        .withDefault("295/75R22.5");
    p.string("model", "comprehensive: rubber-matrix solid layers with cord shells; simplified: one layered composite "
                      "shell per region")
        .oneOf({"comprehensive", "simplified"})
        .withDefault("simplified");
    p.integer("sectors", "circumferential divisions of the carcass (regions 1-8) and the bead fillers").min(8).max(2000).withDefault(96);
    p.integer("refined_sectors", "circumferential divisions of regions 9-14 and the tread: a multiple of sectors")
        .min(8)
        .max(4000)
        .withDefault(192);
    p.number("rim_mass", "mass of the rim (a steel barrel of the rim width, its thickness from this mass)")
        .inUnit("kg")
        .positive()
        .withDefault(32.0);
    p.object("shape", "named contour and layer parameters (docs/tyre.md)", TyreShape::params()).withDefault(json::object());
    p.object("materials", "constituents and compounds; give only what differs from the defaults", tyreMaterialParams()).withDefault(json::object());
    p.object("formulations", "element formulations of the tyre's parts", tyreFormulationParams()).withDefault(json::object());
    return p;
}

void addTyreParam(ParamSet& p)
{
    p.object("tyre", "the tyre: size, model, sectors, shape, materials (the \"tyre\" mesh source)", TyreMeshSource::params())
        .withDefault(json::object());
}

TyreMeshSource::TyreMeshSource(const ConfigNode& node)
    : materials_(node["materials"].value()), formulations_(node["formulations"].value())
{
    try {
        size_ = TyreSize::parse(node.string("size"));
    } catch (const std::invalid_argument& e) {
        throw node["size"].fail(e.what());
    }
    shape_ = TyreShape::from(node["shape"], size_);
    options_.model = node.string("model") == "comprehensive" ? TyreModel::Comprehensive : TyreModel::Simplified;
    options_.sectors = static_cast<int>(node.integer("sectors"));
    options_.refinedSectors = static_cast<int>(node.integer("refined_sectors"));
    if (options_.refinedSectors % options_.sectors != 0)
        throw node["refined_sectors"].fail("refined_sectors " + std::to_string(options_.refinedSectors) +
                                           " is not a multiple of sectors " + std::to_string(options_.sectors) +
                                           ": the refined nodes of the seam are tied between coarse ones");
    options_.rimMass = node.number("rim_mass");
    options_.rimDensity = materials_["rim"]["density"].get<double>();
    if (!std::isfinite(rimThickness(size_, shape_, options_))) throw node["rim_mass"].fail("a rim of " + formatNumber(options_.rimMass) + " kg does not fit inside the rim radius");
    try {
        contour_.emplace(size_, shape_);
    } catch (const std::invalid_argument& e) {
        throw node["shape"].fail(e.what());
    }
}

fe::Mesh TyreMeshSource::build() const { return buildTyreMesh(size_, shape_, *contour_, options_); }

json TyreMeshSource::defaultModel() const
{
    return tyreParts(options_.model, shape_, materials_, formulations_);
}

}  // namespace tyrelab::tyre
