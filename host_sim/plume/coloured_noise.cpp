#include "host_sim/plume/coloured_noise.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace cpt::sim {

ColouredNoise::ColouredNoise(const ColouredNoiseParams& params, double noise_reference_dt_s,
                             std::size_t channels, double step_s, std::uint64_t seed)
    : params_(params),
      sigma_n_(std::sqrt(noise_reference_dt_s)),
      step_s_(step_s),
      x_(channels, 0.0),
      xdot_(channels, 0.0),
      rng_(seed) {
  if (!(step_s > 0.0) || !std::isfinite(step_s)) {
    throw std::invalid_argument("ColouredNoise: step must be finite and > 0");
  }
  const double w = params.bandwidth_rad_s;
  const double zeta = params.damping;
  const double b = params.gain * w * w * sigma_n_;
  Eigen::Matrix2d a;
  a << 0.0, 1.0, -w * w, -2.0 * zeta * w;
  Eigen::Vector2d bvec(0.0, b);

  // Van Loan: exp([[-A, B B^T], [0, A^T]] h) = [[., F12], [0, F22]]; Phi = F22^T, Q = Phi F12.
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<2, 2>() = -a;
  m.topRightCorner<2, 2>() = bvec * bvec.transpose();
  m.bottomRightCorner<2, 2>() = a.transpose();
  const Eigen::Matrix4d e = (m * step_s).exp();
  phi_ = e.bottomRightCorner<2, 2>().transpose();
  Eigen::Matrix2d q = phi_ * e.topRightCorner<2, 2>();
  q = 0.5 * (q + q.transpose());
  // A square root robust to a (numerically) singular Q: V sqrt(max(lambda, 0)).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(q);
  const Eigen::Vector2d lambda = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  l_ = eig.eigenvectors() * lambda.asDiagonal();

  // Start in the stationary distribution: var(x) = b^2 / (4 zeta w^3), var(x') = b^2 /
  // (4 zeta w), uncorrelated (the Lyapunov equation of a damped oscillator).
  const double sx = stationary_std();
  const double sxd = b / (2.0 * std::sqrt(zeta * w));
  for (std::size_t c = 0; c < channels; ++c) {
    x_[c] = sx * rng_.normal();
    xdot_[c] = sxd * rng_.normal();
  }
}

double ColouredNoise::stationary_std() const { return params_.stationary_std(sigma_n_); }

void ColouredNoise::step() {
  for (std::size_t c = 0; c < x_.size(); ++c) {
    const double n0 = rng_.normal();
    const double n1 = rng_.normal();
    const double x = phi_(0, 0) * x_[c] + phi_(0, 1) * xdot_[c] + l_(0, 0) * n0 + l_(0, 1) * n1;
    const double xd = phi_(1, 0) * x_[c] + phi_(1, 1) * xdot_[c] + l_(1, 0) * n0 + l_(1, 1) * n1;
    x_[c] = x;
    xdot_[c] = xd;
  }
}

}  // namespace cpt::sim
