#pragma once
/// URDF export: the robot as the hinge chain of kinematics/hinge_chain.hpp (docs/interop.md).
///
/// Links: `world`, `base_disk`, per joint its hinge link(s) and its distal disk
/// `sSS_diskKK` (section SS, disk KK, 1-based), and `tool`. Joints: `base_mount` (world →
/// base disk, X_WB), per 1-DoF joint the revolute `sSS_jKK` at the middle of its segment about
/// its pivot line (axis −x for an x-joint, +y for a y-joint: positive angles bend as in the
/// model), per continuous piece the pair `sSS_jKK_bx` (+y) and `sSS_jKK_by` (−x), a fixed
/// `sSS_jKK_disk` half a segment on, and `tool_mount` (X_LT). Limits are the interlocks; a
/// coordinate without limits is a `continuous` joint. Masses are the disks' (lumped at the disk
/// origin, with the inertia of a flat annulus of the disk's diameters and thickness) and the
/// tool's.
#include <string>

#include <nlohmann/json.hpp>

#include "slender/kinematics/hinge_chain.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// The URDF document of `model`.
std::string robot_to_urdf(const model::RobotModel& model);

/// URDF's roll-pitch-yaw of a rotation: R = R_z(yaw)·R_y(pitch)·R_x(roll) [rad].
Vector3 urdf_rpy(const Matrix3& R);

/// How far the URDF's hinge chain puts the tool from the model's arc chain (`export urdf
/// --report`): `seed` and `unlimited_bound` [rad] are the sampling's settings, `urdf_written`
/// the file the URDF went to (empty: none; JSON null) (schema "slender.export-urdf-report/1").
nlohmann::json hinge_arc_report_json(const model::RobotModel& model, const kinematics::HingeArcDifference& d,
                                     unsigned seed, double unlimited_bound, const std::string& urdf_written);
/// The same as a table; `unlimited_deg` as the user gave it [deg].
std::string hinge_arc_report_text(const model::RobotModel& model, const kinematics::HingeArcDifference& d,
                                  unsigned seed, double unlimited_deg);

}  // namespace slender::io
