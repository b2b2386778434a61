#include "slender/core/bounded_least_squares.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace slender {
namespace {

// The line y = a + b·t through four points: r_k = a + b·t_k − y_k.
struct Line {
  VectorX t = (VectorX(4) << 0.0, 1.0, 2.0, 3.0).finished();
  VectorX y = (VectorX(4) << 1.0, 3.1, 4.9, 7.0).finished();
  VectorX residual(const VectorX& x) const { return (x[0] + x[1] * t.array() - y.array()).matrix(); }
  double cost(const VectorX& x) const { return residual(x).squaredNorm(); }
  void normal_equations(const VectorX& x, MatrixX& JtJ, VectorX& Jtr) const {
    MatrixX J(4, 2);
    J.col(0).setOnes();
    J.col(1) = t;
    JtJ = J.transpose() * J;
    Jtr = J.transpose() * residual(x);
  }
};

BoundedLeastSquaresSummary solve(const Line& line, const VectorX& lower, const VectorX& upper, VectorX& x,
                                 const BoundedLeastSquaresOptions& o = {}) {
  return solve_bounded_least_squares([&](const VectorX& v) { return line.cost(v); },
                                     [&](const VectorX& v, MatrixX& JtJ, VectorX& Jtr) { line.normal_equations(v, JtJ, Jtr); },
                                     lower, upper, x, o);
}

TEST(BoundedLeastSquares, FindsTheLinearFitInsideTheBox) {
  const Line line;
  const VectorX inf = VectorX::Constant(2, 1e9);
  VectorX x = VectorX::Zero(2);
  BoundedLeastSquaresOptions o;
  o.step_tolerance = 1e-14;
  const auto s = solve(line, -inf, inf, x, o);
  // By hand: b = Σ(t−t̄)(y−ȳ)/Σ(t−t̄)² = 9.9/5 = 1.98, a = ȳ − b·t̄ = 4 − 2.97 = 1.03.
  EXPECT_NEAR(x[1], 1.98, 1e-9);
  EXPECT_NEAR(x[0], 1.03, 1e-9);
  EXPECT_NE(s.status, BoundedLeastSquaresStatus::MaxIterations);
  EXPECT_EQ(s.cost, line.cost(x));
}

TEST(BoundedLeastSquares, AnActiveBoundHoldsItsNumberAndTheOthersFitAroundIt) {
  const Line line;
  const VectorX lower = (VectorX(2) << -10.0, -10.0).finished(), upper = (VectorX(2) << 10.0, 1.5).finished();
  BoundedLeastSquaresOptions o;
  o.hold_active_bounds = true;
  o.step_tolerance = 1e-14;
  VectorX x = VectorX::Zero(2);
  solve(line, lower, upper, x, o);
  EXPECT_EQ(x[1], 1.5);
  // With b at 1.5 the best a is ȳ − 1.5·t̄ = 4 − 2.25.
  EXPECT_NEAR(x[0], 1.75, 1e-9);
  // Without holding, the steps are projected on the box: never outside it.
  o.hold_active_bounds = false;
  x.setZero();
  const auto s = solve(line, lower, upper, x, o);
  EXPECT_EQ(x[1], 1.5);
  EXPECT_LT(s.cost, line.cost(VectorX::Zero(2)));
}

TEST(BoundedLeastSquares, StartsInsideTheBoxAndStopsWhereTheCostIsDone) {
  const Line line;
  const VectorX lower = VectorX::Constant(2, -1.0), upper = VectorX::Constant(2, 1.0);
  VectorX x = VectorX::Constant(2, 5.0);
  BoundedLeastSquaresOptions o;
  o.done_cost = std::numeric_limits<double>::infinity();
  const auto s = solve(line, lower, upper, x, o);
  EXPECT_EQ(s.status, BoundedLeastSquaresStatus::Done);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(x, upper) << "clamped to the box";
}

}  // namespace
}  // namespace slender
