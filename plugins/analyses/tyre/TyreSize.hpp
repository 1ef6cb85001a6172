#pragma once
// A tyre size code as moulded on the sidewall (ETRTO/TRA designations), turned into the
// dimensions the generator needs: section width, aspect ratio, rim diameter. Accepted forms:
//   metric    [P|LT|ST|T] W/AA [Z]R|D|B|- D [LT|C] [service description]   e.g. 295/75R22.5, LT265/70 R17 121/118S
//   flotation OD x W R D [LT]                                                 e.g. 31x10.50R15LT
// with W in mm and AA in percent (metric) or OD and W in inches (flotation); D is the rim
// diameter in inches. The service description (load index, speed symbol) is read and ignored.
#include <stdexcept>
#include <string>

namespace tyrelab::tyre {

struct TyreSize {
    std::string code;
    double sectionWidth = 0.0;  // [m]
    double aspectRatio = 0.0;   // section height / section width
    double rimDiameter = 0.0;   // [m]

    double sectionHeight() const { return aspectRatio * sectionWidth; }
    double rimRadius() const { return 0.5 * rimDiameter; }
    double outerRadius() const { return rimRadius() + sectionHeight(); }

    // Throws std::invalid_argument saying what is wrong with the code.
    static TyreSize parse(const std::string& code);
};

}  // namespace tyrelab::tyre
