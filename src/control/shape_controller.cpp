#include "slender/control/shape_controller.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::control {

const char* to_string(TrackingStatus status) {
  switch (status) {
    case TrackingStatus::Met: return "met";
    case TrackingStatus::NotMet: return "not met";
    case TrackingStatus::PlantFailed: return "plant failed";
  }
  return "?";
}

namespace {
Vector3 marker_position(const kinematics::KinematicsResult& kin, const Marker& m) {
  const Isometry3& X = kin.X_WD[m.disk];
  return X.translation() + m.ahead * X.linear().col(2);
}
}  // namespace

std::vector<Marker> tool_markers(const model::RobotModel& model, double lever) {
  return {{model.joint_count(), 0.0}, {model.joint_count(), lever}};
}

std::vector<Marker> section_end_markers(const model::RobotModel& model) {
  std::vector<Marker> markers;
  for (const model::Section& s : model.sections())
    if (s.dof == 2) markers.push_back({s.first_joint + s.joint_count, 0.0});
  return markers;
}

std::vector<Marker> tip_markers(const model::RobotModel& model) { return {{model.joint_count(), 0.0}}; }

VectorX cable_compliances(const model::RobotModel& model) {
  VectorX compliance(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k) {
    const model::Cable& c = model.cables()[k];
    double length = c.outside_length;
    for (const model::CablePiece& piece : c.pieces) length += piece.rest_length;
    compliance[k] = length / c.axial_stiffness;
  }
  return compliance;
}

std::vector<int> every_section(const model::RobotModel& model) {
  std::vector<int> sections;
  for (int s = 0; s < model.section_count(); ++s) sections.push_back(s);
  return sections;
}

void ControllerOptions::validate() const {
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidArgument(fmt::format("controller: {} must be > 0, got {}", what, v));
  };
  positive(gain, "gain");
  if (gain > 1.0) throw InvalidArgument(fmt::format("controller: gain must be ≤ 1 (a share of the correction), got {}", gain));
  if (!(damping >= 0.0) || !std::isfinite(damping))
    throw InvalidArgument(fmt::format("controller: damping must be ≥ 0 m, got {}", damping));
  if (!(posture_gain >= 0.0) || posture_gain > 1.0)
    throw InvalidArgument(fmt::format("controller: posture gain must be 0…1, got {}", posture_gain));
  positive(tolerance, "tolerance [m]");
  positive(max_step, "largest step [rad]");
  if (!(tension_floor >= 0.0) || !std::isfinite(tension_floor))
    throw InvalidArgument(fmt::format("controller: tension floor must be ≥ 0 (a share of the pretension), got {}",
                                      tension_floor));
  if (max_cycles < 1) throw InvalidArgument(fmt::format("controller: cycles per command must be ≥ 1, got {}", max_cycles));
}

ShapeController::ShapeController(const model::RobotModel& model, ControllerOptions options)
    : model_(model), options_(std::move(options)), split_(kinematics::even_split_map(model)) {
  options_.validate();
  std::vector<int> sections = options_.sections;
  if (sections.empty())
    for (int s = 0; s < model_.section_count(); ++s)
      if (model_.sections()[s].dof == 2) sections.push_back(s);
  if (sections.empty()) throw InvalidArgument("controller: the robot has no 2-DoF section to correct; name the sections");
  for (const int s : sections)
    if (s < 0 || s >= model_.section_count())
      throw InvalidArgument(fmt::format("controller: section {} is not the robot's (it has 1…{})", s + 1,
                                        model_.section_count()));
  for (int k = 0; k < model_.dof(); ++k)
    if (std::find(sections.begin(), sections.end(), split_.section[k]) != sections.end()) numbers_.push_back(k);
  markers_ = options_.markers.empty() ? tool_markers(model_) : options_.markers;
  for (const Marker& m : markers_) {
    if (m.disk < 1 || m.disk > model_.joint_count())
      throw InvalidArgument(fmt::format("controller: disk {} is not a moving disk of the robot (1…{})", m.disk,
                                        model_.joint_count()));
    if (!std::isfinite(m.ahead))
      throw InvalidArgument(fmt::format("controller: the marker on disk {} is not at a finite place", m.disk));
  }
  correction_ = VectorX::Zero(model_.dof());
  common_pull_ = VectorX::Zero(model_.cable_count());
  compliance_ = cable_compliances(model_);
  for (const int s : sections) {
    std::vector<int> cables;
    for (int k = 0; k < model_.cable_count(); ++k)
      if (model_.cables()[k].section == s) cables.push_back(k);
    section_cables_.push_back(std::move(cables));
  }
}

bool ShapeController::guard_tensions(const VectorX& tensions) {
  if (options_.tension_floor <= 0.0) return false;
  bool pulled = false;
  for (const std::vector<int>& cables : section_cables_) {
    double lacking = 0.0;  // the largest stretch a cable of the section lacks [m]
    bool below = false;
    for (const int k : cables) {
      const double floor = options_.tension_floor * model_.cables()[k].pretension;
      lacking = std::max(lacking, (floor - tensions[k]) * compliance_[k]);
      // A cable the last pull left on its floor is not below it (2 % of the floor: the load cell's
      // resolution, say, rather than round-off asking for another pull every cycle).
      below |= tensions[k] < 0.98 * floor;
    }
    if (!below) continue;
    for (const int k : cables) common_pull_[k] += lacking;
    pulled = true;
  }
  return pulled;
}

std::vector<Vector3> ShapeController::measure(const VectorX& q) const {
  const kinematics::KinematicsResult kin = kinematics::forward(model_, q);
  std::vector<Vector3> p;
  p.reserve(markers_.size());
  for (const Marker& m : markers_) p.push_back(marker_position(kin, m));
  return p;
}

std::vector<Vector3> ShapeController::targets_of(const VectorX& x_ref) const {
  if (x_ref.size() != model_.dof())
    throw InvalidArgument(fmt::format("controller: {} configuration numbers for {}", x_ref.size(), model_.dof()));
  return measure(split_.joints(x_ref));
}

VectorX ShapeController::command_displacements(const VectorX& x, const VectorX& base) const {
  // A cable whose path through the arm grows by ΔL must be paid out by as much (u + pulls in).
  return base + common_pull_ - kinematics::cable_length_changes(model_, split_.joints(x));
}

MatrixX ShapeController::marker_jacobian(const VectorX& q) const {
  // Every coordinate c that follows number k (even split: factor f_c), of a joint proximal to
  // marker i's disk, turns the marker about that joint: ∂p_i/∂q_c = v_c + w_c × (p_i − o_{j+1}).
  const int m = static_cast<int>(markers_.size()), n = static_cast<int>(numbers_.size());
  kinematics::KinematicsResult kin;
  kinematics::forward(model_, q, kin);
  kinematics::JointTwists twists;
  kinematics::joint_twists(model_, q, kin, twists);
  std::vector<int> column(model_.dof(), -1);
  for (int a = 0; a < n; ++a) column[numbers_[a]] = a;
  MatrixX J = MatrixX::Zero(3 * m, n);
  for (int j = 0; j < model_.joint_count(); ++j) {
    const model::Joint& joint = model_.joints()[j];
    const Vector3 o = kin.X_WD[j + 1].translation();
    for (int dc = 0; dc < joint.dof; ++dc) {
      const int c = joint.coordinate + dc;
      const int a = column[split_.number[c]];
      if (a < 0) continue;
      for (int i = 0; i < m; ++i) {
        if (markers_[i].disk < j + 1) continue;
        const Vector3 p = marker_position(kin, markers_[i]);
        J.block<3, 1>(3 * i, a) += split_.factor[c] * (twists.v_W.col(c) + twists.w_W.col(c).cross(p - o));
      }
    }
  }
  return J;
}

bool ShapeController::clamp_into_box(VectorX& x) const {
  bool cut = false;
  for (const int k : numbers_) {
    const double v = std::clamp(x[k], split_.lower[k], split_.upper[k]);
    cut |= v != x[k];
    x[k] = v;
  }
  return cut;
}

Eigen::VectorXd ShapeController::correction_step(const MatrixX& J, const Eigen::VectorXd& e, const VectorX& x,
                                                 const VectorX& correction, const std::vector<bool>& movable) const {
  const int n = static_cast<int>(numbers_.size());
  // A number on its bound that the step would push further out is held there and the step
  // solved for the others (else the box cuts the step and the rest of it no longer fits e).
  Eigen::VectorXd c(n);
  for (int a = 0; a < n; ++a) c[a] = correction[numbers_[a]];
  Eigen::VectorXd dx;
  std::vector<bool> held(n, false);
  if (!movable.empty())
    for (int a = 0; a < n; ++a) held[a] = !movable[split_.section[numbers_[a]]];
  for (int pass = 0; pass <= n; ++pass) {  // until no more number is newly held
    Eigen::MatrixXd Jf = J;
    for (int a = 0; a < n; ++a)
      if (held[a]) Jf.col(a).setZero();
    Eigen::MatrixXd A = Jf.transpose() * Jf;
    A.diagonal().array() += options_.damping * options_.damping;
    const Eigen::MatrixXd J_pinv = A.ldlt().solve(Jf.transpose());  // n × 3m
    Eigen::MatrixXd null_space = Eigen::MatrixXd::Identity(n, n) - J_pinv * Jf;
    for (int a = 0; a < n; ++a)
      if (held[a]) null_space.row(a).setZero();
    dx = options_.gain * (J_pinv * e) - options_.posture_gain * (null_space * c);
    bool more = false;
    for (int a = 0; a < n; ++a) {
      const int k = numbers_[a];
      const bool out = (x[k] >= split_.upper[k] && dx[a] > 0) || (x[k] <= split_.lower[k] && dx[a] < 0);
      if (out && !held[a]) held[a] = more = true;
    }
    if (!more) break;
  }
  for (int a = 0; a < n; ++a)
    if (held[a]) dx[a] = 0.0;
  const double largest = dx.size() > 0 ? dx.cwiseAbs().maxCoeff() : 0.0;
  if (largest > options_.max_step) dx *= options_.max_step / largest;
  return dx;
}

TrackingResult ShapeController::track(ArmPlant& plant, const VectorX& x_ref, const VectorX& u_ff,
                                      const statics::Load& load, const std::vector<Vector3>& targets_in,
                                      const MoveObserver& on_move, const std::vector<bool>& movable) {
  if (!movable.empty() && static_cast<int>(movable.size()) != model_.section_count())
    throw InvalidArgument(fmt::format("controller: {} movable flags for {} sections", movable.size(),
                                      model_.section_count()));
  if (u_ff.size() != model_.cable_count())
    throw InvalidArgument(fmt::format("controller: {} feedforward displacements for {} cables", u_ff.size(),
                                      model_.cable_count()));
  const std::vector<Vector3> targets = targets_in.empty() ? targets_of(x_ref) : targets_in;
  if (targets.size() != markers_.size())
    throw InvalidArgument(fmt::format("controller: {} targets for {} markers", targets.size(), markers_.size()));
  if (x_ref.size() != model_.dof() || !x_ref.allFinite())
    throw InvalidArgument("controller: the commanded configuration numbers are not finite or do not fit the robot");

  TrackingResult r;
  const int m = static_cast<int>(markers_.size());
  kinematics::KinematicsResult kin;
  Eigen::VectorXd e(3 * m);
  VectorX x = x_ref + correction_;
  r.saturated = clamp_into_box(x);
  const VectorX base = u_ff + kinematics::cable_length_changes(model_, split_.joints(x_ref));
  for (int cycle = 0; cycle < options_.max_cycles; ++cycle) {
    if (plant.move_to(command_displacements(x, base), load) != MoveStatus::Settled) {
      r.status = TrackingStatus::PlantFailed;
      r.message = plant.message();
      break;
    }
    ++r.cycles;
    if (on_move) on_move(plant.state());
    correction_ = x - x_ref;
    r.commanded = x;
    // The error at the measured disks.
    const VectorX& q = plant.state().joint_angles;
    kinematics::forward(model_, q, kin);
    r.error = 0.0;
    for (int i = 0; i < m; ++i) {
      const Vector3 d = targets[i] - marker_position(kin, markers_[i]);
      e.segment<3>(3 * i) = d;
      if (d.norm() > r.error) {
        r.error = d.norm();
        r.error_marker = i;
      }
    }
    if (cycle == 0) r.first_error = r.error;
    r.errors.push_back(r.error);
    const bool close = r.error <= options_.tolerance;
    const bool pulled = cycle + 1 < options_.max_cycles && guard_tensions(plant.state().tensions);
    r.tension_guarded |= pulled;
    if (close && !pulled) {
      r.status = TrackingStatus::Met;
      break;
    }
    if (cycle + 1 == options_.max_cycles) break;
    if (close) continue;  // only the tension floor's pull to make
    const Eigen::VectorXd dx = correction_step(marker_jacobian(q), e, x, correction_, movable);
    for (int a = 0; a < static_cast<int>(numbers_.size()); ++a) x[numbers_[a]] += dx[a];
    r.saturated |= clamp_into_box(x);
  }
  if (r.status == TrackingStatus::NotMet)
    r.message = fmt::format("the markers stayed {:.2f} mm from their targets after {} cycles (marker {}: disk {}, {:.0f} mm ahead)",
                            r.error * 1e3, r.cycles, r.error_marker + 1, markers_[r.error_marker].disk,
                            markers_[r.error_marker].ahead * 1e3);
  return r;
}

}  // namespace slender::control
