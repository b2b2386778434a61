#pragma once
/// The three static solves of the paper's flowchart (Fig. 5; model-notes §3). Each finds joint
/// coordinates q where Q_c(q, T) = 0 for every joint not resting on an interlock, and a contact
/// force of the right sign at every joint that is (unilateral, complementarity), by Newton's
/// method on the exact Jacobians of generalized_forces.hpp with an active set of joints at a limit.
///
/// - solve_inverse: a section configuration (θ per 1-DoF section, (θ, φ) per 2-DoF section) plus
///   the load → every input tension, every motor displacement, all joint angles. The section sums
///   are constraints; each section's spare cables (cables anchored there minus its DoF) sit at
///   their pretension, and the others take what equilibrium needs: the least tension set that
///   keeps every cable at or above its pretension (docs/statics.md). A section held wholly on its
///   interlocks gets the least tension at which every one of its joints still presses on its
///   interlock (one of them with zero contact force).
/// - solve_forward_tension: input tensions plus the load → q. Under tension control the
///   equilibrium need not be unique; this returns the one reached by Newton continuation from
///   the start it is given, and says whether it is stable.
/// - solve_forward_displacement: motor displacements plus the load → q and the tensions, the
///   cables acting as springs: T_k = (u_k + ΔL_k(q))/c_k(q), c_k the cable's compliance (inside
///   and outside the arm); a cable that would need negative tension goes slack (T_k = 0).
#include <memory>
#include <vector>

#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {

/// Buffers a solve reuses: pass the same one to every solve of a control loop, so that a warm solve
/// does not allocate. Not shared between threads.
class Workspace {
 public:
  Workspace();
  ~Workspace();
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  struct Buffers;
  Buffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<Buffers> buffers_;
};

/// The same direction for every cable.
std::vector<FrictionDirection> uniform_directions(const model::RobotModel& model, FrictionDirection direction);

/// @param warm_start a previous result (e.g. of a configuration 1° away) to start from; nullptr: from the
///        even split of the configuration at pretension.
/// @throws InvalidArgument for a configuration beyond an interlock, a bad load or option.
StaticsResult solve_inverse(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                            const Load& load, const std::vector<FrictionDirection>& directions,
                            const Options& options = {}, const StaticsResult* warm_start = nullptr,
                            Workspace* workspace = nullptr);

/// @param q_start where the continuation starts (e.g. straight, or a previous solution).
/// @throws InvalidArgument for a negative or non-finite tension, a bad load, a start beyond a limit.
StaticsResult solve_forward_tension(const model::RobotModel& model, const VectorX& tensions, const Load& load,
                                    const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                                    const Options& options = {}, Workspace* workspace = nullptr);

/// Newton on the joint angles and the tensions together (each tension equal to its cable's
/// stretch force); from q_start the tensions start at what the stretch gives there.
/// @throws InvalidArgument for a non-finite displacement, a bad load, a start beyond a limit.
StaticsResult solve_forward_displacement(const model::RobotModel& model, const VectorX& displacements,
                                         const Load& load, const std::vector<FrictionDirection>& directions,
                                         const VectorX& q_start, const Options& options = {},
                                         Workspace* workspace = nullptr);
/// Warm start from a previous solution (a control loop's last step): its joint angles and tensions.
StaticsResult solve_forward_displacement(const model::RobotModel& model, const VectorX& displacements,
                                         const Load& load, const std::vector<FrictionDirection>& directions,
                                         const StaticsResult& start, const Options& options = {},
                                         Workspace* workspace = nullptr);

/// How a motor holds its cable in a forward solve: at its displacement (position control; the
/// cable a spring on its length) or at its tension (force control, its load cell).
enum class CableHold { Displacement, Tension };

/// Each cable on displacement or on tension (model-notes §7, "a per-cable hold").
struct MixedHold {
  std::vector<CableHold> cables;  ///< one per cable, in the robot file's order
  VectorX displacements;          ///< [m], + pulling in: the held values of the cables on displacement
  VectorX tensions;               ///< [N]: the held values of the cables on tension
};

/// Forward solve of a mixed hold: Newton on the joint angles and every tension, a cable on
/// displacement with the row T_k = max(0, (u_k + ΔL_k(q))/c_k(q)) (slack at zero), one on tension
/// with T_k = its held value. Every cable on tension is the tension-controlled solve, every one on
/// displacement the displacement-controlled solve.
/// @throws InvalidArgument for a hold or value missing for a cable, a negative tension or one above
///         the cable's rated load, a non-finite displacement, a bad load, a start beyond a limit.
StaticsResult solve_forward(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                            const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                            const Options& options = {}, Workspace* workspace = nullptr);
/// Warm start from a previous solution: its joint angles, tensions and wall contacts.
StaticsResult solve_forward(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                            const std::vector<FrictionDirection>& directions, const StaticsResult& start,
                            const Options& options = {}, Workspace* workspace = nullptr);

/// The share of its pretension below which a taut hold's motor holds a cable on tension (the
/// shape controller's load-cell floor is the same share: ControllerOptions::tension_floor).
inline constexpr double kDefaultTensionFloor = 0.5;

/// A displacement hold whose motors keep every cable taut (issue 16, model-notes §7: the paper's
/// motors keep every cable from going slack; each has a load cell): a motor holds its displacement
/// while its cable's tension stays at or above its floor, `floor_share` × the cable's pretension; a
/// cable that would drop below it is held at it instead, on tension (its motor takes in what the
/// floor needs). Solved as the displacement hold from `start`, then, while some cable on
/// displacement is below its floor, as the mixed hold with those cables moved onto tension, each
/// round warm from the last (at most one round per cable; a cable once floored stays on its floor).
/// A share of 0 is the plain displacement hold (cables may go slack). `floored`, when given,
/// receives the names of the cables held at their floor, in order (as `slack_cables` names those slack). The result's control_mode is
/// "mixed" when a floor acted.
/// @throws InvalidArgument for a share outside [0, 1].
StaticsResult solve_forward_taut(const model::RobotModel& model, const VectorX& displacements, const Load& load,
                                 const std::vector<FrictionDirection>& directions, const StaticsResult& start,
                                 double floor_share = kDefaultTensionFloor, const Options& options = {},
                                 std::vector<std::string>* floored = nullptr);

}  // namespace slender::statics
