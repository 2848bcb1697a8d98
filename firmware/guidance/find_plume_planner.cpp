#include "firmware/guidance/find_plume_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "firmware/guidance/angles.hpp"
#include "firmware/sensing/counter.hpp"

namespace cpt::guidance {

hal::Status FindPlumeParams::validate() const {
  if (!std::isfinite(lane_spacing_m) || lane_spacing_m <= 0.0 || lane_spacing_m > 1000.0) {
    return hal::Status::kInvalidArgument;
  }
  if (!std::isfinite(edge_margin_m) || edge_margin_m < 0.0) return hal::Status::kInvalidArgument;
  if (!std::isfinite(restart_downflow_m) || restart_downflow_m < 0.0 ||
      restart_downflow_m > 1000.0) {
    return hal::Status::kInvalidArgument;
  }
  if (!std::isfinite(trace_threshold) || trace_threshold < 0.0) {
    return hal::Status::kInvalidArgument;
  }
  if (!std::isfinite(focus_half_width_m) || focus_half_width_m <= 0.0 ||
      focus_half_width_m > 1000.0 || !std::isfinite(focus_widen_m) || focus_widen_m < 0.0 ||
      focus_widen_m > 1000.0) {
    return hal::Status::kInvalidArgument;
  }
  if (!within_reach(suspected_source_m) || suspected_source_passes < 1 ||
      suspected_source_passes > kMaxSuspectedSourcePasses ||
      !std::isfinite(suspected_source_cast_m) || suspected_source_cast_m <= 0.0 ||
      suspected_source_cast_m > 1000.0 || !std::isfinite(suspected_source_downflow_m) ||
      suspected_source_downflow_m < 0.0 || suspected_source_downflow_m > 1000.0) {
    return hal::Status::kInvalidArgument;
  }
  return hal::Status::kOk;
}

hal::Status FindPlumePlanner::configure(const FindPlumeParams& params, Rect operation_area) {
  if (!hal::ok(params.validate())) return hal::Status::kInvalidArgument;
  // Beyond reach, the lanes' projections overflow (and NaN fails this too).
  if (!within_reach(operation_area.min_m) || !within_reach(operation_area.max_m)) {
    return hal::Status::kInvalidArgument;
  }
  const double w = operation_area.max_m.x - operation_area.min_m.x;
  const double h = operation_area.max_m.y - operation_area.min_m.y;
  if (!(w > 2.0 * params.edge_margin_m) || !(h > 2.0 * params.edge_margin_m)) {
    return hal::Status::kInvalidArgument;
  }
  if (params.go_to_suspected_source && !contains(operation_area, params.suspected_source_m)) {
    return hal::Status::kInvalidArgument;
  }
  params_ = params;
  passes_left_ = 0;  // a new configuration ends any approach under way
  first_search_ = true;
  area_ = inset(operation_area, params.edge_margin_m);
  return hal::Status::kOk;
}

void FindPlumePlanner::start(hal::Vec2 from_m, double upflow_rad) {
  const bool approach = params_.go_to_suspected_source &&
                        (first_search_ || params_.suspected_source_every_search);
  first_search_ = false;
  passes_left_ = approach ? params_.suspected_source_passes : 0;
  approach_leg_ = 0;
  suspect_ = clamp_into(area_, params_.suspected_source_m -
                                   params_.suspected_source_downflow_m * unit(upflow_rad));
  lay_lanes(approach ? suspect_ : from_m, upflow_rad);
  plan_legs();
  focused_ = false;
  legs_ = 0;
  traces_ = 0;
  traces_rejected_non_finite_ = 0;
}

void FindPlumePlanner::lay_lanes(hal::Vec2 from_m, double upflow_rad) {
  constexpr double kQuarterTurn = std::numbers::pi / 2.0;
  const double lanes_rad =
      params_.square_to_area ? kQuarterTurn * std::round(upflow_rad / kQuarterTurn) : upflow_rad;
  up_ = unit(lanes_rad);
  across_ = unit(lanes_rad + kQuarterTurn);
  // The area's extent along both axes: project its four corners.
  const hal::Vec2 corners[4] = {area_.min_m, {area_.max_m.x, area_.min_m.y}, area_.max_m,
                                {area_.min_m.x, area_.max_m.y}};
  along_min_ = along_max_ = hal::dot(corners[0], up_);
  across_min_ = across_max_ = hal::dot(corners[0], across_);
  for (const hal::Vec2& c : corners) {
    along_min_ = std::min(along_min_, hal::dot(c, up_));
    along_max_ = std::max(along_max_, hal::dot(c, up_));
    across_min_ = std::min(across_min_, hal::dot(c, across_));
    across_max_ = std::max(across_max_, hal::dot(c, across_));
  }
  along_ = std::clamp(hal::dot(from_m, up_), along_min_, along_max_);
  direction_ = 1.0;
  at_far_end_ = false;
  // First run toward the side of the area farther from where we are.
  to_max_side_ = hal::dot(from_m, across_) < 0.5 * (across_min_ + across_max_);
}

void FindPlumePlanner::focus(hal::Vec2 trace_m) {
  if (!hal::is_finite(trace_m)) {
    sensing::saturating_increment(traces_rejected_non_finite_);
    return;
  }
  sensing::saturating_increment(traces_);
  if (approaching_suspected_source()) return;
  focused_ = true;
  focus_centre_ = std::clamp(hal::dot(trace_m, across_), across_min_, across_max_);
  focus_half_width_ = params_.focus_half_width_m;
  // The source is up-flow of the trace: the next lane is one step up-flow of it.
  along_ = std::clamp(hal::dot(trace_m, up_), along_min_, along_max_);
  direction_ = 1.0;
  if (at_far_end_) {
    // The trace came while stepping along an edge: the lane from here runs back across.
    at_far_end_ = false;
    to_max_side_ = !to_max_side_;
  }
}

double FindPlumePlanner::lane_end(bool max_side) const {
  if (!focused_) return max_side ? across_max_ : across_min_;
  return max_side ? std::min(across_max_, focus_centre_ + focus_half_width_)
                  : std::max(across_min_, focus_centre_ - focus_half_width_);
}

hal::Vec2 FindPlumePlanner::point(double along_m, double across_m) const {
  return clamp_into(area_, along_m * up_ + across_m * across_);
}

double FindPlumePlanner::room_along(hal::Vec2 direction) const {
  // Where the ray from the point along `direction` leaves the rectangle: the nearer of the
  // two edges it heads for (an axis it runs parallel to sets no limit).
  constexpr double kParallel = 1e-12;
  double room = std::numeric_limits<double>::infinity();  // direction is a unit vector:
                                                          // one of the four applies
  if (direction.x > kParallel) room = std::min(room, (area_.max_m.x - suspect_.x) / direction.x);
  if (direction.x < -kParallel) room = std::min(room, (area_.min_m.x - suspect_.x) / direction.x);
  if (direction.y > kParallel) room = std::min(room, (area_.max_m.y - suspect_.y) / direction.y);
  if (direction.y < -kParallel) room = std::min(room, (area_.min_m.y - suspect_.y) / direction.y);
  return std::max(room, 0.0);
}

void FindPlumePlanner::plan_legs() {
  const hal::Vec2 plus = across_;
  const hal::Vec2 minus = -1.0 * across_;
  const double room_plus = room_along(plus);
  const double room_minus = room_along(minus);
  const auto end = [this](hal::Vec2 direction, double room_m) {
    const double length = std::min(params_.suspected_source_cast_m, room_m);
    return clamp_into(area_, suspect_ + length * direction);  // the clamp: rounding only
  };
  const bool plus_first = room_plus >= room_minus;  // the roomier side first
  first_leg_end_ = plus_first ? end(plus, room_plus) : end(minus, room_minus);
  second_leg_end_ = plus_first ? end(minus, room_minus) : end(plus, room_plus);
}

hal::Vec2 FindPlumePlanner::approach_point() const {
  if (approach_leg_ == 0) return suspect_;
  // Odd legs end on the first side, even ones on the other.
  return approach_leg_ % 2 == 1 ? first_leg_end_ : second_leg_end_;
}

void FindPlumePlanner::advance_approach() {
  // Reaching the point is the first pass; the first leg only leaves it; every later leg
  // crosses it.
  if (approach_leg_ != 1 && passes_left_ > 0) --passes_left_;
  if (passes_left_ == 0) return;  // the last pass: the lanes laid from the point begin
  ++approach_leg_;
}

hal::Vec2 FindPlumePlanner::current() const {
  if (approaching_suspected_source()) return approach_point();
  const double across = lane_end(to_max_side_);
  if (!at_far_end_) return point(along_, across);
  // Stepping to the next lane along the edge we are on.
  double next = along_ + direction_ * params_.lane_spacing_m;
  next = std::clamp(next, along_min_, along_max_);
  return point(next, across);
}

void FindPlumePlanner::advance() {
  sensing::saturating_increment(legs_);
  if (approaching_suspected_source()) {
    advance_approach();
    return;
  }
  if (!at_far_end_) {
    at_far_end_ = true;
    return;
  }
  // Arrived on the next lane: it runs back across.
  along_ += direction_ * params_.lane_spacing_m;
  if (along_ >= along_max_) {
    along_ = along_max_;
    direction_ = -1.0;
  } else if (along_ <= along_min_) {
    along_ = along_min_;
    direction_ = 1.0;
  }
  at_far_end_ = false;
  to_max_side_ = !to_max_side_;
  if (focused_) {
    // A lane without a trace: widen the band; once it spans the area the focus is gone.
    focus_half_width_ += params_.focus_widen_m;
    if (focus_centre_ - focus_half_width_ <= across_min_ &&
        focus_centre_ + focus_half_width_ >= across_max_) {
      focused_ = false;
    }
  }
}

}  // namespace cpt::guidance
