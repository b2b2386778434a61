// A downstream project: loads the default robot through the installed package and prints
// the straight robot's tool position.
#include <cmath>
#include <cstdio>

#include "slender/io/robot_file.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto model = slender::io::load_robot(argv[1]);
  const auto kin = slender::kinematics::forward(model, slender::VectorX::Zero(model.coordinate_count()));
  const auto p = kin.X_WT.translation();
  // Rounded to µm, so that a rounding residue of R_X(180°) does not print as "-0.000000".
  auto um = [](double v) { return std::round(v * 1e6) / 1e6 + 0.0; };
  std::printf("%.6f %.6f %.6f\n", um(p.x()), um(p.y()), um(p.z()));
  return 0;
}
