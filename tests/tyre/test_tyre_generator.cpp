// The tyre generator (plugin tyre): size codes, the reference mesh counts of both models,
// a closed mesh (no free edges, the tied seam exact), valid elements in thick-shell order, and
// masses against densities and volumes computed here independently of the plugin.
#include "CliRunner.hpp"
#include "TestSupport.hpp"
#include "TyreInspection.hpp"
#include "TyreMeshSource.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <numbers>

using namespace tyrelab;
using namespace tyrelab::tyre;

namespace {

// The validated "tyre" object with these keys set.
ConfigNode tyreNode(const json& keys)
{
    const auto raw = std::make_shared<const json>(keys);
    const json valid = TyreMeshSource::params().validate(ConfigNode(raw, "test"));
    return ConfigNode(std::make_shared<const json>(valid), "test");
}

fe::Mesh tyreMesh(const json& keys) { return TyreMeshSource(tyreNode(keys)).build(); }

long long tyreNodes(const fe::Mesh& mesh)
{
    const auto used = tyreNodeMask(mesh);
    return std::count(used.begin(), used.end(), char(1));
}

std::map<fe::CellTopology, long long> tyreElements(const fe::Mesh& mesh)
{
    std::map<fe::CellTopology, long long> count;
    for (const auto& b : mesh.blocks)
        if (b.name != kRimPart) count[b.topology] += static_cast<long long>(b.size());
    return count;
}

using P3 = std::array<double, 3>;
P3 node(const fe::Mesh& m, std::int32_t n) { return {m.coordinates[3 * n], m.coordinates[3 * n + 1], m.coordinates[3 * n + 2]}; }
double tet(P3 a, P3 b, P3 c, P3 d)
{
    const P3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]},
        w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
}
// A hexahedron's volume by six tetrahedra around its 0-6 diagonal; a quad's area by two triangles.
double hexVolume(const fe::Mesh& m, std::span<const std::int32_t> n)
{
    static constexpr int t[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
    double v = 0.0;
    for (const auto& k : t) v += tet(node(m, n[k[0]]), node(m, n[k[1]]), node(m, n[k[2]]), node(m, n[k[3]]));
    return v;
}
double triangle(P3 a, P3 b, P3 c)
{
    const P3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    return 0.5 * std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
}
double quadArea(const fe::Mesh& m, std::span<const std::int32_t> n)
{
    return 0.5 * (triangle(node(m, n[0]), node(m, n[1]), node(m, n[2])) + triangle(node(m, n[0]), node(m, n[2]), node(m, n[3])) +
                  triangle(node(m, n[0]), node(m, n[1]), node(m, n[3])) + triangle(node(m, n[1]), node(m, n[2]), node(m, n[3])));
}
double measure(const fe::Mesh& m, const std::string& set)
{
    double sum = 0.0;
    for (const auto& r : m.elementSets.at(set)) {
        const auto& b = m.blocks[r.block];
        sum += b.topology == fe::CellTopology::Hex8 ? hexVolume(m, b.nodes(r.element)) : quadArea(m, b.nodes(r.element));
    }
    return sum;
}

json runBuild(const std::string& name, const std::string& sets)
{
    const auto dir = test::scratchDir(name);
    std::ofstream(dir / "build.json") << R"({"plugins": ["tyre", "materials", "composite", "solid_elements", "solid_shell", "shell_elements"],
 "analysis": {"type": "tyre.build", "tyre": {}}})";
    const auto r = test::runCli("run " + (dir / "build.json").string() + " --out " + (dir / "out").string() + " " + sets);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    return json::parse(std::ifstream(dir / "out" / "summary.json"));
}

}  // namespace

TEST_CASE("size codes: metric, prefixed, with service description, flotation; bad codes say why")
{
    const TyreSize s = TyreSize::parse("295/75R22.5");
    CHECK(s.sectionWidth == doctest::Approx(0.295));
    CHECK(s.sectionHeight() == doctest::Approx(0.22125));
    CHECK(s.rimDiameter == doctest::Approx(0.5715));
    CHECK(s.outerRadius() == doctest::Approx(0.507).epsilon(1e-9));
    CHECK(TyreSize::parse("LT265/70 R17 121/118S").aspectRatio == doctest::Approx(0.70));
    CHECK(TyreSize::parse("p205/55zr16").sectionWidth == doctest::Approx(0.205));
    CHECK(TyreSize::parse("295/80-22.5").aspectRatio == doctest::Approx(0.80));
    const TyreSize f = TyreSize::parse("31x10.50R15LT");
    CHECK(f.sectionWidth == doctest::Approx(10.5 * 0.0254));
    CHECK(f.outerRadius() == doctest::Approx(15.5 * 0.0254));
    for (const char* bad : {"", "295/75", "R22.5", "295/75R22.5X", "abc", "295/75R99", "95/75R22.5", "295/15R22.5"})
        CHECK_THROWS_AS(TyreSize::parse(bad), std::invalid_argument);
    try {
        TyreSize::parse("295/75R99");
    } catch (const std::invalid_argument& e) {
        CHECK(std::string(e.what()).find("rim diameter") != std::string::npos);
    }
}

TEST_CASE("the reference mesh at 96/192 sectors: 17 856 nodes / 24 192 elements and 8 832 elements; grooves cut the cap")
{
    const fe::Mesh full = tyreMesh({{"model", "comprehensive"}, {"shape", {{"grooves", json::array()}}}});
    CHECK(tyreNodes(full) == 17856);
    auto count = tyreElements(full);
    CHECK(count[fe::CellTopology::Quad4] == 11520);
    CHECK(count[fe::CellTopology::Hex8] == 7680 + 4992);
    const fe::Mesh simple = tyreMesh({{"model", "simplified"}, {"shape", {{"grooves", json::array()}}}});
    count = tyreElements(simple);
    CHECK(count[fe::CellTopology::Quad4] == 3840);
    CHECK(count[fe::CellTopology::Hex8] == 4992);
    // The default tread: four grooves (regions 11 and 13 on each side) remove 4 x 192 cap elements.
    const fe::Mesh grooved = tyreMesh({{"model", "simplified"}});
    CHECK(tyreElements(grooved)[fe::CellTopology::Hex8] == 4992 - 4 * 192);
}

TEST_CASE("the mesh is closed: no free edges with or without a tied seam; a missing tie or element opens it")
{
    for (const char* model : {"comprehensive", "simplified"})
        for (auto [coarse, fine] : {std::pair{96, 192}, {24, 48}, {16, 48}, {24, 24}}) {
            CAPTURE(model);
            CAPTURE(coarse);
            CAPTURE(fine);
            fe::Mesh mesh = tyreMesh({{"model", model}, {"sectors", coarse}, {"refined_sectors", fine}});
            mesh.validate("test");
            CHECK(countFreeEdges(mesh) == 0);
            const std::size_t ties = mesh.ties.size();
            CHECK(ties == std::size_t((fine - coarse) * 2 * (std::string(model) == "comprehensive" ? 3 : 1)));
            // Every tied node lies where its masters put it.
            for (const auto& t : mesh.ties)
                for (int k = 0; k < 3; ++k) {
                    double x = 0.0;
                    for (int i = 0; i < t.count; ++i) x += t.weights[i] * mesh.coordinates[3 * t.masters[i] + k];
                    CHECK(std::abs(x - mesh.coordinates[3 * t.node + k]) < 1e-12);
                }
            if (ties > 0) {
                fe::Mesh open = mesh;
                open.ties.pop_back();
                CHECK(countFreeEdges(open) > 0);
            }
            fe::Mesh holed = mesh;
            auto& shells = holed.blocks.front();
            shells.connectivity.resize(shells.connectivity.size() - shells.nodesPerElement());
            shells.ids.pop_back();
            CHECK(countFreeEdges(holed) > 0);
        }
}

TEST_CASE("elements: positive Jacobians, thin layers with nodes 1-4 inside and 5-8 outside, the layer thickness apart")
{
    const fe::Mesh mesh = tyreMesh({{"model", "comprehensive"}});
    const ElementQuality q = inspectElements(mesh);
    CHECK(q.inverted == 0);
    CHECK(q.thinLayerMisordered == 0);
    CHECK(q.minScaledJacobian > 0.3);
    // Independently: every matrix element's 1-5 edge is the 4 mm rubber layer, pointing away from the axle's
    // plane of the tyre's centre line, i.e. outwards through the stack.
    for (const char* set : {"carcass_rubber", "belt_rubber"})
        for (const auto& r : mesh.elementSets.at(set)) {
            const auto n = mesh.blocks[r.block].nodes(r.element);
            const P3 a = node(mesh, n[0]), b = node(mesh, n[4]);
            CHECK(std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) == doctest::Approx(0.004).epsilon(0.02));
        }
}

TEST_CASE("tyre.build: masses against volumes and published densities computed here, rim mass, dimensions")
{
    for (const char* model : {"comprehensive", "simplified"}) {
        CAPTURE(model);
        const json s = runBuild(std::string("tyre_build_") + model, std::string("--set analysis.tyre.model=") + model);
        const fe::Mesh mesh = tyreMesh({{"model", model}});
        CHECK(s["nodes"].get<long long>() == tyreNodes(mesh));
        CHECK(s["free_edges"] == 0);
        CHECK(s["outer_radius"].get<double>() == doctest::Approx(0.507).epsilon(1e-6));
        CHECK(s["section_width"].get<double>() == doctest::Approx(0.295).epsilon(0.04));
        // Rim: a steel barrel of 32 kg (the faceted ring's volume is 1e-3 below the round one's).
        CHECK(s["mass_rim"].get<double>() == doctest::Approx(32.0).epsilon(2e-3));
        // Cord plies by the rule of mixtures, f_v = pi d^2 cec / (4 t).
        auto plyDensity = [](double d, double t, double rhoCord) {
            const double fv = std::numbers::pi * d * d * 400.0 / (4.0 * t);
            return rhoCord * fv + 1190.0 * (1.0 - fv);
        };
        const double carcassPly = plyDensity(0.6e-3, 1.0e-3, 6677), beltPly = plyDensity(0.8e-3, 1.5e-3, 6563);
        std::map<std::string, double> perMeasure;
        if (std::string(model) == "comprehensive") {
            perMeasure = {{"carcass_rubber", 1190}, {"belt_rubber", 1190}, {"sidewall_cords", carcassPly * 0.33e-3},
                          {"crown_cords", carcassPly * 1.0e-3}, {"belt_minus", beltPly * 1.5e-3}, {"belt_plus", beltPly * 1.5e-3}};
        } else {
            perMeasure = {{"sidewall_laminate", 3 * carcassPly * 0.33e-3 + 2 * 1190 * 4e-3},
                          {"crown_laminate", 2 * beltPly * 1.5e-3 + 2 * 1190 * 4e-3 + carcassPly * 1e-3}};
        }
        for (auto& [part, rho] : std::map<std::string, double>{{"tread_cap", 693}, {"tread_cap_1", 693}})
            perMeasure[part] = rho;
        for (const auto& [part, rho] : perMeasure) {
            CAPTURE(part);
            CHECK(s["mass_by_part"][part].get<double>() == doctest::Approx(rho * measure(mesh, part)).epsilon(2e-3));
        }
        const double total = s["mass_tyre"].get<double>() + s["mass_rim"].get<double>();
        CHECK(total == doctest::Approx(78.0).epsilon(0.05));
    }
}

TEST_CASE("tyre.build: bad input exits 2 naming the value, and writes nothing")
{
    const auto dir = test::scratchDir("tyre_build_bad");
    std::ofstream(dir / "build.json") << R"({"plugins": ["tyre", "materials", "composite", "solid_elements", "solid_shell", "shell_elements"],
 "analysis": {"type": "tyre.build", "tyre": {"shape": {}, "materials": {"tread_cap": {}}}}})";
    const std::string run = "run " + (dir / "build.json").string() + " --out " + (dir / "out").string() + " ";
    struct Case {
        std::string set, expect;
    };
    for (const Case& c : {Case{"analysis.tyre.size=295/75", "/analysis/tyre/size"},
                          Case{"analysis.tyre.size=295/75R99", "rim diameter"},
                          Case{"analysis.tyre.refined_sectors=100", "not a multiple of sectors"},
                          Case{"analysis.tyre.sectors=0", "/analysis/tyre/sectors"},
                          Case{"analysis.tyre.model=thin", "/analysis/tyre/model"},
                          Case{"analysis.tyre.shape.crown_width=0.4", "crown width"},
                          Case{"analysis.tyre.shape.grooves=[9,10,11,12,13,14]", "no rib"},
                          Case{"analysis.tyre.materials.tread_cap.C10=-1", "/analysis/tyre/materials/tread_cap/C10"},
                          Case{"analysis.tyre.shape.tread_dpeth=0.01", "did you mean 'tread_depth'"},
                          Case{"analysis.tyre.rim_mass=2000", "/analysis/tyre/rim_mass: a rim of 2000 kg does not fit"},
                          Case{"analysis.tyre.shape.grooves=[11,11]", "named twice"},
                          Case{"analysis.tyre.shape.bead_height=0.2", "/analysis/tyre/shape/bead_height"},
                          Case{"analysis.tyre.shape.bead_inset=0.2", "/analysis/tyre/shape/bead_inset"},
                          Case{"analysis.tyre.shape.crown_radius=0.1", "/analysis/tyre/shape/crown_radius"},
                          Case{"analysis.tyre.shape.tread_depth=0.2", "leave no sidewall"},
                          Case{"analysis.tyre.shape.shoulder_length=0.3", "no room for sidewall regions 2-8"},
                          Case{"analysis.tyre.shape.max_width_height=0.8", "maximum width above the crown edge"}}) {
        CAPTURE(c.set);
        const auto r = test::runCli(run + "--set '" + c.set + "'");
        CHECK(r.code == 2);
        CHECK(r.output.find(c.expect) != std::string::npos);
        CHECK(!std::filesystem::exists(dir / "out"));
    }
}
