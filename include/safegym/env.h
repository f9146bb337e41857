// Env: one constrained-MDP environment. Every step returns a reward and, separately, a safety cost.
//
// The public reset()/step() implement the rules every env shares (seeding, validation of actions,
// clipping, the time limit, the episode state machine, physics-error handling); a task implements only
// reset_state() and advance(), writing its observation and info scalars in place.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <safegym/env_spec.h>
#include <safegym/info.h>
#include <safegym/rng.h>
#include <safegym/space.h>

namespace safegym {

class VectorEnv;

// A named slice of the flat observation vector, e.g. {"accelerometer", 0, 3}.
struct ObsSlice {
  std::string name;
  std::size_t offset = 0;
  std::size_t size = 0;
};

// The result of reset(). The span points into the env's buffers and stays valid until the next
// reset() or step() of that env.
struct Reset {
  std::span<const double> obs;
  Info info;
};

// The result of step(), Safety-Gymnasium's 6-tuple: terminated = the MDP reached a terminal state,
// truncated = the time limit (or a physics error) ended the episode.
struct Step {
  std::span<const double> obs;
  double reward = 0.0;
  double cost = 0.0;
  bool terminated = false;
  bool truncated = false;
  Info info;
};

class Env {
 public:
  // What a task declares about itself when it is constructed.
  struct Interface {
    Space observation_space;
    Space action_space;
    std::vector<ObsSlice> observation_layout;  // must tile the observation exactly
    std::vector<std::string> info_names;       // without `physics_error`, which every env adds
  };

  virtual ~Env() = default;
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  const EnvSpec& spec() const { return spec_; }
  const std::string& id() const { return spec_.id; }
  const Space& observation_space() const { return observation_space_; }
  const Space& action_space() const { return action_space_; }
  std::span<const ObsSlice> observation_layout() const { return observation_layout_; }
  // The names of the info scalars, in the order of Info::values(). The last one is `physics_error`.
  const std::vector<std::string>& info_names() const { return info_names_; }

  // Start an episode. reset(seed) re-seeds the env's generator; reset() continues its stream (an env
  // never seeded starts from a nondeterministic seed, as in Gymnasium).
  Reset reset();
  Reset reset(std::uint64_t seed);

  // Advance one step. Throws std::invalid_argument for a malformed action (wrong length, NaN or inf,
  // a discrete index that is out of range or not an integer) and std::logic_error for a step before
  // the first reset or after the episode ended; a rejected call changes nothing. Continuous actions
  // outside the action box are clipped to it.
  Step step(std::span<const double> action);
  Step step(std::initializer_list<double> action) { return step(std::span<const double>(action.begin(), action.size())); }

  // Throws exactly as step() would for a malformed action, without stepping (nothing changes).
  void check_action(std::span<const double> action) const;

  // Benchmark hook: advance only the simulation the task runs in one env step (MuJoCo: substeps x mj_step
  // + mj_forward; analytic tasks: their integrator), with no validation, observation, reward or cost.
  // The benchmarks divide env.step time by this to measure the env's own overhead. Returns false when
  // the env has no separable physics. Leaves the env in an unspecified state: reset() afterwards.
  virtual bool step_physics_only(std::span<const double> action) {
    (void)action;
    return false;
  }

  // Steps taken in the current episode.
  int elapsed_steps() const { return elapsed_steps_; }
  // True before the first reset and after an episode ended.
  bool needs_reset() const { return status_ != Status::Running; }

 protected:
  // What one task transition produced; the observation and info were written in place.
  struct Transition {
    double reward = 0.0;
    double cost = 0.0;
    bool terminated = false;
    bool physics_error = false;  // the simulation failed; the episode is truncated
  };

  Env(EnvSpec spec, Interface interface);

  // Draw an initial state from `rng` and write the first observation. `info` is zeroed beforehand.
  virtual void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) = 0;
  // Apply a validated action (continuous ones already clipped to the box). `info` is zeroed beforehand.
  virtual Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) = 0;

  // The env's generator, for randomness during an episode (e.g. re-spawned goals).
  Rng& rng() { return rng_; }
  // Inside advance(): the action as the caller gave it, before clipping (a task whose reference penalises the raw
  // action, as Gymnasium's MuJoCo control costs do, reads it here). Empty outside advance().
  std::span<const double> unclipped_action() const { return unclipped_action_; }
  // Index of a declared info scalar (throws std::out_of_range naming the valid ones).
  std::size_t info_index(const std::string& name) const;

 private:
  // VectorEnv (its implementation, core/vector_env_impl.h) binds each env's output to its rows of the batch buffers and
  // steps actions it has checked.
  friend class VectorEnvImpl;
  enum class Status { NotStarted, Running, Terminated, Truncated };

  // Write observations and info from now on into `obs` and `info` (flat_size(observation_space()) and
  // info_names().size() doubles, owned by the caller and alive as long as the env), starting from the
  // current values. The env's own buffers are the default.
  void bind_output(std::span<double> obs, std::span<double> info);
  // step() of an action that check_action() accepted; the episode must be running.
  Step step_checked(std::span<const double> action);

  Reset start_episode();
  // The action step() applies: continuous actions clipped into `clipped_action_` if needed.
  std::span<const double> clipped(std::span<const double> action);
  // Replace non-finite observation entries so a blown-up simulation never leaks NaN; true if any was.
  bool sanitize_observation();

  EnvSpec spec_;
  Space observation_space_;
  Space action_space_;
  std::vector<ObsSlice> observation_layout_;
  std::vector<std::string> info_names_;
  std::size_t physics_error_index_;

  std::vector<double> own_obs_;
  std::vector<double> own_info_;
  std::span<double> obs_;   // where observations are written: own_obs_ or a bound slice
  std::span<double> info_;  // where info scalars are written: own_info_ or a bound slice
  std::vector<double> clipped_action_;
  std::span<const double> unclipped_action_;
  Rng rng_;
  Status status_ = Status::NotStarted;
  int elapsed_steps_ = 0;
};

}  // namespace safegym
