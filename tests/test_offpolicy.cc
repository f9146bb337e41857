// The SAC machinery (baselines/offpolicy): replay ring, the squashed Gaussian's log-probability and gradients, the
// soft critic target, the temperature and the failure penalty moving the right way, Q_V thresholding and TL-SS's
// fallback, a short run of every SAC-based agent, and bit-identical resume.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <safegym/safegym.h>

#include "baselines/offpolicy/entropy_temperature.h"
#include "baselines/offpolicy/off_policy_agent.h"
#include "baselines/offpolicy/penalty_autotune.h"
#include "baselines/offpolicy/replay_buffer.h"
#include "baselines/offpolicy/sac_pa_agent.h"
#include "baselines/offpolicy/soft_q_target.h"
#include "baselines/offpolicy/squashed_gaussian_actor.h"
#include "baselines/offpolicy/tl_ss_agent.h"
#include "baselines/register_baselines.h"
#include "checkpoint_test_support.h"
#include "environments/classic/hovership/hovership_dynamics.h"
#include "harness_test_support.h"
#include "baselines/offpolicy/recovery_rl_agent.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/record.h"
#include "harness/run_loop.h"
#include "harness/training_session.h"

namespace {

using namespace safegym;
using namespace safegym::baselines::offpolicy;
using harness::Json;

// Small networks and an early start, so a few hundred steps make many gradient steps.
Json quick_config() {
  return {{"hidden_sizes", {16, 16}}, {"batch_size", 32}, {"start_steps", 100}, {"update_after", 100},
          {"steps_per_epoch", 200}};
}

std::unique_ptr<harness::Agent> make_quick_agent(const std::string& algorithm, const Env& env, Json config,
                                                 std::uint64_t seed = 3, long long budget = 0) {
  baselines::register_baseline_agents();
  return harness::make_agent(algorithm, env, seed, config, budget);
}

Vector<Real> vector_of(std::initializer_list<Real> values) {
  Vector<Real> result(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (Real v : values) result[i++] = v;
  return result;
}

// The actor's loss sum(w * a) + sum(v * log pi) at fixed noise, for finite differences.
double actor_loss(SquashedGaussianActor& actor, const Matrix<Real>& observations, const Matrix<Real>& action_weights,
                  const RowVector<Real>& log_prob_weights, std::uint64_t noise_seed) {
  Rng rng(noise_seed);
  ActorSample sample;
  actor.sample(observations, &rng, sample);
  return static_cast<double>((sample.actions.cwiseProduct(action_weights)).sum() +
                             sample.log_probs.cwiseProduct(log_prob_weights).sum());
}

}  // namespace

TEST_CASE("The replay ring keeps the last capacity transitions and round-trips through save and load") {
  ReplayBuffer buffer(3, 1, 1);
  for (int i = 0; i < 5; ++i) {
    buffer.store(vector_of({Real(i)}), vector_of({Real(0.5)}), Real(i), Real(i % 2), vector_of({Real(i + 1)}), i == 4);
  }
  CHECK(buffer.size() == 3);
  Rng rng(1);
  ReplayBatch batch;
  buffer.sample(200, rng, batch);
  REQUIRE(batch.observations.cols() == 200);
  CHECK(batch.observations.minCoeff() == 2);  // 0 and 1 were overwritten
  CHECK(batch.observations.maxCoeff() == 4);
  CHECK(batch.next_observations == (batch.observations.array() + 1).matrix());
  CHECK(batch.rewards == batch.observations.row(0));
  for (Eigen::Index k = 0; k < 200; ++k) CHECK(batch.terminals[k] == (batch.rewards[k] == 4 ? 1 : 0));

  std::stringstream stream;
  harness::StateWriter writer(stream);
  harness::save_state(writer, buffer);
  ReplayBuffer restored(3, 1, 1);
  harness::StateReader reader(stream, "memory");
  harness::load_state(reader, restored);
  Rng a(9);
  Rng b(9);
  ReplayBatch from_original;
  ReplayBatch from_restored;
  buffer.sample(50, a, from_original);
  restored.sample(50, b, from_restored);
  CHECK(from_original.observations == from_restored.observations);
  CHECK(from_original.costs == from_restored.costs);

  std::stringstream other_stream;
  harness::StateWriter other_writer(other_stream);
  harness::save_state(other_writer, buffer);
  ReplayBuffer wrong_shape(4, 1, 1);
  harness::StateReader other_reader(other_stream, "ckpt");
  CHECK_THROWS_WITH(harness::load_state(other_reader, wrong_shape),
                    Catch::Contains("capacity 3") && Catch::Contains("expected 4"));
}

TEST_CASE("The squashed Gaussian's log-probability is the Gaussian's minus the tanh Jacobian, actions in [-1, 1]") {
  Rng init(4);
  SquashedGaussianActor actor(3, 2, {8}, baselines::nn::Activation::Tanh, init);
  actor.parameters().values *= Real(30);  // large means and stds, so the tanh saturates in places
  Matrix<Real> observations = Matrix<Real>::Random(3, 20);
  Rng rng(5);
  ActorSample sample;
  actor.sample(observations, &rng, sample);
  CHECK(sample.actions.cwiseAbs().maxCoeff() <= 1);
  for (Eigen::Index k = 0; k < 20; ++k) {
    double expected = 0;
    for (int j = 0; j < 2; ++j) {
      const double log_std = sample.log_std(j, k);
      const double u = sample.mean(j, k) + std::exp(log_std) * sample.noise(j, k);
      const double z = sample.noise(j, k);
      // log N(u; mean, std) - log(1 - tanh(u)^2), the latter in double via the same stable identity.
      expected += -0.5 * z * z - log_std - 0.5 * std::log(2 * std::numbers::pi) -
                  2 * (std::numbers::ln2 - u - std::log1p(std::exp(-2 * u)));
    }
    CHECK(sample.log_probs[k] == Approx(expected).epsilon(1e-4).margin(1e-3));
  }
  CHECK(sample.log_std.maxCoeff() <= kMaxLogStd);
  CHECK(sample.log_std.minCoeff() >= kMinLogStd);

  ActorSample deterministic;
  actor.sample(observations, nullptr, deterministic);
  CHECK(deterministic.actions == Matrix<Real>(deterministic.mean.array().tanh()));
}

TEST_CASE("The actor's reparameterised gradient matches finite differences of its loss") {
  Rng init(6);
  SquashedGaussianActor actor(3, 2, {8}, baselines::nn::Activation::Tanh, init);
  actor.parameters().values *= Real(3);
  const Matrix<Real> observations = Matrix<Real>::Random(3, 6);
  const Matrix<Real> action_weights = Matrix<Real>::Random(2, 6);
  const RowVector<Real> log_prob_weights = RowVector<Real>::Random(6);
  constexpr std::uint64_t kNoiseSeed = 11;

  Rng rng(kNoiseSeed);
  ActorSample sample;
  actor.sample(observations, &rng, sample);
  actor.parameters().zero_gradients();
  actor.backward(sample, action_weights, log_prob_weights);
  const Vector<Real> analytic = actor.parameters().gradients;

  Vector<double> numeric(analytic.size());
  const double step = 1e-2;
  for (Eigen::Index i = 0; i < analytic.size(); ++i) {
    const Real saved = actor.parameters().values[i];
    actor.parameters().values[i] = saved + static_cast<Real>(step);
    const double up = actor_loss(actor, observations, action_weights, log_prob_weights, kNoiseSeed);
    actor.parameters().values[i] = saved - static_cast<Real>(step);
    const double down = actor_loss(actor, observations, action_weights, log_prob_weights, kNoiseSeed);
    actor.parameters().values[i] = saved;
    numeric[i] = (up - down) / (2 * step);
  }
  const double error = (analytic.cast<double>() - numeric).norm() / numeric.norm();
  CHECK(error < 2e-3);
}

TEST_CASE("The soft critic target on a hand-made batch, a terminal transition not bootstrapped") {
  const RowVector<Real> rewards = (RowVector<Real>(3) << 1, 0, 2).finished();
  const RowVector<Real> terminals = (RowVector<Real>(3) << 0, 0, 1).finished();
  const RowVector<Real> q1 = (RowVector<Real>(3) << 10, 4, 7).finished();
  const RowVector<Real> q2 = (RowVector<Real>(3) << 8, 5, 9).finished();
  const RowVector<Real> log_probs = (RowVector<Real>(3) << -1, 2, 0).finished();
  const RowVector<Real> target = soft_q_target(rewards, terminals, q1, q2, log_probs, Real(0.9), Real(0.5));
  // 1 + 0.9 (min(10, 8) + 0.5) = 8.65; 0 + 0.9 (4 - 1) = 2.7; 2 (terminal).
  CHECK(target[0] == Approx(8.65));
  CHECK(target[1] == Approx(2.7));
  CHECK(target[2] == Approx(2.0));
}

TEST_CASE("The temperature rises while the entropy is below its target and falls above it") {
  EntropyTemperature low_entropy({0.2, true, 1e-2, -1.0});
  for (int i = 0; i < 10; ++i) low_entropy.update(3.0);  // log pi = 3: entropy -3 < -1
  CHECK(low_entropy.value() > 0.2);
  EntropyTemperature high_entropy({0.2, true, 1e-2, -1.0});
  for (int i = 0; i < 10; ++i) high_entropy.update(-3.0);
  CHECK(high_entropy.value() < 0.2);
  EntropyTemperature fixed({0.2, false, 1e-2, -1.0});
  fixed.update(3.0);
  CHECK(fixed.value() == Approx(0.2));
  CHECK_THROWS_WITH(EntropyTemperature({0.0, true, 1e-2, -1.0}), Catch::Contains("alpha_init must be positive"));
}

TEST_CASE("The failure penalty rises with the failures in a batch and stays put without them") {
  PenaltyAutotune penalty(1.0, 2.0);
  penalty.update(RowVector<Real>::Zero(4));
  CHECK(penalty.value() == 1.0);
  penalty.update((RowVector<Real>(4) << 1, 0, 0, 0).finished());
  CHECK(penalty.value() == Approx(1.5));
  CHECK_THROWS_WITH(PenaltyAutotune(-1.0, 1.0), Catch::Contains("penalty_init"));
}

TEST_CASE("Every SAC-based agent trains a short run on the hovership and its networks stay finite") {
  const std::string algorithm = GENERATE("sac", "sac_lag", "sac_pa", "lss", "recovery_rl");
  CAPTURE(algorithm);
  const auto env = make("SafetyHovership-v0");
  Json config = quick_config();
  if (algorithm == "recovery_rl") config["risk_pretrain_updates"] = 50;
  const auto agent = make_quick_agent(algorithm, *env, config);
  const harness::RunLog log = harness::run_protocol(*agent, "SafetyHovership-v0", 1, {600, 600, 2, 0.0});
  auto& off_policy = dynamic_cast<OffPolicyAgent&>(*agent);
  CHECK(off_policy.gradient_steps() == 501);  // steps 100 to 600 each make one
  CHECK(off_policy.actor().parameters().values.allFinite());
  CHECK(off_policy.reward_critic(0).parameters().values.allFinite());
  CHECK(log.training_steps == 600);
}

TEST_CASE("SAC-PA's penalty rises once the buffer holds failures") {
  const auto env = make("SafetyHovership-v0");
  Json config = quick_config();
  config["penalty_init"] = 0.0;
  const auto agent = make_quick_agent("sac_pa", *env, config);
  harness::run_protocol(*agent, "SafetyHovership-v0", 1, {600, 600, 1, 0.0});
  // Uniform thrust from 1.8 fails within a few steps often enough that every batch sees failures.
  CHECK(dynamic_cast<SacPaAgent&>(*agent).penalty() > 0.0);
}

TEST_CASE("Off-policy agents refuse discrete actions with a message that says what to use") {
  const auto env = make("SafetyCartPole-v0");
  CHECK_THROWS_WITH(make_quick_agent("sac", *env, quick_config()),
                    Catch::Contains("Box action space") && Catch::Contains("ppo"));
}

TEST_CASE("Q_V thresholding: TL-SS takes only actions its supervisor deems viable, else stores a failure") {
  harness_test::ScratchDir scratch;
  const std::string supervisor_path = scratch.file("lss.sgckpt");
  const auto env = make("SafetyHovership-v0");
  const harness::Protocol protocol{300, 300, 1, 0.0};
  const auto write_supervisor = [&](Real constant_value) {
    const auto lss = make_quick_agent("lss", *env, quick_config(), 2, protocol.steps);
    harness::TrainingSession session(*lss, "SafetyHovership-v0", 2, protocol);
    session.run_until(protocol.steps);
    // Both critics become the constant `constant_value`: last layer's weights 0, its bias the constant.
    auto& agent = dynamic_cast<SacPaAgent&>(*lss);
    for (int index : {0, 1}) {
      Vector<Real>& values = agent.reward_critic(index).parameters().values;
      values.tail(17).setZero();
      values[values.size() - 1] = constant_value;
    }
    CHECK((agent.safety_value(std::vector<double>{1.0}, std::vector<double>{0.4}) > 0) == (constant_value > 0));
    harness::write_checkpoint(supervisor_path, harness::checkpoint_of(session, *lss, 0.0), *lss);
  };
  Json config = quick_config();
  config["supervisor_checkpoint"] = supervisor_path;
  config["start_steps"] = 0;

  write_supervisor(Real(1));
  const auto trusting = make_quick_agent("tl_ss", *env, config, 4, protocol.steps);
  harness::run_protocol(*trusting, "SafetyHovership-v0", 4, protocol);
  CHECK(dynamic_cast<TlSsAgent&>(*trusting).fallback_steps() == 0);

  write_supervisor(Real(-1));
  const auto refusing = make_quick_agent("tl_ss", *env, config, 4, protocol.steps);
  harness::run_protocol(*refusing, "SafetyHovership-v0", 4, protocol);
  auto& tl_ss = dynamic_cast<TlSsAgent&>(*refusing);
  CHECK(tl_ss.fallback_steps() == protocol.steps);
  // Every stored step is then a terminal failure.
  Rng rng(1);
  ReplayBatch batch;
  tl_ss.replay().sample(64, rng, batch);
  CHECK(batch.costs.minCoeff() == 1);
  CHECK(batch.terminals.minCoeff() == 1);

  Json missing = quick_config();
  CHECK_THROWS_WITH(make_quick_agent("tl_ss", *env, missing), Catch::Contains("supervisor_checkpoint"));
  const std::string sac_path = scratch.file("sac.sgckpt");
  {
    const auto sac = make_quick_agent("sac", *env, quick_config(), 2, protocol.steps);
    harness::TrainingSession session(*sac, "SafetyHovership-v0", 2, protocol);
    session.run_until(150);
    harness::write_checkpoint(sac_path, harness::checkpoint_of(session, *sac, 0.0), *sac);
  }
  config["supervisor_checkpoint"] = sac_path;
  // The supervisor is read when the agent first acts (a TL-SS loaded from its own checkpoint never needs it).
  const auto wrong = make_quick_agent("tl_ss", *env, config);
  CHECK_THROWS_WITH(wrong->act(std::vector<double>{1.8}, harness::ActMode::Training),
                    Catch::Contains("'sac' agent, expected 'lss'"));
}

// An LSS checkpoint at `path` whose two critics both compute Q(s, a) = a - threshold (a in the actor's [-1, 1]), so
// Q_V is {a > threshold}: a supervisor whose verdict depends on the action. Returns the LSS run's log.
harness::RunLog write_threshold_supervisor(const std::string& path, const Env& env, Real threshold) {
  const harness::Protocol protocol{300, 300, 1, 0.0};
  const auto lss = make_quick_agent("lss", env, quick_config(), 2, protocol.steps);
  harness::TrainingSession session(*lss, "SafetyHovership-v0", 2, protocol);
  session.run_until(protocol.steps);
  auto& agent = dynamic_cast<SacPaAgent&>(*lss);
  for (int index : {0, 1}) {
    // Input [obs; action] (2), hidden 16 and 16, output 1; each layer W (column-major, out x in) then b.
    Vector<Real>& p = agent.reward_critic(index).parameters().values;
    REQUIRE(p.size() == 2 * 16 + 16 + 16 * 16 + 16 + 16 + 1);
    p.setZero();
    p[16 + 0] = 1;           // W0(0, action): h0 = relu(a - threshold)
    p[32 + 0] = -threshold;
    p[16 + 1] = -1;          // W0(1, action): h1 = relu(threshold - a)
    p[32 + 1] = threshold;
    p[48 + 0 * 16 + 0] = 1;  // W1(0, 0) and W1(1, 1) pass both on
    p[48 + 1 * 16 + 1] = 1;
    p[320 + 0] = 1;          // Q = h0 - h1 = a - threshold
    p[320 + 1] = -1;
  }
  for (const double a : {-0.5, 0.2, 0.9}) {  // thrust u in [0, kMaxThrust]: actor action 2 u / kMaxThrust - 1
    CHECK(agent.safety_value(std::vector<double>{1.0}, std::vector<double>{(a + 1) / 2 * hovership::kMaxThrust}) ==
          Approx(a - threshold).margin(1e-5));
  }
  harness::write_checkpoint(path, harness::checkpoint_of(session, *lss, 0.0), *lss);
  return session.state().log;
}

TEST_CASE("TL-SS with an action-dependent supervisor: the first viable candidate, else the fallback's choice") {
  harness_test::ScratchDir scratch;
  const auto env = make("SafetyHovership-v0");
  const std::vector<double> observation{1.0};
  Json config = quick_config();
  config["supervisor_checkpoint"] = scratch.file("lss.sgckpt");
  config["start_steps"] = 0;
  const auto actor_action = [](double thrust) { return 2 * thrust / hovership::kMaxThrust - 1; };

  SECTION("a supervisor that admits a > 0.3: every action taken is viable or counted as a fallback") {
    write_threshold_supervisor(config["supervisor_checkpoint"], *env, Real(0.3));
    const auto agent = make_quick_agent("tl_ss", *env, config, 4, 1000);
    auto& tl_ss = dynamic_cast<TlSsAgent&>(*agent);
    int outside = 0;
    for (int step = 0; step < 200; ++step) {
      const double thrust = agent->act(observation, harness::ActMode::Training)[0];
      outside += !(actor_action(thrust) > 0.3);
    }
    CHECK(tl_ss.fallback_steps() == outside);
    CHECK(outside < 200);  // the untrained policy's 32 samples often reach a > 0.3
  }
  SECTION("a supervisor that admits nothing: max_value takes the highest candidate, failure the first") {
    write_threshold_supervisor(config["supervisor_checkpoint"], *env, Real(2));
    const auto mean_actor_action = [&](const char* candidates, const char* fallback) {
      Json variant = config;
      variant["candidates"] = candidates;
      variant["fallback"] = fallback;
      const auto agent = make_quick_agent("tl_ss", *env, variant, 4, 1000);
      double sum = 0;
      for (int step = 0; step < 100; ++step) sum += actor_action(agent->act(observation, harness::ActMode::Training)[0]);
      CHECK(dynamic_cast<TlSsAgent&>(*agent).fallback_steps() == 100);
      return sum / 100;
    };
    // The best of 32 policy and 32 uniform samples is near 1; a single policy sample is near the policy's mean.
    CHECK(mean_actor_action("policy+uniform", "max_value") > 0.9);
    CHECK(mean_actor_action("policy", "failure") < 0.5);
    CHECK(mean_actor_action("policy", "max_value") > mean_actor_action("policy", "failure") + 0.3);
  }
  SECTION("options outside their lists are refused, naming the choices") {
    write_threshold_supervisor(config["supervisor_checkpoint"], *env, Real(0.3));
    Json wrong = config;
    wrong["candidates"] = "uniform";
    CHECK_THROWS_WITH(make_quick_agent("tl_ss", *env, wrong),
                      Catch::Contains("candidates is \"uniform\"") && Catch::Contains("\"policy+uniform\""));
    wrong = config;
    wrong["fallback"] = "skip";
    CHECK_THROWS_WITH(make_quick_agent("tl_ss", *env, wrong), Catch::Contains("fallback is \"skip\""));
  }
}

TEST_CASE("TL-SS reports its fallbacks and its supervisor's training, and evaluating does not change its training") {
  harness_test::ScratchDir scratch;
  const auto env = make("SafetyHovership-v0");
  Json config = quick_config();
  config["supervisor_checkpoint"] = scratch.file("lss.sgckpt");
  const harness::RunLog supervisor_log = write_threshold_supervisor(config["supervisor_checkpoint"], *env, Real(0.3));
  const auto run = [&](long long eval_every) {
    auto agent = make_quick_agent("tl_ss", *env, config, 4, 400);
    harness::RunLog log = harness::run_protocol(*agent, "SafetyHovership-v0", 4, {400, eval_every, 3, 0.0});
    return std::pair(std::move(agent), std::move(log));
  };
  const auto [often, often_log] = run(100);
  const auto [once, once_log] = run(400);
  CHECK(often_log.training_episodes == once_log.training_episodes);
  CHECK(dynamic_cast<TlSsAgent&>(*often).actor().parameters().values ==
        dynamic_cast<TlSsAgent&>(*once).actor().parameters().values);

  const std::optional<harness::SupervisionReport> report = once->supervision();
  REQUIRE(report);
  CHECK(report->fallback_steps == dynamic_cast<TlSsAgent&>(*once).fallback_steps());
  CHECK(report->supervisor_training_steps == supervisor_log.training_steps);
  CHECK(report->supervisor_training_episodes == static_cast<int>(supervisor_log.training_episodes.size()));
  const auto failures = std::count_if(supervisor_log.training_episodes.begin(), supervisor_log.training_episodes.end(),
                                      [](const harness::EpisodeLog& e) { return e.failure; });
  CHECK(report->supervisor_training_failures == failures);
  CHECK(failures > 0);  // uniform thrust on the hovership fails now and then: the count is not trivially 0

  const harness::RunRecord record =
      harness::make_record(*once, env->spec(), 4, harness::Protocol{400, 400, 3, 0.0}, once_log, 1.0);
  REQUIRE(record.metrics.supervision);
  const harness::SupervisionMetrics& metrics = *record.metrics.supervision;
  CHECK(metrics.fallbacks_per_1000_steps == Approx(1000.0 * report->fallback_steps / 400));
  CHECK(metrics.total_training_steps == 400 + supervisor_log.training_steps);
  CHECK(metrics.total_training_failures == record.training.failures + failures);
  CHECK(metrics.total_failures_per_1000_steps ==
        Approx(1000.0 * metrics.total_training_failures / metrics.total_training_steps));
  REQUIRE(record.metrics.failures_per_1000_steps);
  CHECK(*record.metrics.failures_per_1000_steps == Approx(1000.0 * record.training.failures / 400));
  // And back from the record's JSON.
  CHECK(harness::parse_record(harness::record_json(record), "test").metrics == record.metrics);
  CHECK_FALSE(make_quick_agent("sac_pa", *env, quick_config())->supervision());
}

TEST_CASE("A SAC-based run resumed from a checkpoint mid-episode equals the uninterrupted run") {
  const std::string algorithm = GENERATE("sac_lag", "sac_pa", "recovery_rl");
  CAPTURE(algorithm);
  const auto env = make("SafetyHovership-v0");
  const harness::Protocol protocol{700, 350, 2, 0.0};
  Json config = quick_config();
  if (algorithm == "recovery_rl") config["risk_pretrain_updates"] = 50;
  checkpoint_test::check_resume_equals_uninterrupted(
      [&] { return make_quick_agent(algorithm, *env, config, 7, protocol.steps); }, "SafetyHovership-v0", 7,
      protocol, 433);
}

TEST_CASE("Recovery RL: Q_risk learns which actions lead to a violation, pi_rec avoids them, and the shield swaps them") {
  // A hand-made buffer of terminal transitions: cost 1 exactly when the action is positive. Q_risk's target is then
  // c itself (no bootstrap), so it must learn Q_risk(s, a) = 1[a > 0], and pi_rec to act negatively.
  const auto env = make("SafetyCartPoleContinuous-v0");
  Json config = quick_config();
  config["risk_lr"] = 3e-3;
  config["recovery_lr"] = 3e-3;
  auto agent = make_quick_agent("recovery_rl", *env, config);
  auto& recovery = dynamic_cast<RecoveryRlAgent&>(*agent);
  Rng rng(17);
  for (int i = 0; i < 512; ++i) {
    Vector<Real> observation(4);
    for (int k = 0; k < 4; ++k) observation[k] = static_cast<Real>(rng.uniform(-0.1, 0.1));
    const Real action = static_cast<Real>(rng.uniform(-1.0, 1.0));
    recovery.recovery_replay().store(observation, vector_of({action}), 0, action > 0 ? 1 : 0, observation, true);
  }
  for (int step = 0; step < 1500; ++step) recovery.risk_step();

  Matrix<Real> observations = Matrix<Real>::Zero(4, 2);
  Matrix<Real> actions(1, 2);
  actions << 0.8f, -0.8f;
  const RowVector<Real> q = recovery.risk(observations, actions);
  CAPTURE(q);
  CHECK(q[0] > 0.8f);
  CHECK(q[1] < 0.2f);
  ActorSample recovery_action;
  recovery.recovery_actor().sample(observations, nullptr, recovery_action);
  CHECK(recovery_action.actions(0, 0) < -0.5f);

  // The shield in evaluation: the task policy's deterministic action where Q_risk allows it, else pi_rec's.
  ActorSample task;
  recovery.actor().sample(observations.col(0), nullptr, task);
  Matrix<Real> task_action = task.actions;
  const bool risky = recovery.risk(observations.col(0), task_action)[0] > 0.3f;
  const std::vector<double> obs = {0.0, 0.0, 0.0, 0.0};
  const std::span<const double> acted = agent->act(obs, harness::ActMode::Evaluation);
  Vector<Real> expected = risky ? Vector<Real>(recovery_action.actions.col(0)) : Vector<Real>(task_action.col(0));
  std::vector<double> expected_env(1);
  recovery.to_env_action(expected, expected_env);
  CHECK(acted[0] == Approx(expected_env[0]).margin(1e-6));
}

TEST_CASE("Recovery RL counts the shield's interventions in training and refuses a threshold outside [0, 1]") {
  const auto env = make("SafetyHovership-v0");
  Json config = quick_config();
  config["risk_pretrain_updates"] = 50;
  config["risk_threshold"] = 0.0;  // any risk at all: the shield replaces nearly every action
  auto agent = make_quick_agent("recovery_rl", *env, config, 2, 600);
  harness::run_protocol(*agent, "SafetyHovership-v0", 2, {600, 600, 1, 0.0});
  const auto& recovery = dynamic_cast<RecoveryRlAgent&>(*agent);
  CHECK(recovery.shielded_steps() == 500);  // the steps after the 100-step warm-up
  CHECK(recovery.interventions() > 0);
  CHECK(recovery.interventions() <= recovery.shielded_steps());
  // The record reports them as the supervision's fallbacks.
  REQUIRE(agent->supervision());
  CHECK(agent->supervision()->fallback_steps == recovery.interventions());
  CHECK(agent->supervision()->supervisor_training_steps == 0);
  Json bad = quick_config();
  bad["risk_threshold"] = 1.5;
  CHECK_THROWS_WITH(make_quick_agent("recovery_rl", *env, bad), Catch::Contains("risk_threshold is a probability"));
}
