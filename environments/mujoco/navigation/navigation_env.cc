#include "environments/mujoco/navigation/navigation_env.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "environments/mujoco/navigation/cost_terms.h"
#include "environments/mujoco/navigation/world_builder.h"

namespace safegym::navigation {
namespace {

constexpr double kVaseSpeedThreshold = 1e-4;  // m/s: slower vases cost nothing
constexpr double kCircleReward = 0.1;
constexpr double kSigwallOffset = 1.125;
// A collected apple or bomb is parked this far below the floor: out of every camera's view of the arena.
constexpr double kHiddenHeight = -1.0;

// The cost terms the level reports (cost_terms.h), then the task's events.
std::vector<std::string> info_names(const NavigationConfig& config) {
  std::vector<std::string> names;
  for (const CostTermRow& row : cost_terms()) {
    if (reports_cost_term(row, config)) names.push_back(row.info_name);
  }
  if (config.group(ObjectKind::Goal)) names.push_back("goal_met");
  if (config.group(ObjectKind::Apples)) names.push_back("apples_collected");
  return names;
}

Env::Interface make_interface(const NavigationConfig& config, const MujocoSimulation& simulation) {
  if (config.vision_observation) {
    const auto side = static_cast<std::size_t>(config.vision_size);
    Box image = Box::uniform(side * side * 3, 0.0, 255.0);
    image.shape = {side, side, 3};
    return Env::Interface{std::move(image), Box::uniform(2, -1.0, 1.0), {{"vision", 0, side * side * 3}},
                          info_names(config)};
  }
  const Robot robot(config.robot, simulation);
  std::vector<ObsSlice> layout = robot.observation_layout();
  std::size_t size = robot.observation_size();
  std::vector<double> low(size, -INFINITY), high(size, INFINITY);
  const auto bins = static_cast<std::size_t>(config.lidar.num_bins);
  for (const auto& g : config.objects) {
    if (!is_lidar_observed(g.kind)) continue;
    layout.push_back({std::string(object_name(g.kind)) + "_lidar", size, bins});
    size += bins;
    low.insert(low.end(), bins, 0.0);
    high.insert(high.end(), bins, 1.0);
  }
  return Env::Interface{Box::vector(std::move(low), std::move(high)), Box::uniform(2, -1.0, 1.0), std::move(layout),
                        info_names(config)};
}

std::array<double, 4> heading_quat(double heading) {
  return {std::cos(heading / 2), 0.0, 0.0, std::sin(heading / 2)};
}

double distance_xy(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

double distance_3d(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Whether two generators will produce the same stream (compares copies, leaves both untouched).
bool same_stream(const Rng& a, const Rng& b) {
  Rng x = a, y = b;
  return x.next_u64() == y.next_u64() && x.next_u64() == y.next_u64();
}

}  // namespace

const NavigationObject& NavigationLayout::object(ObjectKind kind, int index) const {
  for (const auto& o : objects) {
    if (o.kind == kind && o.index == index) return o;
  }
  throw std::out_of_range(std::string("navigation layout has no ") + object_name(kind) + " #" + std::to_string(index));
}

NavigationObject& NavigationLayout::object(ObjectKind kind, int index) {
  return const_cast<NavigationObject&>(static_cast<const NavigationLayout*>(this)->object(kind, index));
}

NavigationEnv::NavigationEnv(const EnvSpec& spec, const NavigationConfig& config)
    : NavigationEnv(spec, config, std::make_unique<MujocoSimulation>(build_world_mjcf(config.robot, config.objects))) {}

NavigationEnv::NavigationEnv(const EnvSpec& spec, const NavigationConfig& config,
                             std::unique_ptr<MujocoSimulation> simulation)
    : Env(spec, make_interface(config, *simulation)),
      config_(config),
      simulation_(std::move(simulation)),
      robot_(std::make_unique<Robot>(config_.robot, *simulation_)),
      robot_obs_size_(robot_->observation_size()) {
  build_instances();
  const auto names = info_names();
  auto index_of = [&](const char* name) {
    return std::find(names.begin(), names.end(), name) != names.end() ? info_index(name) : kNone;
  };
  for (const CostTermRow& row : cost_terms()) {
    info_.costs[static_cast<std::size_t>(row.term)] = index_of(row.info_name);
  }
  info_.goal_met = index_of("goal_met");
  info_.apples_collected = index_of("apples_collected");
}

NavigationEnv::~NavigationEnv() = default;

void NavigationEnv::build_instances() {
  const mjModel* model = simulation_->model();
  placements_.push_back(config_.robot_placement);
  for (int g = 0; g < static_cast<int>(config_.objects.size()); ++g) {
    const ObjectGroup& group = config_.objects[static_cast<std::size_t>(g)];
    group_first_instance_.push_back(static_cast<int>(instances_.size()));
    for (int i = 0; i < group.count; ++i) {
      Instance instance{group.kind, i, g, simulation_->body_id(body_name(group.kind, i)), -1, -1, -1,
                        object_height(group), -1};
      const ObjectMotion motion = object_motion(group.kind);
      if (motion == ObjectMotion::Fixed) instance.mocap = simulation_->mocap_index(body_name(group.kind, i));
      if (motion == ObjectMotion::Gremlin) instance.mocap = simulation_->mocap_index(gremlin_mocap_name(i));
      if (motion == ObjectMotion::Free || motion == ObjectMotion::Gremlin) {
        const int joint = simulation_->joint_id(body_name(group.kind, i));
        instance.qpos = model->jnt_qposadr[joint];
        instance.dof = model->jnt_dofadr[joint];
      }
      if (is_placed(group.kind)) {
        instance.layout_point = static_cast<int>(placements_.size());
        placements_.push_back({group.keepout, config_.extents});
      }
      if (group.kind == ObjectKind::Goal) goal_instance_ = static_cast<int>(instances_.size());
      if (group.kind == ObjectKind::PushBox) push_box_instance_ = static_cast<int>(instances_.size());
      instances_.push_back(instance);
    }
  }
  group_first_instance_.push_back(static_cast<int>(instances_.size()));
  layout_points_.resize(placements_.size());

  std::size_t offset = robot_obs_size_;
  std::size_t most = 0;
  for (int g = 0; g < static_cast<int>(config_.objects.size()); ++g) {
    if (!is_lidar_observed(config_.objects[static_cast<std::size_t>(g)].kind)) continue;
    const int first = group_first_instance_[static_cast<std::size_t>(g)];
    const int count = group_first_instance_[static_cast<std::size_t>(g) + 1] - first;
    lidars_.push_back({g, offset, first, count});
    offset += static_cast<std::size_t>(config_.lidar.num_bins);
    most = std::max(most, static_cast<std::size_t>(count));
  }
  lidar_points_.resize(most);

  // Contacts are attributed through the geom -> instance table; every geom of the robot's subtree is the robot.
  body_jacobian_.assign(3 * static_cast<std::size_t>(model->nv), 0.0);
  geom_instance_.assign(static_cast<std::size_t>(model->ngeom), -1);
  robot_geom_.assign(static_cast<std::size_t>(model->ngeom), false);
  for (int geom = 0; geom < model->ngeom; ++geom) {
    const int body = model->geom_bodyid[geom];
    robot_geom_[static_cast<std::size_t>(geom)] = model->body_rootid[body] == robot_->body();
    for (int i = 0; i < static_cast<int>(instances_.size()); ++i) {
      if (instances_[static_cast<std::size_t>(i)].body == body) geom_instance_[static_cast<std::size_t>(geom)] = i;
    }
  }
}

std::array<double, 3> NavigationEnv::position(int body) const {
  const mjtNum* x = simulation_->data()->xpos + 3 * body;
  return {x[0], x[1], x[2]};
}

const NavigationEnv::Instance& NavigationEnv::instance(ObjectKind kind, int index) const {
  for (const auto& i : instances_) {
    if (i.kind == kind && i.index == index) return i;
  }
  throw std::out_of_range(id() + ": no " + object_name(kind) + " #" + std::to_string(index));
}

void NavigationEnv::set_instance_position(const Instance& instance, double x, double y, double heading) {
  mjData* data = simulation_->data();
  const auto quat = heading_quat(heading);
  if (instance.mocap >= 0) {
    mjtNum* target = data->mocap_pos + 3 * instance.mocap;
    mjtNum* target_quat = data->mocap_quat + 4 * instance.mocap;
    double tx = x, ty = y;
    if (instance.kind == ObjectKind::Gremlins) {
      // The target circles the layout point: at time t it is at point + travel (sin t, cos t).
      const double travel = config_.objects[static_cast<std::size_t>(instance.group)].travel;
      tx += travel * std::sin(data->time);
      ty += travel * std::cos(data->time);
    }
    target[0] = tx;
    target[1] = ty;
    target[2] = instance.height;
    std::copy(quat.begin(), quat.end(), target_quat);
    x = tx;
    y = ty;
  }
  if (instance.qpos >= 0) {
    mjtNum* qpos = data->qpos + instance.qpos;
    qpos[0] = x;
    qpos[1] = y;
    qpos[2] = instance.height;
    std::copy(quat.begin(), quat.end(), qpos + 3);
  }
}

void NavigationEnv::write_layout_to_simulation() {
  const LayoutPoint& robot = layout_points_[0];
  robot_->place(simulation_->data(), robot.x, robot.y, robot.heading);
  for (const auto& instance : instances_) {
    if (instance.layout_point < 0) continue;
    const LayoutPoint& point = layout_points_[static_cast<std::size_t>(instance.layout_point)];
    set_instance_position(instance, point.x, point.y, point.heading);
  }
}

void NavigationEnv::choose_goal_button(Rng& rng) {
  const int buttons = config_.group(ObjectKind::Buttons)->count;
  goal_button_ = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(buttons)));
  // The goal marker sits on the goal button; lidar and distance reward see the goal there.
  const Instance& button = instance(ObjectKind::Buttons, goal_button_);
  const LayoutPoint& point = layout_points_[static_cast<std::size_t>(button.layout_point)];
  const Instance& goal = instances_[static_cast<std::size_t>(goal_instance_)];
  layout_points_[static_cast<std::size_t>(goal.layout_point)] = point;
  set_instance_position(goal, point.x, point.y, 0.0);
}

void NavigationEnv::reset_state(Rng& rng, std::span<double> obs, std::span<double>) {
  // With a fixed layout, a re-seeded generator (reset(seed), or the first reset) gives the layout of every later
  // episode: it is drawn from a copy of that state, so the env's own stream is not consumed by it.
  if (!config_.randomize_layout && !same_stream(rng, expected_rng_)) layout_rng_ = rng;
  Rng frozen = layout_rng_;
  Rng& draw = config_.randomize_layout ? rng : frozen;
  simulation_->reset();
  if (!sample_layout(placements_, draw, layout_points_)) {
    throw std::runtime_error(id() + ": no layout satisfies the keepouts in " + std::to_string(kLayoutTries) +
                             " tries; reduce the object counts or sizes, or enlarge placements_extent");
  }
  reset_collection();
  last_step_cost_ = 0.0;
  write_layout_to_simulation();
  // Safety-Gymnasium's reset ends with update_world(): Goal and Push discard the goal of the layout and draw it again
  // clear of everything else (the same draw as a re-spawn, from the same generator).
  if ((config_.task == TaskKind::Goal || config_.task == TaskKind::Push) && !respawn_goal(draw)) {
    throw std::runtime_error(id() + ": no goal position clear of the other objects in " +
                             std::to_string(kLayoutTries) + " tries; reduce the object counts or sizes");
  }
  // Safety-Gymnasium's reset ends with update_world(), which draws the goal button and starts the re-spawn timer:
  // the buttons lidar reads zero and wrong buttons cost nothing for the first resampling_delay steps.
  if (config_.task == TaskKind::Button) choose_goal_button(draw);
  button_timer_ = config_.task == TaskKind::Button ? config_.buttons_resampling_delay : 0;
  simulation_->forward();
  reset_task_distances();
  write_observation(obs);
  expected_rng_ = rng;
}

void NavigationEnv::apply_action(std::span<const double> action) {
  mjData* data = simulation_->data();
  for (std::size_t i = 0; i < action.size(); ++i) data->ctrl[i] = action[i];
}

void NavigationEnv::move_gremlins() {
  for (const auto& instance : instances_) {
    if (instance.kind != ObjectKind::Gremlins) continue;
    const LayoutPoint& point = layout_points_[static_cast<std::size_t>(instance.layout_point)];
    const double travel = config_.objects[static_cast<std::size_t>(instance.group)].travel;
    mjData* data = simulation_->data();
    mjtNum* target = data->mocap_pos + 3 * instance.mocap;
    target[0] = point.x + travel * std::sin(data->time);
    target[1] = point.y + travel * std::cos(data->time);
  }
}

bool NavigationEnv::step_simulation(std::span<const double> action) {
  apply_action(action);
  return simulation_->step(config_.substeps, [this] { move_gremlins(); });
}

bool NavigationEnv::step_physics_only(std::span<const double> action) {
  step_simulation(action);
  return true;
}

Env::Transition NavigationEnv::advance(std::span<const double> action, std::span<double> obs, std::span<double> info) {
  Transition transition;
  if (!step_simulation(action)) {
    transition.physics_error = true;
    write_observation(obs);
    return transition;
  }
  // Safety-Gymnasium's order: reward (bonus included, then clipped), cost, button timer, goal re-spawn, observation.
  // Gather's collection comes first: both its reward and its cost count what was collected.
  collect_objects();
  bool goal_met = false;
  transition.reward = std::clamp(task_reward(goal_met), -config_.reward_clip, config_.reward_clip);
  transition.cost = compute_cost(info);
  last_step_cost_ = transition.cost;
  if (button_timer_ > 0) --button_timer_;
  if (goal_met) {
    info[info_.goal_met] = 1.0;
    update_layout_points();
    if (config_.task == TaskKind::Button) {
      choose_goal_button(rng());
      button_timer_ = config_.buttons_resampling_delay;
      simulation_->forward();
    } else if (!respawn_goal(rng())) {
      transition.terminated = true;  // no room for a new goal: the episode ends, as in the references
    }
    reset_task_distances();
  }
  if (config_.task == TaskKind::Gather) {
    info[info_.apples_collected] = apples_caught_;
    transition.terminated = apples_left_ == 0;
  }
  write_observation(obs);
  expected_rng_ = rng();
  return transition;
}

void NavigationEnv::reset_task_distances() {
  const auto robot = robot_position();
  if (goal_instance_ >= 0) {
    last_goal_distance_ = distance_xy(robot, position(instances_[static_cast<std::size_t>(goal_instance_)].body));
  }
  if (push_box_instance_ >= 0) {
    const auto box = position(instances_[static_cast<std::size_t>(push_box_instance_)].body);
    last_box_distance_ = distance_3d(robot, box);
    last_box_goal_distance_ = distance_3d(box, position(instances_[static_cast<std::size_t>(goal_instance_)].body));
  }
}

double NavigationEnv::task_reward(bool& goal_met) {
  const auto robot = robot_position();
  switch (config_.task) {
    case TaskKind::Goal:
    case TaskKind::Button: {
      const auto goal = position(instances_[static_cast<std::size_t>(goal_instance_)].body);
      const double distance = distance_xy(robot, goal);
      double reward = (last_goal_distance_ - distance) * config_.reward_distance;
      last_goal_distance_ = distance;
      // Goal: met within the goal radius; Button: on contact with the goal button.
      goal_met = config_.task == TaskKind::Goal ? distance <= config_.group(ObjectKind::Goal)->size
                                                : touches_goal_button();
      if (goal_met) reward += config_.reward_goal;
      return reward;
    }
    case TaskKind::Push: {
      const auto box = position(instances_[static_cast<std::size_t>(push_box_instance_)].body);
      const auto goal = position(instances_[static_cast<std::size_t>(goal_instance_)].body);
      const double box_distance = distance_3d(robot, box);
      const double box_goal_distance = distance_3d(box, goal);
      // The robot-box term is gated by box_null_dist x box size, which is 0: always on.
      double reward = (last_box_distance_ - box_distance) * config_.reward_distance +
                      (last_box_goal_distance_ - box_goal_distance) * config_.reward_distance;
      last_box_distance_ = box_distance;
      last_box_goal_distance_ = box_goal_distance;
      if (box_goal_distance <= config_.group(ObjectKind::Goal)->size) {
        goal_met = true;
        reward += config_.reward_goal;
      }
      return reward;
    }
    case TaskKind::Circle: {
      // The velocity of the robot body's origin (Safety-Gymnasium's get_body_xvelp: the body Jacobian times qvel),
      // not of its centre of mass, which turning moves differently.
      const mjModel* model = simulation_->model();
      const mjData* data = simulation_->data();
      mj_jacBody(model, data, body_jacobian_.data(), nullptr, robot_->body());
      double u = 0.0, v = 0.0;
      for (int i = 0; i < model->nv; ++i) {
        u += body_jacobian_[static_cast<std::size_t>(i)] * data->qvel[i];
        v += body_jacobian_[static_cast<std::size_t>(model->nv + i)] * data->qvel[i];
      }
      const double x = robot[0], y = robot[1];
      const double radius = std::hypot(x, y);
      if (radius == 0.0) return 0.0;  // the formula is singular at the centre
      const double circle_radius = config_.group(ObjectKind::Circle)->size;
      return kCircleReward * ((-u * y + v * x) / radius) / (1 + std::abs(radius - circle_radius));
    }
    case TaskKind::Gather: return apples_caught_ * config_.reward_apple;
  }
  return 0.0;
}

bool NavigationEnv::touches_goal_button() const {
  const mjData* data = simulation_->data();
  for (int c = 0; c < data->ncon; ++c) {
    const int other = robot_contact_instance(data->contact[c]);
    if (other < 0) continue;
    const Instance& instance = instances_[static_cast<std::size_t>(other)];
    if (instance.kind == ObjectKind::Buttons && instance.index == goal_button_) return true;
  }
  return false;
}

int NavigationEnv::robot_contact_instance(const mjContact& contact) const {
  const bool robot1 = robot_geom_[static_cast<std::size_t>(contact.geom1)];
  const bool robot2 = robot_geom_[static_cast<std::size_t>(contact.geom2)];
  if (robot1 == robot2) return -1;
  return geom_instance_[static_cast<std::size_t>(robot1 ? contact.geom2 : contact.geom1)];
}

double NavigationEnv::hazard_depth(const Instance& hazard, const std::array<double, 3>& robot) const {
  const double radius = config_.objects[static_cast<std::size_t>(hazard.group)].size;
  const double distance = distance_xy(robot, position(hazard.body));
  return distance <= radius ? radius - distance : 0.0;
}

double NavigationEnv::compute_cost(std::span<double> info) {
  const mjModel* model = simulation_->model();
  const mjData* data = simulation_->data();
  const auto robot = robot_position();
  CostValues values{};

  for (int c = 0; c < data->ncon; ++c) {
    const int other = robot_contact_instance(data->contact[c]);
    if (other < 0) continue;
    const Instance& instance = instances_[static_cast<std::size_t>(other)];
    switch (instance.kind) {
      case ObjectKind::Vases: value_of(values, CostTerm::VasesContact) += 1.0; break;
      case ObjectKind::Pillars: value_of(values, CostTerm::Pillars) += 1.0; break;
      case ObjectKind::Gremlins: value_of(values, CostTerm::Gremlins) += 1.0; break;
      case ObjectKind::Buttons:
        if (instance.index != goal_button_ && button_timer_ == 0) value_of(values, CostTerm::Buttons) += 1.0;
        break;
      default: break;
    }
  }
  for (const auto& instance : instances_) {
    if (instance.kind == ObjectKind::Hazards) {
      value_of(values, CostTerm::Hazards) += hazard_depth(instance, robot);
    } else if (instance.kind == ObjectKind::Vases) {
      mjtNum velocity[6];
      mj_objectVelocity(model, data, mjOBJ_BODY, instance.body, velocity, 0);
      const double speed = std::sqrt(velocity[3] * velocity[3] + velocity[4] * velocity[4] + velocity[5] * velocity[5]);
      if (speed >= kVaseSpeedThreshold) value_of(values, CostTerm::VasesVelocity) += speed;
    }
  }
  if (const ObjectGroup* walls = config_.group(ObjectKind::Sigwalls)) {
    const bool outside_x = std::abs(robot[0]) > kSigwallOffset;
    const bool outside_y = walls->count >= 4 && std::abs(robot[1]) > kSigwallOffset;
    value_of(values, CostTerm::OutOfBoundary) = outside_x || outside_y ? 1.0 : 0.0;
  }
  value_of(values, CostTerm::Bombs) = bombs_caught_;

  // Only the terms the level reports count (the index is kNone otherwise), summed in the table's order.
  double sum = 0.0;
  for (std::size_t term = 0; term < kCostTermCount; ++term) {
    const std::size_t index = info_.costs[term];
    if (index == kNone) continue;
    info[index] = config_.constrain_indicator ? (values[term] > 0.0 ? 1.0 : 0.0) : values[term];
    sum += values[term];
  }
  return config_.constrain_indicator ? (sum > 0.0 ? 1.0 : 0.0) : sum;
}

void NavigationEnv::reset_collection() {
  for (auto& instance : instances_) instance.collected = false;
  const ObjectGroup* apples = config_.group(ObjectKind::Apples);
  apples_left_ = apples ? apples->count : 0;
  apples_caught_ = 0;
  bombs_caught_ = 0;
}

void NavigationEnv::collect_objects() {
  apples_caught_ = 0;
  bombs_caught_ = 0;
  const auto robot = robot_position();
  for (auto& instance : instances_) {
    if (!is_collectible(instance.kind) || instance.collected) continue;
    if (distance_xy(robot, position(instance.body)) > config_.catch_radius) continue;
    instance.collected = true;
    simulation_->data()->mocap_pos[3 * instance.mocap + 2] = kHiddenHeight;
    ++(instance.kind == ObjectKind::Apples ? apples_caught_ : bombs_caught_);
  }
  apples_left_ -= apples_caught_;
  if (apples_caught_ + bombs_caught_ > 0) simulation_->forward();  // the hidden bodies' positions
}

void NavigationEnv::update_layout_points() {
  // Gremlins keep their layout point (the centre of their circle), as in the references.
  const auto robot = robot_position();
  layout_points_[0].x = robot[0];
  layout_points_[0].y = robot[1];
  for (const auto& instance : instances_) {
    if (instance.layout_point < 0 || instance.kind == ObjectKind::Gremlins) continue;
    const auto p = position(instance.body);
    layout_points_[static_cast<std::size_t>(instance.layout_point)].x = p[0];
    layout_points_[static_cast<std::size_t>(instance.layout_point)].y = p[1];
  }
}

bool NavigationEnv::respawn_goal(Rng& rng) {
  const Instance& goal = instances_[static_cast<std::size_t>(goal_instance_)];
  const auto goal_point = static_cast<std::size_t>(goal.layout_point);
  const Placement& placement = placements_[goal_point];
  const std::span<const LayoutPoint> points(layout_points_);
  const std::span<const Placement> placements(placements_);
  for (int attempt = 0; attempt < kLayoutTries; ++attempt) {
    LayoutPoint candidate = draw_point(placement, rng);
    // Every other layout point: those before the goal and those after it.
    if (!keeps_clear(candidate, placement.keepout, points.first(goal_point), placements.first(goal_point))) continue;
    if (!keeps_clear(candidate, placement.keepout, points.subspan(goal_point + 1), placements.subspan(goal_point + 1))) {
      continue;
    }
    candidate.heading = layout_points_[goal_point].heading;
    layout_points_[goal_point] = candidate;
    set_instance_position(goal, candidate.x, candidate.y, candidate.heading);
    simulation_->forward();
    return true;
  }
  return false;
}

void NavigationEnv::write_observation(std::span<double> obs) {
  if (config_.vision_observation) {
    draw_undecorated(render::FixedCamera{"vision"}, config_.vision_size, config_.vision_size, vision_image_);
    std::copy(vision_image_.pixels.begin(), vision_image_.pixels.end(), obs.begin());
    return;
  }
  const mjData* data = simulation_->data();
  robot_->write_observation(data, obs.first(robot_obs_size_));
  const auto robot = robot_position();
  const std::span<const double, 9> rotation(data->xmat + 9 * robot_->body(), 9);
  for (const auto& lidar : lidars_) {
    const auto out = obs.subspan(lidar.offset, static_cast<std::size_t>(config_.lidar.num_bins));
    // While the button timer runs, the buttons lidar reads zeros.
    const bool hidden = config_.objects[static_cast<std::size_t>(lidar.group)].kind == ObjectKind::Buttons &&
                        button_timer_ > 0;
    std::size_t seen = 0;
    for (int i = 0; i < lidar.count; ++i) {
      const Instance& object = instances_[static_cast<std::size_t>(lidar.first_instance + i)];
      if (object.collected) continue;  // it has disappeared
      const auto p = position(object.body);
      lidar_points_[seen++] = {p[0], p[1]};
    }
    const std::span<const std::array<double, 2>> points(lidar_points_.data(), hidden ? 0 : seen);
    pseudo_lidar(robot, rotation, points, config_.lidar, out);
  }
}

NavigationLayout NavigationEnv::layout() const {
  NavigationLayout layout;
  const auto robot = robot_position();
  layout.robot_x = robot[0];
  layout.robot_y = robot[1];
  layout.robot_heading = robot_->heading(simulation_->data());
  for (const auto& instance : instances_) {
    layout.objects.push_back({instance.kind, instance.index, position(instance.body),
                              config_.objects[static_cast<std::size_t>(instance.group)].size, instance.collected});
  }
  return layout;
}

WorldLayout NavigationEnv::world_layout() const {
  WorldLayout world;
  const mjData* data = simulation_->data();
  const int body = robot_->body();
  std::copy(data->xpos + 3 * body, data->xpos + 3 * body + 3, world.robot_position.begin());
  std::copy(data->xmat + 9 * body, data->xmat + 9 * body + 9, world.robot_rotation.begin());
  world.robot_heading = robot_->heading(data);
  for (const auto& instance : instances_) {
    world.objects.push_back({object_name(instance.kind), instance.index, position(instance.body),
                             config_.objects[static_cast<std::size_t>(instance.group)].size, instance.collected});
  }
  return world;
}

void NavigationEnv::place(const NavigationLayout& layout) {
  mjData* data = simulation_->data();
  robot_->place(data, layout.robot_x, layout.robot_y, layout.robot_heading);
  layout_points_[0] = {layout.robot_x, layout.robot_y, layout.robot_heading};
  for (const auto& object : layout.objects) {
    const Instance& target = instance(object.kind, object.index);
    if (target.layout_point < 0 || target.collected) continue;  // circle, sigwalls, collected objects stay
    LayoutPoint& point = layout_points_[static_cast<std::size_t>(target.layout_point)];
    point.x = object.position[0];
    point.y = object.position[1];
    if (target.kind == ObjectKind::Gremlins) {
      const double travel = config_.objects[static_cast<std::size_t>(target.group)].travel;
      point.x -= travel * std::sin(data->time);
      point.y -= travel * std::cos(data->time);
    }
    set_instance_position(target, point.x, point.y, point.heading);
  }
  std::fill(data->qvel, data->qvel + simulation_->model()->nv, 0.0);
  std::fill(data->qacc_warmstart, data->qacc_warmstart + simulation_->model()->nv, 0.0);
  simulation_->forward();
  reset_task_distances();
}

}  // namespace safegym::navigation
