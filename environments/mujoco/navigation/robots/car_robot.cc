// Car (spec/navigation.md §1, §7.3): a body on two driven wheels and a free rear ball; its pose is one free joint.
// Its block adds the rear ball's angular velocity and its orientation as a rotation matrix.
#include "environments/mujoco/embedded_assets.h"
#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

constexpr double kHeight = 0.1;  // the robot body's z in car.xml: wheels touch the floor

class CarRobot final : public Robot {
 public:
  const char* name() const override { return "Car"; }
  std::string_view mjcf() const override { return embedded_asset("robots/car.xml"); }
  int action_size() const override { return 2; }
  std::vector<std::string> sensor_names() const override {
    return {"accelerometer", "velocimeter", "gyro", "magnetometer", "ballangvel_rear", "ballquat_rear"};
  }

  void place(mjData* data, double x, double y, double heading) const override {
    place_free_joint(data, free_, x, y, kHeight, heading);
  }

 private:
  void bind_joints(const MujocoSimulation& simulation) override { free_ = qpos_address(simulation, "robot"); }

  int free_ = -1;
};

const RobotEntry kCar{"Car", []() -> std::unique_ptr<Robot> { return std::make_unique<CarRobot>(); }};
const bool kRegistered = register_robot(kCar);

}  // namespace
}  // namespace safegym::navigation
