#include "tyrelab/EngineRun.hpp"

#include "tyrelab/Errors.hpp"

#include <fstream>

namespace tyrelab {

void writeJson(const std::filesystem::path& file, const json& value)
{
    std::ofstream out(file);
    out << value.dump(2) << '\n';
    if (!out) throw InputError(file.string() + ": cannot write");
}

EngineRun::EngineRun(const ConfigNode& node, const Registry& registry, json analysis, std::vector<std::string> plugins)
    : config_{{"plugins", plugins}, {"analysis", std::move(analysis)}}
{
    const std::string engine = config_["analysis"]["type"].get<std::string>();
    if (!registry.find(ComponentKind::Analysis, engine)) {
        std::string list;
        for (const auto& p : plugins) list += (list.empty() ? "\"" : ", \"") + p + "\"";
        throw node.fail("this test runs on '" + engine + "', which no loaded plugin provides; add to \"plugins\": " +
                        list);
    }
    const auto root = std::make_shared<const json>(config_);
    engine_ = registry.create<Analysis>(
        ComponentKind::Analysis,
        ConfigNode(root, node.source() + " (generated " + engine + " config)", json::json_pointer("/analysis")));
}

std::filesystem::path runInto(Analysis& analysis, RunContext& ctx, const std::string& folder)
{
    const auto dir = ctx.outputDir / folder;
    std::filesystem::create_directories(dir);
    RunContext sub{dir, ctx.registry, ctx.log, ctx.plots, false};
    analysis.run(sub);
    writeJson(dir / "summary.json", sub.summary);
    return dir;
}

std::filesystem::path EngineRun::run(RunContext& ctx, const std::string& folder) const
{
    std::filesystem::create_directories(ctx.outputDir / folder);
    writeJson(ctx.outputDir / folder / "config.json", config_);
    return runInto(*engine_, ctx, folder);
}

}  // namespace tyrelab
