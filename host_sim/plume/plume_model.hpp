#pragma once
// The filament plume model of Farrell 2002 as the simulator's Environment: the meandering
// wind (WindField, the FlowField) carries the filaments (FilamentField, the ChemicalField).
//
//   cpt::sim::PlumeModel plume(cpt::sim::paper_scenario(), seed);
//   plume.advance(0.01);
//   hal::Vec2 current = plume.flow().velocity_at(x, y);
//   double c = plume.chemistry().concentration_at(x, y, depth);
//
// One step of advance(dt): the filaments move with the wind at the step's start, the wind
// then advances to the step's end. The run is fully determined by the seed: the wind boundary,
// the filament dispersion and the (Poisson) releases draw from their own streams
// (StreamPurpose::kWindBoundary, kFilamentDispersion, kFilamentRelease). All memory is
// allocated by the constructor; advance() and the queries allocate nothing.
#include <cstdint>

#include "host_sim/plume/environment.hpp"
#include "host_sim/plume/filament_field.hpp"
#include "host_sim/plume/plume_params.hpp"
#include "host_sim/plume/wind_field.hpp"

namespace cpt::sim {

class PlumeModel final : public Environment {
 public:
  // Throws std::invalid_argument (from PlumeParams::validate) for bad parameters.
  PlumeModel(const PlumeParams& params, std::uint64_t seed);

  // dt_s must be finite, > 0 and <= 10 s, and long enough for the filaments' precision
  // (PlumeParams::validate_step; std::invalid_argument otherwise). Throws
  // std::runtime_error if the wind solver diverges (it cannot with validated parameters).
  void advance(double dt_s) override;
  double time_s() const override { return t_; }
  const FlowField& flow() const override { return wind_; }
  const ChemicalField& chemistry() const override { return filaments_; }

  const PlumeParams& params() const { return params_; }
  std::uint64_t seed() const { return seed_; }
  const WindField& wind() const { return wind_; }
  const FilamentField& filaments() const { return filaments_; }
  // The mean flow now (its direction turns at tide_rotation_rad_s).
  hal::Vec2 mean_flow() const { return wind_.mean_flow(); }

 private:
  PlumeParams params_;
  std::uint64_t seed_;
  double resolved_dt_s_ = 0.0;  // the last step length validate_step() accepted
  double t_ = 0.0;
  WindField wind_;
  FilamentField filaments_;
};

}  // namespace cpt::sim
