// The parameter set: published defaults and validation that names the bad field.
#include "host_sim/plume/plume_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "host_sim/plume/plume_model.hpp"

namespace cpt::sim {
namespace {

TEST(PlumeParams, DefaultsAreThePaperScenarioWithPublishedValues) {
  const PlumeParams p;
  EXPECT_EQ(p.area_x_min_m, 0.0);
  EXPECT_EQ(p.area_x_max_m, 100.0);
  EXPECT_EQ(p.area_y_min_m, -50.0);
  EXPECT_EQ(p.area_y_max_m, 50.0);
  EXPECT_EQ(p.source_m.x, 10.0);
  EXPECT_EQ(p.source_m.y, 0.0);
  EXPECT_EQ(p.release_rate_hz, 5.0);
  EXPECT_EQ(p.mean_flow_speed_mps, 1.0);
  EXPECT_EQ(p.mean_flow_dir_rad, 0.0);
  EXPECT_EQ(p.tide_rotation_rad_s, 0.0);
  EXPECT_EQ(p.diffusivity_x_m2_s, 10.0);
  EXPECT_EQ(p.diffusivity_y_m2_s, 10.0);
  EXPECT_EQ(p.grid_spacing_m, 5.0);
  EXPECT_EQ(p.r0_sq_m2, 0.001);
  EXPECT_EQ(p.growth_rate_m2_s, 0.001);
  EXPECT_EQ(p.filament_amount, 8.3e8);
  EXPECT_EQ(p.vertical_dispersion_mps, 0.0);
  EXPECT_EQ(p.noise_reference_dt_s, 0.01);
  // Large meander is the scenario's default.
  EXPECT_EQ(p.meander.gain, 20.0);
  EXPECT_EQ(p.meander.bandwidth_rad_s, 0.2);
  EXPECT_EQ(p.meander.damping, 0.1);
  EXPECT_NO_THROW(p.validate());
}

TEST(PlumeParams, SmallMeanderIsFarrellsSmallSetting) {
  const PlumeParams p = paper_scenario(Meander::kSmall);
  EXPECT_EQ(p.meander.gain, 3.0);
  EXPECT_EQ(p.meander.bandwidth_rad_s, 0.71);
  EXPECT_EQ(p.meander.damping, 0.071);
  EXPECT_EQ(to_string(Meander::kSmall), "small");
}

TEST(PlumeParams, GridCoversHomeWhereTheVehicleStarts) {
  const PlumeParams p;
  EXPECT_LE(p.grid_x_min_m(), 110.0);
  EXPECT_GE(p.grid_x_max_m(), 110.0);
  EXPECT_LE(p.grid_y_min_m(), 40.0);
  EXPECT_GE(p.grid_y_max_m(), 40.0);
}

void expect_rejected(const std::function<void(PlumeParams&)>& change, const std::string& field) {
  PlumeParams p;
  change(p);
  try {
    p.validate();
    ADD_FAILURE() << field << " was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(PlumeParams, ValidateNamesTheBadField) {
  expect_rejected([](PlumeParams& p) { p.area_x_max_m = -1.0; }, "area_x_max_m");
  expect_rejected([](PlumeParams& p) { p.grid_spacing_m = 0.0; }, "grid_spacing_m");
  expect_rejected([](PlumeParams& p) { p.grid_spacing_m = NAN; }, "grid_spacing_m");
  expect_rejected([](PlumeParams& p) { p.grid_spacing_m = 80.0; }, "grid_spacing_m");
  expect_rejected([](PlumeParams& p) { p.source_m = {200.0, 0.0}; }, "source_m");
  expect_rejected([](PlumeParams& p) { p.release_rate_hz = 0.0; }, "release_rate_hz");
  expect_rejected([](PlumeParams& p) { p.diffusivity_x_m2_s = -1.0; }, "diffusivity_x_m2_s");
  expect_rejected([](PlumeParams& p) { p.meander.damping = 0.0; }, "meander.damping");
  expect_rejected([](PlumeParams& p) { p.meander.gain = -1.0; }, "meander.gain");
  expect_rejected([](PlumeParams& p) { p.wind_step_s = 2.0; }, "wind_step_s");
  expect_rejected([](PlumeParams& p) { p.r0_sq_m2 = 0.0; }, "r0_sq_m2");
  expect_rejected([](PlumeParams& p) { p.growth_rate_m2_s = INFINITY; }, "growth_rate_m2_s");
  expect_rejected([](PlumeParams& p) { p.cutoff_sigmas = 2.0; }, "cutoff_sigmas");
  expect_rejected([](PlumeParams& p) { p.max_filaments = 0; }, "max_filaments");
  expect_rejected([](PlumeParams& p) { p.filament_margin_m = 5.0; }, "filament_margin_m");
  expect_rejected([](PlumeParams& p) { p.source_depth_m = -1.0; }, "source_depth_m");
  expect_rejected([](PlumeParams& p) { p.tide_rotation_rad_s = NAN; }, "tide_rotation_rad_s");
}

// Parameters the model could not step are refused by validate(), not met as a "diverged"
// wind in the middle of a run: a meander whose Van Loan discretisation overflows (ζ = ω =
// 100), one whose boundary wind would blow at tens of km/s, and a diffusivity that needs
// more solver sub-steps than the solver takes.
TEST(PlumeParams, ValidateRefusesAModelItCouldNotStep) {
  expect_rejected([](PlumeParams& p) { p.meander = {3.0, 100.0, 100.0}; }, "meander");
  expect_rejected([](PlumeParams& p) { p.meander = {1000.0, 1000.0, 0.001}; }, "meander");
  expect_rejected([](PlumeParams& p) { p.diffusivity_x_m2_s = 1e8; }, "diffusivity_x_m2_s");
  PlumeParams overflowing;
  overflowing.meander = {3.0, 100.0, 100.0};
  EXPECT_THROW(PlumeModel(overflowing, 1), std::invalid_argument);
  // The small meander and the defaults are well inside.
  EXPECT_NO_THROW(paper_scenario(Meander::kSmall).validate());
  EXPECT_NO_THROW(PlumeParams{}.validate());
}

// Filament positions are single precision: a step that its rounding would change by more
// than 1 % is refused, naming what to change; the paper scenario's steps are well inside.
TEST(PlumeParams, ValidateStepRefusesAStepTheFilamentsCannotResolve) {
  const PlumeParams paper;
  EXPECT_NO_THROW(paper.validate_step(0.01));
  EXPECT_NO_THROW(paper.validate_step(0.001));
  EXPECT_THROW(paper.validate_step(1e-5), std::invalid_argument);
  PlumeParams far;  // the same area 100 km east, where a float's ulp is 7.8 mm
  far.area_x_min_m += 1e5;
  far.area_x_max_m += 1e5;
  far.source_m.x += 1e5;
  ASSERT_NO_THROW(far.validate());
  try {
    far.validate_step(0.01);
    ADD_FAILURE() << "a 1 cm step at x = 1e5 m was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("move the area nearer the origin"), std::string::npos)
        << e.what();
  }
  PlumeModel model(paper, 1);
  EXPECT_THROW(model.advance(1e-5), std::invalid_argument);
  EXPECT_NO_THROW(model.advance(0.01));
}

}  // namespace
}  // namespace cpt::sim
