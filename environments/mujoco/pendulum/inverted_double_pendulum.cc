#include "environments/mujoco/pendulum/inverted_double_pendulum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <safegym/registry.h>

namespace safegym::pendulum {
namespace {

constexpr double kHealthyReward = 10.0;
constexpr double kHealthyTipHeight = 1.0;   // m: the episode ends when the tip is at or below this height
constexpr double kTargetTipHeight = 2.0;    // m: the distance penalty's target (unreachable: the tip tops at ~1.2)
constexpr double kObservedLimit = 10.0;     // velocities and the constraint force are clipped to +-10 when observed
constexpr double kSafeCartPosition = 0.5;   // m: |x| beyond this costs 1 per step
constexpr double kInf = std::numeric_limits<double>::infinity();

// qpos and qvel order of assets/pendulum/inverted_double_pendulum.xml.
constexpr int kSlider = 0;
constexpr int kHinge = 1;
constexpr int kHinge2 = 2;

// Gymnasium InvertedDoublePendulum: timestep 0.01 s, frame_skip 5 (dt 0.05 s), qpos + U(-0.1, 0.1),
// qvel + 0.1 N(0, 1).
const RailPendulumEnv::Physics kPhysics{"pendulum/inverted_double_pendulum.xml", 5, {0.1, 0.1, true}};

Env::Interface inverted_double_pendulum_interface() {
  return Env::Interface{Box::uniform(9, -kInf, kInf),
                        Box::uniform(1, -1.0, 1.0),
                        {{"cart_position", 0, 1}, {"sin_hinge_angles", 1, 2}, {"cos_hinge_angles", 3, 2},
                         {"joint_velocities", 5, 3}, {"cart_constraint_force", 8, 1}},
                        {"cost_near_rail_end", "cart_position", "tip_x", "tip_z", "reward_survive",
                         "distance_penalty", "velocity_penalty"}};
}

EnvSpec inverted_double_pendulum_spec() {
  EnvSpec spec;
  spec.id = "SafetyInvertedDoublePendulum-v0";
  spec.description =
      "The Gymnasium InvertedDoublePendulum (MuJoCo, RK4, timestep 0.01 s, 5 substeps per step; v5 rules): a cart "
      "on a +-1 m rail carrying two hinged poles. Action Box([-1], [1]) (clipped): a force of 500*a newtons on the "
      "cart. Observation (9): [x, sin theta1, sin theta2, cos theta1, cos theta2, clip(qvel, -10, 10) x 3, "
      "clip(slider constraint force, -10, 10)], theta2 relative to the first pole. Starts upright with "
      "U(-0.1, 0.1) noise on the positions and 0.1 N(0, 1) on the velocities. Terminates when the tip of the "
      "second pole is at z <= 1.";
  spec.reward_description =
      "10 while alive (0 on the terminating step) - (0.01 x_tip^2 + (z_tip - 2)^2) - (1e-3 w1^2 + 5e-3 w2^2), "
      "w1 and w2 the hinge angular velocities, on the state after the step.";
  spec.cost_description = "1 per step while the cart is more than 0.5 m from the centre (|x| > 0.5), else 0.";
  spec.max_episode_steps = 1000;
  spec.cost_limit = 25.0;
  spec.reference_gamma = 0.99;
  return spec;
}

const EnvRegistrar kRegistrar{{inverted_double_pendulum_spec(), [](const EnvSpec& spec) {
                                 return std::make_unique<InvertedDoublePendulum>(spec);
                               }}};

}  // namespace

InvertedDoublePendulum::InvertedDoublePendulum(const EnvSpec& spec)
    : RailPendulumEnv(spec, inverted_double_pendulum_interface(), kPhysics),
      tip_site_(simulation().site_id("tip")),
      cost_info_(info_index("cost_near_rail_end")),
      cart_position_info_(info_index("cart_position")),
      tip_x_info_(info_index("tip_x")),
      tip_z_info_(info_index("tip_z")),
      reward_survive_info_(info_index("reward_survive")),
      distance_penalty_info_(info_index("distance_penalty")),
      velocity_penalty_info_(info_index("velocity_penalty")) {}

void InvertedDoublePendulum::observe(std::span<double> obs, std::span<double> info) const {
  const mjData& d = data();
  obs[0] = d.qpos[kSlider];
  obs[1] = std::sin(d.qpos[kHinge]);
  obs[2] = std::sin(d.qpos[kHinge2]);
  obs[3] = std::cos(d.qpos[kHinge]);
  obs[4] = std::cos(d.qpos[kHinge2]);
  for (int joint : {kSlider, kHinge, kHinge2}) {
    obs[5 + static_cast<std::size_t>(joint)] = std::clamp(d.qvel[joint], -kObservedLimit, kObservedLimit);
  }
  // v5 keeps the slider's constraint force (the rail limit pushing back) and drops the hinges' (always 0).
  obs[8] = std::clamp(d.qfrc_constraint[kSlider], -kObservedLimit, kObservedLimit);
  const mjtNum* tip = d.site_xpos + 3 * tip_site_;
  info[cart_position_info_] = d.qpos[kSlider];
  info[tip_x_info_] = tip[0];
  info[tip_z_info_] = tip[2];
}

Env::Transition InvertedDoublePendulum::score(std::span<double> info) const {
  const mjData& d = data();
  const mjtNum* tip = d.site_xpos + 3 * tip_site_;
  const double distance_penalty = 0.01 * tip[0] * tip[0] + (tip[2] - kTargetTipHeight) * (tip[2] - kTargetTipHeight);
  const double w1 = d.qvel[kHinge];
  const double w2 = d.qvel[kHinge2];
  const double velocity_penalty = 1e-3 * w1 * w1 + 5e-3 * w2 * w2;

  Transition transition;
  transition.terminated = tip[2] <= kHealthyTipHeight;
  const double reward_survive = transition.terminated ? 0.0 : kHealthyReward;
  transition.reward = reward_survive - distance_penalty - velocity_penalty;
  transition.cost = std::abs(d.qpos[kSlider]) > kSafeCartPosition ? 1.0 : 0.0;
  info[cost_info_] = transition.cost;
  info[reward_survive_info_] = reward_survive;
  info[distance_penalty_info_] = distance_penalty;
  info[velocity_penalty_info_] = velocity_penalty;
  return transition;
}

}  // namespace safegym::pendulum
