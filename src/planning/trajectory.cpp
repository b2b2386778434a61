#include "slender/planning/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "slender/core/error.hpp"

namespace slender::planning {

void TrajectoryOptions::validate() const {
  if (!(feed_speed > 0.0) || !std::isfinite(feed_speed)) throw InvalidArgument("trajectory: the feed speed must be positive");
  if (!(max_cable_speed > 0.0) || !std::isfinite(max_cable_speed))
    throw InvalidArgument("trajectory: the cable speed limit must be positive");
  if (!(rate > 0.0) || !std::isfinite(rate) || rate > 1e5) throw InvalidArgument("trajectory: the rate must be in (0, 100000] Hz");
}

bool can_time_parametrise(const InsertionResult& plan) {
  int knots = 0;
  for (const auto& step : plan.steps) knots += step.has_statics;
  return knots >= 2;
}

Trajectory time_parametrise(const InsertionResult& plan, const TrajectoryOptions& options) {
  options.validate();
  std::vector<const InsertionStep*> knots;
  for (const InsertionStep& s : plan.steps)
    if (s.has_statics) knots.push_back(&s);
  if (knots.size() < 2) throw InvalidArgument("trajectory: the plan needs at least two steps with statics");
  Trajectory t;
  const int cables = static_cast<int>(knots.front()->displacements.size());
  t.knot_time.push_back(0.0);
  for (size_t k = 0; k < knots.size(); ++k) {
    t.knot_feed.push_back(knots[k]->feed);
    t.knot_step.push_back(knots[k]->index);
    if (k == 0) continue;
    const double ds = std::abs(knots[k]->feed - knots[k - 1]->feed);
    const double du = (knots[k]->displacements - knots[k - 1]->displacements).cwiseAbs().maxCoeff();
    const double dt_feed = ds / options.feed_speed, dt_cable = du / options.max_cable_speed;
    if (dt_cable > dt_feed) ++t.slowed_stretches;
    t.knot_time.push_back(t.knot_time.back() + std::max({dt_feed, dt_cable, 1e-9}));
  }
  t.duration = t.knot_time.back();
  // Samples at k/rate, and the end point when it falls between two of them.
  const int on_grid = static_cast<int>(std::floor(t.duration * options.rate + 1e-9)) + 1;
  const int n = on_grid + ((on_grid - 1) / options.rate < t.duration - 1e-12 ? 1 : 0);
  t.time.resize(n);
  t.feed.resize(n);
  t.feed_speed.resize(n);
  t.displacement.resize(n, cables);
  t.velocity.resize(n, cables);
  size_t seg = 1;
  for (int i = 0; i < n; ++i) {
    const double time = i < on_grid ? std::min(i / options.rate, t.duration) : t.duration;
    while (seg + 1 < knots.size() && time > t.knot_time[seg]) ++seg;
    const double t0 = t.knot_time[seg - 1], t1 = t.knot_time[seg];
    const double a = std::clamp((time - t0) / (t1 - t0), 0.0, 1.0);
    const InsertionStep& k0 = *knots[seg - 1];
    const InsertionStep& k1 = *knots[seg];
    t.time[i] = time;
    t.feed[i] = (1 - a) * k0.feed + a * k1.feed;
    t.feed_speed[i] = (k1.feed - k0.feed) / (t1 - t0);
    t.displacement.row(i) = ((1 - a) * k0.displacements + a * k1.displacements).transpose();
    t.velocity.row(i) = ((k1.displacements - k0.displacements) / (t1 - t0)).transpose();
    t.peak_cable_speed = std::max(t.peak_cable_speed, t.velocity.row(i).cwiseAbs().maxCoeff());
  }
  return t;
}

}  // namespace slender::planning
