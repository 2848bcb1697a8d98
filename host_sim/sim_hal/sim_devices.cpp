#include "host_sim/sim_hal/sim_devices.hpp"

#include <algorithm>
#include <limits>
#include <ostream>

namespace cpt::sim {

hal::Status MemoryParameterStore::load(std::span<std::byte> out, std::size_t& length) {
  // `length` is set on success only, as the HAL asks (and the board's store does).
  if (!has_blob_) return hal::Status::kNoData;
  if (blob_.size() > out.size()) return hal::Status::kCapacity;
  std::copy(blob_.begin(), blob_.end(), out.begin());
  length = blob_.size();
  return hal::Status::kOk;
}

hal::Status MemoryParameterStore::store(std::span<const std::byte> blob) {
  if (blob.size() > capacity_) return hal::Status::kCapacity;
  blob_.assign(blob.begin(), blob.end());
  has_blob_ = true;
  return hal::Status::kOk;
}

hal::Status MemoryMissionLog::write(const hal::LogRecord& record) {
  if (records_.size() >= capacity_) {
    ++dropped_;
    return hal::Status::kCapacity;
  }
  records_.push_back(record);
  return hal::Status::kOk;
}

void MemoryMissionLog::write_csv(std::ostream& out) const {
  const auto precision = out.precision(std::numeric_limits<double>::max_digits10);
  out << "time_us,event,v0,v1,v2,v3\n";
  for (const auto& r : records_) {
    out << r.time_us << ',' << static_cast<unsigned>(r.event);
    for (double v : r.values) out << ',' << v;
    out << '\n';
  }
  out.precision(precision);
}

}  // namespace cpt::sim
