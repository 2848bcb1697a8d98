// SIZ_F against a plain reference implementation of Table I written here, on 10,000 random
// cases; and the invariances a source estimate must have (rotating or translating the
// points together with the flow direction changes nothing but the coordinates).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "firmware/siz/siz_f.hpp"

namespace {

using cpt::hal::Vec2;
using cpt::siz::SizParams;

constexpr std::size_t kCap = 128;

struct RefResult {
  bool declared = false;
  Vec2 source;
  std::size_t kept = 0;
};

// Table I, written as plainly as possible with the standard library.
RefResult reference_siz_f(const std::vector<Vec2>& lcdps, double flow_dir, const SizParams& p) {
  RefResult out;
  if (lcdps.size() < p.n_ini) return out;
  struct P { Vec2 v; double up; };
  std::vector<P> list;
  for (const Vec2& v : lcdps) {
    list.push_back({v, -(v.x * std::cos(flow_dir) + v.y * std::sin(flow_dir))});
  }
  // stable: equal up-flow coordinates keep detection order (older first)
  std::stable_sort(list.begin(), list.end(), [](const P& a, const P& b) { return a.up > b.up; });
  while (list.size() >= p.n_min) {
    double mx = 0, my = 0;
    for (const P& q : list) { mx += q.v.x; my += q.v.y; }
    mx /= static_cast<double>(list.size());
    my /= static_cast<double>(list.size());
    std::vector<double> d2(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      d2[i] = (list[i].v.x - mx) * (list[i].v.x - mx) + (list[i].v.y - my) * (list[i].v.y - my);
    }
    const double d2max = *std::max_element(d2.begin(), d2.end());
    // squared distances equal to within 1e-9 (relative) are ties: the most down-flow one goes
    std::size_t far = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (d2[i] >= d2max * (1 - 1e-9)) far = i;
    }
    const double dmax = std::sqrt(d2max);
    if (dmax > p.eps_f_m) {
      list.erase(list.begin() + static_cast<std::ptrdiff_t>(far));
    } else {
      out.declared = true;
      out.source = list.front().v;
      out.kept = list.size();
      return out;
    }
  }
  out.kept = list.size();
  return out;
}

struct Case {
  std::vector<Vec2> points;
  double flow_dir = 0;
  SizParams params;
};

// A plausible mission's LCDPs: a cluster near a source, a tail along the plume, outliers.
Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Case c;
  c.flow_dir = 2 * std::numbers::pi * u01(rng);
  const Vec2 source{200 * u01(rng) - 100, 200 * u01(rng) - 100};
  const Vec2 down{std::cos(c.flow_dir), std::sin(c.flow_dir)};
  const Vec2 across{-down.y, down.x};
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto total = static_cast<std::size_t>(u01(rng) * (kCap + 1)) % (kCap + 1);
  const double cluster_sigma = 0.5 + 5 * u01(rng);
  for (std::size_t i = 0; i < total; ++i) {
    const double kind = u01(rng);
    double a = 0, b = 0;
    if (kind < 0.5) { a = cluster_sigma * n01(rng); b = cluster_sigma * n01(rng); }
    else if (kind < 0.9) { a = 80 * u01(rng); b = 5 * n01(rng); }
    else { a = 150 * u01(rng) - 75; b = 150 * u01(rng) - 75; }
    c.points.push_back(source + a * down + b * across);
  }
  c.params.eps_f_m = 0.5 + 20 * u01(rng);
  c.params.n_min = static_cast<std::uint16_t>(1 + rng() % 10);
  c.params.n_ini = static_cast<std::uint16_t>(c.params.n_min + rng() % 15);
  return c;
}

cpt::siz::SizResult run_firmware(const Case& c) {
  auto queue = std::make_unique<cpt::siz::LcdpQueue<kCap>>();
  auto siz = std::make_unique<cpt::siz::SizF<kCap>>();
  EXPECT_EQ(siz->configure(c.params), cpt::hal::Status::kOk);
  for (const Vec2& v : c.points) {
    EXPECT_EQ(queue->push(v, 0, c.flow_dir + std::numbers::pi), cpt::siz::PushResult::kStored);
  }
  return siz->evaluate(*queue, c.flow_dir);
}

TEST(SizFProperty, AgreesWithThePlainReferenceOn10000RandomCases) {
  std::mt19937_64 rng(20261214);
  int declared = 0;
  for (int i = 0; i < 10'000; ++i) {
    const Case c = random_case(rng);
    const RefResult want = reference_siz_f(c.points, c.flow_dir, c.params);
    const auto got = run_firmware(c);
    ASSERT_EQ(got.declared, want.declared) << "case " << i;
    ASSERT_EQ(got.n_all, c.points.size()) << "case " << i;
    if (c.points.size() >= c.params.n_ini) {
      ASSERT_EQ(got.kept, want.kept) << "case " << i;
    }
    if (want.declared) {
      ASSERT_EQ(got.source_m, want.source) << "case " << i;
      ++declared;
    }
  }
  // The generator must exercise both outcomes, or the comparison proves little.
  EXPECT_GT(declared, 2'000);
  EXPECT_LT(declared, 9'000);
}

Vec2 rotate(Vec2 v, double angle) {
  return {v.x * std::cos(angle) - v.y * std::sin(angle), v.x * std::sin(angle) + v.y * std::cos(angle)};
}

TEST(SizFProperty, RotatingPointsAndFlowTogetherChangesNoDecision) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < 1'000; ++i) {
    const Case c = random_case(rng);
    Case turned = c;
    const double a = angle(rng);
    for (Vec2& v : turned.points) v = rotate(v, a);
    turned.flow_dir = c.flow_dir + a;
    const auto r0 = run_firmware(c);
    const auto r1 = run_firmware(turned);
    ASSERT_EQ(r0.declared, r1.declared) << "case " << i;
    ASSERT_EQ(r0.kept, r1.kept) << "case " << i;
    if (r0.declared) {
      ASSERT_EQ(r0.source_sequence, r1.source_sequence) << "case " << i;
      const Vec2 expect = rotate(r0.source_m, a);
      ASSERT_NEAR(r1.source_m.x, expect.x, 1e-9) << "case " << i;
      ASSERT_NEAR(r1.source_m.y, expect.y, 1e-9) << "case " << i;
    }
  }
}

TEST(SizFProperty, TranslatingAllPointsChangesNoDecision) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> shift(-500.0, 500.0);
  int declared = 0;
  for (int i = 0; i < 1'000; ++i) {
    const Case c = random_case(rng);
    Case moved = c;
    const Vec2 t{shift(rng), shift(rng)};
    for (Vec2& v : moved.points) v = v + t;
    const auto r0 = run_firmware(c);
    const auto r1 = run_firmware(moved);
    ASSERT_EQ(r0.declared, r1.declared) << "case " << i;
    ASSERT_EQ(r0.kept, r1.kept) << "case " << i;
    if (r0.declared) {
      ASSERT_EQ(r0.source_sequence, r1.source_sequence) << "case " << i;
      // The source moves with the points (the same LCDP, so by exactly the translation, up to
      // the rounding of adding t).
      const Vec2 expect = r0.source_m + t;
      ASSERT_NEAR(r1.source_m.x, expect.x, 1e-9) << "case " << i;
      ASSERT_NEAR(r1.source_m.y, expect.y, 1e-9) << "case " << i;
      ++declared;
    }
  }
  EXPECT_GT(declared, 100);  // the source check above ran
}

}  // namespace
