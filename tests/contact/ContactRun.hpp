#pragma once
// Contact runs of the explicit engine through the CLI (plugins explicit, meshing, materials,
// solid_elements and contact), and the models the contact tests share.
#include "TwoBlocks.hpp"
#include "explicit/ExplicitRun.hpp"

#include "tyrelab/Csv.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tyrelab::test {

// `flags`: further options of `tyrelab run` (default --quiet). The models are a few elements:
// one thread (ElementAssembly::addTo starts a thread team every step, which on a loaded
// machine costs milliseconds per step; results do not depend on the thread count).
inline ExplicitRun runContact(const std::string& name, const nlohmann::json& analysis,
                              const std::string& flags = "--quiet", const std::string& env = "OMP_NUM_THREADS=1")
{
    const auto d = scratchDir("contact_" + name);
    const nlohmann::json config = {{"plugins", {"explicit", "meshing", "materials", "solid_elements", "contact"}},
                                   {"analysis", analysis}};
    std::ofstream(d / "config.json") << config.dump(2);
    auto r = runCli("run " + (d / "config.json").string() + " --out " + (d / "out").string() + " " + flags, env);
    return {r.code, r.output, d / "out"};
}

// A box of elastic hexahedra [origin, origin + size] as the one part "block".
inline nlohmann::json blockModel(const std::vector<double>& size, const std::vector<int>& divisions,
                                 const std::vector<double>& origin, double E = 1e6, double rho = 1000.0)
{
    return {{"type", "explicit.dynamics"},
            {"mesh", {{"type", "block"}, {"size", size}, {"divisions", divisions}, {"origin", origin}}},
            {"parts", {{{"name", "block"}, {"elements", "all"}, {"material", elasticMaterial(E, 0.3, rho)},
                        {"element", {{"type", "hex8_full"}}}}}},
            {"output", {{"history_interval", 1e-3}}}};
}

// A fixed time step `dt` to `end`, with a history row every step: the energy balance of a
// short impact at round-off, and every step of it in the history.
inline void fixedStepRun(nlohmann::json& analysis, double dt, double end)
{
    analysis["max_time_increment"] = dt;
    analysis["time"] = {{"end", end}};
    analysis["output"]["history_interval"] = dt;
}

inline nlohmann::json gravity(double g = 9.81)
{
    return {{"type", "gravity"}, {"acceleration", {0.0, 0.0, -g}}};
}

// The block's bottom face on the plane z = z0 (normal +z).
inline nlohmann::json floorContact(double z0 = 0.0)
{
    return {{"type", "rigid_surface"},
            {"name", "floor"},
            {"faces", "zmin"},
            {"surface", {{"shape", "plane"}, {"point", {0.0, 0.0, z0}}, {"normal", {0.0, 0.0, 1.0}}}}};
}

inline std::string fileText(const std::filesystem::path& f)
{
    std::stringstream ss;
    ss << std::ifstream(f).rdbuf();
    return ss.str();
}

inline double maxOf(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
inline double minOf(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// Two elastic blocks A and B (TwoBlocks.hpp) as a model without contacts or loads yet, its mesh
// in a scratch folder "contact_NAME".
inline nlohmann::json twoBlockModel(const std::string& name, const Box& a, const Box& b)
{
    const auto file = scratchDir("contact_" + name) / "blocks.msh";
    writeTwoBlocks(file, a, b);
    return {{"type", "explicit.dynamics"},
            {"mesh", {{"type", "gmsh"}, {"file", file.string()}}},
            {"parts", {{{"name", "A"}, {"elements", "A"}, {"material", elasticMaterial(1e6, 0.3, 1000.0)},
                        {"element", {{"type", "hex8_full"}}}},
                       {{"name", "B"}, {"elements", "B"}, {"material", elasticMaterial(1e6, 0.3, 1000.0)},
                        {"element", {{"type", "hex8_full"}}}}}},
            {"output", {{"history_interval", 1e-3}}}};
}

}  // namespace tyrelab::test
