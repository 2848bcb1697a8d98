#pragma once
// What the rest of the simulator needs from the environment, independent of how the plume
// model computes it: the water's velocity (it carries the filaments and the vehicle alike)
// and the chemical concentration, both at the current simulated time. The filament plume
// model (plume_model.hpp) is the real implementation; tests may use simple ones.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hal/vec2.hpp"
#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim {

// Velocity of the water over ground, world frame (x east, y north), m/s.
class FlowField {
 public:
  virtual ~FlowField() = default;
  virtual hal::Vec2 velocity_at(double x_m, double y_m) const = 0;
};

// The flow at (x_m, y_m) for `user`, refused when not finite: a NaN current would make the
// vehicle's state NaN for the rest of the run, and every DVL sample with it, still flagged
// valid. The field is broken, which is the simulator's fault, so say so (the fluorometer
// refuses a non-finite concentration the same way).
inline hal::Vec2 finite_velocity_at(const FlowField& flow, double x_m, double y_m,
                                    const char* user) {
  const hal::Vec2 v = flow.velocity_at(x_m, y_m);
  if (!hal::is_finite(v)) {
    throw std::runtime_error(std::string(user) + ": the flow at (" + shortest_number(x_m) +
                             ", " + shortest_number(y_m) + ") is not finite");
  }
  return v;
}

// Chemical concentration at a point (z positive down, metres), in the model's units.
class ChemicalField {
 public:
  virtual ~ChemicalField() = default;
  virtual double concentration_at(double x_m, double y_m, double z_m) const = 0;
};

// An environment that evolves with simulated time.
class Environment {
 public:
  virtual ~Environment() = default;
  // Advances the environment by dt_s seconds of simulated time.
  virtual void advance(double dt_s) = 0;
  virtual double time_s() const = 0;
  virtual const FlowField& flow() const = 0;
  virtual const ChemicalField& chemistry() const = 0;
};

}  // namespace cpt::sim
