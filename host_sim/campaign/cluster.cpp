#include "host_sim/campaign/cluster.hpp"

#include <bit>
#include <cstdlib>

namespace cpt::sim::campaign {
namespace {

std::uint64_t check_word(const RecordWords& w) {
  std::uint64_t h = 0x6A09'E667'F3BC'C908ull;
  for (std::size_t i = 0; i + 1 < kRecordWords; ++i) {
    h ^= w[i];
    h *= 0x9E37'79B9'7F4A'7C15ull;
    h ^= h >> 29;
  }
  return h;
}

}  // namespace

RecordWords encode(const RunRecord& r) {
  const MissionResult& m = r.result;
  RecordWords w{};
  w[0] = static_cast<std::uint64_t>(r.position);
  w[1] = m.seed;
  w[2] = static_cast<std::uint64_t>(m.outcome) | (std::uint64_t{m.declared} << 8) |
         (std::uint64_t{m.home_reached} << 9) |
         (static_cast<std::uint64_t>(m.declared_by) << 10);
  w[3] = std::bit_cast<std::uint64_t>(m.source_m.x);
  w[4] = std::bit_cast<std::uint64_t>(m.source_m.y);
  w[5] = std::bit_cast<std::uint64_t>(m.error_m);
  w[6] = std::bit_cast<std::uint64_t>(m.identification_time_s);
  w[7] = m.lcdps;
  w[8] = std::bit_cast<std::uint64_t>(m.distance_m);
  w[9] = std::bit_cast<std::uint64_t>(m.mission_time_s);
  w[10] = std::bit_cast<std::uint64_t>(m.true_source_m.x);
  w[11] = std::bit_cast<std::uint64_t>(m.true_source_m.y);
  w[kRecordWords - 1] = check_word(w);
  return w;
}

RunRecord decode(const RecordWords& w) {
  if (w[kRecordWords - 1] != check_word(w)) throw std::runtime_error("campaign record: bad check word");
  const std::uint64_t flags = w[2];
  if ((flags & 0xFF) > static_cast<std::uint64_t>(Outcome::kAborted) ||
      (flags >> 10) > static_cast<std::uint64_t>(app::DeclaredBy::kDeadline) ||
      w[7] > 0xFFFF'FFFFull) {
    throw std::runtime_error("campaign record: field out of range");
  }
  RunRecord r;
  r.position = static_cast<std::size_t>(w[0]);
  MissionResult& m = r.result;
  m.seed = w[1];
  m.outcome = static_cast<Outcome>(flags & 0xFF);
  m.declared = ((flags >> 8) & 1) != 0;
  m.home_reached = ((flags >> 9) & 1) != 0;
  m.declared_by = static_cast<app::DeclaredBy>(flags >> 10);
  if (m.declared != (m.declared_by != app::DeclaredBy::kNone)) {
    throw std::runtime_error("campaign record: declared and declared_by disagree");
  }
  m.source_m.x = std::bit_cast<double>(w[3]);
  m.source_m.y = std::bit_cast<double>(w[4]);
  m.error_m = std::bit_cast<double>(w[5]);
  m.identification_time_s = std::bit_cast<double>(w[6]);
  m.lcdps = static_cast<std::uint32_t>(w[7]);
  m.distance_m = std::bit_cast<double>(w[8]);
  m.mission_time_s = std::bit_cast<double>(w[9]);
  m.true_source_m.x = std::bit_cast<double>(w[10]);
  m.true_source_m.y = std::bit_cast<double>(w[11]);
  return r;
}

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

}  // namespace cpt::sim::campaign
