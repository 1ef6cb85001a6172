#pragma once
// Checks and measures of a generated tyre mesh, for tyre.build's summary and the tests:
// free edges (edges of the tyre's shells and solid boundary faces used by one face only, the
// beads on the rim and the seams closed by ties excepted), inverted elements, the thin-layer
// node order, and the dimensions of a (deformed) tyre.
#include "TyreMesh.hpp"

#include "tyrelab/fe/Mesh.hpp"

#include <string>

namespace tyrelab::tyre {

// Edges of the tyre's surface mesh used by a single face; the rim's own part is left out.
long long countFreeEdges(const fe::Mesh& mesh);

struct ElementQuality {
    long long inverted = 0;           // hexahedra with a non-positive corner Jacobian, shells with a folded corner
    double minScaledJacobian = 1.0;   // over hexahedra: corner Jacobian / product of its three edge lengths
    long long thinLayerMisordered = 0;  // solid-shells whose 1-5 edge is not their shortest
};
ElementQuality inspectElements(const fe::Mesh& mesh);

// Outer radius (largest distance of a tread node from the axle, y) and section width (twice
// the largest |y| of a tyre node plus the distance to the sidewall's outer face) of the
// generated, undeformed tyre.
struct TyreDimensions {
    double outerRadius = 0.0, sectionWidth = 0.0;
};
TyreDimensions unloadedDimensions(const fe::Mesh& mesh, TyreModel model, const TyreShape& shape);

}  // namespace tyrelab::tyre
