#pragma once
// What a plugin includes to register its components. A plugin is a shared library that
// exports exactly two symbols through Boost.DLL aliases (no static-initialisation
// self-registration, which linkers and static builds break):
//   tyrelab_plugin_info : PluginInfo()      -- ABI version, name, version, description
//   tyrelab_register    : void(Registrar&)  -- adds the components
// Usage, once per plugin:
//   static void registerAll(tyrelab::Registrar& r) { r.add<MyAnalysis>(...); }
//   TYRELAB_PLUGIN("myplugin", "1.0", "What it provides", registerAll)
#include "tyrelab/Registry.hpp"

#include <boost/dll/alias.hpp>

#include <string>
#include <type_traits>
#include <utility>

// ABI of the core interfaces. Major: incompatible change (plugin must be rebuilt); minor:
// additions only (a plugin built for minor m loads into a core with minor >= m).
// 2: element formulations give per-element time steps, tangent stiffness and consistent mass
// (new virtual functions), contact interfaces.
// 3: element formulations name their fully integrated variant, contacts report their
// constraints (eigen analyses).
// 4: rotational degrees of freedom (dofsPerNode, lumped rotary inertia, moments in BlockStep).
// 5: meshes carry node ties, mesh sources propose parts (a new virtual function), plots colour
// markers by a column (new members of PlotSeries and LinePlot).
#define TYRELAB_ABI_MAJOR 5
#define TYRELAB_ABI_MINOR 0

namespace tyrelab {

struct PluginInfo {
    int abiMajor;
    int abiMinor;
    const char* name;
    const char* version;
    const char* description;
};

class Registrar {
public:
    Registrar(Registry& registry, std::string plugin, std::shared_ptr<const void> library)
        : registry_(registry), plugin_(std::move(plugin)), library_(std::move(library))
    {
    }

    void add(ComponentKind kind, std::string name, std::string summary, ParamSet params, ComponentFactory factory);

    // T is constructed from the validated config node of its object, and from the registry
    // if it has a constructor T(const ConfigNode&, const Registry&) (to create sub-components).
    template <class T>
    void add(ComponentKind kind, std::string name, std::string summary, ParamSet params)
    {
        add(kind, std::move(name), std::move(summary), std::move(params),
            [](const ConfigNode& node, const Registry& registry) -> std::unique_ptr<Component> {
                if constexpr (std::is_constructible_v<T, const ConfigNode&, const Registry&>)
                    return std::make_unique<T>(node, registry);
                else
                    return std::make_unique<T>(node);
            });
    }

    const std::string& plugin() const { return plugin_; }
    const std::vector<std::pair<ComponentKind, std::string>>& added() const { return added_; }

private:
    Registry& registry_;
    std::string plugin_;
    std::shared_ptr<const void> library_;
    std::vector<std::pair<ComponentKind, std::string>> added_;
};

}  // namespace tyrelab

#define TYRELAB_PLUGIN(NAME, VERSION, DESCRIPTION, REGISTER_FUNCTION)                                 \
    namespace {                                                                                      \
    ::tyrelab::PluginInfo tyrelabPluginInfo()                                                        \
    {                                                                                                \
        return ::tyrelab::PluginInfo{TYRELAB_ABI_MAJOR, TYRELAB_ABI_MINOR, NAME, VERSION, DESCRIPTION}; \
    }                                                                                                \
    }                                                                                                \
    BOOST_DLL_ALIAS(tyrelabPluginInfo, tyrelab_plugin_info)                                          \
    BOOST_DLL_ALIAS(REGISTER_FUNCTION, tyrelab_register)
