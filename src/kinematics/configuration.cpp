#include "slender/kinematics/configuration.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slender/core/units.hpp"

namespace slender::kinematics {

namespace {
// A commanded angle within this of a limit is taken to be exactly on it (rounding of deg→rad).
constexpr double kLimitTolerance = 1e-9;

double wrap_phase(double phi) {
  double w = std::fmod(phi, 2 * units::kPi);
  if (w < 0) w += 2 * units::kPi;
  return w;
}
}  // namespace

std::string joint_label(const model::RobotModel& model, int joint) {
  const model::Joint& j = model.joints()[joint];
  return fmt::format("section {}, joint {}", j.section + 1, j.index_in_section + 1);
}

std::string coordinate_name(const model::RobotModel& model, int c) {
  const model::Joint& j = model.joints()[model.joint_of_coordinate(c)];
  const std::string stem = fmt::format("s{}j{}", j.section + 1, j.index_in_section + 1);
  if (j.dof == 1) return stem;
  return stem + "." + model::to_string(j.coordinate_kind(model.index_in_joint(c)));
}

std::vector<std::string> coordinate_names(const model::RobotModel& model) {
  std::vector<std::string> names;
  for (int c = 0; c < model.coordinate_count(); ++c) names.push_back(coordinate_name(model, c));
  return names;
}

bool has_multi_coordinate_joints(const model::RobotModel& model) {
  for (const model::Joint& j : model.joints())
    if (j.dof > 1) return true;
  return false;
}

std::string coordinate_layout(const model::RobotModel& model) {
  std::vector<std::string> parts;
  bool one = false, bend_only = false, twisting = false;
  for (const model::Joint& j : model.joints()) {
    one = one || j.dof == 1;
    bend_only = bend_only || (j.dof == 2);
    twisting = twisting || j.twists;
  }
  if (one) parts.push_back("1 per bevelled or twin-pivot joint");
  if (bend_only) parts.push_back("2 per torsion-rigid continuous joint: bend_x, bend_y");
  if (twisting) parts.push_back("3 per continuous joint: bend_x, bend_y, twist");
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
  return out;
}

SectionConfiguration straight_configuration(const model::RobotModel& model) {
  return SectionConfiguration(model.section_count());
}

std::optional<std::string> cc_configuration_error(const model::RobotModel& model, double radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    return fmt::format("C-c radius must be positive and finite, got {} m", radius);
  // The C-c shape is section 1 at 90°: a robot whose interlocks stop it short cannot make the
  // shape, and is told so rather than given another shape under the same name.
  const model::Section& first = model.sections()[0];
  const double interlock = first.joint_count * model.joints()[first.first_joint].upper;
  if (interlock < units::deg_to_rad(90.0) - 1e-9)
    return fmt::format("the C-c shape needs section 1 bent 90°, but its interlocks stop it at {:.2f}° "
                       "({} joints of {:.2f}°)",
                       units::rad_to_deg(interlock), first.joint_count,
                       units::rad_to_deg(model.joints()[first.first_joint].upper));
  return std::nullopt;
}

SectionConfiguration cc_configuration(const model::RobotModel& model, double radius) {
  if (auto error = cc_configuration_error(model, radius)) throw InvalidArgument(*error);
  SectionConfiguration c(model.section_count());
  for (int s = 0; s < model.section_count(); ++s) {
    const model::Section& sec = model.sections()[s];
    if (s == 0) {
      c[s].theta = units::deg_to_rad(90.0);
      c[s].phi = units::deg_to_rad(90.0);
    } else if (sec.dof == 1) {
      c[s].theta = -sec.length / radius;
    } else {
      c[s].theta = sec.length / radius;
      c[s].phi = units::deg_to_rad(270.0);
    }
  }
  return c;
}

std::optional<LimitViolation> first_beyond_limit(const model::RobotModel& model, const VectorX& q) {
  for (int i = 0; i < model.joint_count(); ++i) {
    const model::Joint& j = model.joints()[i];
    for (int k = 0; k < j.dof; ++k) {
      const double v = q[j.coordinate + k];
      if (!std::isfinite(v))
        return LimitViolation{j.coordinate + k, j.section, i,
                              fmt::format("{}: joint angle is not a finite number", joint_label(model, i))};
      if (v > j.upper_of(k) + kLimitTolerance || v < j.lower_of(k) - kLimitTolerance)
        return LimitViolation{j.coordinate + k, j.section, i,
                              fmt::format("{}: angle {:.4f}° is beyond its interlock [{:.4f}°, {:.4f}°]",
                                          joint_label(model, i), units::rad_to_deg(v), units::rad_to_deg(j.lower_of(k)),
                                          units::rad_to_deg(j.upper_of(k)))};
    }
  }
  return std::nullopt;
}

void check_joint_limits(const model::RobotModel& model, const VectorX& q) {
  if (auto beyond = first_beyond_limit(model, q)) throw InvalidArgument(beyond->message);
}

namespace {
/// The even split of a configuration, each coordinate within kLimitTolerance of a limit put on it
/// (and clamped to its limits when `clamp`); the limits themselves not checked.
VectorX even_split(const model::RobotModel& model, const SectionConfiguration& configuration, bool clamp) {
  if (static_cast<int>(configuration.size()) != model.section_count())
    throw InvalidArgument(fmt::format("configuration has {} sections, the robot has {}", configuration.size(),
                                      model.section_count()));
  VectorX q = VectorX::Zero(model.coordinate_count());
  for (int s = 0; s < model.section_count(); ++s) {
    const model::Section& sec = model.sections()[s];
    const SectionBend& b = configuration[s];
    if (!std::isfinite(b.theta) || !std::isfinite(b.phi))
      throw InvalidArgument(fmt::format("section {}: bend angle is not a finite number", s + 1));
    if (sec.dof == 2 && b.theta < 0)
      throw InvalidArgument(fmt::format("section {}: the bend θ of a 2-DoF section must be ≥ 0 (use the direction φ), got {:.4f}°",
                                        s + 1, units::rad_to_deg(b.theta)));
    const double phi = wrap_phase(b.phi);
    const double towards_x = b.theta * std::cos(phi), towards_y = b.theta * std::sin(phi);
    int count_x_joints = 0, count_y_joints = 0;  // joints that bend towards x (Y axis) / towards y (X axis)
    for (int k = 0; k < sec.joint_count; ++k) {
      const model::Joint& j = model.joints()[sec.first_joint + k];
      if (j.axis == model::JointAxis::Y) ++count_x_joints;
      if (j.axis == model::JointAxis::X) ++count_y_joints;
    }
    for (int k = 0; k < sec.joint_count; ++k) {
      const model::Joint& j = model.joints()[sec.first_joint + k];
      switch (j.axis) {
        case model::JointAxis::X:
          q[j.coordinate] = (sec.dof == 1 ? b.theta : towards_y) / count_y_joints;
          break;
        case model::JointAxis::Y: q[j.coordinate] = towards_x / count_x_joints; break;
        case model::JointAxis::XY:
          q[j.coordinate] = towards_x / sec.joint_count;
          q[j.coordinate + 1] = towards_y / sec.joint_count;
          break;
      }
    }
  }
  for (const model::Joint& j : model.joints()) {
    for (int k = 0; k < j.dof; ++k) {
      double& v = q[j.coordinate + k];
      if (std::abs(v - j.upper_of(k)) <= kLimitTolerance) v = j.upper_of(k);
      if (std::abs(v - j.lower_of(k)) <= kLimitTolerance) v = j.lower_of(k);
      if (clamp) v = std::clamp(v, j.lower_of(k), j.upper_of(k));
    }
  }
  return q;
}
}  // namespace

VectorX joints_from_sections(const model::RobotModel& model, const SectionConfiguration& configuration, bool clamp) {
  VectorX q = even_split(model, configuration, clamp);
  check_joint_limits(model, q);
  return q;
}

std::optional<LimitViolation> first_beyond_limit(const model::RobotModel& model,
                                                 const SectionConfiguration& configuration) {
  return first_beyond_limit(model, even_split(model, configuration, false));
}

SectionSums section_sums(const model::RobotModel& model, const VectorX& q, int section) {
  const model::Section& sec = model.sections()[section];
  SectionSums sums;
  for (int k = 0; k < sec.joint_count; ++k) {
    const model::Joint& j = model.joints()[sec.first_joint + k];
    switch (j.axis) {
      case model::JointAxis::X: sums.towards_y += q[j.coordinate]; break;
      case model::JointAxis::Y: sums.towards_x += q[j.coordinate]; break;
      case model::JointAxis::XY:
        sums.towards_x += q[j.coordinate];
        sums.towards_y += q[j.coordinate + 1];
        break;
    }
  }
  return sums;
}

double section_twist(const model::RobotModel& model, const VectorX& q, int section) {
  const model::Section& sec = model.sections()[section];
  double sum = 0.0;
  for (int k = 0; k < sec.joint_count; ++k) {
    const model::Joint& j = model.joints()[sec.first_joint + k];
    if (j.twists) sum += q[j.coordinate + model::Joint::kTwist];
  }
  return sum;
}

bool section_twists(const model::RobotModel& model, int section) {
  return model.joints()[model.sections()[section].first_joint].twists;
}

SectionConfiguration sections_from_joints(const model::RobotModel& model, const VectorX& q) {
  SLENDER_DEMAND(q.size() == model.coordinate_count(), "joint vector has the wrong size");
  SectionConfiguration c(model.section_count());
  for (int s = 0; s < model.section_count(); ++s) {
    const SectionSums sums = section_sums(model, q, s);
    if (model.sections()[s].dof == 1) {
      c[s].theta = sums.towards_y;
    } else {
      c[s].theta = std::hypot(sums.towards_x, sums.towards_y);
      c[s].phi = c[s].theta > 0 ? wrap_phase(std::atan2(sums.towards_y, sums.towards_x)) : 0.0;
    }
  }
  return c;
}

VectorX EvenSplitMap::joints(const VectorX& x) const {
  VectorX q(static_cast<Eigen::Index>(number.size()));
  for (Eigen::Index c = 0; c < q.size(); ++c) q[c] = x[number[c]] * factor[c];
  return q;
}

EvenSplitMap even_split_map(const model::RobotModel& model) {
  EvenSplitMap m;
  m.number.assign(model.coordinate_count(), 0);
  m.factor.assign(model.coordinate_count(), 0.0);
  m.lower = VectorX::Constant(model.dof(), -1e9);
  m.upper = VectorX::Constant(model.dof(), 1e9);
  m.section.assign(model.dof(), 0);
  int k = 0;
  for (int s = 0; s < model.section_count(); ++s) {
    const model::Section& sec = model.sections()[s];
    int count_x = 0, count_y = 0;  // coordinates bending towards x / towards y
    for (int i = 0; i < sec.joint_count; ++i) {
      const model::Joint& j = model.joints()[sec.first_joint + i];
      if (j.axis == model::JointAxis::Y) ++count_x;
      if (j.axis == model::JointAxis::X) ++count_y;
      if (j.axis == model::JointAxis::XY) ++count_x, ++count_y;
    }
    // A 1-DoF section has one number, its θ (the X joints' sum); a 2-DoF section two.
    const int kx = k, ky = sec.dof == 1 ? k : k + 1;
    for (int i = 0; i < sec.joint_count; ++i) {
      const model::Joint& j = model.joints()[sec.first_joint + i];
      auto assign = [&](int coordinate, int var, int count) {
        m.number[coordinate] = var;
        m.factor[coordinate] = 1.0 / count;
        m.lower[var] = std::max(m.lower[var], j.lower * count);
        m.upper[var] = std::min(m.upper[var], j.upper * count);
      };
      switch (j.axis) {
        case model::JointAxis::X: assign(j.coordinate, ky, count_y); break;
        case model::JointAxis::Y: assign(j.coordinate, kx, count_x); break;
        case model::JointAxis::XY:
          assign(j.coordinate, kx, count_x);
          assign(j.coordinate + 1, ky, count_y);
          // The kinematic default has no twist: the twist follows no number (its share is 0).
          if (j.twists) {
            m.number[j.coordinate + model::Joint::kTwist] = kx;
            m.factor[j.coordinate + model::Joint::kTwist] = 0.0;
          }
          break;
      }
    }
    for (int d = 0; d < sec.dof; ++d) m.section[k + d] = s;
    k += sec.dof;
  }
  return m;
}

VectorX configuration_numbers(const model::RobotModel& model, const SectionConfiguration& configuration) {
  SLENDER_DEMAND(static_cast<int>(configuration.size()) == model.section_count(), "configuration has the wrong size");
  VectorX x(model.dof());
  int k = 0;
  for (int s = 0; s < model.section_count(); ++s) {
    if (model.sections()[s].dof == 1) {
      x[k++] = configuration[s].theta;
    } else {
      x[k++] = configuration[s].theta * std::cos(configuration[s].phi);
      x[k++] = configuration[s].theta * std::sin(configuration[s].phi);
    }
  }
  return x;
}

SectionConfiguration configuration_from_numbers(const model::RobotModel& model, const VectorX& numbers) {
  SLENDER_DEMAND(numbers.size() == model.dof(), "configuration numbers have the wrong size");
  SectionConfiguration c(model.section_count());
  int k = 0;
  for (int s = 0; s < model.section_count(); ++s) {
    if (model.sections()[s].dof == 1) {
      c[s].theta = numbers[k++];
    } else {
      const double towards_x = numbers[k], towards_y = numbers[k + 1];
      k += 2;
      c[s].theta = std::hypot(towards_x, towards_y);
      c[s].phi = c[s].theta > 0 ? wrap_phase(std::atan2(towards_y, towards_x)) : 0.0;
    }
  }
  return c;
}

}  // namespace slender::kinematics
