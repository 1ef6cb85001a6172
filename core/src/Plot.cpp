#include "tyrelab/Plot.hpp"

#include "tyrelab/Csv.hpp"

#include <cstdlib>
#include <fstream>

namespace tyrelab {

namespace {

// gnuplot string literal: single quotes, doubled inside.
std::string quoted(const std::string& s)
{
    std::string out = "'";
    for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
    return out + "'";
}

std::string shellQuoted(const std::string& s)
{
    std::string out = "'";
    for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// gnuplot treats '_' as subscript in enhanced text; plain labels are wanted here.
std::string label(const std::string& s)
{
    return quoted(s) + " noenhanced";
}

}  // namespace

bool renderPlot(const LinePlot& plot, const std::filesystem::path& png, const Log& log)
{
    std::filesystem::path script = png;
    script.replace_extension(".gp");
    {
        std::ofstream gp(script);
        gp << "set terminal pngcairo size 1000,700 font 'Sans,11'\n"
           << "set output " << quoted(png.filename().string()) << "\n"
           << "set datafile separator comma\n"
           << "set grid\nset key outside top center horizontal\n"
           << "set title " << label(plot.title) << "\n"
           << "set xlabel " << label(plot.xlabel) << "\n"
           << "set ylabel " << label(plot.ylabel) << "\n";
        if (plot.logX) gp << "set logscale x\n";
        if (plot.logY) gp << "set logscale y\n";
        if (plot.equalAxes) gp << "set size ratio -1\n";
        if (!plot.colourLabel.empty()) gp << "set cblabel " << label(plot.colourLabel) << "\nset palette rgb 33,13,10\n";
        bool right = false;
        for (const auto& s : plot.series) right = right || s.rightAxis;
        if (right) gp << "set y2label " << label(plot.y2label) << "\nset y2tics\nset ytics nomirror\n";
        gp << "plot ";
        for (std::size_t i = 0; i < plot.series.size(); ++i) {
            const auto& s = plot.series[i];
            const auto rel = std::filesystem::relative(s.csv, png.parent_path());
            std::string y = "column(" + quoted(s.y) + ")";
            if (!s.whereColumn.empty())
                y = "(column(" + quoted(s.whereColumn) + ") == " + formatNumber(s.whereValue) + " ? " + y + " : NaN)";
            gp << (i ? ", \\\n     " : "") << quoted(rel.string()) << " using (column(" << quoted(s.x) << ")):(" << y << ")";
            if (!s.colour.empty())
                gp << ":(column(" << quoted(s.colour) << ")) with points pointtype 7 pointsize 1.5 palette";
            else
                gp << " with " << (s.points ? "points pointsize 1.2" : "lines lw 2");
            gp << (s.rightAxis ? " axes x1y2" : "") << " title " << label(s.title);
        }
        gp << "\n";
    }
    const std::string cmd = "cd " + shellQuoted(png.parent_path().string()) + " && gnuplot " +
                            shellQuoted(script.filename().string()) + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) {
        log.warn("could not render " + png.string() + " (is gnuplot installed?); the data and " +
                 script.filename().string() + " are written");
        return false;
    }
    return true;
}

}  // namespace tyrelab
