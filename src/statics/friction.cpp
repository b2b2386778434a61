#include "slender/statics/friction.hpp"

#include <cmath>

namespace slender::statics {

const char* to_string(FrictionDirection direction) {
  switch (direction) {
    case FrictionDirection::Pulling: return "pull";
    case FrictionDirection::Releasing: return "release";
    case FrictionDirection::None: return "none";
  }
  return "?";
}

Eigen::Vector2d piece_lean(const Eigen::Vector2d& beta) {
  const double theta = beta.norm();
  // sin(θ/2)/θ, with its series where the closed form would divide by ~0.
  const double s = theta < 1e-4 ? 0.5 - theta * theta / 48.0 : std::sin(theta / 2) / theta;
  return s * beta;
}

double turn_angle(const Eigen::Vector2d& beta_in, const Eigen::Vector2d& beta_out) {
  const Eigen::Vector2d B = -piece_lean(beta_in), A = piece_lean(beta_out);
  const Vector3 u_in(B.x(), B.y(), std::cos(beta_in.norm() / 2));
  const Vector3 u_out(A.x(), A.y(), std::cos(beta_out.norm() / 2));
  return std::atan2(u_in.cross(u_out).norm(), u_in.dot(u_out));
}

double tension_ratio(const model::FrictionDescription& friction, const Eigen::Vector2d& beta_in,
                     const Eigen::Vector2d& beta_out, FrictionDirection direction) {
  if (direction == FrictionDirection::None) return 1.0;
  const Eigen::Vector2d A = piece_lean(beta_out), B = -piece_lean(beta_in);
  const double mu = friction.mu(turn_angle(beta_in, beta_out));
  const double m2 = mu * mu;
  const double a2 = 1.0 - m2 * A.squaredNorm();
  const double a0 = 1.0 - m2 * B.squaredNorm();
  const double half_b = 1.0 - m2 * A.dot(B);
  const double cross = A.x() * B.y() - A.y() * B.x();
  // Discriminant written so that it is exactly 0 for a straight pass (A = B) and never negative.
  const double disc = std::max(0.0, m2 * (A - B).squaredNorm() - m2 * m2 * cross * cross);
  const double larger = (half_b + std::sqrt(disc)) / a2;
  // Paid out: the larger root. Pulled in: the smaller, as a0/(a2·larger) to avoid cancellation.
  return direction == FrictionDirection::Releasing ? larger : a0 / (a2 * larger);
}

}  // namespace slender::statics
