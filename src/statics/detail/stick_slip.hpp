#pragma once
/// The stick–slip of a hold inside the engine (stick_slip.hpp): one cable's holes at fixed joint
/// angles, and the per-cable data a hold's evaluation keeps.
#include <vector>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics::detail {

// A tridiagonal matrix, factored in place (Thomas' algorithm: the holes' Jacobian is diagonally
// dominant to O(μ), each slip row weighing the two pieces beside it, so no pivoting).
struct Tridiagonal {
  VectorX lower, diag, upper;  // lower[0] and upper[n−1] unused
  VectorX factor_upper, inverse_pivot;
  void resize(int n);
  bool factor();                 // false when a pivot vanishes
  void solve(Eigen::Ref<VectorX> rhs) const;  // after factor()
  // The solve of a right-hand side that is zero but in rows first and first + 1, into `rhs`, zero
  // outside [lo, hi): the rows between which it is not zero are returned. A row that couples to
  // neither neighbour (a stuck hole's: lower = upper = 0) ends the solution's reach, so a cable
  // whose holes mostly stick costs a few rows per coordinate, not the cable's length.
  void solve_local(Eigen::Ref<VectorX> rhs, int first, int& lo, int& hi) const;
};

// One cable's pieces at fixed joint angles: what its holes' equations need.
struct CableGeometry {
  const model::FrictionDescription* friction = nullptr;
  double axial_stiffness = 0.0;  // EA [N]
  double outside_length = 0.0;   // [m]
  VectorX lengths;               // each piece's current length, from the base [m]
  std::vector<Eigen::Vector2d> betas;  // bend vector of each joint the cable crosses
  VectorX kappa;                 // per hole: the stiffness of the piece after it, EA/ℓ_rest [N/m]
  // Per hole, what its limit μ(ψ)·|T_out·A − T_in·B| takes from the geometry alone (friction.hpp:
  // A = h(β_out), B = −h(β_in)), so that the holes' iterations need no derivative of it in β.
  VectorX mu;
  std::vector<Eigen::Vector2d> lean_out, lean_in;  // A, B
};

// Cable k's geometry at joint angles q, from configuration terms evaluated there.
void cable_geometry(const model::RobotModel& model, const VectorX& q, const ConfigurationTerms& terms, int k,
                    CableGeometry& g);

// The holes of one cable solved: slips, tensions, the stick/slip set and its Jacobian.
struct CableSlips {
  VectorX slips;        // per hole, + towards the anchor [m]
  VectorX tensions;     // outside the arm, then each piece [N]
  VectorX dT_dM;        // ∂T/∂M per piece as tensions (0 where slack) [N/m]
  VectorX dT_dL;        // ∂T/∂L(q) per piece [N/m]
  VectorX jacobian_dT_dM;  // as dT_dM, a slack piece's faint (kSlackSlope) for the holes' Jacobian
  VectorX residual;     // per hole [N]
  std::vector<signed char> branch;  // per hole: +1 slipping towards the anchor, −1 back, 0 stuck
  // Per hole, ∂(μF_N)/∂(β_in, β_out, T_in, T_out) (friction.hpp); the β part only where
  // add_hold_jacobian has asked for it (slipping holes), the T part always.
  std::vector<Eigen::Matrix<double, 6, 1>> limit_gradient;
  Tridiagonal jacobian; // ∂residual/∂slips, factored at the solution
  VectorX step, trial;
  bool solved = false;
};

// Tensions and residuals of the holes at slips `s`, with the branch of each hole and its Jacobian.
void evaluate_cable_slips(const CableGeometry& g, const VectorX& rest, double material, const VectorX& s,
                          CableSlips& out);

// Semismooth Newton on one cable's slips, from out.slips when it fits (else 0): the tensions of its
// pieces at fixed joint angles, each hole stuck or slipping at its limit. `rest` holds the start's
// unstretched lengths (outside, then each piece), `material` the cable's unstretched length from the
// motor to the anchor now, L_rest − u [m]. False when it does not converge.
bool solve_cable_slips(const CableGeometry& g, const VectorX& rest, double material, CableSlips& out);

// Per hold: which cables stick, and where their material was at the start of the increment.
struct HoldProblem {
  std::vector<bool> stick;
  FrictionState start;
};

// What a hold's evaluation keeps per cable (stick cables only), reused across evaluations.
struct HoldEvaluation {
  std::vector<CableGeometry> geometry;
  std::vector<CableSlips> cables;
  VectorX sliding_tensions;  // the sliding cables' input tensions, 0 for the stick ones
  bool solved = true;
};

// The cable's unstretched length from the motor to the anchor at motor displacement u: L_rest − u.
double cable_material(const model::Cable& cable, double displacement);

// Rest lengths after slips s from `rest`.
void rest_lengths_after(const VectorX& rest, double material, const VectorX& s, VectorX& out);

}  // namespace slender::statics::detail
