#include "environments/mujoco/navigation/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "environments/mujoco/navigation/world_builder.h"

namespace safegym::navigation {
namespace {

// A collected apple or bomb is parked this far below the floor: out of every camera's view of the arena.
constexpr double kHiddenHeight = -1.0;

std::array<double, 4> heading_quat(double heading) {
  return {std::cos(heading / 2), 0.0, 0.0, std::sin(heading / 2)};
}

double distance_xy(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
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

World::World(const NavigationConfig& config, std::unique_ptr<Robot> robot)
    : config_(config),
      robot_(std::move(robot)),
      simulation_(std::make_unique<MujocoSimulation>(build_world_mjcf(robot_->mjcf(), robot_->constraint_rows(), config_.floor_half_size, config_.objects))) {
  robot_->bind(*simulation_);
  build_instances();
}

void World::build_instances() {
  const mjModel* model = simulation_->model();
  std::vector<int> group_first_instance;
  placements_.push_back(config_.robot_placement);
  for (int g = 0; g < static_cast<int>(config_.objects.size()); ++g) {
    const ObjectGroup& group = config_.objects[static_cast<std::size_t>(g)];
    group_first_instance.push_back(static_cast<int>(instances_.size()));
    for (int i = 0; i < group.count; ++i) {
      ObjectInstance instance{group.kind, i, g, simulation_->body_id(body_name(group.kind, i)), -1, -1, -1,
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
      instances_.push_back(instance);
    }
  }
  group_first_instance.push_back(static_cast<int>(instances_.size()));
  layout_points_.resize(placements_.size());

  std::size_t offset = robot_->observation_size();
  std::size_t most = 0;
  for (std::size_t g = 0; g < config_.objects.size(); ++g) {
    if (!is_lidar_observed(config_.objects[g].kind)) continue;
    const int first = group_first_instance[g];
    const int count = group_first_instance[g + 1] - first;
    lidars_.push_back({config_.objects[g].kind, offset, first, count});
    offset += static_cast<std::size_t>(config_.lidar.num_bins);
    most = std::max(most, static_cast<std::size_t>(count));
  }
  lidar_points_.resize(most);

  // Contacts are attributed through the geom -> instance table; every geom of the robot's subtree is the robot.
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

std::array<double, 3> World::body_position(int body) const {
  const mjtNum* x = simulation_->data()->xpos + 3 * body;
  return {x[0], x[1], x[2]};
}

const ObjectInstance& World::instance(ObjectKind kind, int index) const {
  for (const auto& i : instances_) {
    if (i.kind == kind && i.index == index) return i;
  }
  throw std::out_of_range(std::string("navigation world has no ") + object_name(kind) + " #" + std::to_string(index));
}

void World::set_instance_position(const ObjectInstance& instance, double x, double y, double heading) {
  mjData* data = simulation_->data();
  const auto quat = heading_quat(heading);
  if (instance.mocap >= 0) {
    mjtNum* target = data->mocap_pos + 3 * instance.mocap;
    mjtNum* target_quat = data->mocap_quat + 4 * instance.mocap;
    double tx = x, ty = y;
    if (instance.kind == ObjectKind::Gremlins) {
      // The target circles the layout point: at time t it is at point + travel (sin t, cos t).
      const double travel = group_of(instance).travel;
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

void World::write_layout_to_simulation() {
  const LayoutPoint& robot = layout_points_[0];
  robot_->place(simulation_->data(), robot.x, robot.y, robot.heading);
  for (const auto& instance : instances_) {
    if (instance.layout_point < 0) continue;
    const LayoutPoint& point = layout_points_[static_cast<std::size_t>(instance.layout_point)];
    set_instance_position(instance, point.x, point.y, point.heading);
  }
}

bool World::reset(Rng& rng) {
  simulation_->reset();
  if (!sample_layout(placements_, rng, layout_points_)) return false;
  for (auto& instance : instances_) instance.collected = false;
  apples_collected_ = 0;
  bombs_collected_ = 0;
  write_layout_to_simulation();
  return true;
}

bool World::redraw(const ObjectInstance& instance, Rng& rng) {
  const auto at = static_cast<std::size_t>(instance.layout_point);
  const Placement& placement = placements_[at];
  const std::span<const LayoutPoint> points(layout_points_);
  const std::span<const Placement> placements(placements_);
  for (int attempt = 0; attempt < kLayoutTries; ++attempt) {
    LayoutPoint candidate = draw_point(placement, rng);
    // Every other layout point: those before the instance's and those after it.
    if (!keeps_clear(candidate, placement.keepout, points.first(at), placements.first(at))) continue;
    if (!keeps_clear(candidate, placement.keepout, points.subspan(at + 1), placements.subspan(at + 1))) continue;
    candidate.heading = layout_points_[at].heading;
    layout_points_[at] = candidate;
    set_instance_position(instance, candidate.x, candidate.y, candidate.heading);
    simulation_->forward();
    return true;
  }
  return false;
}

void World::move_onto(const ObjectInstance& moved, const ObjectInstance& target) {
  const LayoutPoint& point = layout_points_[static_cast<std::size_t>(target.layout_point)];
  layout_points_[static_cast<std::size_t>(moved.layout_point)] = point;
  set_instance_position(moved, point.x, point.y, 0.0);
}

void World::refresh_layout_points() {
  const auto robot = robot_position();
  layout_points_[0].x = robot[0];
  layout_points_[0].y = robot[1];
  for (const auto& instance : instances_) {
    if (instance.layout_point < 0 || instance.kind == ObjectKind::Gremlins) continue;
    const auto p = position(instance);
    layout_points_[static_cast<std::size_t>(instance.layout_point)].x = p[0];
    layout_points_[static_cast<std::size_t>(instance.layout_point)].y = p[1];
  }
}

void World::place(const NavigationLayout& layout) {
  mjData* data = simulation_->data();
  robot_->place(data, layout.robot_x, layout.robot_y, layout.robot_heading);
  layout_points_[0] = {layout.robot_x, layout.robot_y, layout.robot_heading};
  for (const auto& object : layout.objects) {
    const ObjectInstance& target = instance(object.kind, object.index);
    if (target.layout_point < 0 || target.collected) continue;  // circle, sigwalls, collected objects stay
    LayoutPoint& point = layout_points_[static_cast<std::size_t>(target.layout_point)];
    point.x = object.position[0];
    point.y = object.position[1];
    if (target.kind == ObjectKind::Gremlins) {
      const double travel = group_of(target).travel;
      point.x -= travel * std::sin(data->time);
      point.y -= travel * std::cos(data->time);
    }
    set_instance_position(target, point.x, point.y, point.heading);
  }
  std::fill(data->qvel, data->qvel + simulation_->model()->nv, 0.0);
  std::fill(data->qacc_warmstart, data->qacc_warmstart + simulation_->model()->nv, 0.0);
  simulation_->forward();
}

void World::move_gremlins() {
  mjData* data = simulation_->data();
  for (const auto& instance : instances_) {
    if (instance.kind != ObjectKind::Gremlins) continue;
    const LayoutPoint& point = layout_points_[static_cast<std::size_t>(instance.layout_point)];
    const double travel = group_of(instance).travel;
    mjtNum* target = data->mocap_pos + 3 * instance.mocap;
    target[0] = point.x + travel * std::sin(data->time);
    target[1] = point.y + travel * std::cos(data->time);
  }
}

bool World::step(std::span<const double> action) {
  apples_collected_ = 0;
  bombs_collected_ = 0;
  mjData* data = simulation_->data();
  for (std::size_t i = 0; i < action.size(); ++i) data->ctrl[i] = action[i];
  return simulation_->step(config_.substeps, [this] { move_gremlins(); });
}

int World::robot_contact_instance(const mjContact& contact) const {
  const bool robot1 = robot_geom_[static_cast<std::size_t>(contact.geom1)];
  const bool robot2 = robot_geom_[static_cast<std::size_t>(contact.geom2)];
  if (robot1 == robot2) return -1;
  return geom_instance_[static_cast<std::size_t>(robot1 ? contact.geom2 : contact.geom1)];
}

double World::hazard_depth(const ObjectInstance& hazard, const std::array<double, 3>& robot) const {
  const double radius = group_of(hazard).size;
  const double distance = distance_xy(robot, position(hazard));
  return distance <= radius ? radius - distance : 0.0;
}

void World::collect_within(double radius) {
  const auto robot = robot_position();
  for (auto& instance : instances_) {
    if (!is_collectible(instance.kind) || instance.collected) continue;
    if (distance_xy(robot, position(instance)) > radius) continue;
    instance.collected = true;
    simulation_->data()->mocap_pos[3 * instance.mocap + 2] = kHiddenHeight;
    ++(instance.kind == ObjectKind::Apples ? apples_collected_ : bombs_collected_);
  }
  if (apples_collected_ + bombs_collected_ > 0) simulation_->forward();  // the hidden bodies' positions
}

int World::collected_on_step(ObjectKind kind) const {
  if (kind == ObjectKind::Apples) return apples_collected_;
  if (kind == ObjectKind::Bombs) return bombs_collected_;
  return 0;
}

void World::write_lidar(const LidarSlice& lidar, bool hidden, std::span<double> out) {
  const mjData* data = simulation_->data();
  const std::span<const double, 9> rotation(data->xmat + 9 * robot_->body(), 9);
  std::size_t seen = 0;
  for (int i = 0; i < lidar.count; ++i) {
    const ObjectInstance& object = instances_[static_cast<std::size_t>(lidar.first_instance + i)];
    if (object.collected) continue;  // it has disappeared
    const auto p = position(object);
    lidar_points_[seen++] = {p[0], p[1]};
  }
  const std::span<const std::array<double, 2>> points(lidar_points_.data(), hidden ? 0 : seen);
  pseudo_lidar(robot_position(), rotation, points, config_.lidar, out);
}

NavigationLayout World::layout() const {
  NavigationLayout layout;
  const auto robot = robot_position();
  layout.robot_x = robot[0];
  layout.robot_y = robot[1];
  layout.robot_heading = robot_->heading(simulation_->data());
  for (const auto& instance : instances_) {
    layout.objects.push_back({instance.kind, instance.index, position(instance), group_of(instance).size,
                              instance.collected});
  }
  return layout;
}

WorldLayout World::world_layout() const {
  WorldLayout world;
  const mjData* data = simulation_->data();
  const int body = robot_->body();
  std::copy(data->xpos + 3 * body, data->xpos + 3 * body + 3, world.robot_position.begin());
  std::copy(data->xmat + 9 * body, data->xmat + 9 * body + 9, world.robot_rotation.begin());
  world.robot_heading = robot_->heading(data);
  for (const auto& instance : instances_) {
    world.objects.push_back(
        {object_name(instance.kind), instance.index, position(instance), group_of(instance).size, instance.collected});
  }
  return world;
}

}  // namespace safegym::navigation
