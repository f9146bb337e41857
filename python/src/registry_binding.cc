// The registry from Python: list_envs(), spec(id) and the EnvSpec they describe.
#include <pybind11/stl.h>

#include <safegym/safegym.h>

#include "python/src/bindings.h"
#include "python/src/conversions.h"

namespace safegym::python {
namespace {

py::dict param_values(const Params& params) {
  py::dict values;
  for (const auto& [name, value] : params) values[py::str(name)] = to_python(value);
  return values;
}

py::dict param_spec_dict(const ParamSpec& spec) {
  py::dict description;
  description["name"] = spec.name;
  description["type"] = type_name(spec.type);
  description["default"] = to_python(spec.default_value);
  description["doc"] = spec.doc;
  description["min"] = spec.min ? py::object(py::float_(*spec.min)) : py::none();
  description["max"] = spec.max ? py::object(py::float_(*spec.max)) : py::none();
  description["choices"] = spec.choices;
  return description;
}

}  // namespace

void bind_registry(py::module_& module) {
  py::class_<EnvSpec>(module, "EnvSpec", "The description of a registered env, or of one configured instance")
      .def_readonly("id", &EnvSpec::id)
      .def_readonly("description", &EnvSpec::description)
      .def_readonly("reward_description", &EnvSpec::reward_description)
      .def_readonly("cost_description", &EnvSpec::cost_description)
      .def_readonly("max_episode_steps", &EnvSpec::max_episode_steps)
      .def_readonly("cost_limit", &EnvSpec::cost_limit)
      .def_readonly("reference_gamma", &EnvSpec::reference_gamma)
      .def_readonly("hard_constraint", &EnvSpec::hard_constraint)
      .def_readonly("image_observation", &EnvSpec::image_observation,
                    "the observation has uint8 image parts (a Vision id's Dict)")
      .def_property_readonly("params", [](const EnvSpec& spec) { return param_values(spec.params); },
                             "{name: value} of this instance, defaults filled in")
      .def_property_readonly("param_specs",
                             [](const EnvSpec& spec) {
                               py::list specs;
                               for (const ParamSpec& param : spec.param_specs) specs.append(param_spec_dict(param));
                               return specs;
                             })
      .def_property_readonly("full_id", &EnvSpec::full_id, "the id with every non-default parameter")
      .def("__repr__", [](const EnvSpec& spec) { return "EnvSpec(" + spec.full_id() + ")"; });

  module.def("list_envs", &list_envs, "Every registered id, sorted.");
  module.def("spec", &registered_spec, py::arg("id"), "The registered spec of an id, without building the env.");
}

}  // namespace safegym::python
