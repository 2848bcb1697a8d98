#pragma once
// Coloured noise of Farrell 2002 (the meander of the wind): independent channels of the
// second-order system
//     x'' = -w^2 x - 2 zeta w x' + G w^2 sigma_n xi(t)
// with xi unit white noise. The published update is an Euler step with n ~ N(0, 1) per step,
// x' += (... + G w^2 n) dt at dt = 0.01 s; in distribution that is white noise of intensity
// sigma_n = sqrt(0.01 s) (PlumeParams::noise_reference_dt_s): the increment G w^2 n dt has the
// variance (G w^2)^2 dt^2 = (G w^2 sigma_n)^2 dt exactly when sigma_n^2 = dt.
//
// The system is linear, so it is stepped with its exact discretisation instead of any Euler
// rule: s(t+h) = Phi s(t) + L xi, Phi = exp(A h), L L^T = Q_d = the integral of
// exp(A u) B B^T exp(A^T u) over [0, h] (Van Loan's method). The process sampled at any step h
// is then the same process; its statistics do not depend on h at all. The state starts in the
// stationary distribution, so the boundary noise needs no warm-up.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "host_sim/plume/plume_params.hpp"
#include "host_sim/random/rng.hpp"

namespace cpt::sim {

class ColouredNoise {
 public:
  // channels independent outputs, stepped every step_s seconds, from the given stream seed.
  ColouredNoise(const ColouredNoiseParams& params, double noise_reference_dt_s,
                std::size_t channels, double step_s, std::uint64_t seed);

  // Advances every channel by one step of step_s.
  void step();

  std::size_t channels() const { return x_.size(); }
  double value(std::size_t channel) const { return x_[channel]; }
  double rate(std::size_t channel) const { return xdot_[channel]; }
  double step_s() const { return step_s_; }

  // Stationary standard deviation of the output (ColouredNoiseParams::stationary_std).
  double stationary_std() const;

  // The discretisation (for tests).
  const Eigen::Matrix2d& transition() const { return phi_; }
  const Eigen::Matrix2d& noise_factor() const { return l_; }

 private:
  ColouredNoiseParams params_;
  double sigma_n_;
  double step_s_;
  Eigen::Matrix2d phi_;
  Eigen::Matrix2d l_;
  std::vector<double> x_;
  std::vector<double> xdot_;
  Xoshiro256pp rng_;
};

}  // namespace cpt::sim
