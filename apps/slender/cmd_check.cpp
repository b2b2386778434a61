// slender check: the requirements of the paper's Section II and its Table I, from the robot file.
#include "cli.hpp"
#include "slender/calibration/requirements.hpp"
#include "slender/io/requirements_output.hpp"

namespace slender::cli {

namespace {

struct CheckOptions {
  RobotOptions robot;
};

int check(const CheckOptions& o, std::ostream& out) {
  const auto model = load_model(o.robot);
  const calibration::Requirements requirements;
  const auto c = calibration::check_requirements(model, requirements);
  if (o.robot.json) write_json(out, io::requirements_to_json(model, requirements, c));
  else out << io::requirements_text(model, requirements, c);
  return c.passed() ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_check_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand("check",
                                 "Check the robot against the paper's requirements (Sec. II) and reproduce Table I; "
                                 "exit 1 if a requirement fails");
  add_robot_options(*cmd, options->robot);
  on_chosen(*cmd, action, options, check);
}

}  // namespace slender::cli
