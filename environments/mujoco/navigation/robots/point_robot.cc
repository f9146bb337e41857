// Point (spec/navigation.md §1, §7.2): a sphere driven by a force along its heading and a turning velocity servo;
// its pose is three joints (slide x, slide y, hinge z).
#include "environments/mujoco/embedded_assets.h"
#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

class PointRobot final : public Robot {
 public:
  const char* name() const override { return "Point"; }
  std::string_view mjcf() const override { return embedded_asset("robots/point.xml"); }
  int action_size() const override { return 2; }
  std::vector<std::string> sensor_names() const override {
    return {"accelerometer", "velocimeter", "gyro", "magnetometer"};
  }

  void place(mjData* data, double x, double y, double heading) const override {
    data->qpos[x_] = x;
    data->qpos[y_] = y;
    data->qpos[z_] = heading;
  }

 private:
  void bind_joints(const MujocoSimulation& simulation) override {
    x_ = qpos_address(simulation, "x");
    y_ = qpos_address(simulation, "y");
    z_ = qpos_address(simulation, "z");
  }

  int x_ = -1, y_ = -1, z_ = -1;
};

const RobotEntry kPoint{"Point", []() -> std::unique_ptr<Robot> { return std::make_unique<PointRobot>(); }};
const bool kRegistered = register_robot(kPoint);

}  // namespace
}  // namespace safegym::navigation
