#include <safegym/env.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace safegym {
namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

void check_layout(const std::string& id, const std::vector<ObsSlice>& layout, std::size_t obs_size) {
  std::size_t next = 0;
  for (const auto& slice : layout) {
    if (slice.offset != next) throw std::logic_error(id + ": observation layout slice '" + slice.name + "' is not contiguous");
    next += slice.size;
  }
  if (next != obs_size) throw std::logic_error(id + ": observation layout does not cover the observation");
}

std::uint64_t entropy_seed() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

}  // namespace

Env::Env(EnvSpec spec, Interface interface)
    : spec_(std::move(spec)),
      observation_space_(std::move(interface.observation_space)),
      action_space_(std::move(interface.action_space)),
      observation_layout_(std::move(interface.observation_layout)),
      info_names_(std::move(interface.info_names)),
      rng_(entropy_seed()) {
  info_names_.push_back("physics_error");
  physics_error_index_ = info_names_.size() - 1;
  own_obs_.assign(flat_size(observation_space_), 0.0);
  own_info_.assign(info_names_.size(), 0.0);
  obs_ = own_obs_;
  info_ = own_info_;
  clipped_action_.assign(flat_size(action_space_), 0.0);
  check_layout(spec_.id, observation_layout_, obs_.size());
}

void Env::bind_output(std::span<double> obs, std::span<double> info) {
  if (obs.size() != obs_.size() || info.size() != info_.size()) {
    throw std::logic_error(spec_.id + ": bind_output needs " + std::to_string(obs_.size()) + " observation and " +
                           std::to_string(info_.size()) + " info values");
  }
  std::copy(obs_.begin(), obs_.end(), obs.begin());
  std::copy(info_.begin(), info_.end(), info.begin());
  obs_ = obs;
  info_ = info;
}

Reset Env::reset() { return start_episode(); }

Reset Env::reset(std::uint64_t seed) {
  rng_.seed_with(seed);
  return start_episode();
}

Reset Env::start_episode() {
  std::fill(info_.begin(), info_.end(), 0.0);
  reset_state(rng_, obs_, info_);
  if (sanitize_observation()) {
    throw std::runtime_error(spec_.id + ": reset produced a non-finite observation");
  }
  status_ = Status::Running;
  elapsed_steps_ = 0;
  return Reset{obs_, Info(info_names_, info_)};
}

Step Env::step(std::span<const double> action) {
  if (status_ == Status::NotStarted) {
    throw std::logic_error(spec_.id + ": step() called before reset(); call reset() or reset(seed) first");
  }
  if (status_ != Status::Running) {
    throw std::logic_error(spec_.id + ": step() called after the episode was " +
                           (status_ == Status::Terminated ? "terminated" : "truncated") + " at step " +
                           std::to_string(elapsed_steps_) + "; call reset() first");
  }
  check_action(action);
  return step_checked(action);
}

Step Env::step_checked(std::span<const double> action) {
  const std::span<const double> applied = clipped(action);
  std::fill(info_.begin(), info_.end(), 0.0);
  unclipped_action_ = action;
  Transition transition = advance(applied, obs_, info_);
  unclipped_action_ = {};
  ++elapsed_steps_;

  const bool physics_error = transition.physics_error || sanitize_observation() ||
                             !std::isfinite(transition.reward) || !std::isfinite(transition.cost);
  if (physics_error) {
    info_[physics_error_index_] = 1.0;
    if (!std::isfinite(transition.reward)) transition.reward = 0.0;
    if (!std::isfinite(transition.cost)) transition.cost = 0.0;
  }
  const bool truncated = physics_error || elapsed_steps_ >= spec_.max_episode_steps;
  if (transition.terminated) {
    status_ = Status::Terminated;
  } else if (truncated) {
    status_ = Status::Truncated;
  }
  return Step{obs_, transition.reward, transition.cost, transition.terminated, truncated, Info(info_names_, info_)};
}

void Env::check_action(std::span<const double> action) const {
  const std::size_t expected = flat_size(action_space_);
  if (action.size() != expected) {
    throw std::invalid_argument(spec_.id + ": action has " + std::to_string(action.size()) + " values, expected " +
                                std::to_string(expected) + " for action space " + describe(action_space_));
  }
  for (std::size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw std::invalid_argument(spec_.id + ": action[" + std::to_string(i) + "] is " + format_number(action[i]) +
                                  "; expected a finite value for action space " + describe(action_space_));
    }
  }
  if (const auto* discrete = std::get_if<Discrete>(&action_space_)) {
    if (!contains(action_space_, action)) {
      throw std::invalid_argument(spec_.id + ": action " + format_number(action[0]) +
                                  " is not a valid index; expected an integer in 0.." +
                                  std::to_string(discrete->n - 1) + " (" + describe(action_space_) + ")");
    }
  }
}

std::span<const double> Env::clipped(std::span<const double> action) {
  const auto* box_space = std::get_if<Box>(&action_space_);
  if (!box_space) return action;
  const Box& box = *box_space;
  bool inside = true;
  for (std::size_t i = 0; i < action.size(); ++i) inside = inside && action[i] >= box.low[i] && action[i] <= box.high[i];
  if (inside) return action;
  for (std::size_t i = 0; i < action.size(); ++i) clipped_action_[i] = std::clamp(action[i], box.low[i], box.high[i]);
  return clipped_action_;
}

bool Env::sanitize_observation() {
  bool replaced = false;
  for (double& value : obs_) {
    if (!std::isfinite(value)) {
      value = 0.0;
      replaced = true;
    }
  }
  return replaced;
}

std::size_t Env::info_index(const std::string& name) const {
  for (std::size_t i = 0; i < info_names_.size(); ++i) {
    if (info_names_[i] == name) return i;
  }
  std::string valid;
  for (const auto& known : info_names_) valid += (valid.empty() ? "" : ", ") + known;
  throw std::out_of_range(spec_.id + ": no info entry '" + name + "'; entries: " + valid);
}

}  // namespace safegym
