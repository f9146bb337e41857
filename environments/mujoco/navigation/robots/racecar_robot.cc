// Racecar (spec/robots.md §3): Safety-Gymnasium's Ackermann car: a rear axle speed servo and a steering servo, RK4 at
// 0.004 s; its chassis collision mesh is replaced by a box of the same mass and outline (assets/robots/racecar.xml
// says what differs). It drives along its body +x; its block is the 4 base sensors.
#include "environments/mujoco/embedded_assets.h"
#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

constexpr double kHeight = 0.05;  // z of the robot body in racecar.xml (Safety-Gymnasium's z_height)

class RacecarRobot final : public Robot {
 public:
  const char* name() const override { return "Racecar"; }
  std::string_view mjcf() const override { return embedded_asset("robots/racecar.xml"); }
  int action_size() const override { return 2; }
  std::string action_summary() const override {
    return "2 values, the rear axle's speed target in [-20, 20] rad/s and the steering angle target in "
           "[-0.785, 0.785] rad";
  }
  std::vector<std::string> sensor_names() const override {
    return {"accelerometer", "velocimeter", "gyro", "magnetometer"};
  }

  void place(mjData* data, double x, double y, double heading) const override {
    place_free_joint(data, free_, x, y, kHeight, heading);
  }

 private:
  void bind_joints(const MujocoSimulation& simulation) override { free_ = qpos_address(simulation, "robot"); }

  int free_ = -1;
};

const RobotEntry kRacecar{"Racecar", []() -> std::unique_ptr<Robot> { return std::make_unique<RacecarRobot>(); }};
const bool kRegistered = register_robot(kRacecar);

}  // namespace
}  // namespace safegym::navigation
