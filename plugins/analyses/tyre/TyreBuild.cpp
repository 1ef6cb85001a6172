#include "TyreBuild.hpp"

#include "TyreInspection.hpp"

#include "tyrelab/EngineRun.hpp"
#include "tyrelab/Material.hpp"
#include "tyrelab/VtkXml.hpp"

#include <array>
#include <cmath>

namespace tyrelab::tyre {

namespace {

// Volume of a hexahedron and area of a quadrilateral by 2 x 2 (x 2) Gauss points of the
// trilinear / bilinear map.
double hexVolume(const fe::Mesh& m, std::span<const std::int32_t> n)
{
    const double g = 1.0 / std::sqrt(3.0);
    static constexpr int sx[8] = {-1, 1, 1, -1, -1, 1, 1, -1}, sy[8] = {-1, -1, 1, 1, -1, -1, 1, 1},
                         sz[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
    double v = 0.0;
    for (int p = 0; p < 8; ++p) {
        const double a = g * sx[p], b = g * sy[p], c = g * sz[p];
        double j[3][3] = {};
        for (int k = 0; k < 8; ++k) {
            const double d[3] = {0.125 * sx[k] * (1 + sy[k] * b) * (1 + sz[k] * c),
                                 0.125 * sy[k] * (1 + sx[k] * a) * (1 + sz[k] * c),
                                 0.125 * sz[k] * (1 + sx[k] * a) * (1 + sy[k] * b)};
            for (int r = 0; r < 3; ++r)
                for (int s = 0; s < 3; ++s) j[r][s] += d[r] * m.coordinates[3 * n[k] + s];
        }
        v += j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
             j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    }
    return v;
}

double quadArea(const fe::Mesh& m, std::span<const std::int32_t> n)
{
    const double g = 1.0 / std::sqrt(3.0);
    static constexpr int sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    double area = 0.0;
    for (int p = 0; p < 4; ++p) {
        const double a = g * sx[p], b = g * sy[p];
        std::array<double, 3> t1{}, t2{};
        for (int k = 0; k < 4; ++k)
            for (int s = 0; s < 3; ++s) {
                t1[s] += 0.25 * sx[k] * (1 + sy[k] * b) * m.coordinates[3 * n[k] + s];
                t2[s] += 0.25 * sy[k] * (1 + sx[k] * a) * m.coordinates[3 * n[k] + s];
            }
        area += std::hypot(t1[1] * t2[2] - t1[2] * t2[1], t1[2] * t2[0] - t1[0] * t2[2], t1[0] * t2[1] - t1[1] * t2[0]);
    }
    return area;
}

double densityOf(const json& material, const Registry& registry, const std::string& source)
{
    const auto root = std::make_shared<const json>(material);
    return registry.create<Material>(ComponentKind::Material, ConfigNode(root, source))->density();
}

}  // namespace

json partMasses(const fe::Mesh& mesh, const json& parts, const Registry& registry, const std::string& source)
{
    json masses = json::object();
    for (const auto& part : parts) {
        const std::string name = part["name"].get<std::string>();
        const std::string where = source + " (part " + name + ")";
        // Mass per unit volume of a solid, per unit area of a shell.
        double perMeasure = 0.0;
        const json& element = part["element"];
        if (element.contains("section")) {
            for (const auto& ply : element["section"]["plies"])
                perMeasure += ply["thickness"].get<double>() *
                              densityOf(ply.contains("material") ? ply["material"] : part["material"], registry, where);
        } else {
            perMeasure = densityOf(part["material"], registry, where);
            if (element.contains("thickness")) perMeasure *= element["thickness"].get<double>();
        }
        double measure = 0.0;
        for (const auto& ref : mesh.elementSets.at(part["elements"].get<std::string>())) {
            const auto& blk = mesh.blocks[ref.block];
            measure += blk.topology == fe::CellTopology::Hex8 ? hexVolume(mesh, blk.nodes(ref.element))
                                                              : quadArea(mesh, blk.nodes(ref.element));
        }
        masses[name] = perMeasure * measure;
    }
    return masses;
}

ParamSet TyreBuild::params()
{
    ParamSet p;
    addTyreParam(p);
    return p;
}

TyreBuild::TyreBuild(const ConfigNode& node, const Registry&)
    : tyreConfig_(node["tyre"].value()), source_(node["tyre"])
{
}

void TyreBuild::run(RunContext& ctx)
{
    const fe::Mesh mesh = source_.build();
    mesh.validate("tyre.build");
    const json model = source_.defaultModel();

    json counts = json::object(), byPart = json::object(), byRegion = json::object();
    long long hexes = 0, quads = 0;
    for (const auto& blk : mesh.blocks) {
        byPart[blk.name] = blk.size();
        (blk.topology == fe::CellTopology::Hex8 ? hexes : quads) += static_cast<long long>(blk.size());
    }
    for (const auto& [name, set] : mesh.elementSets)
        if (name.rfind("region_", 0) == 0) byRegion[name] = set.size();
    const long long rimElements = static_cast<long long>(mesh.elementSets.at(kRimPart).size());
    counts["hex8"] = hexes - rimElements;
    counts["quad4"] = quads;
    counts["rim"] = rimElements;
    counts["by_part"] = byPart;
    counts["by_region"] = byRegion;

    const json masses = partMasses(mesh, model["parts"], ctx.registry, "tyre.build");
    double tyreMass = 0.0;
    for (const auto& [name, m] : masses.items())
        if (name != kRimPart) tyreMass += m.get<double>();
    const ElementQuality quality = inspectElements(mesh);
    const TyreDimensions dims = unloadedDimensions(mesh, source_.options().model, source_.shape());

    const std::vector<char> tyreNode = tyreNodeMask(mesh);
    const long long tyreNodes = std::count(tyreNode.begin(), tyreNode.end(), char(1));

    auto& s = ctx.summary;
    s["size"] = source_.size().code;
    s["model"] = source_.options().model == TyreModel::Comprehensive ? "comprehensive" : "simplified";
    s["nodes"] = tyreNodes;
    s["elements"] = hexes + quads - rimElements;
    s["element_counts"] = counts;
    s["ties"] = mesh.ties.size();
    s["mass_tyre"] = tyreMass;
    s["mass_rim"] = masses[kRimPart];
    s["mass_by_part"] = masses;
    s["free_edges"] = countFreeEdges(mesh);
    s["inverted_elements"] = quality.inverted;
    s["min_scaled_jacobian"] = quality.minScaledJacobian;
    s["thin_layer_misordered"] = quality.thinLayerMisordered;
    s["outer_radius"] = dims.outerRadius;
    s["section_width"] = dims.sectionWidth;
    s["rim_radius"] = source_.size().rimRadius();

    // Cell data: part index, region (0 outside the carcass/belt stack), element id; point data:
    // 1 at tied nodes.
    std::vector<std::int32_t> connectivity, part, region;
    std::vector<std::int64_t> ids;
    std::vector<VtkCellType> types;
    std::vector<std::vector<int>> regionOf(mesh.blocks.size());
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) regionOf[b].assign(mesh.blocks[b].size(), 0);
    for (int r = 1; r <= kRegions; ++r) {
        const std::string name = regionSetName(r);
        if (mesh.elementSets.count(name))
            for (const auto& ref : mesh.elementSets.at(name)) regionOf[ref.block][ref.element] = r;
    }
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
        const auto& blk = mesh.blocks[b];
        for (std::size_t e = 0; e < blk.size(); ++e) {
            const auto nodes = blk.nodes(e);
            connectivity.insert(connectivity.end(), nodes.begin(), nodes.end());
            types.push_back(blk.topology == fe::CellTopology::Hex8 ? VtkCellType::Hexahedron : VtkCellType::Quad);
            part.push_back(static_cast<std::int32_t>(b));
            region.push_back(regionOf[b][e]);
            ids.push_back(blk.ids[e]);
        }
    }
    std::vector<std::int32_t> tied(mesh.nodeCount(), 0);
    for (const auto& t : mesh.ties) tied[t.node] = 1;
    VtkUnstructuredGrid grid;
    grid.points = mesh.coordinates;
    grid.cells = VtkCells(connectivity, types);
    grid.cellData.push_back(VtkDataArray("region", std::span<const std::int32_t>(region)).role(VtkDataArray::Role::Scalars));
    grid.cellData.push_back(VtkDataArray("part", std::span<const std::int32_t>(part)));
    grid.cellData.push_back(VtkDataArray("element_id", std::span<const std::int64_t>(ids)));
    grid.pointData.push_back(VtkDataArray("tied", std::span<const std::int32_t>(tied)));
    writeVtu(ctx.outputDir / "tyre.vtu", grid);
    json parts = json::array();
    for (const auto& blk : mesh.blocks) parts.push_back(blk.name);
    s["vtu_parts"] = parts;

    json modelConfig = model;
    modelConfig["mesh"] = tyreConfig_;
    modelConfig["mesh"]["type"] = "tyre";
    writeJson(ctx.outputDir / "model.json", modelConfig);
    ctx.log.info("tyre " + source_.size().code + ": " + std::to_string(tyreNodes) + " nodes, " +
                 std::to_string(hexes + quads - rimElements) + " elements, " + std::to_string(mesh.ties.size()) +
                 " tied nodes, tyre mass " + std::to_string(tyreMass) + " kg");
}

}  // namespace tyrelab::tyre
