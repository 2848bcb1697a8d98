#include "firmware/guidance/cloverleaf_planner.hpp"

#include <cmath>
#include <numbers>

#include "firmware/guidance/angles.hpp"

namespace cpt::guidance {

hal::Status CloverleafParams::validate() const {
  if (leaves < 2 || leaves > 8 || repetitions < 1 || repetitions > 10 || first_leaf >= leaves) {
    return hal::Status::kInvalidArgument;
  }
  if (!std::isfinite(leaf_length_m) || !std::isfinite(turning_radius_m) ||
      turning_radius_m <= 0.0) {
    return hal::Status::kInvalidArgument;
  }
  if (leaf_length_m <= turning_radius_m || leaf_length_m > 1000.0) {
    return hal::Status::kInvalidArgument;
  }
  return hal::Status::kOk;
}

hal::Status CloverleafPlanner::configure(const CloverleafParams& params) {
  if (!hal::ok(params.validate())) return hal::Status::kInvalidArgument;
  params_ = params;
  started_ = false;
  index_ = 0;
  return hal::Status::kOk;
}

void CloverleafPlanner::start(hal::Vec2 centre_m, double downflow_rad) {
  centre_m_ = centre_m;
  downflow_rad_ = downflow_rad;
  index_ = 0;
  started_ = true;
}

hal::Status CloverleafPlanner::current(hal::Vec2& waypoint_m) const {
  if (!started_ || done()) return hal::Status::kNoData;
  if (index_ % kWaypointsPerLeaf == 1u) {
    waypoint_m = centre_m_;
    return hal::Status::kOk;
  }
  const unsigned leaf = (index_ / kWaypointsPerLeaf + params_.first_leaf) % params_.leaves;
  const double axis = downflow_rad_ + 2.0 * std::numbers::pi * leaf / params_.leaves;
  waypoint_m = centre_m_ + params_.leaf_length_m * unit(axis);
  return hal::Status::kOk;
}

void CloverleafPlanner::advance() {
  if (!done()) ++index_;
}

}  // namespace cpt::guidance
