#pragma once
// A sub-run of a composed test (soil laboratory, tyre tests): a generated engine config ("explicit.dynamics", "sph.dynamics",
// "identify.*") made through the registry like any user config (the DeckAnalysis pattern:
// plugins never link each other), run in the same process into a sub-folder of the test's
// output. The config is made, and so checked, when the test is constructed, before any output
// folder exists; run() writes it as config.json beside its results, so the folder can be re-run
// on its own with `tyrelab run`.
#include "tyrelab/Analysis.hpp"
#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Registry.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace tyrelab {

class EngineRun {
public:
    // `analysis` is the "analysis" object of the generated config; `plugins` the plugins it needs
    // (named in the error when the engine is not loaded). `node` is the user's analysis node the
    // errors are told at; the generated config keeps its source, so relative paths stay relative to the user's config.
    EngineRun(const ConfigNode& node, const Registry& registry, json analysis, std::vector<std::string> plugins);

    // Runs into ctx.outputDir / folder; returns that folder (config.json, summary.json and the
    // engine's files inside).
    std::filesystem::path run(RunContext& ctx, const std::string& folder) const;

    const json& config() const { return config_; }

private:
    json config_;
    std::shared_ptr<Analysis> engine_;
};

// Runs `analysis` into ctx.outputDir / folder (made here) with its own summary.json; returns the folder.
std::filesystem::path runInto(Analysis& analysis, RunContext& ctx, const std::string& folder);

// Writes `value` as indented JSON; InputError when the file cannot be written.
void writeJson(const std::filesystem::path& file, const json& value);

}  // namespace tyrelab
