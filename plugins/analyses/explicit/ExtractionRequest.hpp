#pragma once
// What an eigen extraction asks for (spec modal.md): in a frequency step, or at an instant of a
// dynamic step ("extract_modes"), docs/explicit.md "Modes".
#include "ModeLabels.hpp"

#include "tyrelab/fe/PressureStiffness.hpp"

#include <optional>
#include <string>

namespace tyrelab::fe {

struct ExtractionRequest {
    std::string name;
    double at = 0.0;  // step time of the extraction (0 in a frequency step)
    int modes = 10;
    std::optional<double> shiftHz;  // present: the modes nearest this frequency, else the lowest
    bool lumpedMass = false;        // default: consistent mass
    bool geometricStiffness = true;
    PressureStiffness loadStiffness = PressureStiffness::Symmetric;
    bool fullyIntegrated = true;
    bool contactConstraints = true;
    bool sturmCheck = true;  // count the eigenvalues by inertia, recover missed modes (docs/solvers.md)
    LabelOptions labels;
};

}  // namespace tyrelab::fe
