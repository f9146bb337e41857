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

std::vector<ObsSlice> float_entries(const Dict& dict) {
  std::vector<ObsSlice> layout;
  std::size_t offset = 0;
  for (const auto& entry : dict.entries) {
    if (entry.box.dtype != DType::Float64) continue;
    layout.push_back({entry.name, offset, entry.box.size()});
    offset += entry.box.size();
  }
  return layout;
}

// The rules a task's spaces must follow (a task's bug, so std::logic_error).
void check_spaces(const std::string& id, const Space& observation_space, const Space& action_space) {
  const auto check_box = [&](const Box& box, const std::string& what) {
    const bool uniform_bounds = box.dtype == DType::UInt8;
    if ((uniform_bounds ? 1 : box.size()) != box.low.size() || box.low.size() != box.high.size()) {
      throw std::logic_error(id + ": " + what + " has " + std::to_string(box.low.size()) + " low and " +
                             std::to_string(box.high.size()) + " high bounds for shape size " +
                             std::to_string(box.size()));
    }
  };
  if (const auto* dict = std::get_if<Dict>(&observation_space)) {
    if (dict->entries.empty()) throw std::logic_error(id + ": a Dict observation space needs at least one entry");
    for (const auto& entry : dict->entries) check_box(entry.box, "observation part '" + entry.name + "'");
  } else if (const auto* box = std::get_if<Box>(&observation_space)) {
    if (box->dtype != DType::Float64) {
      throw std::logic_error(id + ": a uint8 observation Box must be an entry of a Dict observation space");
    }
    check_box(*box, "the observation space");
  }
  if (const auto* box = std::get_if<Box>(&action_space); box && box->dtype != DType::Float64) {
    throw std::logic_error(id + ": the action space must be a float64 Box or Discrete");
  }
  if (std::holds_alternative<Dict>(action_space)) {
    throw std::logic_error(id + ": the action space must be a float64 Box or Discrete, not a Dict");
  }
}

std::uint64_t entropy_seed() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

}  // namespace

ObsParts::ObsParts(std::string env_id, const Space& observation_space) : env_id_(std::move(env_id)) {
  const auto* dict = std::get_if<Dict>(&observation_space);
  if (!dict) {
    const auto* box = std::get_if<Box>(&observation_space);
    parts_.push_back({"obs", DType::Float64, box ? box->shape : std::vector<std::size_t>{}, 0,
                      flat_size(observation_space)});
    return;
  }
  std::size_t values = 0, bytes = 0;
  for (const auto& entry : dict->entries) {
    std::size_t& offset = entry.box.dtype == DType::UInt8 ? bytes : values;
    parts_.push_back({entry.name, entry.box.dtype, entry.box.shape, offset, entry.box.size()});
    offset += entry.box.size();
  }
}

const ObsPart& ObsParts::get(std::string_view name, DType dtype) const {
  for (const auto& part : parts_) {
    if (part.name != name) continue;
    if (part.dtype == dtype) return part;
    throw std::invalid_argument(env_id_ + ": observation part '" + std::string(name) + "' holds " +
                                to_string(part.dtype) + " values, not " + to_string(dtype));
  }
  std::string known;
  for (const auto& part : parts_) known += (known.empty() ? "" : ", ") + part.name + " (" + to_string(part.dtype) + ")";
  throw std::invalid_argument(env_id_ + ": no observation part '" + std::string(name) + "'; parts: " + known);
}

template <>
std::span<const double> ObsView::part<double>(std::string_view name) const {
  if (!parts) throw std::logic_error("ObsView::part: this observation has no parts table (a default-made view)");
  const ObsPart& found = parts->get(name, DType::Float64);
  return obs.subspan(found.offset, found.size);
}

template <>
std::span<const std::uint8_t> ObsView::part<std::uint8_t>(std::string_view name) const {
  if (!parts) throw std::logic_error("ObsView::part: this observation has no parts table (a default-made view)");
  const ObsPart& found = parts->get(name, DType::UInt8);
  return obs_bytes.subspan(found.offset, found.size);
}

Env::Env(EnvSpec spec, Interface interface)
    : spec_(std::move(spec)),
      observation_space_(std::move(interface.observation_space)),
      action_space_(std::move(interface.action_space)),
      observation_layout_(std::move(interface.observation_layout)),
      info_names_(std::move(interface.info_names)),
      rng_(entropy_seed()) {
  check_spaces(spec_.id, observation_space_, action_space_);
  if (const auto* dict = std::get_if<Dict>(&observation_space_); dict && observation_layout_.empty()) {
    observation_layout_ = float_entries(*dict);
  }
  observation_parts_ = ObsParts(spec_.id, observation_space_);
  info_names_.push_back("physics_error");
  physics_error_index_ = info_names_.size() - 1;
  own_obs_.assign(flat_size(observation_space_), 0.0);
  own_obs_bytes_.assign(byte_size(observation_space_), 0);
  own_info_.assign(info_names_.size(), 0.0);
  obs_ = own_obs_;
  obs_bytes_ = own_obs_bytes_;
  info_ = own_info_;
  clipped_action_.assign(flat_size(action_space_), 0.0);
  check_layout(spec_.id, observation_layout_, obs_.size());
}

void Env::bind_output(std::span<double> obs, std::span<std::uint8_t> obs_bytes, std::span<double> info) {
  if (obs.size() != obs_.size() || obs_bytes.size() != obs_bytes_.size() || info.size() != info_.size()) {
    throw std::logic_error(spec_.id + ": bind_output needs " + std::to_string(obs_.size()) + " observation values, " +
                           std::to_string(obs_bytes_.size()) + " observation bytes and " +
                           std::to_string(info_.size()) + " info values");
  }
  std::copy(obs_.begin(), obs_.end(), obs.begin());
  std::copy(obs_bytes_.begin(), obs_bytes_.end(), obs_bytes.begin());
  std::copy(info_.begin(), info_.end(), info.begin());
  obs_ = obs;
  obs_bytes_ = obs_bytes;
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
  return Reset{{obs_, obs_bytes_, &observation_parts_}, Info(info_names_, info_)};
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
  return Step{{obs_, obs_bytes_, &observation_parts_}, transition.reward,    transition.cost,
              transition.terminated,                    truncated,              Info(info_names_, info_)};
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
