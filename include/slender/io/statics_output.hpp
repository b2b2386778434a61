#pragma once
/// Tables and JSON of a static solve's result.
#include <string>

#include <nlohmann/json.hpp>

#include "slender/model/robot_model.hpp"
#include "slender/statics/reversal.hpp"
#include "slender/statics/rod_strain.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::io {

/// {"status", "converged", "message", "iterations", "residual_nm", "stability": {...},
///  "cables": [{"name","section","tension_n","displacement_m","length_change_m","stretch_m","friction"}],
///  "sections": [{"section","theta_rad","phi_rad","joint_min_rad","joint_max_rad","joints_at_interlock"}],
///  "joint_angles_rad": [...], "rod_strain": {...}, "contact_moments_nm": [...], "X_WT": {...},
///  "slack_cables": [...]}
/// A hold's result (stick_slip.hpp) also has "friction_state" (io/friction_state.hpp); `stick`
/// (one per cable, or null) names its stick cables' friction "stick".
nlohmann::json statics_to_json(const model::RobotModel& model, const statics::StaticsResult& result,
                               const std::vector<statics::FrictionDirection>& directions,
                               const std::vector<bool>* stick = nullptr);

/// The rods' peak strain: {"peak", "limit", "over_limit", "joint", "section", "first_joint_over_limit"}
/// (joints and sections 1-based; a fraction, not a percentage).
nlohmann::json rod_strain_to_json(const model::RobotModel& model, const statics::RodStrain& strain);
/// "Peak rod strain: 1.52 % at joint 8 of section 13 (recoverable: 6.0 %)", and where it is over.
std::string rod_strain_line(const model::RobotModel& model, const statics::RodStrain& strain);

/// A human summary: status line, per-cable table, per-section table, tool pose.
std::string statics_to_text(const model::RobotModel& model, const statics::StaticsResult& result,
                            const std::vector<statics::FrictionDirection>& directions,
                            const std::vector<bool>* stick = nullptr);

/// friction_reversals() as JSON (schema slender.statics-reversal/1), a table, and a bar chart of
/// the tool's displacement per reversed cable.
nlohmann::json reversal_to_json(const model::RobotModel& model, const statics::ReversalReport& report,
                                const std::vector<statics::FrictionDirection>& directions);
std::string reversal_to_text(const model::RobotModel& model, const statics::ReversalReport& report,
                             const std::vector<statics::FrictionDirection>& directions);
std::string reversal_to_svg(const model::RobotModel& model, const statics::ReversalReport& report);

}  // namespace slender::io
