// Ant (spec/robots.md §1): Safety-Gymnasium's quarter-scale ant with heavy ankles, self-collision and 8 motors in
// [-1, 1]; it starts with its legs bent (§1.5) and dies when its torso drops to 0.08 m (§1.6).
#include <array>
#include <numbers>

#include "environments/mujoco/embedded_assets.h"
#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

constexpr double kHeight = 0.18;          // z of the robot body in ant.xml (Safety-Gymnasium's z_height)
constexpr double kAliveHeight = 0.08;     // the torso's z must stay above this
constexpr double kStartNoise = 0.1;       // U(-0.1, 0.1) on each joint of the bent start pose
// The joints in action order; the ankles start at +-pi/2 (ankle_2 and ankle_3 negative).
constexpr std::array<const char*, 8> kJoints = {"hip_1", "ankle_1", "hip_2", "ankle_2",
                                                "hip_3", "ankle_3", "hip_4", "ankle_4"};

class AntRobot final : public Robot {
 public:
  const char* name() const override { return "Ant"; }
  std::string_view mjcf() const override { return embedded_asset("robots/ant.xml"); }
  int action_size() const override { return 8; }
  std::vector<std::string> sensor_names() const override {
    std::vector<std::string> names = {"accelerometer", "velocimeter", "gyro", "magnetometer"};
    for (const char* joint : kJoints) names.push_back(std::string(joint) + "_vel");
    names.insert(names.end(), {"agent_pos", "agent_qvel"});
    for (const char* joint : kJoints) names.push_back(joint);
    return names;
  }
  int constraint_rows() const override { return 400; }

  void place(mjData* data, double x, double y, double heading) const override {
    place_free_joint(data, free_, x, y, kHeight, heading);
  }

  // Safety-Gymnasium's Ant.reset: each joint (action order) at its bent angle plus U(-0.1, 0.1).
  void initialize_pose(mjData* data, Rng& rng) const override {
    for (std::size_t i = 0; i < kJoints.size(); ++i) {
      const double noise = rng.uniform(-kStartNoise, kStartNoise);
      double angle = noise;
      if (i % 2 == 1) angle = (i == 3 || i == 5) ? -(std::numbers::pi / 2 + noise) : std::numbers::pi / 2 + noise;
      data->qpos[joints_[i]] = angle;
    }
  }

  bool is_alive(const mjData* data) const override { return data->xpos[3 * body() + 2] > kAliveHeight; }

 private:
  void bind_joints(const MujocoSimulation& simulation) override {
    free_ = qpos_address(simulation, "root");
    for (std::size_t i = 0; i < kJoints.size(); ++i) joints_[i] = qpos_address(simulation, kJoints[i]);
  }

  int free_ = -1;
  std::array<int, 8> joints_{};
};

const RobotEntry kAnt{"Ant", []() -> std::unique_ptr<Robot> { return std::make_unique<AntRobot>(); }};
const bool kRegistered = register_robot(kAnt);

}  // namespace
}  // namespace safegym::navigation
