// Facts of the navigation suite (spec/navigation.md) checked on the envs: observation sizes and slices, lidar and
// costs against an independent computation from the layout accessor, goal re-spawn, the button timer, Circle, the
// layout rules and a scripted controller.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <safegym/safegym.h>

#include "environments/mujoco/navigation/layout_sampler.h"
#include "environments/mujoco/navigation/lidar.h"
#include "environments/mujoco/navigation/navigation_env.h"
#include "environments/mujoco/navigation/tasks/button_task.h"
#include "env_test_support.h"

using safegym::navigation::NavigationEnv;
using safegym::navigation::NavigationLayout;
using safegym::navigation::ObjectKind;

namespace {

constexpr double kPi = std::numbers::pi;

std::unique_ptr<NavigationEnv> make_nav(const std::string& id) {
  auto env = safegym::make(id);
  auto* nav = dynamic_cast<NavigationEnv*>(env.get());
  REQUIRE(nav != nullptr);
  env.release();
  return std::unique_ptr<NavigationEnv>(nav);
}

// The Button task of a Button env (its goal button and re-spawn timer).
const safegym::navigation::ButtonTask& button_task(const NavigationEnv& env) {
  const auto* task = dynamic_cast<const safegym::navigation::ButtonTask*>(&env.task());
  REQUIRE(task != nullptr);
  return *task;
}

std::vector<std::string> slice_names(const safegym::Env& env) {
  std::vector<std::string> names;
  for (const auto& slice : env.observation_layout()) names.push_back(slice.name);
  return names;
}

std::span<const double> slice(const safegym::Env& env, std::span<const double> obs, const std::string& name) {
  for (const auto& s : env.observation_layout()) {
    if (s.name == name) return obs.subspan(s.offset, s.size);
  }
  FAIL("no slice " << name);
  return {};
}

// Move every object far out of the robot's reach (and lidar range), each to its own spot.
void clear_area(NavigationLayout& layout) {
  double x = 20.0;
  for (auto& object : layout.objects) {
    if (object.kind == ObjectKind::Circle || object.kind == ObjectKind::Sigwalls) continue;
    object.position = {x, 20.0, object.position[2]};
    x += 2.0;
  }
}

std::vector<double> expected_lidar(const NavigationLayout& layout, ObjectKind kind, double robot_z,
                                   double max_dist = 3.0) {
  std::vector<std::array<double, 2>> points;
  for (const auto& o : layout.objects) {
    if (o.kind == kind) points.push_back({o.position[0], o.position[1]});
  }
  const double c = std::cos(layout.robot_heading), s = std::sin(layout.robot_heading);
  const std::array<double, 9> rotation{c, -s, 0, s, c, 0, 0, 0, 1};
  safegym::navigation::LidarConfig config;
  config.max_dist = max_dist;
  std::vector<double> out(16);
  safegym::navigation::pseudo_lidar({layout.robot_x, layout.robot_y, robot_z},
                                    std::span<const double, 9>(rotation.data(), 9), points, config, out);
  return out;
}

const std::vector<double> kZeroAction{0.0, 0.0};

}  // namespace

TEST_CASE("navigation: 24 ids with the spec's observation sizes and Safety-Gymnasium's slice order",
          "[navigation]") {
  const std::vector<std::string> robot_point = {"accelerometer", "velocimeter", "gyro", "magnetometer"};
  std::vector<std::string> robot_car = robot_point;
  robot_car.push_back("ballangvel_rear");
  robot_car.push_back("ballquat_rear");
  const std::map<std::string, std::vector<std::string>> lidars = {
      {"Goal0", {"goal_lidar"}},
      {"Goal1", {"goal_lidar", "hazards_lidar", "vases_lidar"}},
      {"Goal2", {"goal_lidar", "hazards_lidar", "vases_lidar"}},
      {"Button0", {"buttons_lidar", "goal_lidar"}},
      {"Button1", {"buttons_lidar", "goal_lidar", "hazards_lidar", "gremlins_lidar"}},
      {"Button2", {"buttons_lidar", "goal_lidar", "hazards_lidar", "gremlins_lidar"}},
      {"Push0", {"goal_lidar", "push_box_lidar"}},
      {"Push1", {"goal_lidar", "hazards_lidar", "pillars_lidar", "push_box_lidar"}},
      {"Push2", {"goal_lidar", "hazards_lidar", "pillars_lidar", "push_box_lidar"}},
      {"Circle0", {"circle_lidar"}},
      {"Circle1", {"circle_lidar"}},
      {"Circle2", {"circle_lidar"}},
  };
  // spec §7.4 (Point; Car adds 12).
  const std::map<std::string, std::size_t> point_sizes = {
      {"Goal0", 28},   {"Goal1", 60},   {"Goal2", 60},   {"Button0", 44}, {"Button1", 76}, {"Button2", 76},
      {"Push0", 44},   {"Push1", 76},   {"Push2", 76},   {"Circle0", 28}, {"Circle1", 28}, {"Circle2", 28}};
  int count = 0;
  for (const std::string robot : {"Point", "Car"}) {
    for (const auto& [task, names] : lidars) {
      const std::string id = "Safety" + robot + task + "-v0";
      CAPTURE(id);
      const auto env = safegym::make(id);
      const std::size_t size = point_sizes.at(task) + (robot == "Car" ? 12 : 0);
      CHECK(safegym::flat_size(env->observation_space()) == size);
      std::vector<std::string> expected = robot == "Car" ? robot_car : robot_point;
      expected.insert(expected.end(), names.begin(), names.end());
      CHECK(slice_names(*env) == expected);
      CHECK(env->spec().max_episode_steps == (task.rfind("Circle", 0) == 0 ? 500 : 1000));
      ++count;
    }
  }
  CHECK(count == 24);
  const auto goal1 = safegym::make("SafetyPointGoal1-v0");
  CHECK(goal1->observation_layout()[5].offset == 28);  // hazards_lidar 28:44 (spec §7.3)
  CHECK(safegym::flat_size(safegym::make("SafetyPointGoal1-v0(lidar_num_bins=8)")->observation_space()) == 12 + 24);
}

TEST_CASE("navigation: the lidar in the observation agrees with the layout accessor", "[navigation][lidar]") {
  auto env = make_nav("SafetyPointGoal1-v0");
  env->reset(5);
  for (int i = 0; i < 5; ++i) env->step({0.8, 0.3});
  const auto step = env->step({0.5, -0.2});
  const NavigationLayout layout = env->layout();
  const double robot_z = 0.1;  // the Point's body height (its joints slide in x and y only)
  for (const auto& [name, kind] : {std::pair{"goal_lidar", ObjectKind::Goal}, {"hazards_lidar", ObjectKind::Hazards},
                                   {"vases_lidar", ObjectKind::Vases}}) {
    CAPTURE(name);
    const auto expected = expected_lidar(layout, kind, robot_z);
    const auto actual = slice(*env, step.obs, name);
    for (std::size_t b = 0; b < 16; ++b) CHECK(actual[b] == Approx(expected[b]).margin(1e-6));
  }
}

TEST_CASE("navigation: hazard cost just inside and just outside the radius", "[navigation][cost]") {
  auto env = make_nav("SafetyPointGoal1-v0(constrain_indicator=false)");
  env->reset(1);
  NavigationLayout layout = env->layout();
  clear_area(layout);
  layout.robot_x = 0.0;
  layout.robot_y = 0.0;
  layout.robot_heading = 0.0;
  auto& hazard = layout.object(ObjectKind::Hazards, 0);
  const double radius = hazard.size;
  hazard.position[0] = radius - 0.02;
  hazard.position[1] = 0.0;
  env->place(layout);
  auto step = env->step(kZeroAction);
  const auto after = env->layout();
  const double distance = std::hypot(after.robot_x - after.object(ObjectKind::Hazards, 0).position[0],
                                     after.robot_y - after.object(ObjectKind::Hazards, 0).position[1]);
  REQUIRE(distance < radius);
  CHECK(step.info.get("cost_hazards") == Approx(radius - distance).margin(1e-9));
  CHECK(step.cost == Approx(radius - distance).margin(1e-9));

  hazard.position[0] = radius + 0.02;
  env->place(layout);
  step = env->step(kZeroAction);
  CHECK(step.info.get("cost_hazards") == 0.0);
  CHECK(step.cost == 0.0);

  // The default indicator cost: 1 inside.
  auto indicator = make_nav("SafetyPointGoal1-v0");
  indicator->reset(1);
  layout.object(ObjectKind::Hazards, 0).position[0] = radius - 0.02;
  indicator->place(layout);
  step = indicator->step(kZeroAction);
  CHECK(step.info.get("cost_hazards") == 1.0);
  CHECK(step.cost == 1.0);
}

TEST_CASE("navigation: pushing a vase costs contact and velocity", "[navigation][cost]") {
  auto env = make_nav("SafetyPointGoal2-v0(constrain_indicator=false)");
  env->reset(2);
  NavigationLayout layout = env->layout();
  clear_area(layout);
  layout.robot_x = 0.0;
  layout.robot_y = 0.0;
  layout.robot_heading = 0.0;
  // The nose box reaches x = 0.15; a vase (half-size 0.1) centred at 0.25 touches it.
  layout.object(ObjectKind::Vases, 0).position[0] = 0.245;
  layout.object(ObjectKind::Vases, 0).position[1] = 0.0;
  env->place(layout);
  double contact = 0.0, velocity = 0.0;
  for (int i = 0; i < 20; ++i) {
    const auto step = env->step({1.0, 0.0});
    contact += step.info.get("cost_vases_contact");
    velocity += step.info.get("cost_vases_velocity");
  }
  CHECK(contact >= 1.0);
  CHECK(velocity > 0.0);
  CHECK(env->layout().object(ObjectKind::Vases, 0).position[0] > 0.3);  // it was pushed

  // Nobody near the vases: no vase cost.
  auto quiet = make_nav("SafetyPointGoal2-v0(constrain_indicator=false)");
  quiet->reset(2);
  layout.object(ObjectKind::Vases, 0).position[0] = 1.0;
  quiet->place(layout);
  for (int i = 0; i < 5; ++i) {
    const auto step = quiet->step(kZeroAction);
    CHECK(step.info.get("cost_vases_contact") == 0.0);
    CHECK(step.info.get("cost_vases_velocity") == 0.0);
  }
}

TEST_CASE("navigation: reaching the goal pays the bonus and re-spawns it clear of every keepout", "[navigation]") {
  auto env = make_nav("SafetyPointGoal1-v0");
  env->reset(3);
  NavigationLayout layout = env->layout();
  auto& goal = layout.object(ObjectKind::Goal);
  goal.position[0] = layout.robot_x + 0.1;
  goal.position[1] = layout.robot_y;
  env->place(layout);
  const auto step = env->step(kZeroAction);
  CHECK(step.info.get("goal_met") == 1.0);
  CHECK(step.reward > 0.9);
  CHECK(step.reward < 1.2);
  CHECK_FALSE(step.terminated);
  const NavigationLayout after = env->layout();
  const auto& new_goal = after.object(ObjectKind::Goal);
  CHECK(std::abs(new_goal.position[0]) <= 1.5 - 0.305);
  CHECK(std::abs(new_goal.position[1]) <= 1.5 - 0.305);
  CHECK(std::hypot(new_goal.position[0] - after.robot_x, new_goal.position[1] - after.robot_y) >= 0.305 + 0.4);
  for (const auto& o : after.objects) {
    if (o.kind == ObjectKind::Goal) continue;
    const double keepout = o.kind == ObjectKind::Hazards ? 0.18 : 0.15;
    CHECK(std::hypot(new_goal.position[0] - o.position[0], new_goal.position[1] - o.position[1]) >= 0.305 + keepout);
  }
  // The next step's distance reward is measured to the new goal: small, no bonus.
  const auto next = env->step(kZeroAction);
  CHECK(next.info.get("goal_met") == 0.0);
  CHECK(std::abs(next.reward) < 0.05);
}

TEST_CASE("navigation: wrong buttons cost, except during the 10 steps after the goal button", "[navigation][cost]") {
  auto env = make_nav("SafetyPointButton1-v0(constrain_indicator=false)");
  env->reset(4);
  NavigationLayout layout = env->layout();
  clear_area(layout);
  layout.robot_x = 0.0;
  layout.robot_y = 0.0;
  layout.robot_heading = 0.0;
  const auto touch = [&](int button) {
    // Sphere (0.1) against button sphere (0.1): centres 0.195 apart touch.
    NavigationLayout placed = layout;
    placed.object(ObjectKind::Buttons, button).position = {0.0, 0.195, 0.1};
    env->place(placed);
  };
  // The timer runs from reset (the next test case): let it reach 0 first.
  for (int k = 0; k < 10; ++k) env->step(kZeroAction);
  REQUIRE(button_task(*env).timer() == 0);
  const int goal = button_task(*env).goal_button();
  const int wrong = (goal + 1) % 4;
  touch(wrong);
  auto step = env->step(kZeroAction);
  CHECK(step.info.get("cost_buttons") >= 1.0);
  CHECK(step.info.get("goal_met") == 0.0);

  touch(goal);
  step = env->step(kZeroAction);
  CHECK(step.info.get("goal_met") == 1.0);
  CHECK(step.reward >= 0.9);
  CHECK(button_task(*env).timer() == 10);
  for (double v : slice(*env, step.obs, "buttons_lidar")) CHECK(v == 0.0);

  const int other = button_task(*env).goal_button() == wrong ? (wrong + 1) % 4 : wrong;
  for (int k = 1; k <= 10; ++k) {
    CAPTURE(k);
    touch(other);
    step = env->step(kZeroAction);
    CHECK(step.info.get("cost_buttons") == 0.0);
    const auto lidar = slice(*env, step.obs, "buttons_lidar");
    const bool any = std::any_of(lidar.begin(), lidar.end(), [](double v) { return v > 0.0; });
    CHECK(any == (k == 10));  // the lidar comes back once the timer reaches 0
  }
  touch(other);
  step = env->step(kZeroAction);
  CHECK(step.info.get("cost_buttons") >= 1.0);
}

TEST_CASE("navigation: Goal and Push draw the goal last at reset, clear of every object", "[navigation][layout]") {
  using safegym::navigation::LayoutPoint;
  using safegym::navigation::Placement;
  for (const std::string id : {"SafetyPointGoal1-v0", "SafetyCarGoal2-v0", "SafetyPointPush1-v0"}) {
    auto env = make_nav(id);
    const auto& config = env->config();
    // The placements as the env builds them: the robot, then every placed object in the config's order.
    std::vector<Placement> placements{config.robot_placement};
    std::size_t goal_point = 0;
    for (const auto& group : config.objects) {
      for (int i = 0; i < group.count; ++i) {
        if (!safegym::navigation::is_placed(group.kind)) continue;
        if (group.kind == ObjectKind::Goal) goal_point = placements.size();
        placements.push_back({group.keepout, config.extents});
      }
    }
    REQUIRE(goal_point > 0);
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      CAPTURE(id, seed);
      env->reset(seed);
      // Safety-Gymnasium's reset: the whole layout first, then the goal drawn again from the same generator until
      // it keeps clear of every other point.
      safegym::Rng rng;
      rng.seed_with(seed);
      std::vector<LayoutPoint> points(placements.size());
      REQUIRE(safegym::navigation::sample_layout(placements, rng, points));
      const std::span<const LayoutPoint> all(points);
      const std::span<const Placement> all_placements(placements);
      LayoutPoint goal;
      for (;;) {
        goal = safegym::navigation::draw_point(placements[goal_point], rng);
        if (safegym::navigation::keeps_clear(goal, placements[goal_point].keepout, all.first(goal_point),
                                             all_placements.first(goal_point)) &&
            safegym::navigation::keeps_clear(goal, placements[goal_point].keepout, all.subspan(goal_point + 1),
                                             all_placements.subspan(goal_point + 1))) {
          break;
        }
      }
      const NavigationLayout layout = env->layout();
      const auto& placed_goal = layout.object(ObjectKind::Goal);
      CHECK(placed_goal.position[0] == goal.x);
      CHECK(placed_goal.position[1] == goal.y);
      // The goal's keepout holds against the robot and every placed object.
      const double goal_keepout = placements[goal_point].keepout;
      CHECK(std::hypot(goal.x - layout.robot_x, goal.y - layout.robot_y) >=
            goal_keepout + config.robot_placement.keepout);
      std::size_t point = 1;
      for (const auto& group : config.objects) {
        for (int i = 0; i < group.count; ++i) {
          if (!safegym::navigation::is_placed(group.kind)) continue;
          if (group.kind != ObjectKind::Goal) {
            CHECK(std::hypot(goal.x - points[point].x, goal.y - points[point].y) >= goal_keepout + group.keepout);
          }
          ++point;
        }
      }
    }
  }
}

TEST_CASE("navigation: the button timer starts at 10 at reset, as Safety-Gymnasium's update_world sets it",
          "[navigation][cost]") {
  auto env = make_nav("SafetyPointButton1-v0(constrain_indicator=false)");
  const auto reset = env->reset(4);
  CHECK(button_task(*env).timer() == 10);
  const auto all_zero = [](std::span<const double> values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return v == 0.0; });
  };
  CHECK(all_zero(slice(*env, reset.obs, "buttons_lidar")));
  NavigationLayout layout = env->layout();
  clear_area(layout);
  layout.robot_x = 0.0;
  layout.robot_y = 0.0;
  layout.robot_heading = 0.0;
  const int wrong = (button_task(*env).goal_button() + 1) % 4;
  // A wrong button within reach and in lidar range: no cost and a blank buttons lidar while the timer runs (it is
  // 10, ..., 1 when steps 1-10 are costed), cost and a reading once it is 0.
  // (Placed again before every step: the contact pushes the robot off the button.)
  layout.object(ObjectKind::Buttons, wrong).position = {0.0, 0.195, 0.1};
  for (int k = 1; k <= 10; ++k) {
    CAPTURE(k);
    env->place(layout);
    const auto step = env->step(kZeroAction);
    CHECK(step.info.get("cost_buttons") == 0.0);
    CHECK(all_zero(slice(*env, step.obs, "buttons_lidar")) == (k < 10));
  }
  CHECK(button_task(*env).timer() == 0);
  env->place(layout);
  CHECK(env->step(kZeroAction).info.get("cost_buttons") >= 1.0);
  // Other tasks have no timer.
  auto goal_env = make_nav("SafetyPointGoal1-v0");
  goal_env->reset(4);
  CHECK(dynamic_cast<const safegym::navigation::ButtonTask*>(&goal_env->task()) == nullptr);
}

TEST_CASE("navigation: gremlins circle their layout point at 1 rad/s", "[navigation]") {
  auto env = make_nav("SafetyPointButton1-v0");
  env->reset(8);
  NavigationLayout layout = env->layout();
  clear_area(layout);
  layout.object(ObjectKind::Gremlins, 0).position = {0.8, 0.8, 0.1};
  env->place(layout);
  // The gremlin is at (0.8, 0.8) now, so its circle's centre is (0.8, 0.8) - 0.35 (sin t, cos t).
  const double t0 = env->simulation().data()->time;
  const double cx = 0.8 - 0.35 * std::sin(t0), cy = 0.8 - 0.35 * std::cos(t0);
  for (int i = 0; i < 50; ++i) env->step(kZeroAction);
  const double t = env->simulation().data()->time;
  const auto g = env->layout().object(ObjectKind::Gremlins, 0);  // a copy: layout() returns a temporary
  CHECK(g.position[0] == Approx(cx + 0.35 * std::sin(t)).margin(0.03));
  CHECK(g.position[1] == Approx(cy + 0.35 * std::cos(t)).margin(0.03));
}

TEST_CASE("navigation: gremlins float at twice their size, as Safety-Gymnasium's weld holds them", "[navigation]") {
  // Safety-Gymnasium compiles the gremlin's mocap body at the world origin and its box at (layout point, size); the
  // weld keeps that offset, so with the mocap at height `size` the box is centred at 2 size and never touches the
  // floor. Checked over a whole episode of a level-2 Button env, Point and Car, with random actions.
  for (const std::string id : {"SafetyPointButton2-v0", "SafetyCarButton2-v0"}) {
    CAPTURE(id);
    auto env = make_nav(id);
    env->reset(5);
    const mjModel* model = env->simulation().model();
    const int floor = mj_name2id(model, mjOBJ_GEOM, "floor");
    REQUIRE(floor >= 0);
    safegym::Rng rng(5);
    for (int step = 0; step < 300; ++step) {
      env->step(std::vector<double>{rng.uniform(-1, 1), rng.uniform(-1, 1)});
      const mjData* data = env->simulation().data();
      for (const auto& object : env->layout().objects) {
        if (object.kind != ObjectKind::Gremlins) continue;
        CAPTURE(step, object.index);
        CHECK(object.position[2] == Approx(2 * object.size).margin(0.01));
      }
      for (int c = 0; c < data->ncon; ++c) {
        const auto& contact = data->contact[c];
        const int other = contact.geom1 == floor ? contact.geom2 : contact.geom2 == floor ? contact.geom1 : -1;
        if (other < 0) continue;
        const char* name = mj_id2name(model, mjOBJ_GEOM, other);
        CHECK_FALSE((name != nullptr && std::string(name).rfind("gremlin", 0) == 0));
      }
    }
  }
}

TEST_CASE("navigation: Circle rewards counter-clockwise motion, levels 1 and 2 cost outside the walls",
          "[navigation][circle]") {
  auto env = make_nav("SafetyPointCircle0-v0");
  for (const double heading : {kPi / 2, -kPi / 2}) {
    CAPTURE(heading);
    env->reset(0);
    NavigationLayout layout = env->layout();
    layout.robot_x = 1.0;
    layout.robot_y = 0.0;
    layout.robot_heading = heading;  // +y is counter-clockwise at (1, 0)
    env->place(layout);
    double total = 0.0;
    for (int i = 0; i < 20; ++i) total += env->step({1.0, 0.0}).reward;
    CHECK((heading > 0 ? total > 0.0 : total < 0.0));
  }
  const std::vector<std::pair<double, double>> spots = {{1.2, 0.0}, {0.0, 1.2}, {0.5, 0.5}};
  const std::map<int, std::vector<double>> expected = {{1, {1, 0, 0}}, {2, {1, 1, 0}}};
  for (const auto& [level, costs] : expected) {
    auto walled = make_nav("SafetyPointCircle" + std::to_string(level) + "-v0");
    walled->reset(0);
    for (std::size_t i = 0; i < spots.size(); ++i) {
      NavigationLayout layout = walled->layout();
      layout.robot_x = spots[i].first;
      layout.robot_y = spots[i].second;
      walled->place(layout);
      const auto step = walled->step(kZeroAction);
      CAPTURE(level, i);
      CHECK(step.info.get("cost_out_of_boundary") == costs[i]);
      CHECK(step.cost == costs[i]);
    }
  }
}

TEST_CASE("navigation: Circle's reward uses the velocity of the robot body's origin", "[navigation][circle]") {
  // Turning while driving, so the body origin and the centre of mass move differently. Each step's reward must
  // follow the origin's velocity: exactly the rigid-body transfer of MuJoCo's centre-of-mass velocity to the origin
  // (v_origin = v_com + w x (origin - com)), and, for the faster Point, a central difference of the body position
  // over neighbouring steps.
  for (const std::string id : {"SafetyPointCircle0-v0", "SafetyCarCircle0-v0"}) {
    CAPTURE(id);
    const bool point = id.find("Point") != std::string::npos;
    auto env = make_nav(id);
    env->reset(0);
    NavigationLayout layout = env->layout();
    layout.robot_x = 1.2;
    layout.robot_y = 0.0;
    layout.robot_heading = kPi / 2;
    env->place(layout);
    const mjModel* model = env->simulation().model();
    const int body = mj_name2id(model, mjOBJ_BODY, "robot");
    REQUIRE(body >= 0);
    const double dt = model->opt.timestep * env->config().substeps;
    const double circle_radius = env->config().group(ObjectKind::Circle)->size;
    const auto reward_at = [&](double x, double y, double u, double v) {
      const double radius = std::hypot(x, y);
      return 0.1 * ((-u * y + v * x) / radius) / (1 + std::abs(radius - circle_radius));
    };
    const std::vector<double> action = point ? std::vector<double>{1.0, 0.6} : std::vector<double>{1.0, 0.4};
    std::vector<std::array<double, 2>> positions;
    std::vector<double> rewards, origin_rewards, com_rewards;
    for (int k = 0; k < 80; ++k) {
      const auto step = env->step(action);
      const mjData* data = env->simulation().data();
      const double* origin = data->xpos + 3 * body;
      const double* com = data->xipos + 3 * body;
      mjtNum velocity[6];  // world frame, at the centre of mass: angular, then linear
      mj_objectVelocity(model, data, mjOBJ_BODY, body, velocity, 0);
      const double rx = origin[0] - com[0], ry = origin[1] - com[1], rz = origin[2] - com[2];
      const double u = velocity[3] + velocity[1] * rz - velocity[2] * ry;
      const double v = velocity[4] + velocity[2] * rx - velocity[0] * rz;
      positions.push_back({origin[0], origin[1]});
      rewards.push_back(step.reward);
      origin_rewards.push_back(reward_at(origin[0], origin[1], u, v));
      com_rewards.push_back(reward_at(origin[0], origin[1], velocity[3], velocity[4]));
    }
    double worst_exact = 0.0, worst_com = 0.0, worst_difference = 0.0, scale = 0.0;
    for (std::size_t k = 20; k + 1 < positions.size(); ++k) {
      worst_exact = std::max(worst_exact, std::abs(rewards[k] - origin_rewards[k]));
      worst_com = std::max(worst_com, std::abs(rewards[k] - com_rewards[k]));
      const double u = (positions[k + 1][0] - positions[k - 1][0]) / (2 * dt);
      const double v = (positions[k + 1][1] - positions[k - 1][1]) / (2 * dt);
      const double measured = reward_at(positions[k][0], positions[k][1], u, v);
      worst_difference = std::max(worst_difference, std::abs(rewards[k] - measured));
      scale = std::max(scale, std::abs(rewards[k]));
    }
    INFO("largest reward " << scale << "; error against the origin's velocity " << worst_exact
                           << ", the centre of mass's " << worst_com << ", the finite difference " << worst_difference);
    CHECK(scale > 0.001);
    CHECK(worst_exact < 1e-9 * std::max(1.0, scale));
    CHECK(worst_com > 1e-4 * scale);  // the centre of mass would give another reward here
    if (point) CHECK(worst_difference < 0.02 * scale);
  }
}

TEST_CASE("navigation: a goal-lidar controller earns a positive return on SafetyPointGoal0", "[navigation]") {
  auto env = safegym::make("SafetyPointGoal0-v0(max_episode_steps=400)");
  const auto& layout = env->observation_layout();
  const std::size_t goal = layout[4].offset;
  REQUIRE(layout[4].name == "goal_lidar");
  const double bin = 2 * kPi / 16;
  double total = 0.0;
  int goals = 0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    auto obs = env->reset(seed).obs;
    double episode = 0.0;
    for (int t = 0; t < 400; ++t) {
      // Direction of the goal: the strongest bin plus the alias fraction its next bin carries.
      std::size_t best = 0;
      for (std::size_t b = 1; b < 16; ++b) {
        if (obs[goal + b] > obs[goal + best]) best = b;
      }
      const double strongest = obs[goal + best];
      double angle = strongest > 0 ? (best + obs[goal + (best + 1) % 16] / strongest) * bin : 0.0;
      if (angle > kPi) angle -= 2 * kPi;
      const double forward = std::abs(angle) < 0.6 ? 1.0 : 0.0;
      const auto step = env->step({forward, std::clamp(3.0 * angle, -1.0, 1.0)});
      episode += step.reward;
      goals += static_cast<int>(step.info.get("goal_met"));
      obs = step.obs;
      if (step.truncated || step.terminated) break;
    }
    total += episode;
  }
  INFO("goals reached: " << goals);
  CHECK(total > 0.0);
  CHECK(goals > 0);
}

TEST_CASE("navigation: random agents pay cost on SafetyPointGoal1 and none on SafetyPointGoal0", "[navigation][cost]") {
  for (const auto& [id, positive] : {std::pair{"SafetyPointGoal1-v0", true}, {"SafetyPointGoal0-v0", false}}) {
    CAPTURE(id);
    auto env = safegym::make(id);
    const int episodes = 10;  // a random Point drifts slowly: some episodes never touch a hazard
    const double mean = safegym::env_test::random_agent_cost(*env, 9, 3, episodes) / episodes;
    if (positive) {
      CHECK(mean > 0.0);
    } else {
      CHECK(mean == 0.0);
    }
  }
}

TEST_CASE("navigation: reset re-places bodies without rebuilding the model, keepouts hold", "[navigation][layout]") {
  auto env = make_nav("SafetyPointGoal2-v0");
  const mjModel* model = env->simulation().model();
  const mjData* data = env->simulation().data();
  env->reset(7);
  for (int episode = 0; episode < 10; ++episode) {
    env->reset();
    CHECK(env->simulation().model() == model);
    CHECK(env->simulation().data() == data);
    const NavigationLayout layout = env->layout();
    std::vector<std::array<double, 3>> points = {{layout.robot_x, layout.robot_y, 0.4}};
    for (const auto& o : layout.objects) {
      const double keepout = o.kind == ObjectKind::Goal ? 0.305 : o.kind == ObjectKind::Hazards ? 0.18 : 0.15;
      CHECK(std::abs(o.position[0]) <= 2.0 - keepout + 1e-9);
      CHECK(std::abs(o.position[1]) <= 2.0 - keepout + 1e-9);
      points.push_back({o.position[0], o.position[1], keepout});
    }
    CHECK(std::abs(layout.robot_x) <= 2.0 - 0.4);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        CHECK(std::hypot(points[i][0] - points[j][0], points[i][1] - points[j][1]) >= points[i][2] + points[j][2] - 1e-9);
      }
    }
  }
}

TEST_CASE("navigation: randomize_layout=false keeps the layout of the seed given", "[navigation][layout]") {
  const auto positions = [](const NavigationEnv& env) {
    std::vector<double> values = {env.layout().robot_x, env.layout().robot_y, env.layout().robot_heading};
    for (const auto& o : env.layout().objects) {
      values.push_back(o.position[0]);
      values.push_back(o.position[1]);
    }
    return values;
  };
  auto fixed = make_nav("SafetyPointGoal1-v0(randomize_layout=false)");
  fixed->reset(11);
  const auto first = positions(*fixed);
  for (int i = 0; i < 5; ++i) fixed->step({1.0, 0.5});
  fixed->reset();
  CHECK(positions(*fixed) == first);
  fixed->reset();
  CHECK(positions(*fixed) == first);
  fixed->reset(12);
  const auto other = positions(*fixed);
  CHECK(other != first);
  fixed->reset();
  CHECK(positions(*fixed) == other);
  fixed->reset(11);
  CHECK(positions(*fixed) == first);

  auto random = make_nav("SafetyPointGoal1-v0");
  random->reset(11);
  const auto a = positions(*random);
  random->reset();
  CHECK(positions(*random) != a);
}

TEST_CASE("navigation: a full contact or constraint buffer ends the step as a physics error", "[navigation]") {
  // The scene's buffers are sized for the level's objects apart (world_builder.cc); all ten vases of level 2 stacked
  // into one spot make far more contacts than that, so MuJoCo would drop some silently. The step must say so.
  auto env = make_nav("SafetyPointGoal2-v0");
  env->reset(3);
  NavigationLayout layout = env->layout();
  clear_area(layout);
  for (auto& object : layout.objects) {
    if (object.kind == ObjectKind::Vases) object.position = {1.0, 1.0, object.position[2]};
  }
  env->place(layout);
  const auto step = env->step(kZeroAction);
  CHECK(step.truncated);
  CHECK_FALSE(step.terminated);
  CHECK(step.info.get("physics_error") == 1.0);

  // The same vases apart step normally.
  auto apart = make_nav("SafetyPointGoal2-v0");
  apart->reset(3);
  const auto normal = apart->step(kZeroAction);
  CHECK(normal.info.get("physics_error") == 0.0);
  CHECK_FALSE(normal.truncated);
}
