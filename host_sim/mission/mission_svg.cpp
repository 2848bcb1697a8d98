#include "host_sim/mission/mission_svg.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "host_sim/plume/plume_model.hpp"

namespace cpt::sim {
namespace {

using behaviour::Behaviour;

// World metres to SVG pixels: x to the right, y up (SVG's y grows downward).
struct Frame {
  double x0, y1, px_per_m;
  double px(double x) const { return (x - x0) * px_per_m; }
  double py(double y) const { return (y1 - y) * px_per_m; }
};

void draw_plume(std::ostream& out, const Frame& f, const PlumeModel& plume) {
  const auto& fil = plume.filaments();
  out << "<g fill=\"#1f77b4\" fill-opacity=\"0.35\">\n";
  for (std::size_t i = 0; i < fil.size(); ++i) {
    const double r = std::max(2.0 * std::sqrt(fil.r_sq_m2(i)) * f.px_per_m, 0.8);
    fmt::print(out, "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.2f}\"/>\n", f.px(fil.x()[i]),
               f.py(fil.y()[i]), r);
  }
  out << "</g>\n";
}

void draw_track(std::ostream& out, const Frame& f, const MissionTrace& trace) {
  // One polyline per run of the same behaviour.
  std::size_t i = 0;
  while (i < trace.rows.size()) {
    const Behaviour b = trace.rows[i].behaviour;
    std::string points;
    std::size_t j = i;
    for (; j < trace.rows.size() && trace.rows[j].behaviour == b; ++j) {
      points += fmt::format("{:.1f},{:.1f} ", f.px(trace.rows[j].position_m.x),
                            f.py(trace.rows[j].position_m.y));
    }
    if (j < trace.rows.size()) {  // join to the next segment's first point
      points += fmt::format("{:.1f},{:.1f}", f.px(trace.rows[j].position_m.x),
                            f.py(trace.rows[j].position_m.y));
    }
    fmt::print(out,
               "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\"/>\n",
               points, behaviour_colour(b));
    i = j;
  }
}

void draw_markers(std::ostream& out, const Frame& f, const Scenario& sc,
                  const MissionTrace& trace, const MissionResult& r) {
  out << "<g fill=\"#ff7f0e\">\n";
  for (const hal::Vec2& h : trace.hits) {
    fmt::print(out, "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2\"/>\n", f.px(h.x), f.py(h.y));
  }
  out << "</g>\n<g stroke=\"#000\" stroke-width=\"1.5\">\n";
  for (const hal::Vec2& l : trace.lcdps) {
    const double x = f.px(l.x), y = f.py(l.y);
    fmt::print(out, "<path d=\"M{:.1f},{:.1f}l6,6m0,-6l-6,6\"/>\n", x - 3, y - 3);
  }
  out << "</g>\n";
  const hal::Vec2 src = true_source(sc);
  fmt::print(out,
             "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"6\" fill=\"none\" stroke=\"#d62728\" "
             "stroke-width=\"2.5\"/>\n",
             f.px(src.x), f.py(src.y));
  if (r.declared) {
    fmt::print(out,
               "<path d=\"M{:.1f},{:.1f}l5,-10l5,10z\" fill=\"#2ca02c\" stroke=\"#000\"/>\n",
               f.px(r.source_m.x) - 5, f.py(r.source_m.y) + 5);
  }
  const hal::Vec2 home = sc.firmware.mission.home_m;
  fmt::print(out, "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" fill=\"#444\"/>\n",
             f.px(home.x) - 5, f.py(home.y) - 5);
}

void draw_legend(std::ostream& out, double x, double y) {
  const Behaviour shown[] = {Behaviour::kTransit,   Behaviour::kFindPlume, Behaviour::kTrackIn,
                             Behaviour::kTrackOut,  Behaviour::kReacquire,
                             Behaviour::kReturnHome};
  for (const Behaviour b : shown) {
    fmt::print(out,
               "<line x1=\"{0:.0f}\" y1=\"{1:.0f}\" x2=\"{2:.0f}\" y2=\"{1:.0f}\" stroke=\"{3}\" "
               "stroke-width=\"3\"/><text x=\"{4:.0f}\" y=\"{5:.0f}\">{6}</text>\n",
               x, y, x + 18, behaviour_colour(b), x + 22, y + 4, behaviour::to_string(b));
    y += 16;
  }
  const char* marks[][2] = {{"#ff7f0e", "odour hit"}, {"#000", "LCDP (x)"},
                            {"#d62728", "true source (o)"}, {"#2ca02c", "declared source"},
                            {"#444", "home"}};
  for (const auto& m : marks) {
    fmt::print(out,
               "<circle cx=\"{:.0f}\" cy=\"{:.0f}\" r=\"4\" fill=\"{}\"/><text x=\"{:.0f}\" "
               "y=\"{:.0f}\">{}</text>\n",
               x + 9, y, m[0], x + 22, y + 4, m[1]);
    y += 16;
  }
}

}  // namespace

const char* behaviour_colour(Behaviour b) {
  switch (b) {
    case Behaviour::kTransit: return "#7f7f7f";
    case Behaviour::kFindPlume: return "#9467bd";
    case Behaviour::kTrackIn: return "#d62728";
    case Behaviour::kTrackOut: return "#e377c2";
    case Behaviour::kReacquire: return "#17becf";
    case Behaviour::kDeclareSource:
    case Behaviour::kReturnHome: return "#2ca02c";
    case Behaviour::kIdle:
    case Behaviour::kAtHome:
    case Behaviour::kAbort: return "#000000";
  }
  return "#000000";
}

void write_mission_svg(std::ostream& out, const Scenario& sc, const PlumeModel& plume,
                       const MissionTrace& trace, const MissionResult& r) {
  const auto& m = sc.firmware.mission;
  // The geofence: the operation area enlarged to contain home, plus its margin.
  const double x0 = std::min(m.operation_area.min_m.x, m.home_m.x) - m.geofence_margin_m;
  const double x1 = std::max(m.operation_area.max_m.x, m.home_m.x) + m.geofence_margin_m;
  const double y0 = std::min(m.operation_area.min_m.y, m.home_m.y) - m.geofence_margin_m;
  const double y1 = std::max(m.operation_area.max_m.y, m.home_m.y) + m.geofence_margin_m;
  const Frame f{x0, y1, 6.0};
  const double width = (x1 - x0) * f.px_per_m, height = (y1 - y0) * f.px_per_m;
  const double legend_w = 170;
  fmt::print(out,
             "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
             "font-family=\"sans-serif\" font-size=\"12\">\n"
             "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n",
             width + legend_w, height + 40);
  fmt::print(out,
             "<rect x=\"0\" y=\"0\" width=\"{:.0f}\" height=\"{:.0f}\" fill=\"none\" "
             "stroke=\"#bbb\" stroke-dasharray=\"4 3\"/>\n",
             width, height);
  fmt::print(out,
             "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#f4f8fb\" "
             "stroke=\"#888\"/>\n",
             f.px(m.operation_area.min_m.x), f.py(m.operation_area.max_m.y),
             (m.operation_area.max_m.x - m.operation_area.min_m.x) * f.px_per_m,
             (m.operation_area.max_m.y - m.operation_area.min_m.y) * f.px_per_m);
  draw_plume(out, f, plume);
  draw_track(out, f, trace);
  draw_markers(out, f, sc, trace, r);
  draw_legend(out, width + 10, 20);
  std::string caption = fmt::format("seed {}: {}", r.seed, to_string(r.outcome));
  if (r.declared) {
    caption += fmt::format(", declared ({:.1f}, {:.1f}) m, error {:.2f} m, after {:.0f} s",
                           r.source_m.x, r.source_m.y, r.error_m, r.identification_time_s);
  }
  caption += fmt::format("; {} LCDPs, {:.0f} m travelled", r.lcdps, r.distance_m);
  fmt::print(out, "<text x=\"4\" y=\"{:.0f}\">{}</text>\n</svg>\n", height + 24, caption);
}

}  // namespace cpt::sim
