#include "host_sim/plume/plume_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace cpt::sim {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

}  // namespace

void write_plume_svg(std::ostream& out, const PlumeModel& model, const SvgOptions& options) {
  const WindField& wind = model.wind();
  const FilamentField& fil = model.filaments();
  const PlumeParams& p = model.params();
  const double s = options.px_per_m;
  const double pad = 20.0;
  const double gx0 = wind.x0_m();
  const double gy1 = wind.node_y(wind.ny() - 1);
  const double gw = wind.node_x(wind.nx() - 1) - gx0;
  const double gh = gy1 - wind.y0_m();
  const double width = gw * s + 2 * pad;
  const double height = gh * s + 2 * pad + 24.0;
  auto px = [&](double x) { return pad + (x - gx0) * s; };
  auto py = [&](double y) { return pad + (gy1 - y) * s; };  // north up

  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << ' ' << num(height) << "\">\n"
      << "<defs><marker id=\"head\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"4\" "
         "markerHeight=\"4\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#4a6fa5\"/>"
         "</marker></defs>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<rect x=\"" << num(px(gx0)) << "\" y=\"" << num(py(gy1)) << "\" width=\"" << num(gw * s)
      << "\" height=\"" << num(gh * s) << "\" fill=\"#f4f6f9\" stroke=\"#c8ccd2\"/>\n"
      << "<rect x=\"" << num(px(p.area_x_min_m)) << "\" y=\"" << num(py(p.area_y_max_m))
      << "\" width=\"" << num((p.area_x_max_m - p.area_x_min_m) * s) << "\" height=\""
      << num((p.area_y_max_m - p.area_y_min_m) * s)
      << "\" fill=\"white\" stroke=\"#777\" stroke-dasharray=\"6,4\"/>\n";

  out << "<g stroke=\"#4a6fa5\" stroke-width=\"1\" marker-end=\"url(#head)\">\n";
  for (int j = 0; j < wind.ny(); ++j) {
    for (int i = 0; i < wind.nx(); ++i) {
      const double x = wind.node_x(i);
      const double y = wind.node_y(j);
      const hal::Vec2 w = wind.node(i, j);
      out << "<line x1=\"" << num(px(x)) << "\" y1=\"" << num(py(y)) << "\" x2=\""
          << num(px(x + w.x * options.arrow_s)) << "\" y2=\"" << num(py(y + w.y * options.arrow_s))
          << "\"/>\n";
    }
  }
  out << "</g>\n<g fill=\"#d62728\" fill-opacity=\"0.45\" stroke=\"none\">\n";
  for (std::size_t i = 0; i < fil.size(); ++i) {
    const double r = std::max(2.0 * std::sqrt(fil.r_sq_m2(i)) * s, 0.8);
    out << "<circle cx=\"" << num(px(fil.x()[i])) << "\" cy=\"" << num(py(fil.y()[i])) << "\" r=\""
        << num(r) << "\"/>\n";
  }
  out << "</g>\n";

  const double sx = px(p.source_m.x);
  const double sy = py(p.source_m.y);
  out << "<path d=\"M" << num(sx) << ',' << num(sy - 7) << " L" << num(sx + 6) << ',' << num(sy + 5)
      << " L" << num(sx - 6) << ',' << num(sy + 5) << " z\" fill=\"black\"/><text x=\""
      << num(sx + 8) << "\" y=\"" << num(sy - 6)
      << "\" font-family=\"sans-serif\" font-size=\"11\">source</text>\n";
  for (const SvgMarker& m : options.probes) {
    out << "<rect x=\"" << num(px(m.at_m.x) - 4) << "\" y=\"" << num(py(m.at_m.y) - 4)
        << "\" width=\"8\" height=\"8\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\"/>"
        << "<text x=\"" << num(px(m.at_m.x) + 6) << "\" y=\"" << num(py(m.at_m.y) - 6)
        << "\" font-family=\"sans-serif\" font-size=\"10\" fill=\"#1f77b4\">" << escape(m.label)
        << "</text>\n";
  }
  if (options.home) {
    out << "<circle cx=\"" << num(px(options.home->at_m.x)) << "\" cy=\""
        << num(py(options.home->at_m.y)) << "\" r=\"5\" fill=\"#2ca02c\"/><text x=\""
        << num(px(options.home->at_m.x) + 7) << "\" y=\"" << num(py(options.home->at_m.y) + 4)
        << "\" font-family=\"sans-serif\" font-size=\"11\">" << escape(options.home->label)
        << "</text>\n";
  }
  const std::string title = options.title.empty() ? "t = " + num(model.time_s()) + " s, " +
                                                        std::to_string(fil.size()) + " filaments"
                                                  : options.title;
  out << "<text x=\"" << num(pad) << "\" y=\"" << num(height - 10)
      << "\" font-family=\"sans-serif\" font-size=\"12\">" << escape(title) << "</text>\n</svg>\n";
}

}  // namespace cpt::sim
