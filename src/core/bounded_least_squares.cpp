#include "slender/core/bounded_least_squares.hpp"

#include <algorithm>
#include <vector>

#include <Eigen/Cholesky>

namespace slender {

BoundedLeastSquaresSummary solve_bounded_least_squares(const LeastSquaresCost& cost_of,
                                                       const LeastSquaresNormalEquations& normal_equations,
                                                       const VectorX& lower, const VectorX& upper, VectorX& x,
                                                       const BoundedLeastSquaresOptions& o) {
  using Status = BoundedLeastSquaresStatus;
  BoundedLeastSquaresSummary summary;
  const int n = static_cast<int>(x.size());
  x = x.cwiseMax(lower).cwiseMin(upper);
  double cost = cost_of(x);
  double lambda = o.initial_damping;
  MatrixX JtJ(n, n);
  VectorX Jtr(n);
  std::vector<int> free;
  free.reserve(n);
  summary.status = Status::MaxIterations;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (cost <= o.done_cost) {
      summary.status = Status::Done;
      break;
    }
    ++summary.iterations;
    normal_equations(x, JtJ, Jtr);
    free.clear();
    for (int v = 0; v < n; ++v) {
      const bool at_lo = o.hold_active_bounds && x[v] <= lower[v] + 1e-12 && Jtr[v] > 0;
      const bool at_hi = o.hold_active_bounds && x[v] >= upper[v] - 1e-12 && Jtr[v] < 0;
      if (!(at_lo || at_hi)) free.push_back(v);
    }
    if (free.empty()) {
      summary.status = Status::AtBounds;
      break;
    }
    const int nf = static_cast<int>(free.size());
    bool taken = false;
    double moved = 0.0;
    for (int trial = 0; (o.max_trials == 0 || trial < o.max_trials) && lambda < o.most_damping; ++trial) {
      MatrixX A(nf, nf);
      VectorX b(nf);
      for (int a = 0; a < nf; ++a) {
        b[a] = -Jtr[free[a]];
        for (int c = 0; c < nf; ++c) A(a, c) = JtJ(free[a], free[c]);
        A(a, a) += lambda * (JtJ(free[a], free[a]) + o.diagonal_floor);
      }
      const VectorX delta = A.ldlt().solve(b);
      VectorX x_new = x;
      for (int a = 0; a < nf; ++a) x_new[free[a]] += delta[a];
      x_new = x_new.cwiseMax(lower).cwiseMin(upper);
      moved = (x_new - x).cwiseAbs().maxCoeff();
      const double cost_new = cost_of(x_new);
      if (cost_new < cost || (o.accept_equal_cost && cost_new == cost)) {
        x = x_new;
        cost = cost_new;
        lambda = std::max(lambda / o.damping_decrease, o.least_damping);
        taken = true;
        break;
      }
      lambda *= o.damping_increase;
    }
    if (!taken) {
      summary.status = Status::NoDescent;
      break;
    }
    if (moved < o.step_tolerance) {
      summary.status = Status::SmallStep;
      break;
    }
  }
  summary.cost = cost;
  return summary;
}

}  // namespace slender
