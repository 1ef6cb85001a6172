#pragma once
// Line plots of CSV columns rendered to PNG by gnuplot (Debian's gnuplot-nox). The gnuplot
// script is kept next to the PNG so a user can restyle and re-run it.
#include "tyrelab/Log.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tyrelab {

struct PlotSeries {
    std::filesystem::path csv;
    std::string x, y;  // column names in the CSV header
    std::string title;
    bool rightAxis = false;
    bool points = false;      // markers only (measured data) instead of lines
    std::string whereColumn;  // if set, only rows whose whereColumn equals whereValue
    double whereValue = 0.0;
    std::string colour;       // if set, markers coloured by this column (a map: a footprint's pressure)
};

struct LinePlot {
    std::string title, xlabel, ylabel, y2label;
    std::vector<PlotSeries> series;
    bool logX = false, logY = false;
    bool equalAxes = false;  // one unit the same length on both axes (a map)
    std::string colourLabel;  // the colour bar's label, for series with a colour column
};

// Writes <png without extension>.gp and runs gnuplot on it. Returns false (with a warning,
// never an error: the numbers are already written) when gnuplot is missing or fails.
bool renderPlot(const LinePlot& plot, const std::filesystem::path& png, const Log& log);

}  // namespace tyrelab
