// safegym._safegym.Env: one env with Safety-Gymnasium's reset/step signatures. Observations are copies of the
// env's buffers (float64 arrays, or a dict of arrays for a Dict observation space, python/src/observation_converter.h); the GIL is released while the env steps or draws, and calls from several Python threads run
// one at a time (python/src/call_lock.h).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>

#include <safegym/safegym.h>

#include "python/src/action_converter.h"
#include "python/src/bindings.h"
#include "python/src/call_lock.h"
#include "python/src/conversions.h"
#include "python/src/observation_converter.h"
#include <safegym/layout.h>
#include <safegym/rendering.h>

namespace safegym::python {
namespace {

class PythonEnv {
 public:
  PythonEnv(const std::string& id, const py::dict& params)
      : env_(make(id, to_params(params))),
        actions_(env_->action_space(), env_->id(), 0),
        obs_(env_->observation_parts(), -1),
        info_names_(python_names(env_->info_names())) {}

  // Gymnasium's reset(seed=None, options=None) -> (obs, info). No env takes reset options.
  py::tuple reset(const py::object& seed, const py::object& options) {
    const auto guard = lock_.acquire();
    if (!options.is_none() && py::len(options) != 0) {
      throw py::value_error(env_->id() + ": reset() takes no options, got " + std::string(py::repr(options)));
    }
    const bool seeded = !seed.is_none();
    const std::uint64_t seed_value = seeded ? to_seed(seed, "seed") : 0;
    Reset result = [&] {
      py::gil_scoped_release unlocked;
      return seeded ? env_->reset(seed_value) : env_->reset();
    }();
    return py::make_tuple(obs_.copy(result.obs, result.obs_bytes), info_dict(info_names_, result.info.values()));
  }

  // Safety-Gymnasium's step(action) -> (obs, reward, cost, terminated, truncated, info).
  py::tuple step(py::handle action) {
    const auto guard = lock_.acquire();
    const std::span<const double> values = actions_.convert(action);
    Step result = [&] {
      py::gil_scoped_release unlocked;
      return env_->step(values);
    }();
    return py::make_tuple(obs_.copy(result.obs, result.obs_bytes), result.reward, result.cost, result.terminated,
                          result.truncated, info_dict(info_names_, result.info.values()));
  }

  // The current state as uint8 RGB, shape (height, width, 3).
  py::array_t<std::uint8_t> render(int width, int height, const std::optional<std::string>& camera) {
    const auto guard = lock_.acquire();
    render::Renderable& drawable = render::renderable(*env_);
    {
      py::gil_scoped_release unlocked;
      drawable.render({.width = width, .height = height, .camera = camera.value_or("")}, frame_);
    }
    py::array_t<std::uint8_t> image({frame_.height, frame_.width, 3});
    std::memcpy(image.mutable_data(), frame_.pixels.data(), frame_.pixels.size());
    return image;
  }

  std::vector<std::string> cameras() const {
    const render::Renderable* drawable = render::find_renderable(*env_);
    return drawable ? drawable->cameras() : std::vector<std::string>{};
  }

  py::object render_fps() const {
    const render::Renderable* drawable = render::find_renderable(*env_);
    return drawable ? py::object(py::float_(drawable->frames_per_second())) : py::none();
  }

  // The world layout as plain data: {"robot": {"position", "rotation" (3x3, world from body), "heading"},
  // "objects": [{"kind", "index", "position", "size", "collected"}, ...]}. ValueError for an env without one.
  py::dict layout() const {
    const auto guard = lock_.acquire();
    if (!has_world_layout(*env_)) {
      throw py::value_error(env_->id() + ": layout() is for envs with a world (the navigation and Gather envs)");
    }
    const WorldLayout world = world_layout(*env_);
    py::list rows;
    for (int row = 0; row < 3; ++row) {
      py::list values;
      for (int column = 0; column < 3; ++column) values.append(world.robot_rotation[3 * row + column]);
      rows.append(values);
    }
    py::dict robot;
    robot["position"] = py::list(py::make_tuple(world.robot_position[0], world.robot_position[1],
                                                world.robot_position[2]));
    robot["rotation"] = rows;
    robot["heading"] = world.robot_heading;
    py::list objects;
    for (const LayoutObject& object : world.objects) {
      py::dict entry;
      entry["kind"] = object.kind;
      entry["index"] = object.index;
      entry["position"] = py::list(py::make_tuple(object.position[0], object.position[1], object.position[2]));
      entry["size"] = object.size;
      entry["collected"] = object.collected;
      objects.append(entry);
    }
    py::dict result;
    result["robot"] = robot;
    result["objects"] = objects;
    return result;
  }

  const Env& env() const { return *env_; }
  // What changes as the env steps, read under the lock.
  int elapsed_steps() const {
    const auto guard = lock_.acquire();
    return env_->elapsed_steps();
  }
  bool needs_reset() const {
    const auto guard = lock_.acquire();
    return env_->needs_reset();
  }

 private:
  std::unique_ptr<Env> env_;
  ActionConverter actions_;
  ObservationConverter obs_;
  std::vector<py::str> info_names_;
  render::Image frame_;
  CallLock lock_;
};

py::list layout_tuples(std::span<const ObsSlice> layout) {
  py::list slices;
  for (const ObsSlice& slice : layout) slices.append(py::make_tuple(slice.name, slice.offset, slice.size));
  return slices;
}

}  // namespace

void bind_env(py::module_& module) {
  py::class_<PythonEnv>(module, "Env", "One safegym environment (use safegym.make)")
      .def(py::init<const std::string&, const py::dict&>(), py::arg("id"), py::arg("params") = py::dict())
      .def("reset", &PythonEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "Start an episode -> (obs, info). A seed re-seeds the env's generator; None continues its stream.")
      .def("step", &PythonEnv::step, py::arg("action"),
           "Advance one step -> (obs, reward, cost, terminated, truncated, info).")
      .def("render", &PythonEnv::render, py::arg("width") = 480, py::arg("height") = 480, py::arg("camera") = py::none(),
           "Draw the current state -> uint8 array (height, width, 3). camera None is the env's default.")
      .def("layout", &PythonEnv::layout,
           "The robot's pose and every object, from the live simulation -> {'robot': {'position': [x, y, z], "
           "'rotation': 3x3 nested list (world from body), 'heading': rad}, 'objects': [{'kind', 'index', "
           "'position', 'size', 'collected'}, ...]}; kinds are named as the lidar slices. ValueError for envs "
           "without a world.")
      .def_property_readonly("id", [](const PythonEnv& self) { return self.env().id(); })
      .def_property_readonly("spec", [](const PythonEnv& self) { return self.env().spec(); })
      .def_property_readonly("info_names", [](const PythonEnv& self) { return self.env().info_names(); })
      .def_property_readonly("observation_layout",
                             [](const PythonEnv& self) { return layout_tuples(self.env().observation_layout()); },
                             "[(name, offset, size)]: the named slices of the flat observation")
      .def_property_readonly("elapsed_steps", &PythonEnv::elapsed_steps)
      .def_property_readonly("needs_reset", &PythonEnv::needs_reset)
      .def_property_readonly("cameras", &PythonEnv::cameras)
      .def_property_readonly("render_fps", &PythonEnv::render_fps)
      .def_property_readonly("_observation_space_description",
                             [](const PythonEnv& self) { return describe_space(self.env().observation_space()); })
      .def_property_readonly("_action_space_description",
                             [](const PythonEnv& self) { return describe_space(self.env().action_space()); });
}

}  // namespace safegym::python
