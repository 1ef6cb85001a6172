#pragma once
// The plugins each engine of the soil tests needs, for the configs they generate and messages.
#include <string>
#include <vector>

namespace tyrelab::soiltest {

std::vector<std::string> fePlugins(bool contact);
std::vector<std::string> sphPlugins();

}  // namespace tyrelab::soiltest
