#include "io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "io/atomic_file.hpp"

namespace trestle {

namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string num(double v) {
  char t[32];
  std::snprintf(t, sizeof t, "%.4g", std::abs(v) < 1e-300 ? 0.0 : v);
  return t;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / target, decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

std::string write_svg_plot(const std::string& path, const std::string& title, const std::string& x_label,
                           const std::vector<PlotSeries>& series) {
  const double W = 760, panel = 200, left = 90, right = 20, top = 50, gap = 60;
  const double H = top + static_cast<double>(series.size()) * (panel + gap) + 10;
  AtomicFile file(path);
  std::ostream& o = file.stream();
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" "
    << "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" << escaped(title) << "</text>\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const double y0 = top + static_cast<double>(k) * (panel + gap), w = W - left - right;
    double xlo = 0, xhi = 1, ylo = 0, yhi = 0;
    if (!s.x.empty()) {
      xlo = *std::min_element(s.x.begin(), s.x.end()), xhi = *std::max_element(s.x.begin(), s.x.end());
      ylo = std::min(0.0, *std::min_element(s.y.begin(), s.y.end())), yhi = std::max(0.0, *std::max_element(s.y.begin(), s.y.end()));
    }
    if (!(xhi > xlo)) xhi = xlo + 1;
    if (!(yhi > ylo)) yhi = ylo + 1;
    const double pad = 0.05 * (yhi - ylo);
    ylo -= pad, yhi += pad;
    auto px = [&](double x) { return left + (x - xlo) / (xhi - xlo) * w; };
    auto py = [&](double y) { return y0 + panel - (y - ylo) / (yhi - ylo) * panel; };
    o << "<text x=\"" << left << "\" y=\"" << y0 - 8 << "\">" << escaped(s.title) << " (" << escaped(s.unit) << ")</text>\n";
    o << "<rect x=\"" << left << "\" y=\"" << y0 << "\" width=\"" << w << "\" height=\"" << panel
      << "\" fill=\"none\" stroke=\"black\"/>\n";
    for (double t : nice_ticks(xlo, xhi, 8))
      o << "<line x1=\"" << px(t) << "\" y1=\"" << y0 + panel << "\" x2=\"" << px(t) << "\" y2=\"" << y0 + panel + 4
        << "\" stroke=\"black\"/><text x=\"" << px(t) << "\" y=\"" << y0 + panel + 17 << "\" text-anchor=\"middle\">" << num(t)
        << "</text>\n";
    for (double t : nice_ticks(ylo, yhi, 5))
      o << "<line x1=\"" << left - 4 << "\" y1=\"" << py(t) << "\" x2=\"" << left << "\" y2=\"" << py(t)
        << "\" stroke=\"black\"/><text x=\"" << left - 7 << "\" y=\"" << py(t) + 4 << "\" text-anchor=\"end\">" << num(t)
        << "</text>\n";
    o << "<line x1=\"" << left << "\" y1=\"" << py(0) << "\" x2=\"" << left + w << "\" y2=\"" << py(0)
      << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n<polyline fill=\"none\" stroke=\"#1f5fa8\" stroke-width=\"1.6\" points=\"";
    for (std::size_t i = 0; i < s.x.size(); ++i) o << px(s.x[i]) << "," << py(s.y[i]) << " ";
    o << "\"/>\n<text x=\"" << left + w / 2 << "\" y=\"" << y0 + panel + 34 << "\" text-anchor=\"middle\">" << escaped(x_label)
      << "</text>\n";
  }
  o << "</svg>\n";
  file.commit();
  return path;
}

}  // namespace trestle
