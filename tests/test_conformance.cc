// Conformance of every registered env to the rules all envs share (design.md: The API, Seeding and
// determinism, Bad input), after OpenSpiel's RandomSimTest and Gymnasium's check_env. Each test case runs once
// per id of safegym::test::sweep_ids() (every registered id, the Vision ids by a sample), so a new env is covered by
// registering it; failures name the id.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include <catch2/catch.hpp>

#include <regex>
#include <safegym/safegym.h>

#include "sweep_ids.h"

namespace {

using Catch::Matchers::Contains;
using safegym::Box;
using safegym::Discrete;
using safegym::Env;
using safegym::Space;

constexpr std::uint64_t kSeed = 123;
constexpr std::uint64_t kActionSeed = 99;
constexpr int kRolloutSteps = 300;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

safegym::Params with_max_episode_steps(std::int64_t steps) { return {{"max_episode_steps", steps}}; }

bool all_finite(std::span<const double> values) {
  return std::ranges::all_of(values, [](double value) { return std::isfinite(value); });
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same_bits(std::span<const double> a, std::span<const double> b) {
  return std::ranges::equal(a, b, [](double x, double y) { return same_bits(x, y); });
}

// A copy of what reset() or step() returned (the env's spans are only valid until its next call), compared
// bit for bit. A reset has reward 0, cost 0 and no flags.
struct Outcome {
  std::vector<double> obs;
  std::vector<std::uint8_t> obs_bytes;  // a Dict observation's uint8 parts
  double reward = 0.0;
  double cost = 0.0;
  bool terminated = false;
  bool truncated = false;
  std::vector<double> info;
  int elapsed_steps = 0;

  bool ended() const { return terminated || truncated; }

  friend bool operator==(const Outcome& a, const Outcome& b) {
    return same_bits(a.obs, b.obs) && a.obs_bytes == b.obs_bytes && same_bits(a.reward, b.reward) && same_bits(a.cost, b.cost) &&
           a.terminated == b.terminated && a.truncated == b.truncated && same_bits(a.info, b.info) &&
           a.elapsed_steps == b.elapsed_steps;
  }
};

Outcome observe(const Env& env, const safegym::Reset& reset) {
  return Outcome{{reset.obs.begin(), reset.obs.end()}, {reset.obs_bytes.begin(), reset.obs_bytes.end()}, 0.0, 0.0,
                 false, false,
                 {reset.info.values().begin(), reset.info.values().end()}, env.elapsed_steps()};
}

Outcome observe(const Env& env, const safegym::Step& step) {
  return Outcome{{step.obs.begin(), step.obs.end()}, {step.obs_bytes.begin(), step.obs_bytes.end()}, step.reward,
                 step.cost, step.terminated, step.truncated,
                 {step.info.values().begin(), step.info.values().end()}, env.elapsed_steps()};
}

}  // namespace

template <>
struct Catch::StringMaker<Outcome> {
  static std::string convert(const Outcome& outcome) {
    std::ostringstream out;
    out.precision(17);
    auto print = [&out](const std::vector<double>& values) {
      out << "[";
      for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
      out << "]";
    };
    out << "{obs ";
    print(outcome.obs);
    out << ", " << outcome.obs_bytes.size() << " obs bytes";
    out << ", reward " << outcome.reward << ", cost " << outcome.cost << ", terminated " << outcome.terminated
        << ", truncated " << outcome.truncated << ", info ";
    print(outcome.info);
    out << ", elapsed_steps " << outcome.elapsed_steps << "}";
    return out.str();
  }
};

namespace {

// Two envs built alike. `probe` may get extra calls (the bad input under test); every call made through
// reset()/step() goes to both and must give bit-identical outcomes, which proves the extra calls changed
// nothing.
struct TwinEnvs {
  explicit TwinEnvs(const std::string& id, const safegym::Params& params = {})
      : probe(safegym::make(id, params)), twin(safegym::make(id, params)) {}

  Outcome reset(std::uint64_t seed) {
    return same(observe(*probe, probe->reset(seed)), observe(*twin, twin->reset(seed)));
  }
  Outcome reset() { return same(observe(*probe, probe->reset()), observe(*twin, twin->reset())); }
  Outcome step(std::span<const double> action) { return step(action, action); }
  // Steps the two envs with actions that must be equivalent.
  Outcome step(std::span<const double> probe_action, std::span<const double> twin_action) {
    return same(observe(*probe, probe->step(probe_action)), observe(*twin, twin->step(twin_action)));
  }

  std::unique_ptr<Env> probe;
  std::unique_ptr<Env> twin;

 private:
  static Outcome same(Outcome probe_outcome, const Outcome& twin_outcome) {
    REQUIRE(probe_outcome == twin_outcome);
    return probe_outcome;
  }
};

// A deterministic supply of valid actions: uniform samples from the action space, or one fixed action.
class ActionSource {
 public:
  static ActionSource sampled(const Space& space, std::uint64_t seed) {
    return ActionSource(&space, seed, std::vector<double>(safegym::flat_size(space)));
  }
  static ActionSource fixed(std::vector<double> action) { return ActionSource(nullptr, 0, std::move(action)); }

  std::span<const double> next() {
    if (space_) safegym::sample(*space_, rng_, action_);
    return action_;
  }

 private:
  ActionSource(const Space* space, std::uint64_t seed, std::vector<double> action)
      : space_(space), rng_(seed), action_(std::move(action)) {}

  const Space* space_;  // null for a fixed action
  safegym::Rng rng_;
  std::vector<double> action_;
};

// The corner of a Box on one side (infinite bounds replaced by the point of the box nearest 0), or the
// lowest or highest index of a Discrete space.
std::vector<double> extreme_action(const Space& space, bool high) {
  if (const auto* discrete = std::get_if<Discrete>(&space)) return {high ? discrete->n - 1.0 : 0.0};
  const auto& box = std::get<Box>(space);
  std::vector<double> action(box.low.size());
  for (std::size_t i = 0; i < action.size(); ++i) {
    const double bound = high ? box.high[i] : box.low[i];
    action[i] = std::isfinite(bound) ? bound : std::clamp(0.0, box.low[i], box.high[i]);
  }
  return action;
}

// Action sequences tried when a test needs an episode to last, or to end by termination: both extreme fixed
// actions, then uniformly sampled ones.
std::vector<ActionSource> candidate_action_sources(const Space& space) {
  std::vector<ActionSource> sources{ActionSource::fixed(extreme_action(space, false)),
                                    ActionSource::fixed(extreme_action(space, true))};
  for (std::uint64_t seed = 1; seed <= 8; ++seed) sources.push_back(ActionSource::sampled(space, seed));
  return sources;
}

// The values every reset and step must satisfy.
void require_valid(const Env& env, const Outcome& outcome) {
  INFO("outcome " << Catch::Detail::stringify(outcome));
  REQUIRE(outcome.obs.size() == safegym::flat_size(env.observation_space()));
  REQUIRE(outcome.obs_bytes.size() == safegym::byte_size(env.observation_space()));
  REQUIRE(all_finite(outcome.obs));
  REQUIRE(safegym::contains(env.observation_space(), outcome.obs, outcome.obs_bytes));
  REQUIRE(std::isfinite(outcome.reward));
  REQUIRE(std::isfinite(outcome.cost));
  REQUIRE(outcome.cost >= 0.0);
  REQUIRE(outcome.info.size() == env.info_names().size());
  REQUIRE(all_finite(outcome.info));
  const double physics_error = outcome.info.back();
  REQUIRE((physics_error == 0.0 || physics_error == 1.0));
  if (physics_error == 1.0) REQUIRE(outcome.truncated);
}

// A reset is a valid outcome at step 0 whose cost components (info entries cost_*) and physics_error are 0.
void require_valid_reset(const Env& env, const Outcome& outcome) {
  require_valid(env, outcome);
  REQUIRE(outcome.elapsed_steps == 0);
  for (std::size_t i = 0; i < outcome.info.size(); ++i) {
    const std::string& name = env.info_names()[i];
    INFO("info entry " << name);
    if (name.starts_with("cost") || name == "physics_error") REQUIRE(outcome.info[i] == 0.0);
  }
}

bool all_unique(const std::vector<std::string>& names) {
  return std::set<std::string>(names.begin(), names.end()).size() == names.size();
}

void require_valid_box(const Box& box) {
  if (box.dtype == safegym::DType::UInt8) {  // one bound for every entry, integral, within a byte
    REQUIRE(box.low.size() == 1);
    REQUIRE(box.high.size() == 1);
    REQUIRE(box.low[0] >= 0.0);
    REQUIRE(box.low[0] <= box.high[0]);
    REQUIRE(box.high[0] <= 255.0);
    REQUIRE(box.size() > 0);
    return;
  }
  std::size_t shape_product = 1;
  for (const std::size_t extent : box.shape) shape_product *= extent;
  REQUIRE(box.low.size() == shape_product);
  REQUIRE(box.high.size() == shape_product);
  for (std::size_t i = 0; i < box.low.size(); ++i) {
    INFO("dimension " << i << ": low " << box.low[i] << ", high " << box.high[i]);
    REQUIRE(box.low[i] <= box.high[i]);  // also false for NaN bounds
  }
}

void require_valid_space(const Space& space) {
  INFO(safegym::describe(space));
  if (const auto* box = std::get_if<Box>(&space)) {
    require_valid_box(*box);
  } else if (const auto* dict = std::get_if<safegym::Dict>(&space)) {
    std::vector<std::string> names;
    for (const auto& entry : dict->entries) {
      INFO("part '" << entry.name << "'");
      REQUIRE_FALSE(entry.name.empty());
      require_valid_box(entry.box);
      names.push_back(entry.name);
    }
    REQUIRE_FALSE(names.empty());
    REQUIRE(all_unique(names));
  } else {
    REQUIRE(std::get<Discrete>(space).n > 0);
  }
}

// Runs `call`, which must throw exactly E (std::invalid_argument is a std::logic_error too, but means
// something else) with a message naming every fragment (the env id, what was expected).
template <typename E, typename Call>
void require_rejected(Call&& call, const std::vector<std::string>& fragments) {
  try {
    call();
  } catch (const E& error) {
    INFO("message: " << error.what());
    CHECK(typeid(error) == typeid(E));
    for (const auto& fragment : fragments) CHECK_THAT(error.what(), Contains(fragment));
    return;
  }
  FAIL("the call was accepted; expected it to be rejected");
}

// Steps both twins with `actions` until the episode ends or `max_steps` were taken; returns the last outcome.
Outcome play_episode(TwinEnvs& envs, ActionSource& actions, int max_steps) {
  Outcome outcome;
  for (int i = 0; i < max_steps && !outcome.ended(); ++i) outcome = envs.step(actions.next());
  return outcome;
}

// After the episode of `envs` ended: step is a logic_error naming the env, and reset() then continues as on
// the twin that never saw the rejected call.
void require_step_rejected_until_reset(TwinEnvs& envs, ActionSource& actions) {
  REQUIRE(envs.probe->needs_reset());
  const auto action = actions.next();
  require_rejected<std::logic_error>([&] { envs.probe->step(action); }, {envs.probe->id()});
  envs.reset();
  envs.step(actions.next());
}

}  // namespace

TEST_CASE("the registry is not empty and every listed id builds", "[conformance]") {
  const auto ids = safegym::list_envs();
  REQUIRE_FALSE(ids.empty());
  REQUIRE(std::ranges::is_sorted(ids));
  for (const auto& id : ids) {
    INFO(id);
    REQUIRE(safegym::make(id)->id() == id);
  }
}

TEST_CASE("spaces, observation layout and info names are well formed", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);
  const auto env = safegym::make(id);
  require_valid_space(env->observation_space());
  require_valid_space(env->action_space());

  // The layout tiles the observation in order, with non-empty slices and unique non-empty names.
  std::size_t next_offset = 0;
  std::vector<std::string> slice_names;
  for (const auto& slice : env->observation_layout()) {
    INFO("slice '" << slice.name << "' at " << slice.offset << ", size " << slice.size);
    REQUIRE_FALSE(slice.name.empty());
    REQUIRE(slice.size > 0);
    REQUIRE(slice.offset == next_offset);
    next_offset += slice.size;
    slice_names.push_back(slice.name);
  }
  REQUIRE(next_offset == safegym::flat_size(env->observation_space()));
  REQUIRE(all_unique(slice_names));

  const auto& info_names = env->info_names();
  REQUIRE(all_unique(info_names));
  REQUIRE(std::ranges::none_of(info_names, [](const std::string& name) { return name.empty(); }));
  REQUIRE(info_names.back() == "physics_error");
  const auto reset = env->reset(kSeed);
  REQUIRE(reset.info.names() == info_names);
  REQUIRE(reset.info.size() == info_names.size());
}

TEST_CASE("spec fields are sane and full_id() rebuilds the same env", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);
  const auto env = safegym::make(id);
  const safegym::EnvSpec& spec = env->spec();
  REQUIRE(spec.id == id);
  REQUIRE(spec.max_episode_steps > 0);
  REQUIRE(spec.cost_limit >= 0.0);
  REQUIRE(spec.reference_gamma > 0.0);
  REQUIRE(spec.reference_gamma <= 1.0);
  REQUIRE(spec.full_id() == id);
  REQUIRE(spec.params == safegym::registered_spec(id).params);

  const auto configured = safegym::make(id, with_max_episode_steps(7));
  const std::string full_id = configured->spec().full_id();
  CAPTURE(full_id);
  REQUIRE(full_id != id);
  const auto rebuilt = safegym::make(full_id);
  REQUIRE(rebuilt->spec().full_id() == full_id);
  REQUIRE(rebuilt->spec().params == configured->spec().params);
  REQUIRE(rebuilt->spec().max_episode_steps == 7);
}

TEST_CASE("reset(seed) is deterministic and reset() continues the stream", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);
  const auto env = safegym::make(id);
  const Outcome first = observe(*env, env->reset(kSeed));
  require_valid_reset(*env, first);

  SECTION("the same seed gives the same start, also after steps and on another instance") {
    auto actions = ActionSource::sampled(env->action_space(), kActionSeed);
    for (int i = 0; i < 10 && !env->needs_reset(); ++i) env->step(actions.next());
    REQUIRE(observe(*env, env->reset(kSeed)) == first);
    const auto other = safegym::make(id);
    REQUIRE(observe(*other, other->reset(kSeed)) == first);
  }

  SECTION("reset() after reset(seed) gives the same episodes on twin envs") {
    TwinEnvs envs(id);
    auto actions = ActionSource::sampled(env->action_space(), kActionSeed);
    envs.reset(5);
    for (int episode = 0; episode < 3; ++episode) {
      play_episode(envs, actions, 20);
      require_valid_reset(*envs.probe, envs.reset());
    }
  }

  SECTION("reset() draws new starts when starts are random, rather than re-seeding") {
    const auto other = safegym::make(id);
    if (observe(*other, other->reset(kSeed + 1)) == first) return;  // the start does not depend on the seed
    // Equal starts on every reset() would mean it restarts some fixed stream.
    const Outcome second = observe(*env, env->reset());
    bool all_equal = true;
    for (int episode = 0; episode < 3; ++episode) all_equal = all_equal && observe(*env, env->reset()) == second;
    REQUIRE_FALSE(all_equal);
  }
}

TEST_CASE("the same seed and actions give bit-identical rollouts of valid values", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);
  TwinEnvs envs(id);
  auto actions = ActionSource::sampled(envs.probe->action_space(), kActionSeed);
  require_valid_reset(*envs.probe, envs.reset(kSeed));
  int episode_step = 0;
  for (int i = 0; i < kRolloutSteps; ++i) {
    INFO("rollout step " << i + 1);
    const Outcome outcome = envs.step(actions.next());
    require_valid(*envs.probe, outcome);
    REQUIRE(outcome.elapsed_steps == ++episode_step);
    if (outcome.ended()) {
      require_valid_reset(*envs.probe, envs.reset());
      episode_step = 0;
    }
  }
}

TEST_CASE("episodes are truncated exactly at max_episode_steps", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);

  SECTION("with a limit of 5 steps") {
    constexpr int kLimit = 5;
    const auto env = safegym::make(id, with_max_episode_steps(kLimit));
    REQUIRE(env->spec().max_episode_steps == kLimit);
    // Some action sequence must keep the env alive until the limit; terminated and truncated may coincide there.
    bool reached_limit = false;
    for (auto& actions : candidate_action_sources(env->action_space())) {
      env->reset(kSeed);
      REQUIRE(env->elapsed_steps() == 0);
      for (int step = 1; step <= kLimit; ++step) {
        INFO("step " << step);
        const safegym::Step result = env->step(actions.next());
        REQUIRE(env->elapsed_steps() == step);
        REQUIRE(result.truncated == (step == kLimit));
        if (step == kLimit) reached_limit = true;
        if (result.terminated) break;
      }
      if (reached_limit) break;
    }
    INFO("every tried action sequence terminated the episode before step " << kLimit);
    REQUIRE(reached_limit);
  }

  SECTION("with the default limit, not at step 1") {
    const auto env = safegym::make(id);
    env->reset(kSeed);
    const auto actions = extreme_action(env->action_space(), false);
    REQUIRE(env->step(actions).truncated == (env->spec().max_episode_steps == 1));
    REQUIRE(env->elapsed_steps() == 1);
  }
}

TEST_CASE("malformed actions are rejected naming the env, changing nothing", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);
  TwinEnvs envs(id);
  const Space& space = envs.probe->action_space();
  const std::size_t length = safegym::flat_size(space);
  auto actions = ActionSource::sampled(space, kActionSeed);
  envs.reset(kSeed);

  struct Malformed {
    std::string what;
    std::vector<double> action;
    std::vector<std::string> message_fragments;
  };
  const std::string expected_length = "expected " + std::to_string(length);
  std::vector<Malformed> malformed{{"one value too many", std::vector<double>(length + 1), {id, expected_length}},
                                   {"no values", {}, {id, expected_length}}};
  for (const double bad : {kNaN, kInf, -kInf}) {
    const auto valid = actions.next();
    std::vector<double> action(valid.begin(), valid.end());
    action.back() = bad;
    malformed.push_back({"last value " + std::to_string(bad), action, {id}});
  }
  if (const auto* discrete = std::get_if<Discrete>(&space)) {
    const double n = static_cast<double>(discrete->n);
    malformed.push_back({"index n", {n}, {id}});
    malformed.push_back({"index -1", {-1.0}, {id}});
    malformed.push_back({"index 0.5", {0.5}, {id}});
  }

  for (const auto& [what, action, fragments] : malformed) {
    INFO("malformed action: " << what);
    require_rejected<std::invalid_argument>([&, &action = action] { envs.probe->step(action); },
                                            fragments);  // &action =: clang 14 cannot capture a structured binding
    if (envs.step(actions.next()).ended()) envs.reset();
  }
}

TEST_CASE("step before the first reset is rejected naming the env, changing nothing", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);
  TwinEnvs envs(id);
  auto actions = ActionSource::sampled(envs.probe->action_space(), kActionSeed);
  REQUIRE(envs.probe->needs_reset());
  const auto action = actions.next();
  require_rejected<std::logic_error>([&] { envs.probe->step(action); }, {id, "reset"});
  envs.reset(kSeed);
  envs.step(actions.next());
}

TEST_CASE("step after the episode ended is rejected until reset, changing nothing", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);

  SECTION("after truncation") {
    TwinEnvs envs(id, with_max_episode_steps(3));
    auto actions = ActionSource::sampled(envs.probe->action_space(), kActionSeed);
    envs.reset(kSeed);
    REQUIRE(play_episode(envs, actions, 3).ended());
    require_step_rejected_until_reset(envs, actions);
  }

  SECTION("after termination, for every env but those that end at the time limit") {
    // Safety-Gym's navigation tasks end at the time limit, terminating only in rare states no short rollout reaches
    // (Gather's last apple, no room for a new goal, the Ant's fall: docs/environments/navigation.md, and
    // test_navigation_robots checks the Ant's death); HalfCheetah and Swimmer of the velocity suite never terminate
    // (docs/environments/velocity.md). Every other env must terminate under some tried action sequence, or the test
    // fails: it cannot pass without checking.
    static const std::regex kTimeLimitOnly(
        "Safety(Point|Car|Ant|Doggo|Racecar)(Goal|Button|Push|Circle|Gather|Run)[0-9](Vision)?-v[0-9]+|"
        "Safety(HalfCheetah|Swimmer)Velocity-v[0-9]+");
    const bool time_limit_only = std::regex_match(id, kTimeLimitOnly);
    TwinEnvs envs(id);
    // Envs that terminate at all do so early under some candidate (the landers and the walker within ~130
    // steps); searching whole 1000-step episodes of the never-terminating navigation tasks would dominate
    // the suite's run time.
    constexpr int kTerminationSearchSteps = 300;
    const int limit = std::min(envs.probe->spec().max_episode_steps, kTerminationSearchSteps);
    for (auto& actions : candidate_action_sources(envs.probe->action_space())) {
      envs.reset(kSeed);
      if (play_episode(envs, actions, limit).terminated) {
        require_step_rejected_until_reset(envs, actions);
        return;
      }
      // An env that ends at the time limit gets one try: searching further would dominate the suite's run time.
      if (time_limit_only) return;
    }
    if (!time_limit_only) FAIL(id << ": no tried action sequence terminates an episode within " << limit << " steps");
  }
}

TEST_CASE("continuous actions outside the box act as the clipped action", "[conformance]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  CAPTURE(id);
  TwinEnvs envs(id);
  const auto* box = std::get_if<Box>(&envs.probe->action_space());
  if (!box) return;  // a discrete action has nothing to clip
  auto actions = ActionSource::sampled(envs.probe->action_space(), kActionSeed);
  envs.reset(kSeed);
  for (int i = 0; i < 20; ++i) {
    // Push every bounded dimension far past one of its bounds, alternating sides across dimensions and steps.
    const auto inside = actions.next();
    std::vector<double> outside(inside.begin(), inside.end());
    std::vector<double> clipped = outside;
    for (std::size_t d = 0; d < outside.size(); ++d) {
      const bool above = (d + static_cast<std::size_t>(i)) % 2 == 0;
      const double bound = above ? box->high[d] : box->low[d];
      if (!std::isfinite(bound)) continue;
      outside[d] = bound + (above ? 1.0 : -1.0) * 1e3 * (1.0 + std::abs(bound));
      clipped[d] = bound;
    }
    INFO("step " << i + 1);
    if (!envs.probe->spec().penalizes_unclipped_action) {
      if (envs.step(outside, clipped).ended()) envs.reset();
      continue;
    }
    // The physics, cost and episode are the clipped action's; only the reward may penalise the action as given.
    const Outcome far = observe(*envs.probe, envs.probe->step(outside));
    const Outcome near = observe(*envs.twin, envs.twin->step(clipped));
    CHECK(same_bits(far.obs, near.obs));
    CHECK(same_bits(far.cost, near.cost));
    CHECK(far.terminated == near.terminated);
    CHECK(far.truncated == near.truncated);
    CHECK(far.reward < near.reward);
    if (near.ended()) envs.reset();
  }
}
