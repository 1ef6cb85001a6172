// Plugin "tyre": the parametric FE tyre (mesh source "tyre": comprehensive and simplified
// models, rigid rim) and its rigid-road tests (docs/tyre.md).
#include "TyreBuild.hpp"
#include "TyreInflation.hpp"
#include "TyreLoadDeflection.hpp"
#include "TyreMeshSource.hpp"

#include "tyrelab/PluginApi.hpp"

namespace {

void registerAll(tyrelab::Registrar& r)
{
    using namespace tyrelab::tyre;
    r.add<TyreMeshSource>(tyrelab::ComponentKind::MeshSource, "tyre",
                          "radial tyre from its size code and shape parameters: comprehensive (rubber-matrix "
                          "solids + cord shells) or simplified (layered composite shells) model, tread, bead fillers, rigid rim",
                          TyreMeshSource::params());
    r.add<TyreBuild>(tyrelab::ComponentKind::Analysis, "tyre.build",
                     "generate a tyre and write it (tyre.vtu, model.json) with its counts, masses and mesh checks",
                     TyreBuild::params());
    r.add<TyreInflation>(tyrelab::ComponentKind::Analysis, "tyre.inflation",
                         "the tyre inflated on its held rim (static): outer radius, section width and their growth",
                         TyreInflation::params());
    r.add<TyreLoadDeflection>(tyrelab::ComponentKind::Analysis, "tyre.load_deflection",
                              "the inflated tyre on its held rim pressed by a rising rigid road (static steps): "
                              "deflection, contact patch, pressures and footprint per load, beside the published curve",
                              TyreLoadDeflection::params());
}

}  // namespace

TYRELAB_PLUGIN("tyre", "0.1.0", "parametric FE truck tyre and its rigid-road tests", registerAll)
