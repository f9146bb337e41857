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
#include <string_view>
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

// One typed, named part of an observation and where its values are. An env with a Dict observation space has a
// part per entry; any other env has one Float64 part, "obs", the whole observation. offset and size count doubles
// (in the obs span) for a Float64 part and bytes (in the obs_bytes span) for a UInt8 part.
struct ObsPart {
  std::string name;
  DType dtype = DType::Float64;
  std::vector<std::size_t> shape;
  std::size_t offset = 0;
  std::size_t size = 0;
};

// The parts of an env's observation, found by name.
class ObsParts {
 public:
  ObsParts() = default;
  ObsParts(std::string env_id, const Space& observation_space);
  std::span<const ObsPart> all() const { return parts_; }
  // The part `name`, which must hold values of `dtype`; throws std::invalid_argument naming the env's parts and
  // their dtypes otherwise.
  const ObsPart& get(std::string_view name, DType dtype) const;

 private:
  std::string env_id_;
  std::vector<ObsPart> parts_;
};

// An observation: the Float64 values (the whole observation of an env without a Dict space) and the UInt8 values
// of a Dict space's image parts, in the env's buffers. part<double>("goal_lidar") and part<std::uint8_t>("vision")
// give one part without a copy; they throw std::invalid_argument for a name the env does not have or the wrong type.
struct ObsView {
  std::span<const double> obs;
  std::span<const std::uint8_t> obs_bytes;
  const ObsParts* parts = nullptr;

  template <typename T>
  std::span<const T> part(std::string_view name) const;
};
template <>
std::span<const double> ObsView::part<double>(std::string_view name) const;
template <>
std::span<const std::uint8_t> ObsView::part<std::uint8_t>(std::string_view name) const;

// The result of reset(). The spans point into the env's buffers and stay valid until the next
// reset() or step() of that env.
struct Reset : ObsView {
  Info info;
};

// The result of step(), Safety-Gymnasium's 6-tuple: terminated = the MDP reached a terminal state,
// truncated = the time limit (or a physics error) ended the episode.
struct Step : ObsView {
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
    Space observation_space;                   // Box, Discrete, or Dict (of Float64 and UInt8 boxes)
    Space action_space;                        // Box (Float64) or Discrete
    std::vector<ObsSlice> observation_layout;  // must tile the Float64 values exactly; a Dict's entries if empty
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
  // The observation's typed parts (ObsPart): a Dict space's entries, or the one Float64 part "obs".
  const ObsParts& observation_parts() const { return observation_parts_; }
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
  // Where a Dict observation's UInt8 parts are written (byte_size(observation_space()) bytes, in entry order):
  // reset_state() and advance() write them here beside the Float64 values they are given. Empty for other spaces.
  std::span<std::uint8_t> observation_bytes() { return obs_bytes_; }

 private:
  // VectorEnv (its implementation, core/vector_env_impl.h) binds each env's output to its rows of the batch buffers and
  // steps actions it has checked.
  friend class VectorEnvImpl;
  enum class Status { NotStarted, Running, Terminated, Truncated };

  // Write observations and info from now on into `obs`, `obs_bytes` and `info` (flat_size(observation_space())
  // doubles, byte_size(observation_space()) bytes and info_names().size() doubles, owned by the caller and alive as
  // long as the env), starting from the current values. The env's own buffers are the default.
  void bind_output(std::span<double> obs, std::span<std::uint8_t> obs_bytes, std::span<double> info);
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
  ObsParts observation_parts_;
  std::vector<std::string> info_names_;
  std::size_t physics_error_index_;

  std::vector<double> own_obs_;
  std::vector<double> own_info_;
  std::vector<std::uint8_t> own_obs_bytes_;
  std::span<double> obs_;   // where observations are written: own_obs_ or a bound slice
  std::span<std::uint8_t> obs_bytes_;  // where a Dict's UInt8 parts are written: own_obs_bytes_ or a bound slice
  std::span<double> info_;  // where info scalars are written: own_info_ or a bound slice
  std::vector<double> clipped_action_;
  std::span<const double> unclipped_action_;
  Rng rng_;
  Status status_ = Status::NotStarted;
  int elapsed_steps_ = 0;
};

}  // namespace safegym
