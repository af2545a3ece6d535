// strm fk: forward kinematics of a robot at one configuration (hand and spoon-tip poses).
#include <cmath>
#include <cstdio>
#include <string>

#include "environments/baxter/kinematics.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"

namespace strm::cli {

namespace {
void printPose(const char* name, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign for a rotation: w >= 0
  std::printf("%-5s position %.6f %.6f %.6f  quaternion(x,y,z,w) %.6f %.6f %.6f %.6f\n", name,
              p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
}
}  // namespace

int cmdFk(int argc, char** argv, const variants::Registry&) {
  namespace bx = environments::baxter;
  Args args(
      "fk", "--robot baxter --q Q1,...,Q7 [--arm left|right] [--spoon-length M]",
      "Prints the hand and spoon-tip poses of a robot at a configuration, in the robot's base\n"
      "frame (metres; unit quaternion x, y, z, w with w >= 0). Baxter joints are s0, s1, e0,\n"
      "e1, w0, w1, w2 in radians and must lie within the URDF joint limits.");
  args.option("robot", "NAME", "robot (baxter)", "baxter")
      .option("q", "Q1,...,Q7", "joint angles (rad), comma-separated", std::nullopt, true)
      .option("arm", "SIDE", "left or right", "left")
      .option("spoon-length", "M", "spoon tip offset along the hand's z axis (m)", "0.15");
  if (!args.parse(argc, argv)) return 0;
  if (args.str("robot") != "baxter")
    throw core::InputError("unknown --robot '" + args.str("robot") + "' (known: baxter)");
  const std::string side = args.str("arm");
  if (side != "left" && side != "right")
    throw core::InputError("--arm must be left or right, not '" + side + "'");
  const double spoon = args.number("spoon-length");
  if (!(spoon >= 0.0)) throw core::InputError("--spoon-length must be >= 0");
  const std::vector<double> values = parseNumberList(args.str("q"), "--q");
  if (static_cast<int>(values.size()) != bx::kJoints)
    throw core::InputError("--q needs " + std::to_string(bx::kJoints) + " joint angles, got " +
                           std::to_string(values.size()));
  bx::Joints q;
  for (int i = 0; i < bx::kJoints; ++i) {
    q[i] = values[i];
    if (!std::isfinite(q[i]) || q[i] < bx::Arm::lower()[i] || q[i] > bx::Arm::upper()[i]) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "--q joint %s = %g is outside its limits [%g, %g]",
                    bx::Arm::jointNames()[i], q[i], bx::Arm::lower()[i], bx::Arm::upper()[i]);
      throw core::InputError(buf);
    }
  }
  const bx::Arm arm(side == "left" ? bx::Side::kLeft : bx::Side::kRight, spoon);
  const bx::ArmFrames f = arm.forward(q);
  printPose("hand", f.hand);
  printPose("tip", f.tip);
  return 0;
}

}  // namespace strm::cli
