#include "tyrelab/fe/MeshSource.hpp"

namespace tyrelab::fe {

MeshSource::~MeshSource() = default;

json MeshSource::defaultModel() const { return json::object(); }

}  // namespace tyrelab::fe
