#pragma once
/// Bounded least squares: min ½·Σ r(x)² over the box lower ≤ x ≤ upper, by Levenberg–Marquardt.
///
/// Each iteration takes the normal equations at x (JᵀJ and Jᵀr, J = ∂r/∂x) and tries damped
/// steps δ = −(JᵀJ + λ·diag(JᵀJ_ii + floor))⁻¹·Jᵀr, each projected on the box, until one lowers
/// the cost; λ is divided after a step taken and multiplied after one refused. With
/// `hold_active_bounds` a number on a bound whose gradient points out of the box is held, the
/// step taken in the others. The library's bounded fits (the tip following, the kinematic shape of
/// cable length changes) differ only in these numbers, which their Options set.
#include <functional>
#include <limits>

#include "slender/core/types.hpp"

namespace slender {

struct BoundedLeastSquaresOptions {
  int max_iterations = 100;
  double initial_damping = 1e-3;    ///< λ of the first step
  double damping_decrease = 8.0;    ///< λ ← max(λ / this, least_damping) after a step taken
  double damping_increase = 4.0;    ///< λ ← λ·this after a step refused
  double least_damping = 1e-9;
  /// A step is tried only while λ is below this (and at most max_trials steps per iteration).
  double most_damping = 1e12;
  int max_trials = 0;               ///< damped steps tried per iteration; 0: until most_damping
  double diagonal_floor = 1e-12;    ///< the floor added to JᵀJ_ii in the damping
  bool hold_active_bounds = false;  ///< hold a number on a bound (within 1e-12) its gradient pushes out
  bool accept_equal_cost = false;   ///< a step that keeps the cost is taken (else it must lower it)
  /// Stop after a step taken that moves no number by step_tolerance or more.
  double step_tolerance = 0.0;
  /// Stop once the cost is at or below this (−∞: never).
  double done_cost = 0.0;
};

enum class BoundedLeastSquaresStatus {
  Done,           ///< the cost reached done_cost
  SmallStep,      ///< a step shorter than step_tolerance
  NoDescent,      ///< no damped step lowered the cost: a minimum on the box (to the damping's reach)
  AtBounds,       ///< every number held on a bound (hold_active_bounds)
  MaxIterations,
};

struct BoundedLeastSquaresSummary {
  BoundedLeastSquaresStatus status = BoundedLeastSquaresStatus::MaxIterations;
  int iterations = 0;  ///< iterations begun
  double cost = 0.0;   ///< the cost at the x returned
};

/// The cost Σ r(x)² at x.
using LeastSquaresCost = std::function<double(const VectorX& x)>;
/// The normal equations at x: JᵀJ (n × n) and Jᵀr (n).
using LeastSquaresNormalEquations = std::function<void(const VectorX& x, MatrixX& JtJ, VectorX& Jtr)>;

/// Improves x (clamped to the box first) in place.
BoundedLeastSquaresSummary solve_bounded_least_squares(const LeastSquaresCost& cost,
                                                       const LeastSquaresNormalEquations& normal_equations,
                                                       const VectorX& lower, const VectorX& upper, VectorX& x,
                                                       const BoundedLeastSquaresOptions& options = {});

}  // namespace slender
