#include "SoilEngines.hpp"

namespace tyrelab::soiltest {

std::vector<std::string> fePlugins(bool contact)
{
    std::vector<std::string> p{"explicit", "meshing", "materials", "solid_elements", "soil_materials"};
    if (contact) p.push_back("contact");
    return p;
}

std::vector<std::string> sphPlugins() { return {"sph", "materials", "soil_materials"}; }

}  // namespace tyrelab::soiltest
