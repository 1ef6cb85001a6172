#include "TyreSize.hpp"

#include <regex>

namespace tyrelab::tyre {

namespace {

constexpr double inch = 0.0254;

const char* const metricForm = "metric W/AA R D (e.g. 295/75R22.5) or flotation OD x W R D (e.g. 31x10.50R15)";

}  // namespace

TyreSize TyreSize::parse(const std::string& code)
{
    static const std::regex metric(
        R"(^\s*(?:P|LT|ST|T)?\s*(\d{3})\s*/\s*(\d{2,3})\s*(?:Z?R|D|B|-)\s*(\d{2}(?:\.\d)?)\s*(?:LT|C)?)"
        R"((?:\s+\d{2,3}(?:/\d{2,3})?\s*[A-Z])?\s*$)",
        std::regex::icase);
    static const std::regex flotation(
        R"(^\s*(\d{2}(?:\.\d{1,2})?)\s*[xX]\s*(\d{1,2}(?:\.\d{1,2})?)\s*(?:Z?R|D|B|-)\s*(\d{2}(?:\.\d)?)\s*(?:LT)?)"
        R"((?:\s+\d{2,3}(?:/\d{2,3})?\s*[A-Z])?\s*$)",
        std::regex::icase);
    std::smatch m;
    TyreSize s;
    s.code = code;
    if (std::regex_match(code, m, metric)) {
        s.sectionWidth = std::stod(m[1]) * 1e-3;
        s.aspectRatio = std::stod(m[2]) * 1e-2;
        s.rimDiameter = std::stod(m[3]) * inch;
    } else if (std::regex_match(code, m, flotation)) {
        const double outer = std::stod(m[1]) * inch;
        s.sectionWidth = std::stod(m[2]) * inch;
        s.rimDiameter = std::stod(m[3]) * inch;
        s.aspectRatio = 0.5 * (outer - s.rimDiameter) / s.sectionWidth;
    } else {
        throw std::invalid_argument("'" + code + "' is not a tyre size code: expected " + metricForm);
    }
    if (s.sectionWidth < 0.1 || s.sectionWidth > 0.6)
        throw std::invalid_argument("'" + code + "': a section width of " + std::to_string(s.sectionWidth * 1e3) +
                                    " mm is outside 100-600 mm");
    if (s.aspectRatio < 0.2 || s.aspectRatio > 1.2)
        throw std::invalid_argument("'" + code + "': an aspect ratio of " + std::to_string(s.aspectRatio) +
                                    " is outside 0.2-1.2");
    if (s.rimDiameter < 10 * inch || s.rimDiameter > 60 * inch)
        throw std::invalid_argument("'" + code + "': a rim diameter of " + std::to_string(s.rimDiameter / inch) +
                                    " in is outside 10-60 in");
    return s;
}

}  // namespace tyrelab::tyre
