#include "slender/statics/friction.hpp"

#include <cmath>

#include <unsupported/Eigen/AutoDiff>

namespace slender::statics {

const char* to_string(FrictionDirection direction) {
  switch (direction) {
    case FrictionDirection::Pulling: return "pull";
    case FrictionDirection::Releasing: return "release";
    case FrictionDirection::None: return "none";
  }
  return "?";
}

namespace {

// One implementation of the hole's geometry and friction law for plain numbers and for forward-mode
// derivatives (S = an AutoDiffScalar over (β_in, β_out)). Where the law has a kink — a straight pass
// through the hole, where the turn angle and the discriminant are |·|-like — the derivative taken is
// the symmetric one, 0, as a central difference would give.
template <typename S>
using Vec2 = Eigen::Matrix<S, 2, 1>;

template <typename S>
Vec2<S> lean(const Vec2<S>& beta) {
  using std::sin;
  using std::sqrt;
  const S theta2 = beta.squaredNorm();
  // sin(θ/2)/θ, with its series in θ² where the closed form would divide by ~0.
  if (theta2 < S(1e-8)) return (S(0.5) - theta2 / S(48.0)) * beta;
  const S theta = sqrt(theta2);
  return (sin(theta / S(2.0)) / theta) * beta;
}

template <typename S>
S turn(const Vec2<S>& A, const Vec2<S>& B) {
  using std::atan2;
  using std::sqrt;
  // The pieces' directions in the disk's frame; the axial component cos(θ/2) = sqrt(1 − |h|²) is
  // smooth at θ = 0, where the form with θ = |β| is not.
  const Eigen::Matrix<S, 3, 1> u_in(B.x(), B.y(), sqrt(S(1.0) - B.squaredNorm()));
  const Eigen::Matrix<S, 3, 1> u_out(A.x(), A.y(), sqrt(S(1.0) - A.squaredNorm()));
  const Eigen::Matrix<S, 3, 1> c = u_in.cross(u_out);
  const S c2 = c.squaredNorm();
  if (c2 < S(1e-24)) return S(0.0) * c2;  // a straight pass: ψ = 0 with the symmetric derivative
  return atan2(sqrt(c2), u_in.dot(u_out));
}

template <typename S>
S ratio(const model::FrictionDescription& friction, const Vec2<S>& beta_in, const Vec2<S>& beta_out,
        FrictionDirection direction) {
  using std::max;
  using std::sqrt;
  const Vec2<S> A = lean(beta_out), B = Vec2<S>(-lean(beta_in));
  const S mu = friction.mu(turn(A, B));
  const S m2 = mu * mu;
  const S a2 = S(1.0) - m2 * A.squaredNorm();
  const S a0 = S(1.0) - m2 * B.squaredNorm();
  const S half_b = S(1.0) - m2 * A.dot(B);
  const S cross = A.x() * B.y() - A.y() * B.x();
  // Discriminant written so that it is exactly 0 for a straight pass (A = B) and never negative.
  const S disc = m2 * (A - B).squaredNorm() - m2 * m2 * cross * cross;
  const S root = disc > S(1e-30) ? S(sqrt(disc)) : S(0.0) * disc;
  const S larger = (half_b + root) / a2;
  // Paid out: the larger root. Pulled in: the smaller, as a0/(a2·larger) to avoid cancellation.
  return direction == FrictionDirection::Releasing ? larger : S(a0 / (a2 * larger));
}

template <typename S>
S limit(const model::FrictionDescription& friction, const Vec2<S>& beta_in, const Vec2<S>& beta_out, const S& t_in,
        const S& t_out) {
  using std::sqrt;
  const Vec2<S> A = lean(beta_out), B = Vec2<S>(-lean(beta_in));
  const Vec2<S> normal = t_out * A - t_in * B;
  const S n2 = normal.squaredNorm();
  const S norm = n2 > S(1e-300) ? S(sqrt(n2)) : S(0.0) * n2;
  return friction.mu(turn(A, B)) * norm;
}

}  // namespace

double hole_friction_limit(const model::FrictionDescription& friction, const Eigen::Vector2d& beta_in,
                           const Eigen::Vector2d& beta_out, double tension_in, double tension_out,
                           Eigen::Matrix<double, 6, 1>* gradient) {
  if (!gradient) return limit<double>(friction, beta_in, beta_out, tension_in, tension_out);
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  const Vec2<AD> in(AD(beta_in.x(), 6, 0), AD(beta_in.y(), 6, 1));
  const Vec2<AD> out(AD(beta_out.x(), 6, 2), AD(beta_out.y(), 6, 3));
  const AD value = limit<AD>(friction, in, out, AD(tension_in, 6, 4), AD(tension_out, 6, 5));
  *gradient = value.derivatives();
  if (!gradient->allFinite()) gradient->setZero();
  return value.value();
}

Eigen::Vector2d piece_lean(const Eigen::Vector2d& beta) { return lean<double>(beta); }

double turn_angle(const Eigen::Vector2d& beta_in, const Eigen::Vector2d& beta_out) {
  return turn<double>(lean<double>(beta_out), Eigen::Vector2d(-lean<double>(beta_in)));
}

double tension_ratio(const model::FrictionDescription& friction, const Eigen::Vector2d& beta_in,
                     const Eigen::Vector2d& beta_out, FrictionDirection direction) {
  if (direction == FrictionDirection::None) return 1.0;
  return ratio<double>(friction, beta_in, beta_out, direction);
}

double tension_ratio(const model::FrictionDescription& friction, const Eigen::Vector2d& beta_in,
                     const Eigen::Vector2d& beta_out, FrictionDirection direction, Eigen::Vector4d& gradient) {
  gradient.setZero();
  if (direction == FrictionDirection::None) return 1.0;
  using AD = Eigen::AutoDiffScalar<Eigen::Vector4d>;
  const Vec2<AD> in(AD(beta_in.x(), 4, 0), AD(beta_in.y(), 4, 1));
  const Vec2<AD> out(AD(beta_out.x(), 4, 2), AD(beta_out.y(), 4, 3));
  const AD x = ratio<AD>(friction, in, out, direction);
  gradient = x.derivatives();
  return x.value();
}

}  // namespace slender::statics
