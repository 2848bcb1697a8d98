#include "firmware/sensing/chemical_detector.hpp"

#include <cmath>

#include "firmware/sensing/counter.hpp"

namespace cpt::sensing {
namespace {

// Below 0 or above the instrument's full scale, a reading is not a concentration.
ContentCheck check_content(const hal::ChemicalSample& sample, double full_scale) {
  if (!sample.valid) return ContentCheck::kInvalid;
  if (!std::isfinite(sample.concentration)) return ContentCheck::kNonFinite;
  if (sample.concentration < 0.0 || sample.concentration > full_scale) {
    return ContentCheck::kOutOfRange;
  }
  return ContentCheck::kOk;
}

}  // namespace

hal::Status ChemicalDetector::configure(const ChemicalDetectorParams& params) {
  if (!hal::ok(params.validate())) return hal::Status::kInvalidArgument;
  params_ = params;
  return hal::Status::kOk;
}

SampleVerdict ChemicalDetector::update(const hal::ChemicalSample& sample, std::uint64_t now_us) {
  return ingest(sample, now_us, nullptr);
}

SampleVerdict ChemicalDetector::update(const hal::ChemicalSample& sample, std::uint64_t now_us,
                                       hal::Vec2 position_m) {
  return ingest(sample, now_us, &position_m);
}

SampleVerdict ChemicalDetector::ingest(const hal::ChemicalSample& sample, std::uint64_t now_us,
                                       const hal::Vec2* position_m) {
  const SampleVerdict verdict =
      health_.vet(sample.time_us, now_us, params_.max_age_us,
                  check_content(sample, params_.full_scale));
  if (!accepted(verdict)) return verdict;

  newest_reading_ = sample.concentration;
  newest_concentration_ = compensator_.update(sample.concentration, sample.time_us,
                                              params_.response_time_s, params_.max_age_us);
  newest_is_detection_ = newest_concentration_ > params_.threshold;
  if (!newest_is_detection_) return verdict;

  saturating_increment(detections_);
  Detection d;
  d.time_us = sample.time_us;
  if (position_m != nullptr) {
    if (hal::is_finite(*position_m)) {
      d.position_m = *position_m;
      d.has_position = true;
      last_located_detection_ = d;
    } else {
      saturating_increment(positions_rejected_non_finite_);
    }
  }
  last_detection_ = d;
  return verdict;
}

hal::Status ChemicalDetector::time_since_last_detection_us(std::uint64_t now_us,
                                                           std::uint64_t& out) const {
  if (!has_detection()) return hal::Status::kNoData;
  if (now_us < last_detection_.time_us) return hal::Status::kInvalidArgument;
  out = now_us - last_detection_.time_us;
  return hal::Status::kOk;
}

void ChemicalDetector::reset() {
  const ChemicalDetectorParams kept = params_;
  *this = ChemicalDetector{};
  params_ = kept;
}

}  // namespace cpt::sensing
