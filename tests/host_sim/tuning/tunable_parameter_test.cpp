// The catalogue of tunable parameters: every entry reads and writes its own field of
// PayloadParams under its params-file key, integers are rounded, the detector threshold is
// searched in log10, and bad bounds are refused with a message naming the parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "host_sim/mission/scenario.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/tuning/tunable_parameter.hpp"

namespace {

using namespace cpt::sim::tuning;
using cpt::app::PayloadParams;

// A value inside the default bounds that differs from any default (an integer for integers).
double probe_value(const TunableParameter& p) {
  const double v = p.default_lo + 0.37 * (p.default_hi - p.default_lo);
  return p.integer ? std::round(v) : v;
}

const TunableParameter& entry(const char* name) {
  const TunableParameter* p = find_parameter(name);
  if (p == nullptr) throw std::logic_error(std::string("no catalogue entry ") + name);
  return *p;
}

// The JSON value of key "section.key" in a params file.
double json_value(const PayloadParams& params, const std::string& name) {
  const auto j = cpt::sim::firmware_params_to_json(params);
  const std::size_t dot = name.find('.');
  return j.at(name.substr(0, dot)).at(name.substr(dot + 1)).get<double>();
}

std::string error_of(const std::string& spec) {
  try {
    (void)parse_parameter_spec(spec);
  } catch (const TuningError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TuningCatalogue, HoldsTheDocumentedParameters) {
  EXPECT_EQ(catalogue_names(),
            "siz.eps_f_m, siz.n_min, siz.n_ini, siz.endpoint_gap_fraction, "
            "siz.cross_flow_front_count, siz.anchor_radius_m, siz.anchor_shift_m, "
            "behaviour.lambda_s, behaviour.beta_deg, "
            "behaviour.track_in_s, behaviour.cast_deg, near_source.concentration, "
            "near_source.upflow_shift_m, near_source.confirm_samples, deadline.min_concentration, "
            "cloverleaf.leaf_length_m, "
            "cloverleaf.repetitions, cloverleaf.leaves, detector.threshold, "
            "detector.response_time_s, find_plume.lane_spacing_m, "
            "find_plume.trace_threshold, find_plume.focus_half_width_m, "
            "find_plume.focus_widen_m, find_plume.edge_margin_m");
  for (const char* n :
       {"siz.n_min", "siz.n_ini", "siz.cross_flow_front_count", "near_source.confirm_samples",
        "cloverleaf.repetitions", "cloverleaf.leaves"}) {
    EXPECT_TRUE(entry(n).integer) << n;
  }
  EXPECT_FALSE(entry("siz.eps_f_m").integer);
  EXPECT_EQ(entry("detector.threshold").scale, Scale::kLog10);
  EXPECT_EQ(entry("find_plume.trace_threshold").scale, Scale::kLog10);
  EXPECT_EQ(entry("near_source.concentration").scale, Scale::kLog10);
  EXPECT_EQ(entry("near_source.upflow_shift_m").scale, Scale::kLinear);
  EXPECT_EQ(entry("detector.response_time_s").scale, Scale::kLinear);  // 0 (off) is in range
  EXPECT_EQ(find_parameter("siz.eps"), nullptr);
}

TEST(TuningCatalogue, EverySetIsReadBackByItsGetAndTouchesNoOtherParameter) {
  for (const TunableParameter& p : catalogue()) {
    PayloadParams params;
    const double v = probe_value(p);
    p.set(params, v);
    EXPECT_NEAR(p.get(params), v, 1e-12 * std::abs(v)) << p.name;
    for (const TunableParameter& other : catalogue()) {
      if (&other == &p) continue;
      EXPECT_EQ(other.get(params), other.get(PayloadParams{})) << p.name << " changed " << other.name;
    }
  }
}

TEST(TuningCatalogue, NamesAreParamsFileKeysInTheFilesUnits) {
  for (const TunableParameter& p : catalogue()) {
    PayloadParams params;
    const double v = probe_value(p);
    p.set(params, v);
    EXPECT_NEAR(json_value(params, p.name), v, 1e-9 * std::abs(v)) << p.name;
  }
}

TEST(TuningCatalogue, DefaultBoundsAreValidAndHoldThePaperScenariosValues) {
  const PayloadParams paper = cpt::sim::Scenario::default_firmware();
  for (const TunableParameter& p : catalogue()) {
    EXPECT_NO_THROW(TunedParameter(p, p.default_lo, p.default_hi)) << p.name;
    EXPECT_GE(p.get(paper), p.default_lo) << p.name;
    EXPECT_LE(p.get(paper), p.default_hi) << p.name;
  }
}

TEST(TuningCatalogue, IntegersAreRoundedToTheNearest) {
  const TunedParameter n_min(entry("siz.n_min"), 2, 12);
  EXPECT_EQ(n_min.from_search(4.4), 4.0);
  EXPECT_EQ(n_min.from_search(4.6), 5.0);
  EXPECT_EQ(n_min.from_search(4.5), 5.0);  // halves away from zero
  const PayloadParams p = with_values(PayloadParams{}, {n_min}, {6.7});
  EXPECT_EQ(p.siz.n_min, 7);
  const TunedParameter reps(entry("cloverleaf.repetitions"), 1, 4);
  EXPECT_EQ(with_values(PayloadParams{}, {reps}, {reps.from_search(2.51)}).cloverleaf.repetitions, 3);
}

TEST(TuningCatalogue, SearchValuesAreClampedIntoTheBounds) {
  const TunedParameter eps(entry("siz.eps_f_m"), 5, 30);
  EXPECT_EQ(eps.from_search(31.0), 30.0);
  EXPECT_EQ(eps.from_search(-1.0), 5.0);
  EXPECT_EQ(eps.from_search(12.25), 12.25);
}

TEST(TuningCatalogue, TheThresholdIsSearchedInLog10) {
  const TunedParameter t = parse_parameter_spec("detector.threshold=1e8:1e11");
  EXPECT_DOUBLE_EQ(t.search_lo(), 8.0);
  EXPECT_DOUBLE_EQ(t.search_hi(), 11.0);
  EXPECT_NEAR(t.to_search(6e9), std::log10(6e9), 1e-15);
  EXPECT_NEAR(t.from_search(10.0), 1e10, 1e10 * 1e-14);
  EXPECT_NEAR(t.from_search(t.to_search(3.3e9)), 3.3e9, 3.3e9 * 1e-14);
  EXPECT_DOUBLE_EQ(t.initial_step(9.5), 0.75);  // a quarter of three decades
  EXPECT_EQ(t.from_search(11.0 + 1e-12), 1e11);  // never beyond hi
}

TEST(TuningCatalogue, TheDefaultDetectionThresholdBoundsEndBelowTheNearSourceRulesBounds) {
  EXPECT_LT(entry("detector.threshold").default_hi, entry("near_source.concentration").default_lo);
}

TEST(TuningCatalogue, TheInitialStepIsAQuarterOfTheRangeFromAStartWellInside) {
  EXPECT_DOUBLE_EQ(parse_parameter_spec("siz.eps_f_m=2:50").initial_step(26.0), 12.0);
  EXPECT_DOUBLE_EQ(parse_parameter_spec("siz.n_min=3:8").initial_step(5.0), 1.25);
}

TEST(TuningCatalogue, AStartOnABoundKeepsTheQuarterStep) {
  const TunedParameter eps = parse_parameter_spec("siz.eps_f_m=2:50");
  EXPECT_DOUBLE_EQ(eps.initial_step(2.0), 12.0);
  EXPECT_DOUBLE_EQ(eps.initial_step(50.0), 12.0);
}

// BOBYQA would move a start that lies closer than one step to a bound.
TEST(TuningCatalogue, AStartNearABoundStepsNoFartherThanThatBound) {
  const TunedParameter leaf = parse_parameter_spec("cloverleaf.leaf_length_m=13:20");
  EXPECT_DOUBLE_EQ(leaf.initial_step(14.0), 1.0);   // 1 m above the lower bound
  EXPECT_DOUBLE_EQ(leaf.initial_step(19.5), 0.5);   // 0.5 m below the upper one
  EXPECT_DOUBLE_EQ(leaf.initial_step(13.01), 0.07);  // but at least 1 % of the range
}

// Rounded, a step of less than 1 from an integer can land back on it (2 - 0.5 = 1.5 -> 2):
// the optimiser would then never see that neighbour.
TEST(TuningCatalogue, AnIntegersFirstStepsReachBothNeighbours) {
  const TunedParameter confirm = parse_parameter_spec("near_source.confirm_samples=1:3");
  const double step = confirm.initial_step(2.0);
  EXPECT_DOUBLE_EQ(step, 0.9);  // a quarter would be 0.5, half the range BOBYQA may refuse
  EXPECT_EQ(confirm.from_search(2.0 - step), 1.0);
  EXPECT_EQ(confirm.from_search(2.0 + step), 3.0);
  // A wider range keeps its quarter step, or 1 where the quarter is less.
  EXPECT_DOUBLE_EQ(parse_parameter_spec("siz.n_min=3:8").initial_step(5.0), 1.25);
  EXPECT_DOUBLE_EQ(parse_parameter_spec("siz.n_min=3:6").initial_step(4.0), 1.0);
}

// From a bound BOBYQA steps inward once and then twice as far. A quarter step of a small
// integer range rounds back onto the bound (6 - 0.5 = 5.5 -> 6 in [4, 6]), or its double onto
// the first step's integer (5 - 1.5 = 3.5 -> 4 in [2, 5], as 5 - 0.75 = 4.25 does): the
// optimiser's first steps would never see the far integers.
TEST(TuningCatalogue, AnIntegerOnABoundStepsToTwoOtherIntegers) {
  struct Case {
    const char* spec;
    double start;
    double step;
  };
  for (const Case& c : {Case{"siz.n_ini=4:6", 6.0, 0.9}, Case{"siz.n_ini=4:6", 4.0, 0.9},
                        Case{"siz.n_min=2:5", 5.0, 1.0}, Case{"siz.n_min=2:5", 2.0, 1.0},
                        Case{"siz.n_ini=4:7", 4.0, 1.0}, Case{"siz.n_ini=4:7", 7.0, 1.0},
                        Case{"cloverleaf.repetitions=2:4", 2.0, 0.9}}) {
    const TunedParameter p = parse_parameter_spec(c.spec);
    const double step = p.initial_step(c.start);
    EXPECT_DOUBLE_EQ(step, c.step) << c.spec << " from " << c.start;
    const double inward = c.start == p.lo() ? 1.0 : -1.0;
    EXPECT_EQ(p.from_search(c.start + inward * step), c.start + inward) << c.spec;
    EXPECT_EQ(p.from_search(c.start + 2.0 * inward * step), c.start + 2.0 * inward) << c.spec;
  }
  // A wider range keeps its quarter step, which reaches two other integers already.
  EXPECT_DOUBLE_EQ(parse_parameter_spec("siz.n_min=3:8").initial_step(3.0), 1.25);
  // With a range of 1 no step BOBYQA accepts leaves 2 in [1, 2]; its second step reaches 1.
  const TunedParameter confirm = parse_parameter_spec("near_source.confirm_samples=1:2");
  EXPECT_EQ(confirm.from_search(2.0 - 2.0 * confirm.initial_step(2.0)), 1.0);
  EXPECT_EQ(confirm.from_search(1.0 + 2.0 * confirm.initial_step(1.0)), 2.0);
}

// Every integer step BOBYQA accepts: at most 0.45 of the range, never the half it may refuse.
TEST(TuningCatalogue, AnIntegersStepStaysBelowHalfItsRange) {
  for (const char* spec : {"near_source.confirm_samples=1:2", "near_source.confirm_samples=1:3",
                           "siz.n_min=2:5", "siz.n_min=3:8", "cloverleaf.repetitions=1:10"}) {
    const TunedParameter p = parse_parameter_spec(spec);
    for (double x = p.lo(); x <= p.hi(); x += 1.0) {
      EXPECT_LE(p.initial_step(x), 0.45 * (p.hi() - p.lo())) << spec << " from " << x;
    }
  }
}

TEST(TuningCatalogue, BoundsAreChecked) {
  const TunableParameter& eps = entry("siz.eps_f_m");
  EXPECT_THROW(TunedParameter(eps, 10, 10), TuningError);
  EXPECT_THROW(TunedParameter(eps, 10, 5), TuningError);
  EXPECT_THROW(TunedParameter(eps, 0, 10), TuningError);       // eps_F must be > 0
  EXPECT_THROW(TunedParameter(eps, 1, 2000), TuningError);     // above SIZ_F's maximum
  EXPECT_THROW(TunedParameter(eps, 1, std::numeric_limits<double>::infinity()), TuningError);
  EXPECT_THROW(TunedParameter(eps, std::nan(""), 10), TuningError);
  EXPECT_THROW(TunedParameter(entry("siz.n_min"), 2.5, 8), TuningError);
  EXPECT_THROW(TunedParameter(entry("cloverleaf.repetitions"), 1, 11), TuningError);
  EXPECT_THROW(TunedParameter(entry("detector.threshold"), 0, 1e9), TuningError);  // no log10(0)
  // These two keys accept 0 (the trace focus or the rule off), a log10 search does not.
  EXPECT_THROW(TunedParameter(entry("find_plume.trace_threshold"), 0, 5e9), TuningError);
  EXPECT_THROW(TunedParameter(entry("near_source.concentration"), 0, 1e11), TuningError);
  EXPECT_NO_THROW(TunedParameter(entry("find_plume.trace_threshold"), 1e8, 5e9));
  EXPECT_THROW(TunedParameter(entry("behaviour.beta_deg"), 0, 90), TuningError);
  EXPECT_NO_THROW(TunedParameter(eps, 0.5, 1000));
}

TEST(TuningCatalogue, SpecsNameAParameterAndOptionalBounds) {
  const TunedParameter d = parse_parameter_spec("siz.eps_f_m");
  EXPECT_EQ(std::string(d.name()), "siz.eps_f_m");
  EXPECT_EQ(d.lo(), 2.0);
  EXPECT_EQ(d.hi(), 50.0);
  const TunedParameter b = parse_parameter_spec("siz.n_min=3:8");
  EXPECT_EQ(b.lo(), 3.0);
  EXPECT_EQ(b.hi(), 8.0);
  EXPECT_EQ(parse_parameter_spec("detector.threshold=1e9:2e10").hi(), 2e10);
}

TEST(TuningCatalogue, BadSpecsAreErrorsNamingTheCulprit) {
  EXPECT_NE(error_of("siz.eps").find("unknown parameter 'siz.eps'"), std::string::npos);
  EXPECT_NE(error_of("siz.eps").find("siz.eps_f_m"), std::string::npos);  // lists the known ones
  EXPECT_NE(error_of("siz.n_min=3").find("LO:HI"), std::string::npos);
  EXPECT_NE(error_of("siz.n_min=3:x").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error_of("siz.n_min=:8").find("'' is not a number"), std::string::npos);
  EXPECT_NE(error_of("siz.n_min=8:3").find("siz.n_min: lower bound 8 must be below the upper bound 3"),
            std::string::npos);
  EXPECT_THROW(parse_parameter_specs({}), TuningError);
  EXPECT_THROW(parse_parameter_specs({"siz.n_min", "siz.n_min=3:4"}), TuningError);
  EXPECT_EQ(parse_parameter_specs({"siz.n_min", "siz.n_ini"}).size(), 2u);
}

TEST(TuningCatalogue, TheStartIsClampedIntoTheBounds) {
  PayloadParams p;
  p.siz.eps_f_m = 80.0;
  p.siz.n_min = 3;
  const std::vector<TunedParameter> params = {parse_parameter_spec("siz.eps_f_m=5:30"),
                                              parse_parameter_spec("siz.n_min=2:8")};
  EXPECT_EQ(clamped_values_of(p, params), (std::vector<double>{30.0, 3.0}));
  EXPECT_EQ(values_of(p, params), (std::vector<double>{80.0, 3.0}));
}

}  // namespace
