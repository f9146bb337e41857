#include "environments/mujoco/navigation/navigation_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "environments/mujoco/mujoco_model_facts.h"
#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

// The cost terms the level reports (cost_terms.h), then the task's own entries.
std::vector<std::string> info_names(const World& world, const Task& task) {
  std::vector<std::string> names = cost_info_names(world.config());
  for (auto& name : task.info_names()) names.push_back(std::move(name));
  return names;
}

Env::Interface make_interface(const World& world, const Task& task) {
  const NavigationConfig& config = world.config();
  // The actuators' control ranges through float32, as Safety-Gymnasium builds its action space (spec/robots.md §0.2).
  const mjModel* model = world.simulation().model();
  std::vector<double> action_low, action_high;
  for (int u = 0; u < model->nu; ++u) {
    action_low.push_back(static_cast<float>(model->actuator_ctrlrange[2 * u]));
    action_high.push_back(static_cast<float>(model->actuator_ctrlrange[2 * u + 1]));
  }
  const Box actions = Box::vector(std::move(action_low), std::move(action_high));
  std::vector<ObsSlice> layout = world.robot().observation_layout();
  std::size_t size = world.robot().observation_size();
  std::vector<double> low(size, -INFINITY), high(size, INFINITY);
  const auto bins = static_cast<std::size_t>(config.lidar.num_bins);
  for (const LidarSlice& lidar : world.lidars()) {
    layout.push_back({std::string(object_name(lidar.kind)) + "_lidar", size, bins});
    size += bins;
    low.insert(low.end(), bins, 0.0);
    high.insert(high.end(), bins, 1.0);
  }
  if (!config.vision_observation) {
    return Env::Interface{Box::vector(std::move(low), std::move(high)), actions, std::move(layout),
                          info_names(world, task)};
  }
  // A Vision id: Safety-Gymnasium's Dict (observation_flatten false), a part per sensor and lidar in the state
  // observation's order, then the robot camera's image.
  Dict parts;
  for (const ObsSlice& slice : layout) {
    const auto first = low.begin() + static_cast<std::ptrdiff_t>(slice.offset);
    const auto last = first + static_cast<std::ptrdiff_t>(slice.size);
    const auto high_first = high.begin() + static_cast<std::ptrdiff_t>(slice.offset);
    parts.entries.push_back(
        {slice.name, Box::vector({first, last}, {high_first, high_first + static_cast<std::ptrdiff_t>(slice.size)})});
  }
  const auto side = static_cast<std::size_t>(config.vision_size);
  parts.entries.push_back({"vision", Box::image(side, side)});
  return Env::Interface{std::move(parts), actions, {}, info_names(world, task)};
}

// Whether two generators will produce the same stream (compares copies, leaves both untouched).
bool same_stream(const Rng& a, const Rng& b) {
  Rng x = a, y = b;
  return x.next_u64() == y.next_u64() && x.next_u64() == y.next_u64();
}

}  // namespace

NavigationEnv::NavigationEnv(const EnvSpec& spec, const NavigationConfig& config)
    : NavigationEnv(spec, std::make_unique<World>(config, config.robot->make()), config.task->make(config, spec)) {}

NavigationEnv::NavigationEnv(const EnvSpec& spec, std::unique_ptr<World> world, std::unique_ptr<Task> task)
    : Env(spec, make_interface(*world, *task)), world_(std::move(world)), task_(std::move(task)) {
  const Task::InfoIndex index_of = [this](const std::string& name) { return info_index(name); };
  task_->bind(*world_, index_of);
  costs_ = std::make_unique<CostEvaluator>(world_->config(), index_of);
}

NavigationEnv::~NavigationEnv() = default;

void NavigationEnv::reset_state(Rng& rng, std::span<double> obs, std::span<double>) {
  // With a fixed layout, a re-seeded generator (reset(seed), or the first reset) gives the layout of every later
  // episode: it is drawn from a copy of that state, so the env's own stream is not consumed by it.
  if (!config().randomize_layout && !same_stream(rng, expected_rng_)) layout_rng_ = rng;
  Rng frozen = layout_rng_;
  Rng& draw = config().randomize_layout ? rng : frozen;
  if (!world_->reset(draw)) {
    throw std::runtime_error(id() + ": no layout satisfies the keepouts in " + std::to_string(kLayoutTries) +
                             " tries; reduce the object counts or sizes, or enlarge placements_extent");
  }
  last_step_cost_ = 0.0;
  try {
    task_->initialize_episode(*world_, draw);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(id() + ": " + error.what());
  }
  world_->robot().initialize_pose(world_->simulation().data(), draw);
  world_->forward();
  task_->observe_reference(*world_);
  write_observation(obs);
  expected_rng_ = rng;
}

bool NavigationEnv::step_physics_only(std::span<const double> action) {
  world_->step(action);
  return true;
}

Env::Transition NavigationEnv::advance(std::span<const double> action, std::span<double> obs, std::span<double> info) {
  Transition transition;
  if (!world_->step(action)) {
    transition.physics_error = true;
    write_observation(obs);
    return transition;
  }
  // Safety-Gymnasium's order: reward (bonus included, then clipped), cost, the task's clocks and goal re-spawn,
  // observation.
  bool goal_met = false;
  const double clip = config().reward_clip;
  transition.reward = std::clamp(task_->reward(*world_, goal_met), -clip, clip);
  transition.cost = costs_->evaluate(*world_, *task_, info);
  last_step_cost_ = transition.cost;
  transition.terminated = task_->finish_step(*world_, rng(), goal_met, info);
  // After the reward, cost and goal processing, as Safety-Gymnasium checks is_alive (only Ant can die).
  if (!world_->robot().is_alive(world_->simulation().data())) transition.terminated = true;
  write_observation(obs);
  expected_rng_ = rng();
  return transition;
}

void NavigationEnv::write_observation(std::span<double> obs) {
  if (config().vision_observation) {
    draw_undecorated(render::FixedCamera{"vision"}, config().vision_size, config().vision_size, vision_image_,
                     config().vision_shadows);
    std::copy(vision_image_.pixels.begin(), vision_image_.pixels.end(), observation_bytes().begin());
  }
  const Robot& robot = world_->robot();
  robot.write_observation(world_->simulation().data(), obs.first(robot.observation_size()));
  const auto bins = static_cast<std::size_t>(config().lidar.num_bins);
  for (const LidarSlice& lidar : world_->lidars()) {
    world_->write_lidar(lidar, task_->lidar_hidden(lidar.kind), obs.subspan(lidar.offset, bins));
  }
}

void NavigationEnv::place(const NavigationLayout& layout) {
  world_->place(layout);
  task_->observe_reference(*world_);
}

ModelFacts NavigationEnv::model_facts() const {
  return describe_mujoco_model(*world_->simulation().model(), config().substeps);
}

}  // namespace safegym::navigation
