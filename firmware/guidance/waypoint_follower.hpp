#pragma once
// Steers toward a goal point: the heading set-point is the bearing to the (geofence-clamped)
// goal. A goal counts as reached inside the acceptance radius, or when the vehicle has come
// within reach of it and starts to move away again: a vehicle that cannot turn on the spot
// would otherwise circle a goal that lies inside its turning circle for ever.
#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/guidance/angles.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::guidance {

struct WaypointParams {
  double acceptance_radius_m = 4.0;
  double passing_radius_m = 12.0;  // "close enough" to accept a goal once the vehicle recedes

  hal::Status validate() const {
    if (!std::isfinite(acceptance_radius_m) || acceptance_radius_m <= 0.0 ||
        !std::isfinite(passing_radius_m) || passing_radius_m < acceptance_radius_m) {
      return hal::Status::kInvalidArgument;
    }
    return hal::Status::kOk;
  }
};

class WaypointFollower {
 public:
  hal::Status configure(const WaypointParams& params) {
    if (!hal::ok(params.validate())) return hal::Status::kInvalidArgument;
    params_ = params;
    return hal::Status::kOk;
  }

  // A new goal: forgets the closest approach to the previous one.
  void set_goal(hal::Vec2 goal_m) {
    if (has_goal_ && goal_ == goal_m) return;
    goal_ = goal_m;
    has_goal_ = true;
    closest_m_ = std::numeric_limits<double>::infinity();
  }

  // Heading to steer now; `reached` is set when the goal counts as reached.
  double heading(hal::Vec2 position_m, bool& reached) {
    const double d = hal::norm(goal_ - position_m);
    reached = d <= params_.acceptance_radius_m ||
              (closest_m_ <= params_.passing_radius_m && d > closest_m_ + 0.5);
    if (d < closest_m_) closest_m_ = d;
    return bearing(position_m, goal_);
  }

  hal::Vec2 goal() const { return goal_; }
  bool has_goal() const { return has_goal_; }

 private:
  WaypointParams params_{};
  hal::Vec2 goal_{};
  double closest_m_ = std::numeric_limits<double>::infinity();
  bool has_goal_ = false;
};

}  // namespace cpt::guidance
