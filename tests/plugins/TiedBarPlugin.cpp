// Test plugin: the mesh source test.tied_bar, a bar with a coarse and a twice finer half whose
// seam is closed by node ties (TiedBarMesh.hpp), and the parts it proposes for an
// explicit.dynamics model (MeshSource::defaultModel) by "proposal":
// - "bar": one part "bar" of all elements (elastic, E = 1e7 Pa, nu = 0.3, rho = 1000 kg/m^3,
//   hex8_full), without "rigid" (the validation fills it in);
// - "rigid_coarse": the coarse half a rigid part "grip" in the rigid body "grip", the fine half
//   the part "bar";
// - "broken": a part without "element", for the message naming the source;
// - "none": no parts.
#include "TiedBarMesh.hpp"

#include "tyrelab/PluginApi.hpp"
#include "tyrelab/fe/MeshSource.hpp"

namespace {

using namespace tyrelab;

class TiedBarSource : public fe::MeshSource {
public:
    explicit TiedBarSource(const ConfigNode& node)
        : proposal_(node.string("proposal"))
    {
        bar_.length = node.number("length");
        bar_.width = node.number("width");
        bar_.divisions = static_cast<int>(node.integer("divisions"));
        bar_.section = static_cast<int>(node.integer("section"));
        bar_.conforming = node.boolean("conforming");
        bar_.ties = node.boolean("ties");
    }
    fe::Mesh build() const override { return test::tiedBarMesh(bar_); }
    json defaultModel() const override
    {
        const json material = {{"type", "elastic"}, {"density", 1000.0}, {"youngs_modulus", 1e7}, {"poisson_ratio", 0.3}};
        const json element = {{"type", "hex8_full"}};
        if (proposal_ == "bar")
            return {{"parts", {{{"name", "bar"}, {"elements", "all"}, {"material", material}, {"element", element}}}}};
        if (proposal_ == "rigid_coarse")
            return {{"parts",
                     {{{"name", "grip"}, {"elements", "coarse"}, {"rigid", true}, {"material", material}, {"element", element}},
                      {{"name", "bar"}, {"elements", "fine"}, {"material", material}, {"element", element}}}},
                    {"rigid_bodies", {{{"name", "grip"}, {"parts", {"grip"}}}}}};
        if (proposal_ == "broken") return {{"parts", {{{"name", "bar"}, {"elements", "all"}, {"material", material}}}}};
        return json::object();
    }

private:
    test::TiedBar bar_;
    std::string proposal_;
};

void registerAll(Registrar& r)
{
    ParamSet p;
    p.number("length", "bar length L (the coarse half first)").inUnit("m").positive().withDefault(0.4);
    p.number("width", "side b of the square cross-section").inUnit("m").positive().withDefault(0.1);
    p.integer("divisions", "coarse elements along x").min(1).withDefault(4);
    p.integer("section", "coarse elements across; the fine half has twice as many").min(1).withDefault(2);
    p.boolean("conforming", "the fine half with the coarse section: no ties").withDefault(false);
    p.boolean("ties", "false: the fine interface nodes hang free").withDefault(true);
    p.string("proposal", "the parts the source proposes").oneOf({"bar", "rigid_coarse", "broken", "none"}).withDefault("bar");
    r.add<TiedBarSource>(ComponentKind::MeshSource, "test.tied_bar", "a bar meshed coarse and fine, its seam tied",
                         std::move(p));
}

}  // namespace

TYRELAB_PLUGIN("tied_bar", "1.0.0", "test plugin: a mesh source with node ties and proposed parts", registerAll)
