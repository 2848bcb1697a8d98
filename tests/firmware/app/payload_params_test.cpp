// The payload application's parameter set: validate() checks every part and how the parts
// fit together, including what the modules' configure() checks beyond their own parameters,
// so that a set validate() accepts is a set every module, and the application, accepts.
#include "firmware/app/payload_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "fake_hal.hpp"
#include "firmware/app/payload_app.hpp"
#include "firmware/guidance/find_plume_planner.hpp"
#include "firmware/siz/siz_f.hpp"

namespace {

using cpt::app::PayloadApp;
using cpt::app::PayloadParams;
using cpt::hal::Status;

// Whether the payload application takes `p` (a fresh application each time).
Status app_configure(const PayloadParams& p) {
  cpt::test::FakeHal hal;
  const auto app = std::make_unique<PayloadApp>(hal.payload_hal());
  return app->configure(p);
}

// The module checks validate() must make: whether SIZ_F, with the application's queue, and
// Find-Plume, over the mission's area, take `p`.
Status siz_configure(const PayloadParams& p) {
  const auto siz = std::make_unique<cpt::siz::SizF<PayloadApp::kLcdpCapacity>>();
  return siz->configure(p.siz);
}
Status find_plume_configure(const PayloadParams& p) {
  cpt::guidance::FindPlumePlanner planner;
  return planner.configure(p.find_plume, p.mission.operation_area);
}

TEST(AppPayloadParams, TheDefaultsAreValidAndTheApplicationTakesThem) {
  const PayloadParams p;
  EXPECT_EQ(p.validate(), Status::kOk);
  EXPECT_EQ(app_configure(p), Status::kOk);
}

TEST(AppPayloadParams, ValidateKnowsTheApplicationsLcdpQueueCapacity) {
  EXPECT_EQ(cpt::app::kLcdpQueueCapacity, PayloadApp::kLcdpCapacity);
}

// SIZ_F never holds more LCDPs than its queue: an n_ini above that would never be reached.
TEST(AppPayloadParams, NIniUpToTheQueueCapacityIsValidAndOneMoreIsNot) {
  PayloadParams full;
  full.siz.n_ini = static_cast<std::uint16_t>(PayloadApp::kLcdpCapacity);
  ASSERT_EQ(full.siz.validate(), Status::kOk);
  EXPECT_EQ(full.validate(), Status::kOk);
  EXPECT_TRUE(full.siz_fits_queue());
  EXPECT_EQ(siz_configure(full), Status::kOk);
  EXPECT_EQ(app_configure(full), Status::kOk);

  PayloadParams over = full;
  over.siz.n_ini = static_cast<std::uint16_t>(PayloadApp::kLcdpCapacity + 1);
  ASSERT_EQ(over.siz.validate(), Status::kOk);  // SIZ_F's own parameters do not know the queue
  EXPECT_FALSE(over.siz_fits_queue());
  EXPECT_EQ(over.validate(), Status::kInvalidArgument);
  EXPECT_EQ(siz_configure(over), Status::kInvalidArgument);
  EXPECT_EQ(app_configure(over), Status::kInvalidArgument);
}

// The lanes lie edge_margin_m inside the area: twice the margin must be less than the area's
// width and its height.
TEST(AppPayloadParams, AnEdgeMarginThatLeavesNoRoomForTheLanesIsInvalid) {
  PayloadParams p;
  p.mission.operation_area = {{0.0, -50.0}, {100.0, 30.0}};  // 100 m wide, 80 m high
  for (const double margin : {0.0, 12.5, 39.99}) {
    p.find_plume.edge_margin_m = margin;
    ASSERT_EQ(p.find_plume.validate(), Status::kOk);
    EXPECT_TRUE(p.search_fits_area()) << margin;
    EXPECT_EQ(p.validate(), Status::kOk) << margin;
    EXPECT_EQ(find_plume_configure(p), Status::kOk) << margin;
    EXPECT_EQ(app_configure(p), Status::kOk) << margin;
  }
  for (const double margin : {40.0, 45.0, 50.0, 60.0}) {  // the height runs out first
    p.find_plume.edge_margin_m = margin;
    ASSERT_EQ(p.find_plume.validate(), Status::kOk);  // its own check does not know the area
    EXPECT_FALSE(p.search_fits_area()) << margin;
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << margin;
    EXPECT_EQ(find_plume_configure(p), Status::kInvalidArgument) << margin;
    EXPECT_EQ(app_configure(p), Status::kInvalidArgument) << margin;
  }
  p.mission.operation_area = {{0.0, -50.0}, {70.0, 50.0}};  // 70 m wide, 100 m high
  p.find_plume.edge_margin_m = 35.0;
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  EXPECT_EQ(find_plume_configure(p), Status::kInvalidArgument);
  p.find_plume.edge_margin_m = 34.9;
  EXPECT_EQ(p.validate(), Status::kOk);
  EXPECT_EQ(find_plume_configure(p), Status::kOk);
}

// The operation area's corners, home and a suspected source lie within 1000 km of the origin
// on both axes (guidance::kMaxCoordinate_m): only finite used to be checked, and an area of
// +-1.5e308 m overflowed the search's lanes.
TEST(AppPayloadParams, MissionPointsBeyondReachAreInvalid) {
  constexpr double kReach = cpt::guidance::kMaxCoordinate_m;
  PayloadParams edge;
  edge.mission.operation_area = {{-kReach, -kReach}, {kReach, kReach}};
  edge.mission.home_m = {kReach, -kReach};
  edge.find_plume.suspected_source_m = {-kReach, kReach};
  EXPECT_EQ(edge.validate(), Status::kOk);
  EXPECT_EQ(app_configure(edge), Status::kOk);
  for (const double far : {std::nextafter(kReach, 2e6), -1.5e6, 1.5e308, -1.5e308}) {
    PayloadParams p;
    p.mission.operation_area.min_m.x = far < 0 ? far : 0.0;
    p.mission.operation_area.max_m.y = far > 0 ? far : 50.0;
    EXPECT_EQ(p.mission.validate(), Status::kInvalidArgument) << far;
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << far;
    EXPECT_EQ(app_configure(p), Status::kInvalidArgument) << far;
    p = {};
    p.mission.home_m = {0.0, far};
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << far;
    EXPECT_EQ(app_configure(p), Status::kInvalidArgument) << far;
    p = {};
    p.find_plume.suspected_source_m = {far, 0.0};  // not flown to, and still refused
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << far;
    EXPECT_EQ(app_configure(p), Status::kInvalidArgument) << far;
  }
}

// The detector refuses a reading above its full scale, so a near-source or deadline rule
// that waits for a reading above full_scale (or above full_scale itself, which a reading can
// at most equal) would never fire: switched on and silently off. Such a set is refused; a
// threshold just below full_scale, or a rule that is off, is not.
TEST(AppPayloadParams, ARuleThatWaitsForAReadingAboveFullScaleIsInvalid) {
  PayloadParams p;
  p.detector.threshold = 1e10;
  p.detector.full_scale = 1e11;
  p.near_source.concentration = std::nextafter(1e11, 0.0);
  p.deadline.lead_s = 10.0;
  p.deadline.min_concentration = std::nextafter(1e11, 0.0);
  EXPECT_TRUE(p.near_source_within_full_scale());
  EXPECT_TRUE(p.deadline_within_full_scale());
  EXPECT_EQ(p.validate(), Status::kOk);
  EXPECT_EQ(app_configure(p), Status::kOk);

  for (const double at_or_above : {1e11, 2e11}) {
    PayloadParams near = p;
    near.near_source.concentration = at_or_above;
    ASSERT_EQ(near.near_source.validate(), Status::kOk);  // its own check knows no full scale
    EXPECT_FALSE(near.near_source_within_full_scale()) << at_or_above;
    EXPECT_EQ(near.validate(), Status::kInvalidArgument) << at_or_above;
    EXPECT_EQ(app_configure(near), Status::kInvalidArgument) << at_or_above;

    PayloadParams deadline = p;
    deadline.deadline.min_concentration = at_or_above;
    ASSERT_EQ(deadline.deadline.validate(), Status::kOk);
    EXPECT_FALSE(deadline.deadline_within_full_scale()) << at_or_above;
    EXPECT_EQ(deadline.validate(), Status::kInvalidArgument) << at_or_above;
    EXPECT_EQ(app_configure(deadline), Status::kInvalidArgument) << at_or_above;

    deadline.deadline.lead_s = 0.0;  // the rule is off: its threshold is never used
    EXPECT_TRUE(deadline.deadline_within_full_scale()) << at_or_above;
    EXPECT_EQ(deadline.validate(), Status::kOk) << at_or_above;
  }
  p.near_source.concentration = 0.0;  // off
  p.detector.full_scale = 2e10;
  p.deadline.min_concentration = 0.0;
  EXPECT_EQ(p.validate(), Status::kOk);
}

// The two together, and each with a change elsewhere in the set that is fine on its own
// (the audit's case: a new detector threshold with an n_ini the queue cannot reach): whatever
// validate() accepts, the application accepts; whatever it refuses, the application refuses.
TEST(AppPayloadParams, WhatValidateAcceptsTheApplicationAccepts) {
  for (const std::uint16_t n_ini : {std::uint16_t{6}, std::uint16_t{128}, std::uint16_t{129},
                                    std::uint16_t{200}}) {
    for (const double margin : {5.0, 49.9, 50.0, 60.0}) {
      PayloadParams p;
      p.detector.threshold = 555.0;
      p.siz.n_ini = n_ini;
      p.find_plume.edge_margin_m = margin;
      const bool valid = p.validate() == Status::kOk;
      EXPECT_EQ(valid, n_ini <= 128 && margin < 50.0) << n_ini << ", " << margin;
      EXPECT_EQ(app_configure(p), valid ? Status::kOk : Status::kInvalidArgument)
          << n_ini << ", " << margin;
    }
  }
}

}  // namespace
