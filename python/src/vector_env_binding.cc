// safegym._safegym.VectorEnv: the core's VectorEnv with numpy batches of shape (num_envs, ...), made in C++ with
// no per-env work in Python; the GIL is released while the batch steps, and calls from several Python threads run
// one at a time (python/src/call_lock.h). By default each array is a fresh copy;
// with copy=False they are read-only views of the VectorEnv's own batch buffers (the same memory at every step,
// so the same array objects are returned each time and overwritten by the next step), which saves the copies
// when the batch step is short. In same-step mode the terminal observations and info come in info["final_obs"]
// and info["final_info"], with the masks info["_final_obs"] and info["_final_info"].
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include <safegym/safegym.h>

#include "python/src/action_converter.h"
#include "python/src/bindings.h"
#include "python/src/call_lock.h"
#include "python/src/conversions.h"
#include "python/src/observation_converter.h"

namespace safegym::python {
namespace {

AutoresetMode to_autoreset_mode(const std::string& name) {
  for (AutoresetMode mode : {AutoresetMode::NextStep, AutoresetMode::SameStep}) {
    if (name == to_string(mode)) return mode;
  }
  throw py::value_error("autoreset_mode '" + name + "' is not one of: next_step, same_step");
}

// A read-only array over `data` that keeps `owner` (a capsule holding the VectorEnv) alive as long as it lives.
template <typename T>
py::array read_only_view(const T* data, const Shape& shape, const Shape& strides, const py::capsule& owner) {
  py::array view(py::dtype::of<T>(), shape, strides, data, owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

template <typename T>
py::array read_only_view(std::span<const T> data, const Shape& shape, const py::capsule& owner) {
  return read_only_view(data.data(), shape, {}, owner);
}

// {name: (rows,) view} of the columns of a row-major rows x names.size() block.
py::dict info_column_views(const std::vector<py::str>& names, std::span<const double> values, py::ssize_t rows,
                           const py::capsule& owner) {
  const auto row_stride = static_cast<py::ssize_t>(names.size() * sizeof(double));
  py::dict info;
  for (std::size_t column = 0; column < names.size(); ++column) {
    info[names[column]] = read_only_view(values.data() + column, {rows}, {row_stride}, owner);
  }
  return info;
}

class PythonVectorEnv {
 public:
  PythonVectorEnv(const std::string& id, int num_envs, int num_threads, const py::handle& seed,
                  const std::string& autoreset_mode, bool copy, const py::dict& params)
      : envs_(std::make_shared<VectorEnv>(id, num_envs,
                                          VectorEnvOptions{.num_threads = num_threads,
                                                           .seed = to_seed(seed, "seed"),
                                                           .autoreset_mode = to_autoreset_mode(autoreset_mode),
                                                           .params = to_params(params)})),
        copy_(copy),
        actions_(envs_->action_space(), "VectorEnv(" + envs_->spec().id + ")", num_envs),
        obs_(envs_->observation_parts(), num_envs),
        info_names_(python_names(envs_->info_names())) {}

  // -> (obs, info) of every env; the first call seeds env i with seed + i, unless `seeds` (one per env) is given.
  py::tuple reset(const py::handle& seeds) {
    const auto guard = lock_.acquire();
    std::vector<std::uint64_t> values;
    if (!seeds.is_none()) {
      for (const py::handle seed : seeds) values.push_back(to_seed(seed, "seed"));
    }
    VectorStep batch = [&] {
      py::gil_scoped_release unlocked;
      return seeds.is_none() ? envs_->reset() : envs_->reset(values);
    }();
    if (!copy_) return py::make_tuple(views(batch)[0], views(batch)[5]);
    return py::make_tuple(obs_.copy(batch.obs, batch.obs_bytes), batch_info(batch));
  }

  // actions: (num_envs, *action shape) -> (obs, reward, cost, terminated, truncated, info), each (num_envs, ...).
  py::tuple step(py::handle actions) {
    const auto guard = lock_.acquire();
    const std::span<const double> values = actions_.convert(actions);
    VectorStep batch = [&] {
      py::gil_scoped_release unlocked;
      return envs_->step(values);
    }();
    if (!copy_) return views(batch);
    const py::ssize_t rows = envs_->num_envs();
    return py::make_tuple(obs_.copy(batch.obs, batch.obs_bytes), copy_to_array(batch.reward, {rows}),
                          copy_to_array(batch.cost, {rows}), copy_flags(batch.terminated),
                          copy_flags(batch.truncated), batch_info(batch));
  }

  const VectorEnv& envs() const { return *envs_; }
  bool copy() const { return copy_; }

 private:
  py::dict batch_info(const VectorStep& batch) const {
    const py::ssize_t rows = envs_->num_envs();
    py::dict info = info_columns(info_names_, batch.info, rows);
    if (!batch.has_final.empty()) {
      const py::array_t<bool> ended = copy_flags(batch.has_final);
      info["final_obs"] = obs_.copy(batch.final_obs, batch.final_obs_bytes);
      info["_final_obs"] = ended;
      info["final_info"] = info_columns(info_names_, batch.final_info, rows);
      info["_final_info"] = ended;
    }
    return info;
  }

  // The step() result as views, made on the first reset(): the batch buffers never move.
  const py::tuple& views(const VectorStep& batch) {
    if (!views_) views_ = make_views(batch);
    return *views_;
  }

  py::tuple make_views(const VectorStep& batch) const {
    const py::capsule owner(new std::shared_ptr<VectorEnv>(envs_),
                            [](void* envs) { delete static_cast<std::shared_ptr<VectorEnv>*>(envs); });
    const py::ssize_t rows = envs_->num_envs();
    const auto flags = [&](std::span<const std::uint8_t> values) {
      return read_only_view(reinterpret_cast<const bool*>(values.data()), {rows}, {}, owner);
    };
    py::dict info = info_column_views(info_names_, batch.info, rows, owner);
    if (!batch.has_final.empty()) {
      info["final_obs"] = obs_.views(batch.final_obs, batch.final_obs_bytes, owner);
      info["_final_obs"] = flags(batch.has_final);
      info["final_info"] = info_column_views(info_names_, batch.final_info, rows, owner);
      info["_final_info"] = info["_final_obs"];
    }
    return py::make_tuple(obs_.views(batch.obs, batch.obs_bytes, owner), read_only_view(batch.reward, {rows}, owner),
                          read_only_view(batch.cost, {rows}, owner), flags(batch.terminated), flags(batch.truncated),
                          info);
  }

  // Shared with the capsule of the views, which may outlive this object.
  std::shared_ptr<VectorEnv> envs_;
  bool copy_;
  std::optional<py::tuple> views_;
  ActionConverter actions_;
  ObservationConverter obs_;
  std::vector<py::str> info_names_;
  CallLock lock_;
};

}  // namespace

void bind_vector_env(py::module_& module) {
  py::class_<PythonVectorEnv>(module, "VectorEnv", "num_envs copies of one env stepped as a batch by a thread pool")
      .def(py::init<const std::string&, int, int, const py::handle&, const std::string&, bool, const py::dict&>(),
           py::arg("id"), py::arg("num_envs"), py::arg("num_threads") = 0, py::arg("seed") = 0,
           py::arg("autoreset_mode") = "next_step", py::arg("copy") = true, py::arg("params") = py::dict())
      .def("reset", &PythonVectorEnv::reset, py::arg("seeds") = py::none(),
           "Reset every env -> (obs, info); seeds: one per env, or None to continue (first: seed + i).")
      .def("step", &PythonVectorEnv::step, py::arg("actions"),
           "Step every env -> (obs, reward, cost, terminated, truncated, info), arrays of num_envs rows.")
      .def_property_readonly("num_envs", [](const PythonVectorEnv& self) { return self.envs().num_envs(); })
      .def_property_readonly("copy", &PythonVectorEnv::copy)
      .def_property_readonly("num_threads", [](const PythonVectorEnv& self) { return self.envs().num_threads(); })
      .def_property_readonly("autoreset_mode",
                             [](const PythonVectorEnv& self) { return to_string(self.envs().autoreset_mode()); })
      .def_property_readonly("spec", [](const PythonVectorEnv& self) { return self.envs().spec(); })
      .def_property_readonly("info_names", [](const PythonVectorEnv& self) { return self.envs().info_names(); })
      .def_property_readonly("_observation_space_description",
                             [](const PythonVectorEnv& self) { return describe_space(self.envs().observation_space()); })
      .def_property_readonly("_action_space_description",
                             [](const PythonVectorEnv& self) { return describe_space(self.envs().action_space()); });
}

}  // namespace safegym::python
