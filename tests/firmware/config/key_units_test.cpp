// The unit conversions every params-file reader and writer shares (key_units.hpp). A file
// written from the fields must read back as those fields to the bit, or a tuned or saved set
// would fly an ulp away from the one that was scored.
#include "firmware/config/key_units.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace {

using cpt::config::degrees_to_rad;
using cpt::config::rad_to_degrees;

// Every tenth of a degree over two turns, and a few values the plain conversion misses:
// 37.5 degrees' radians times 180 / pi give 37.50000000000001, 17.3's 17.299999999999997.
TEST(KeyUnits, AnAngleWrittenInDegreesReadsBackAsTheSameRadians) {
  int plain_misses = 0;
  for (int tenths = -3600; tenths <= 3600; ++tenths) {
    const double rad = degrees_to_rad(tenths / 10.0);
    EXPECT_EQ(degrees_to_rad(rad_to_degrees(rad)), rad) << tenths / 10.0;
    if (degrees_to_rad(rad * 180.0 / std::numbers::pi) != rad) ++plain_misses;
  }
  EXPECT_GT(plain_misses, 100);  // what the plain conversion got wrong (about 1 in 30)
  for (const double deg : {37.5, 17.3, 8.9, 34.5, 69.0, 75.0}) {
    const double rad = degrees_to_rad(deg);
    EXPECT_EQ(rad_to_degrees(rad), deg) << deg;
  }
}

// The degrees written are the plain conversion, moved at most a few ulps; a value no degrees
// map onto, and one that is not finite, get the plain conversion itself.
TEST(KeyUnits, TheDegreesWrittenStayWithinAFewUlpsOfThePlainConversion) {
  std::uint64_t bits = 0x3fd3333333333333u;  // 0.3 rad, then its neighbours
  for (int i = 0; i < 2000; ++i, ++bits) {
    const double rad = std::bit_cast<double>(bits);
    const double plain = rad * 180.0 / std::numbers::pi;
    const double ulp = plain - std::nextafter(plain, 0.0);
    EXPECT_LE(std::fabs(rad_to_degrees(rad) - plain), 8.0 * ulp) << rad;
  }
  EXPECT_TRUE(std::isnan(rad_to_degrees(std::nan(""))));
  EXPECT_EQ(rad_to_degrees(HUGE_VAL), HUGE_VAL);
}

}  // namespace
