#include "host_sim/plume/plume_model.hpp"

#include <cmath>
#include <stdexcept>

namespace cpt::sim {

PlumeModel::PlumeModel(const PlumeParams& params, std::uint64_t seed)
    : params_((params.validate(), params)),
      seed_(seed),
      wind_(params_, seed),
      filaments_(params_, seed) {}

void PlumeModel::advance(double dt_s) {
  if (!std::isfinite(dt_s) || !(dt_s > 0.0) || dt_s > 10.0) {
    throw std::invalid_argument("PlumeModel::advance: dt_s must be finite and in (0, 10] s");
  }
  if (dt_s != resolved_dt_s_) {  // checked once per step length, not every step
    params_.validate_step(dt_s);
    resolved_dt_s_ = dt_s;
  }
  filaments_.step(wind_.view(), dt_s);  // the wind at t (explicit Euler)
  t_ = filaments_.time_s();
  wind_.advance_to(t_);
}

}  // namespace cpt::sim
