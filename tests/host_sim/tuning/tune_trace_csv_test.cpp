// The tuner's trace CSV: its header names every tuned parameter, and each row holds exactly
// what the documentation says, empty where a statistic does not exist.
#include <gtest/gtest.h>

#include <sstream>

#include "host_sim/tuning/tune_trace_csv.hpp"

namespace {

using namespace cpt::sim::tuning;

std::vector<TunedParameter> two_params() {
  return {parse_parameter_spec("siz.eps_f_m"), parse_parameter_spec("siz.n_min")};
}

TEST(TuningTraceCsv, HeaderHasOneColumnPerParameter) {
  EXPECT_EQ(trace_csv_header(two_params()),
            "eval,siz.eps_f_m,siz.n_min,valid,cached,successes,success_rate,mean_time_s,"
            "mean_error_m,objective,best_so_far");
}

TEST(TuningTraceCsv, RowsOfAFlownACachedAndAnInvalidCandidate) {
  TraceRow flown;
  flown.eval = 3;
  flown.values = {12.5, 4};
  flown.result.runs = 4;
  flown.result.successes = 1;
  flown.result.success_rate = 0.25;
  flown.result.mean_time_s = 200.0;
  flown.result.mean_error_m = 1.5;
  flown.result.objective = 0.8;
  flown.best_so_far = 0.75;
  EXPECT_EQ(trace_csv_row(flown), "3,12.5,4,1,0,1,0.25,200,1.5,0.8,0.75");

  TraceRow cached = flown;
  cached.cached = true;
  cached.result.successes = 0;
  cached.result.success_rate = 0.0;
  cached.result.mean_time_s.reset();  // no success: no mean time
  EXPECT_EQ(trace_csv_row(cached), "3,12.5,4,1,1,0,0,,1.5,0.8,0.75");

  TraceRow invalid;
  invalid.eval = 4;
  invalid.values = {0.1, 9};
  invalid.result = invalid_result(ObjectiveOptions{});
  invalid.best_so_far = 0.75;
  EXPECT_EQ(trace_csv_row(invalid), "4,0.1,9,0,0,,,,,2.25,0.75");
}

TEST(TuningTraceCsv, TheWriterWritesTheHeaderThenOneLinePerRow) {
  std::ostringstream out;
  TraceCsvWriter w(out, two_params());
  TraceRow row;
  row.eval = 1;
  row.values = {20, 5};
  row.result = invalid_result(ObjectiveOptions{});
  row.best_so_far = 2.25;
  w.write(row);
  EXPECT_EQ(out.str(), trace_csv_header(two_params()) + "\n1,20,5,0,0,,,,,2.25,2.25\n");
}

}  // namespace
