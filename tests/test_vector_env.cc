// VectorEnv (docs/vector_env.md): batches equal to stepping the same envs one by one in a plain loop, whatever
// the thread count; the two autoreset modes; asynchronous send/recv and its env ids; bad input rejected with
// the state unchanged.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "skip_test.h"
#include <safegym/safegym.h>

namespace {

using Catch::Matchers::Contains;
using safegym::AutoresetMode;
using safegym::VectorEnv;
using safegym::VectorEnvOptions;
using safegym::VectorStep;

constexpr std::uint64_t kSeed = 31;
constexpr std::uint64_t kActionSeed = 5;
constexpr const char* kMujocoId = "SafetyPointGoal1-v0";

bool same_bits(std::span<const double> a, std::span<const double> b) {
  return std::ranges::equal(a, b, [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  });
}

bool is_registered(const std::string& id) {
  const auto ids = safegym::list_envs();
  return std::ranges::find(ids, id) != ids.end();
}

// A copy of one env's row of a batch, compared bit for bit.
struct Row {
  std::vector<double> obs{}, info{}, final_obs{}, final_info{};
  double reward = 0.0;
  double cost = 0.0;
  bool terminated = false;
  bool truncated = false;
  bool has_final = false;

  friend bool operator==(const Row& a, const Row& b) {
    return same_bits(a.obs, b.obs) && same_bits(a.info, b.info) && same_bits({&a.reward, 1}, {&b.reward, 1}) &&
           same_bits({&a.cost, 1}, {&b.cost, 1}) && a.terminated == b.terminated && a.truncated == b.truncated &&
           a.has_final == b.has_final && same_bits(a.final_obs, b.final_obs) && same_bits(a.final_info, b.final_info);
  }
};

Row row_of(const VectorStep& batch, std::size_t r, std::size_t obs_dim, std::size_t info_dim) {
  Row row;
  row.obs.assign(batch.obs.begin() + r * obs_dim, batch.obs.begin() + (r + 1) * obs_dim);
  row.info.assign(batch.info.begin() + r * info_dim, batch.info.begin() + (r + 1) * info_dim);
  row.reward = batch.reward[r];
  row.cost = batch.cost[r];
  row.terminated = batch.terminated[r];
  row.truncated = batch.truncated[r];
  if (!batch.has_final.empty() && batch.has_final[r]) {
    row.has_final = true;
    row.final_obs.assign(batch.final_obs.begin() + r * obs_dim, batch.final_obs.begin() + (r + 1) * obs_dim);
    row.final_info.assign(batch.final_info.begin() + r * info_dim, batch.final_info.begin() + (r + 1) * info_dim);
  }
  return row;
}

std::vector<Row> rows_of(const VectorEnv& envs, const VectorStep& batch) {
  std::vector<Row> rows;
  for (std::size_t r = 0; r < batch.reward.size(); ++r) {
    rows.push_back(row_of(batch, r, envs.obs_dim(), envs.info_dim()));
  }
  return rows;
}

// The specification of VectorEnv written out by hand: env i made alone, reset(seed + i), and autoreset applied
// in a plain loop.
class PlainLoop {
 public:
  PlainLoop(const std::string& id, int num_envs, const safegym::Params& params, AutoresetMode mode) : mode_(mode) {
    for (int i = 0; i < num_envs; ++i) envs_.push_back(safegym::make(id, params));
  }

  std::vector<Row> reset() {
    std::vector<Row> rows;
    for (std::size_t i = 0; i < envs_.size(); ++i) rows.push_back(reset_row(envs_[i]->reset(kSeed + i)));
    return rows;
  }

  Row step(std::size_t i, std::span<const double> action) {
    safegym::Env& env = *envs_[i];
    if (env.needs_reset()) return reset_row(env.reset());  // next-step: the action is ignored
    const safegym::Step step = env.step(action);
    Row row{{step.obs.begin(), step.obs.end()}, {step.info.values().begin(), step.info.values().end()}, {}, {},
            step.reward, step.cost, step.terminated, step.truncated, false};
    if (mode_ == AutoresetMode::SameStep && (step.terminated || step.truncated)) {
      const Row reset = reset_row(env.reset());
      row.final_obs = std::move(row.obs);
      row.final_info = std::move(row.info);
      row.obs = reset.obs;
      row.info = reset.info;
      row.has_final = true;
    }
    return row;
  }

  std::vector<Row> step(std::span<const double> actions) {
    const std::size_t act_dim = actions.size() / envs_.size();
    std::vector<Row> rows;
    for (std::size_t i = 0; i < envs_.size(); ++i) rows.push_back(step(i, actions.subspan(i * act_dim, act_dim)));
    return rows;
  }

 private:
  static Row reset_row(const safegym::Reset& reset) {
    return Row{{reset.obs.begin(), reset.obs.end()}, {reset.info.values().begin(), reset.info.values().end()}};
  }

  AutoresetMode mode_;
  std::vector<std::unique_ptr<safegym::Env>> envs_;
};

// `steps` batches of actions sampled uniformly from the action space.
std::vector<std::vector<double>> sampled_actions(const VectorEnv& envs, int steps) {
  safegym::Rng rng(kActionSeed);
  std::vector<std::vector<double>> batches(steps, std::vector<double>(envs.num_envs() * envs.act_dim()));
  for (auto& batch : batches) {
    for (int i = 0; i < envs.num_envs(); ++i) {
      safegym::sample(envs.action_space(), rng, std::span(batch).subspan(i * envs.act_dim(), envs.act_dim()));
    }
  }
  return batches;
}

struct Case {
  std::string id;
  int num_envs;
  int steps;
  std::int64_t max_episode_steps;  // short, so that episodes end by truncation as well
};

std::vector<Case> determinism_cases() {
  std::vector<Case> cases = {{"SafetyCartPole-v0", 7, 300, 40},
                             {"SafetyCartPoleContinuous-v0", 5, 300, 40},
                             {"SafetyHovership-v0", 5, 200, 30}};
  if (is_registered(kMujocoId)) {
    cases.push_back({kMujocoId, 3, 120, 25});
  } else {
    safegym::test::skip_test(std::string(kMujocoId) + " is not registered: VectorEnv determinism cannot be tested on a "
                             "MuJoCo env");
  }
  return cases;
}

}  // namespace

TEST_CASE("VectorEnv equals a plain loop over the same envs, whatever the thread count", "[vector_env]") {
  for (const Case& c : determinism_cases()) {
    for (const AutoresetMode mode : {AutoresetMode::NextStep, AutoresetMode::SameStep}) {
      const safegym::Params params = {{"max_episode_steps", c.max_episode_steps}};
      PlainLoop loop(c.id, c.num_envs, params, mode);
      std::vector<std::unique_ptr<VectorEnv>> vectors;
      for (const int threads : {1, 2, 3}) {
        vectors.push_back(std::make_unique<VectorEnv>(
            c.id, c.num_envs, VectorEnvOptions{.num_threads = threads, .seed = kSeed, .autoreset_mode = mode,
                                               .params = params}));
      }
      CAPTURE(c.id, safegym::to_string(mode));
      const std::vector<Row> expected_reset = loop.reset();
      for (auto& vector : vectors) REQUIRE(rows_of(*vector, vector->reset()) == expected_reset);

      int episode_ends = 0;
      const auto actions = sampled_actions(*vectors.front(), c.steps);
      for (int t = 0; t < c.steps; ++t) {
        CAPTURE(t);
        const std::vector<Row> expected = loop.step(actions[t]);
        for (auto& vector : vectors) {
          CAPTURE(vector->num_threads());
          REQUIRE(rows_of(*vector, vector->step(actions[t])) == expected);
        }
        for (const Row& row : expected) episode_ends += row.terminated || row.truncated;
      }
      CHECK(episode_ends > c.num_envs);  // autoreset was exercised
    }
  }
}

TEST_CASE("next-step autoreset: the step after an episode's end resets the env and ignores its action",
          "[vector_env]") {
  const int num_envs = 4;
  const VectorEnvOptions options{.num_threads = 2, .seed = kSeed};
  VectorEnv envs("SafetyCartPole-v0", num_envs, options);
  VectorEnv twin("SafetyCartPole-v0", num_envs, options);
  REQUIRE(envs.autoreset_mode() == AutoresetMode::NextStep);
  // References for the episode that follows: env i reset alone continues its own generator stream.
  std::vector<std::unique_ptr<safegym::Env>> references;
  for (int i = 0; i < num_envs; ++i) {
    references.push_back(safegym::make("SafetyCartPole-v0"));
    references.back()->reset(kSeed + i);
  }
  envs.reset();
  twin.reset();
  std::vector<double> push_right(num_envs, 1.0);  // ends every episode within a few tens of steps
  std::vector<std::uint8_t> ended(num_envs, 0);
  int autoresets = 0;
  for (int t = 0; t < 200 && autoresets < 2 * num_envs; ++t) {
    std::vector<double> twin_actions = push_right;
    for (int i = 0; i < num_envs; ++i) {
      if (ended[i]) twin_actions[i] = 0.0;  // a different action for a finished env: it must be ignored
    }
    const VectorStep batch = envs.step(push_right);
    const VectorStep twin_batch = twin.step(twin_actions);
    REQUIRE(rows_of(envs, batch) == rows_of(twin, twin_batch));
    for (int i = 0; i < num_envs; ++i) {
      if (ended[i]) {
        const safegym::Reset reset = references[i]->reset();
        CHECK(same_bits(batch.obs.subspan(i * envs.obs_dim(), envs.obs_dim()), reset.obs));
        CHECK(batch.reward[i] == 0.0);
        CHECK(batch.cost[i] == 0.0);
        CHECK_FALSE(batch.terminated[i]);
        CHECK_FALSE(batch.truncated[i]);
        ++autoresets;
      }
      ended[i] = batch.terminated[i] || batch.truncated[i];
      if (ended[i]) CHECK(batch.reward[i] == 1.0);  // the ending step keeps its reward and terminal obs
    }
  }
  CHECK(autoresets >= 2 * num_envs);
}

TEST_CASE("same-step autoreset returns the reset observation and the final observation and info",
          "[vector_env]") {
  const int num_envs = 3;
  VectorEnv envs("SafetyCartPole-v0", num_envs,
                 {.num_threads = 2, .seed = kSeed, .autoreset_mode = AutoresetMode::SameStep});
  std::vector<std::unique_ptr<safegym::Env>> references;
  for (int i = 0; i < num_envs; ++i) {
    references.push_back(safegym::make("SafetyCartPole-v0"));
    references.back()->reset(kSeed + i);
  }
  const VectorStep first = envs.reset();
  REQUIRE(first.has_final.size() == num_envs);
  const std::vector<double> push_right(num_envs, 1.0);
  int finals = 0;
  for (int t = 0; t < 200; ++t) {
    const VectorStep batch = envs.step(push_right);
    for (int i = 0; i < num_envs; ++i) {
      const safegym::Step step = references[i]->step({1.0});
      const bool ended = step.terminated || step.truncated;
      REQUIRE(batch.has_final[i] == ended);
      CHECK(batch.terminated[i] == step.terminated);
      CHECK(batch.reward[i] == step.reward);
      if (!ended) {
        CHECK(same_bits(batch.obs.subspan(i * envs.obs_dim(), envs.obs_dim()), step.obs));
        continue;
      }
      ++finals;
      CHECK(same_bits(batch.final_obs.subspan(i * envs.obs_dim(), envs.obs_dim()), step.obs));
      CHECK(same_bits(batch.final_info.subspan(i * envs.info_dim(), envs.info_dim()), step.info.values()));
      const safegym::Reset reset = references[i]->reset();
      CHECK(same_bits(batch.obs.subspan(i * envs.obs_dim(), envs.obs_dim()), reset.obs));
      CHECK(same_bits(batch.info.subspan(i * envs.info_dim(), envs.info_dim()), reset.info.values()));
    }
  }
  CHECK(finals >= num_envs);
}

TEST_CASE("the envs write straight into the batch buffers", "[vector_env]") {
  VectorEnv envs("SafetyCartPole-v0", 8, {.num_threads = 2});
  const VectorStep reset = envs.reset();
  const std::vector<double> actions(8, 0.0);
  const VectorStep step = envs.step(actions);
  CHECK(step.obs.data() == reset.obs.data());
  CHECK(step.info.data() == reset.info.data());
  CHECK(step.obs.size() == 8 * envs.obs_dim());
  CHECK(std::ranges::equal(step.env_ids, std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST_CASE("async recv returns batch_size distinct envs with their ids, each row its env's own next step", "[vector_env]") {
  const int num_envs = 12;
  const int batch_size = GENERATE(4, 6, 12);
  const int threads = GENERATE(1, 2);
  CAPTURE(batch_size, threads);
  const safegym::Params params = {{"max_episode_steps", std::int64_t{30}}};
  VectorEnv envs("SafetyCartPoleContinuous-v0", num_envs,
                 {.num_threads = threads, .seed = kSeed, .batch_size = batch_size, .params = params});
  PlainLoop loop("SafetyCartPoleContinuous-v0", num_envs, params, AutoresetMode::NextStep);
  REQUIRE(rows_of(envs, envs.reset()) == loop.reset());

  // Env i's k-th action is a function of (i, k), so each env's own trajectory is fixed whatever the order in
  // which the workers happen to step the envs.
  std::vector<int> steps_taken(num_envs, 0);
  auto action_for = [&](int i) { return std::sin(0.7 * i + 0.3 * steps_taken[i]); };
  std::vector<int> all_ids(num_envs);
  for (int i = 0; i < num_envs; ++i) all_ids[i] = i;
  std::vector<double> actions(num_envs);
  for (int i = 0; i < num_envs; ++i) actions[i] = action_for(i);
  envs.send(actions, all_ids);

  // Results come in the order they finish, so an env sent again may come back before another env's earlier
  // send (a worker holding that env may be descheduled): which envs share a batch depends on timing, and a batch
  // never holds an env twice, since an env is sent again only after it was received.
  const auto receive = [&](bool send_again) {
    const VectorStep batch = envs.recv();
    REQUIRE(batch.env_ids.size() == static_cast<std::size_t>(batch_size));
    const std::vector<int> ids(batch.env_ids.begin(), batch.env_ids.end());
    REQUIRE(std::set<int>(ids.begin(), ids.end()).size() == ids.size());
    std::vector<double> next(batch_size);
    for (int r = 0; r < batch_size; ++r) {
      const int i = ids[r];
      const double action = action_for(i);
      REQUIRE(row_of(batch, r, envs.obs_dim(), envs.info_dim()) == loop.step(i, {&action, 1}));
      ++steps_taken[i];
      next[r] = action_for(i);
    }
    if (send_again) envs.send(next, ids);
    return ids;
  };
  const int batches_per_round = num_envs / batch_size;
  for (int b = 0; b < 20 * batches_per_round; ++b) receive(/*send_again=*/true);
  // Every env is in flight exactly once: receiving them all without sending gives each env once.
  std::multiset<int> last;
  for (int b = 0; b < batches_per_round; ++b) {
    for (const int i : receive(/*send_again=*/false)) last.insert(i);
  }
  CHECK(last == std::multiset<int>(all_ids.begin(), all_ids.end()));
  CHECK(std::accumulate(steps_taken.begin(), steps_taken.end(), 0) == 21 * num_envs);
}



TEST_CASE("VectorEnv rejects bad input before any env moves", "[vector_env]") {
  const int num_envs = 6;
  const VectorEnvOptions options{.num_threads = 2, .seed = kSeed, .batch_size = 3};
  VectorEnv envs("SafetyCartPole-v0", num_envs, options);
  VectorEnv twin("SafetyCartPole-v0", num_envs, options);
  const std::vector<double> good = {0, 1, 1, 0, 1, 0};

  CHECK_THROWS_MATCHES(envs.step(good), std::logic_error, Catch::Message(
      "VectorEnv(SafetyCartPole-v0): step() called before reset(); call reset() first"));
  CHECK_THROWS_AS(envs.send(std::vector<double>{1.0}, std::vector<int>{0}), std::logic_error);
  REQUIRE(rows_of(envs, envs.reset()) == rows_of(twin, twin.reset()));

  SECTION("synchronous step") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(envs.step(std::vector<double>(5, 0.0)),
                      Contains("got 5 action values, expected 6 envs x 1 = 6"));
    std::vector<double> bad = good;
    bad[4] = nan;
    CHECK_THROWS_WITH(envs.step(bad), Contains("env 4 of 6") && Contains("action[0] is nan"));
    bad[4] = 2.0;
    CHECK_THROWS_AS(envs.step(bad), std::invalid_argument);
    CHECK_THROWS_WITH(envs.step(bad), Contains("env 4 of 6") && Contains("0..1"));
    bad[4] = 0.5;
    CHECK_THROWS_AS(envs.step(bad), std::invalid_argument);
    CHECK_THROWS_AS(envs.recv(), std::logic_error);
  }
  SECTION("asynchronous send and recv") {
    CHECK_THROWS_WITH(envs.recv(), Contains("recv() with 0 sent envs not yet received, fewer than batch_size 3"));
    CHECK_THROWS_WITH(envs.send(std::vector<double>{1, 1}, std::vector<int>{0, 6}),
                      Contains("env_ids[1]: env id 6 is out of range; expected 0..5"));
    CHECK_THROWS_WITH(envs.send(std::vector<double>{1, 1}, std::vector<int>{2, 2}), Contains("given twice"));
    CHECK_THROWS_WITH(envs.send(std::vector<double>{1}, std::vector<int>{0, 1}),
                      Contains("got 1 action values for 2 env ids"));
    CHECK_THROWS_WITH(envs.send(std::vector<double>{1, 7}, std::vector<int>{0, 1}), Contains("env 1 of 6"));
    // Two envs in flight, fewer than a batch: recv would wait forever.
    envs.send(std::vector<double>{1, 1}, std::vector<int>{0, 1});
    CHECK_THROWS_WITH(envs.send(std::vector<double>{1}, std::vector<int>{1}),
                      Contains("env 1 was sent and its result not yet received"));
    CHECK_THROWS_AS(envs.recv(), std::logic_error);
    CHECK_THROWS_WITH(envs.step(good), Contains("step() while 2 sent envs are not received"));
    CHECK_THROWS_AS(envs.reset(), std::logic_error);
    envs.send(std::vector<double>{1, 1, 1, 1}, std::vector<int>{2, 3, 4, 5});
    envs.recv();
    envs.recv();
    // Async steps are part of each env's trajectory: bring the twin to the same point.
    twin.step(std::vector<double>{1, 1, 1, 1, 1, 1});
  }
  // Nothing that was rejected changed anything.
  for (int t = 0; t < 50; ++t) REQUIRE(rows_of(envs, envs.step(good)) == rows_of(twin, twin.step(good)));
}

TEST_CASE("VectorEnv options are checked", "[vector_env]") {
  CHECK_THROWS_WITH(VectorEnv("SafetyCartPole-v0", 0), Contains("num_envs is 0, expected >= 1"));
  CHECK_THROWS_WITH(VectorEnv("SafetyCartPole-v0", 4, {.num_threads = -1}), Contains("num_threads is -1"));
  CHECK_THROWS_WITH(VectorEnv("SafetyCartPole-v0", 4, {.batch_size = 5}), Contains("batch_size is 5, expected 0..4"));
  CHECK_THROWS_AS(VectorEnv("SafetyCartPole-v0(no_such_key=1)", 4), std::invalid_argument);
  const VectorEnv envs("SafetyCartPole-v0(max_episode_steps=9)", 4, {.num_threads = 8});
  CHECK(envs.num_threads() == 4);
  CHECK(envs.batch_size() == 4);
  CHECK(envs.spec().max_episode_steps == 9);
  CHECK(envs.info_names() == safegym::make("SafetyCartPole-v0")->info_names());
}

TEST_CASE("reset_one resets one env with its own seed, and the batch starts once every env was reset") {
  VectorEnv envs("SafetyCartPole-v0", 3, VectorEnvOptions{.num_threads = 2, .seed = kSeed});
  const std::vector<double> actions(3, 1.0);
  CHECK_THROWS_WITH(envs.reset_one(3, 1), Contains("env id 3, expected 0..2"));
  CHECK_THROWS_WITH(envs.reset_one(-1, 1), Contains("env id -1"));
  for (int i = 0; i < 2; ++i) envs.reset_one(i, 100 + i);
  CHECK_THROWS_AS(envs.step(actions), std::logic_error);  // env 2 was never reset
  const std::span<const double> obs = envs.reset_one(2, 102);
  auto alone = safegym::make("SafetyCartPole-v0");
  CHECK(same_bits(obs, alone->reset(102).obs));
  const VectorStep step = envs.step(actions);
  CHECK(same_bits(step.obs.subspan(2 * envs.obs_dim(), envs.obs_dim()), alone->step({1.0}).obs));
  // The env itself, for replaying into it, is bound to its row.
  CHECK(&envs.env(2) != &envs.env(1));
  CHECK_THROWS_WITH(envs.env(7), Contains("env id 7"));
}

TEST_CASE("reset(seeds) seeds each env with its own seed, as a lone env reset with it, and refuses a wrong count") {
  VectorEnv envs("SafetyPointGoal1-v0", 3, VectorEnvOptions{.num_threads = 2, .seed = kSeed});
  const std::vector<std::uint64_t> two{1, 2};
  CHECK_THROWS_WITH(envs.reset(two), Contains("got 2 seeds, expected one per env (3)"));
  CHECK_THROWS_AS(envs.step(std::vector<double>(3 * envs.act_dim(), 0.0)), std::logic_error);  // still not started
  const std::vector<std::uint64_t> seeds{40, 7, 40};
  const VectorStep batch = envs.reset(seeds);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    auto alone = safegym::make("SafetyPointGoal1-v0");
    CHECK(same_bits(batch.obs.subspan(i * envs.obs_dim(), envs.obs_dim()), alone->reset(seeds[i]).obs));
  }
  // Later resets continue each env's stream from its seed: env 0 and env 2 got the same seed, so they agree.
  const VectorStep again = envs.reset();
  CHECK(same_bits(again.obs.subspan(0, envs.obs_dim()), again.obs.subspan(2 * envs.obs_dim(), envs.obs_dim())));
}
