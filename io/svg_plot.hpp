#pragma once
// Line plots as SVG files (a browser or any image viewer shows them): one panel per series,
// stacked, with axes, 1-2-5 ticks and a zero line. Written by trestle influence, so that an
// influence line can be looked at without another program.

#include <string>
#include <vector>

namespace trestle {

struct PlotSeries {
  std::string title, unit;   // the panel's heading and y unit
  std::vector<double> x, y;
};

// Writes PATH and returns it; throws std::runtime_error naming it on failure.
std::string write_svg_plot(const std::string& path, const std::string& title, const std::string& x_label,
                           const std::vector<PlotSeries>& series);

// Tick positions covering [lo, hi] at a 1, 2 or 5 x 10^k spacing, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

}  // namespace trestle
