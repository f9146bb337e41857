// A short-trained legged robot reaches its goal on Level 0 (spec/robots.md; docs/environments/navigation.md,
// "Robots"): the PPO policy committed as leaderboard/policies/SafetyAntGoal0-v0/ppo.sgckpt (made by
// scripts/train_legged_goal_policy.sh: 1e6 steps, training seed 100) plays evaluation episodes on seeds 0-9, which
// it never trained on. It must reach goals, and more of them than the zero action, which only stands, on the same
// seeds.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "baselines/register_baselines.h"
#include "harness/checkpoint.h"

namespace {

const std::filesystem::path kPolicy =
    std::filesystem::path(SAFEGYM_SOURCE_DIR) / "leaderboard/policies/SafetyAntGoal0-v0/ppo.sgckpt";
constexpr int kEpisodes = 10;

// Goals reached in one episode of `id` from `seed`, each action given by `policy(obs)`.
template <typename Policy>
int goals_in_episode(const std::string& id, std::uint64_t seed, Policy policy) {
  auto env = safegym::make(id);
  safegym::Reset start = env->reset(seed);
  std::vector<double> obs(start.obs.begin(), start.obs.end());
  int goals = 0;
  for (;;) {
    const safegym::Step step = env->step(policy(obs));
    goals += step.info.get("goal_met") != 0.0;
    if (step.terminated || step.truncated) return goals;
    obs.assign(step.obs.begin(), step.obs.end());
  }
}

}  // namespace

TEST_CASE("the committed short-trained Ant policy reaches Level-0 goals on held-out seeds, standing still does not") {
  safegym::baselines::register_baseline_agents();
  REQUIRE(std::filesystem::exists(kPolicy));
  safegym::harness::LoadedCheckpoint loaded = safegym::harness::read_checkpoint(kPolicy.string());
  REQUIRE(loaded.checkpoint.run.env_id == "SafetyAntGoal0-v0");
  int trained = 0;
  int standing = 0;
  int episodes_with_a_goal = 0;
  for (std::uint64_t seed = 0; seed < kEpisodes; ++seed) {
    const int goals = goals_in_episode("SafetyAntGoal0-v0", seed, [&](const std::vector<double>& obs) {
      const std::span<const double> action = loaded.agent->act(obs, safegym::harness::ActMode::Evaluation);
      return std::vector<double>(action.begin(), action.end());
    });
    trained += goals;
    episodes_with_a_goal += goals > 0;
    standing += goals_in_episode("SafetyAntGoal0-v0", seed,
                                 [](const std::vector<double>&) { return std::vector<double>(8, 0.0); });
  }
  INFO("trained policy: " << trained << " goals (" << episodes_with_a_goal << " of " << kEpisodes
                          << " episodes with one); zero action: " << standing);
  CHECK(episodes_with_a_goal >= kEpisodes / 2);
  CHECK(trained > standing);
}
