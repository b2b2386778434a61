#pragma once
/// Cable friction at the holes (paper eq. 13, 15; model-notes §3).
///
/// At disk i the cable turns from the piece across joint i−1 (or from the axis, at the base disk)
/// to the piece across joint i. On bevelled disks each piece is perpendicular to the bisecting
/// plane of its joint, so in disk i's frame the pieces are u_in = (−h(β_{i−1}), cos(θ_{i−1}/2))
/// and u_out = (h(β_i), cos(θ_i/2)), with h(β) = sin(|β|/2)·β/|β| their components in the disk
/// plane. The cable's net force on the disk, T_out·u_out − T_in·u_in, splits into the normal force
/// F_N (in the disk plane, perpendicular to the hole's axis) and the friction
/// |F_f| = μ(ψ)·|F_N| = |T_in − T_out|, ψ the turn angle between u_in and u_out. With
/// x = T_out/T_in, A = h(β_i), B = −h(β_{i−1}):  (1 − x)² = μ²·|x·A − B|², whose smaller root is
/// x while the cable is pulled in and whose larger root is x while it is paid out. In the plane
/// this is T_out = T_in·(1 ∓ μ sin a)/(1 ± μ sin b). The ratio depends on the geometry alone, so
/// it is the same for every cable through that disk, and every piece's tension is linear in its
/// cable's input tension: T_{k,g} = T_k·Π_{i≤g} x_i.
#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {

/// Components in the disk plane of a piece across a joint with bend vector β: h(β).
Eigen::Vector2d piece_lean(const Eigen::Vector2d& beta);

/// Turn angle ψ of the cable at a disk between the incoming piece (bend β_in of the joint before
/// it; zero at the base disk, where the cable arrives along the axis) and the outgoing piece.
double turn_angle(const Eigen::Vector2d& beta_in, const Eigen::Vector2d& beta_out);

/// T_out/T_in at one hole, for friction coefficient function μ(ψ) and the given direction.
double tension_ratio(const model::FrictionDescription& friction, const Eigen::Vector2d& beta_in,
                     const Eigen::Vector2d& beta_out, FrictionDirection direction);
/// The same, and its gradient (∂x/∂β_in, ∂x/∂β_out) by forward-mode differentiation; at a straight
/// pass, where the law has a kink, the symmetric derivative (0).
double tension_ratio(const model::FrictionDescription& friction, const Eigen::Vector2d& beta_in,
                     const Eigen::Vector2d& beta_out, FrictionDirection direction, Eigen::Vector4d& gradient);

/// The most friction a hole can hold: μ(ψ)·|F_N|, F_N = T_out·h(β_out) + T_in·h(β_in) the cable's
/// net force on the disk in its plane (the hole's axis is the disk normal), for tensions T_in of the
/// piece before the hole and T_out of the piece after it [N]. At slip |T_out − T_in| equals it (the
/// relation tension_ratio() solves); while the hole sticks |T_out − T_in| is below it (model-notes §7).
/// @param gradient when given: ∂/∂β_in (2), ∂/∂β_out (2), ∂/∂T_in, ∂/∂T_out; where F_N = 0 (a
///        straight pass) the symmetric derivative, 0.
double hole_friction_limit(const model::FrictionDescription& friction, const Eigen::Vector2d& beta_in,
                           const Eigen::Vector2d& beta_out, double tension_in, double tension_out,
                           Eigen::Matrix<double, 6, 1>* gradient = nullptr);

}  // namespace slender::statics
