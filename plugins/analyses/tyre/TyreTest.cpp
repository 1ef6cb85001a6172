#include "TyreTest.hpp"

#include "TyreParts.hpp"

namespace tyrelab::tyre {

void addTyreTestParams(ParamSet& p)
{
    addTyreParam(p);
    p.number("pressure", "inflation pressure (gauge), a follower load on the cavity wall").inUnit("Pa").positive().withDefault(758e3);
    p.add("road", ParamType::Object, "road: {\"surface\": \"dry_asphalt\" | \"wet_asphalt\" | \"hard_snow\" | "
                                     "\"earth_road\"} or {\"surface\": {\"static\", \"dynamic\", \"decay\"}}")
        .withDefault(json{{"surface", "dry_asphalt"}});
    p.number("mass_scaling_time_step", "time step of the selective mass scaling of the static steps (equilibrium does "
                                       "not depend on the mass)")
        .inUnit("s")
        .positive()
        .withDefault(4e-6);
    p.number("tolerance", "relative residual and distance to equilibrium that end a static step").positive().max(0.1).withDefault(1e-3);
}

json roadFriction(const ConfigNode& road)
{
    if (!road.has("surface")) throw road.fail("give \"surface\": a road name or {\"static\", \"dynamic\", \"decay\"}");
    const ConfigNode s = road["surface"];
    // Published friction of the reference tyre's roads, mu_s / mu_d, decay d_c = 0.5 s/m.
    static const std::map<std::string, std::pair<double, double>> roads = {
        {"dry_asphalt", {0.8, 0.75}}, {"wet_asphalt", {0.5, 0.45}}, {"hard_snow", {0.2, 0.15}}, {"earth_road", {0.55, 0.5}}};
    if (s.value().is_string()) {
        const auto it = roads.find(s.value().get<std::string>());
        if (it == roads.end()) throw s.error("one of \"dry_asphalt\", \"wet_asphalt\", \"hard_snow\", \"earth_road\"");
        return {{"static", it->second.first}, {"dynamic", it->second.second}, {"decay", 0.5}};
    }
    if (!s.value().is_object()) throw s.error("a road name or {\"static\", \"dynamic\", \"decay\"}");
    for (const auto& [key, v] : s.value().items())
        if ((key != "static" && key != "dynamic" && key != "decay") || !v.is_number() || v.get<double>() < 0.0)
            throw s[key].error("\"static\", \"dynamic\" or \"decay\": a number >= 0");
    const double mus = s.number("static"), mud = s.has("dynamic") ? s.number("dynamic") : mus;
    if (mud > mus) throw s["dynamic"].fail("the dynamic friction " + std::to_string(mud) + " exceeds the static " + std::to_string(mus));
    return {{"static", mus}, {"dynamic", mud}, {"decay", s.has("decay") ? s.number("decay") : 0.5}};
}

json inflationLoad(double pressure)
{
    return {{"type", "pressure"}, {"faces", "inner_surface"}, {"value", pressure}};
}

TyreTestConfig tyreTestConfig(const TyreMeshSource& source, const json& tyreKeys, const ConfigNode& test,
                              double roadDepth)
{
    TyreTestConfig c;
    const json model = source.defaultModel();
    json mesh = tyreKeys;
    mesh["type"] = "tyre";
    const double pressure = test.number("pressure");
    json inflate = {{"name", "inflate"},
                    {"duration", 1.0},
                    {"static", {{"tolerance", test.number("tolerance")}}},
                    {"boundary", json::array({{{"rigid_body", "rim"}}})},
                    {"loads", json::array({inflationLoad(pressure)})}};
    inflate["loads"][0]["curve"] = "ramp";
    c.analysis = {{"type", "explicit.dynamics"},
                  {"mesh", mesh},
                  {"parts", model["parts"]},
                  {"rigid_bodies", model["rigid_bodies"]},
                  {"curves", {{"ramp", {{0.0, 0.0}, {1.0, 1.0}}}}},
                  {"contact",
                   json::array({{{"type", "rigid_surface"},
                                 {"name", "road"},
                                 {"faces", "tread"},
                                 {"surface", {{"shape", "plane"}, {"point", {0.0, 0.0, -roadDepth}}, {"normal", {0.0, 0.0, 1.0}}}},
                                 {"friction", roadFriction(test["road"])}}})},
                  {"steps", json::array({inflate})},
                  {"time", json::object()},
                  {"output", {{"history_interval", 0.05}}},
                  {"mass_scaling", {{"time_step", test.number("mass_scaling_time_step")}}}};
    c.plugins = {"tyre", "explicit", "contact"};
    for (const auto& p : tyrePartPlugins()) c.plugins.push_back(p);
    return c;
}

}  // namespace tyrelab::tyre
