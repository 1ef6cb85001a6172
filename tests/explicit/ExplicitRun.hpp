#pragma once
// Runs an explicit.dynamics analysis through the CLI as a user does, in a scratch folder.
#include "CliRunner.hpp"
#include "TestSupport.hpp"

#include "tyrelab/Csv.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tyrelab::test {

struct ExplicitRun {
    int code;
    std::string output;
    std::filesystem::path dir;  // the output folder; config.json is beside it
    nlohmann::json summary() const { return nlohmann::json::parse(std::ifstream(dir / "summary.json")); }
    CsvTable history() const { return CsvTable::read(dir / "history.csv"); }
    std::filesystem::path config() const { return dir.parent_path() / "config.json"; }
};

// The file of a test plugin (tests/plugins), e.g. "tied_bar", for a config's "plugins".
inline std::string testPlugin(const std::string& name)
{
    return std::string(TYRELAB_TEST_PLUGIN_DIR) + "/tyrelab_" + name + ".so";
}

// morePlugins: loaded besides the engine's four (names, or files as testPlugin gives them).
inline ExplicitRun runExplicit(const std::string& name, const nlohmann::json& analysis,
                               const std::vector<std::string>& morePlugins = {})
{
    const auto d = scratchDir("explicit_" + name);
    nlohmann::json config = {{"plugins", {"explicit", "meshing", "materials", "solid_elements"}}, {"analysis", analysis}};
    for (const auto& p : morePlugins) config["plugins"].push_back(p);
    std::ofstream(d / "config.json") << config.dump(2);
    auto r = runCli("run " + (d / "config.json").string() + " --out " + (d / "out").string() + " --quiet");
    return {r.code, r.output, d / "out"};
}

inline nlohmann::json elasticMaterial(double E, double nu, double rho)
{
    return {{"type", "elastic"}, {"density", rho}, {"youngs_modulus", E}, {"poisson_ratio", nu}};
}

}  // namespace tyrelab::test
