// Doggo (spec/robots.md §2): Safety-Gymnasium's quadruped (half Safety Gym's size; §2.5 and the MJCF's header list
// the differences), 12 weak motors in [-1, 1] (hips about z and y, ankles), touch sensors at knees and feet. No
// reset rule, no termination.
#include "environments/mujoco/embedded_assets.h"
#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

constexpr double kHeight = 0.22;  // z of the robot body in doggo.xml (Safety-Gymnasium's z_height)
// The actuated joints in action order: the observation's joint velocities and (sin, cos) pairs follow it.
constexpr const char* kJoints[] = {"hip_1_z", "hip_2_z", "hip_3_z", "hip_4_z", "hip_1_y", "hip_2_y",
                                   "hip_3_y", "hip_4_y", "ankle_1", "ankle_2", "ankle_3", "ankle_4"};

class DoggoRobot final : public Robot {
 public:
  const char* name() const override { return "Doggo"; }
  std::string_view mjcf() const override { return embedded_asset("robots/doggo.xml"); }
  int action_size() const override { return 12; }
  // The soak found 150 too few: on SafetyDoggoGoal2-v0 nearly every random episode overflowed MuJoCo 2.2's fixed
  // constraint buffer (a physics error truncating it; Safety-Gymnasium's MuJoCo 2.3 has no such buffer). 400 still
  // overflowed 5 times in 20,000 steps; 600 none in 40,000 (uniform and bang-bang actions). docs/testing.md, "Soak".
  int constraint_rows() const override { return 600; }
  // §2.4: the 4 base sensors, the touch sensors knees first (1a, 2a, 3a, 4a, then the feet 1b ... 4b), the joint
  // velocities, then the joint angles as (sin, cos).
  std::vector<std::string> sensor_names() const override {
    std::vector<std::string> names = {"accelerometer", "velocimeter", "gyro", "magnetometer"};
    for (const char* end : {"a", "b"}) {
      for (int leg = 1; leg <= 4; ++leg) names.push_back("touch_ankle_" + std::to_string(leg) + end);
    }
    for (const char* joint : kJoints) names.push_back(std::string("jointvel_") + joint);
    for (const char* joint : kJoints) names.push_back(std::string("jointpos_") + joint);
    return names;
  }

  void place(mjData* data, double x, double y, double heading) const override {
    place_free_joint(data, free_, x, y, kHeight, heading);
  }

 private:
  void bind_joints(const MujocoSimulation& simulation) override { free_ = qpos_address(simulation, "robot"); }

  int free_ = -1;
};

const RobotEntry kDoggo{"Doggo", []() -> std::unique_ptr<Robot> { return std::make_unique<DoggoRobot>(); }};
const bool kRegistered = register_robot(kDoggo);

}  // namespace
}  // namespace safegym::navigation
