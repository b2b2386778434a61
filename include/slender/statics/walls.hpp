#pragma once
/// Rigid walls as gap functions on the disks' rims (model-notes §7). A disk is a cylinder of
/// radius r and thickness t = 2h, centre p, axis n; its reach in a unit direction e is
/// e·p + r·√(1 − σ²) + h·|σ| with σ = n·e (the rim of the face that leans that way). So the gap
/// of a disk to
///   - the inside of a cylinder (radius R, axis a):   g = R − ρ(p) − r·√(1 − σ²) − h·|σ|,
///   - the outside of a cylinder:                     g = ρ(p) − R − r·√(1 − σ²) − h·|σ|,
///   - a plane (normal ν into the free side, point o): g = ν·(p − o) − r·√(1 − σ²) − h·|σ|,
/// with ρ(p) the centre's distance from the axis and e its radial direction (outwards for the
/// inside, inwards for the outside of a cylinder; −ν for a plane). With n tilted by α towards the
/// wall, σ = sin α: the notes' g = r_port − ρ − r·cos α − (t/2)·sin α. Exact for a plane and for a
/// disk square to a cylinder's axis; a tilted disk in a cylinder reaches further by the bore's
/// curvature across its rim, at most r²·sin²α/(2ρ) (tested against samples of both rims). |σ| is
/// rounded off over 1e-3 (at most 0.6 µm on the default disks) so that g is smooth where the
/// farther face swaps.
///
/// A disk across an end of a cylinder's axial range (a disk half in the port's mouth) is held on
/// its part inside the range alone: the disk is the union of its side's generators
/// p + s·h·n + r·u(ψ), s ∈ [−1, 1]; each is clipped to the range, and ρ, convex along a line, is
/// largest at a clipped end, so g = R − max_ψ ρ(clipped ends) (inside; min ρ − R outside), the
/// max over ψ sampled and refined. The hold so comes on at the first corner in, with that
/// corner's gap (a hold that switched on with the whole disk's gap jumped by up to h·sin α plus
/// the sag across the disk), and meets the closed form above when the last corner is in (to its
/// curvature and face rounding, about a micrometre).
///
/// A ring (WallShape::Ring, a port's mouth) holds the segment from disk i − 1 to disk i where it
/// crosses the ring's plane, at p_m: g = R − ρ(p_m) − r with r the larger of the two disks' radii
/// (a capsule between them, as the clearance checker measures the backbone); candidate (ring, i).
/// Its pose gradient is (∂g/∂p_{i−1}, ∂g/∂p_i), the two ends' positions, and the contact's force
/// λ·(∂g/∂p_{i−1} + ∂g/∂p_i) is perpendicular to the segment.
///
/// Each (wall, disk) is a candidate contact with multiplier λ ≥ 0: g ≥ 0, λ·g = 0. One per disk,
/// not per rim: a disk square to a wall touches it with both rims at once, and two contacts
/// there would be the same constraint twice (no unique forces, a singular Newton system). Its
/// generalized force is λ·∂g/∂q = λ·Σ_c (∂g/∂p·∂p/∂q_c + (n × ∂g/∂n)·ω_c): a force λ·∂g/∂p at the
/// disk centre and a moment λ·n × ∂g/∂n, on the coordinates proximal of the disk.
#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// One candidate contact: a disk against a wall.
struct WallCandidate {
  int wall = 0;
  int disk = 1;  ///< 1 … joint count (the base disk does not move)
};

/// Candidates are numbered wall by wall, disk by disk.
int wall_candidate_count(const model::RobotModel& model, const Load& load);
WallCandidate wall_candidate(const model::RobotModel& model, int index);

/// Whether the wall holds a disk (rim radius, half thickness, pose X_WD): some part of it in the
/// wall's axial range (a cylinder), its centre outside the wall's hole.
bool wall_holds(const Wall& wall, double radius, double half_thickness, const Isometry3& X_WD);

/// The gap of a disk (rim radius, half thickness, pose X_WD with its axis as z) to the wall [m],
/// with, when asked, its gradient with respect to the disk's pose, (∂g/∂p, n × ∂g/∂n) (a
/// world-frame translation and rotation), and that gradient's derivative with respect to the pose
/// (central differences of the analytic gradient, step 1e-7 m and rad).
double disk_gap(const Wall& wall, double radius, double half_thickness, const Isometry3& X_WD,
                Vector6* gradient = nullptr, Matrix6* hessian = nullptr);

/// Rim radius and half thickness of disk i (its joint's section's disk) [m].
double disk_radius(const model::RobotModel& model, int disk);
double disk_half_thickness(const model::RobotModel& model, int disk);

/// The gap of every candidate at the terms' kinematics [m]; +inf where the wall does not hold the disk.
void evaluate_wall_gaps(const model::RobotModel& model, const Load& load, const ConfigurationTerms& terms,
                        VectorX& gaps);

/// ∂g/∂q of one candidate (coordinates), from the terms' kinematics and twists; its pose gradient
/// and derivative when asked (for add_wall_hessian; a ring's: of its segment's two ends).
void wall_gap_gradient(const model::RobotModel& model, const Load& load, const ConfigurationTerms& terms,
                       int candidate, Eigen::Ref<VectorX> gradient, Vector6* pose_gradient = nullptr,
                       Matrix6* pose_hessian = nullptr);

/// The force in W [N] of a contact with multiplier λ on the arm, from its pose gradient: on the
/// disk's centre, or (a ring) on the segment.
Vector3 wall_contact_force(const Wall& wall, const Vector6& pose_gradient, double lambda);

/// Adds λ·∂²g/∂q² of one candidate to dQ (coordinates × coordinates): the derivative of its
/// generalized force λ·∂g/∂q, from its pose gradient and derivative.
void add_wall_hessian(const model::RobotModel& model, const Load& load, const VectorX& q,
                      const ConfigurationTerms& terms, int candidate, double lambda, const Vector6& pose_gradient,
                      const Matrix6& pose_hessian, MatrixX& dQ);

/// @throws InvalidArgument naming the wall for a non-unit direction, a negative radius or an
/// empty axial range.
void validate_walls(const std::vector<Wall>& walls);

}  // namespace slender::statics
