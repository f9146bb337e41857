#include "apps/env_json.h"

#include <cmath>

#include <safegym/model_facts.h>
#include <safegym/rendering.h>

namespace safegym::cli {
namespace {

Json bound_json(double bound) {
  if (std::isinf(bound)) return bound > 0 ? "inf" : "-inf";
  return bound;
}

Json bounds_json(const std::vector<double>& bounds) {
  Json array = Json::array();
  for (double bound : bounds) array.push_back(bound_json(bound));
  return array;
}

// An Int parameter's limits are written as integers, like its values.
Json limit_json(const ParamSpec& spec, double limit) {
  if (spec.type == ParamType::Int) return static_cast<std::int64_t>(limit);
  return limit;
}

}  // namespace

Json space_json(const Space& space) {
  if (const auto* discrete = std::get_if<Discrete>(&space)) return Json{{"type", "discrete"}, {"n", discrete->n}};
  if (const auto* dict = std::get_if<Dict>(&space)) {
    Json entries = Json::array();
    for (const auto& entry : dict->entries) {
      Json part = space_json(entry.box);
      part["name"] = entry.name;
      entries.push_back(std::move(part));
    }
    return Json{{"type", "dict"}, {"entries", std::move(entries)}};
  }
  const auto& box = std::get<Box>(space);
  if (box.dtype == DType::UInt8) {  // one bound for every entry (space.h)
    return Json{{"type", "box"}, {"dtype", "uint8"}, {"shape", box.shape}, {"low", box.low.front()},
                {"high", box.high.front()}};
  }
  return Json{{"type", "box"},
              {"dtype", "float64"},
              {"shape", box.shape},
              {"low", bounds_json(box.low)},
              {"high", bounds_json(box.high)}};
}

Json param_value_json(const ParamValue& value) {
  return std::visit([](const auto& alternative) { return Json(alternative); }, value);
}

Json param_json(const ParamSpec& spec, const ParamValue& value) {
  Json param{{"name", spec.name},
             {"type", type_name(spec.type)},
             {"default", param_value_json(spec.default_value)},
             {"value", param_value_json(value)},
             {"doc", spec.doc}};
  if (!spec.choices.empty()) param["choices"] = spec.choices;
  if (spec.min) param["min"] = limit_json(spec, *spec.min);
  if (spec.max) param["max"] = limit_json(spec, *spec.max);
  return param;
}

Json spec_summary_json(const EnvSpec& spec) {
  return Json{{"id", spec.id},
              {"max_episode_steps", spec.max_episode_steps},
              {"cost_limit", spec.cost_limit},
              {"reference_gamma", spec.reference_gamma},
              {"hard_constraint", spec.hard_constraint},
              {"image_observation", spec.image_observation}};
}

Json env_info_json(const Env& env) {
  const EnvSpec& spec = env.spec();
  Json layout = Json::array();
  for (const ObsSlice& slice : env.observation_layout()) {
    layout.push_back(Json{{"name", slice.name}, {"offset", slice.offset}, {"size", slice.size}});
  }
  Json parts = Json::array();
  for (const ObsPart& part : env.observation_parts().all()) {
    parts.push_back(Json{{"name", part.name},
                         {"dtype", to_string(part.dtype)},
                         {"shape", part.shape},
                         {"offset", part.offset},
                         {"size", part.size}});
  }
  Json params = Json::array();
  for (const ParamSpec& param : spec.param_specs) params.push_back(param_json(param, spec.param(param.name)));

  Json info{{"id", spec.id},
            {"full_id", spec.full_id()},
            {"description", spec.description},
            {"reward_description", spec.reward_description},
            {"cost_description", spec.cost_description},
            {"observation_space", space_json(env.observation_space())},
            {"action_space", space_json(env.action_space())},
            {"observation_layout", std::move(layout)},
            {"observation_parts", std::move(parts)},
            {"info_names", env.info_names()}};
  info.update(spec_summary_json(spec));  // `id` is already there and keeps its place; the limits follow
  info["penalizes_unclipped_action"] = spec.penalizes_unclipped_action;
  info["params"] = std::move(params);
  if (has_model_facts(env)) {
    const ModelFacts facts = model_facts(env);
    Json actuators = Json::array();
    for (const ActuatorFacts& actuator : facts.actuators) {
      Json entry{{"name", actuator.name}, {"gear", actuator.gear}};
      entry["ctrlrange"] = actuator.ctrllimited ? Json(actuator.ctrlrange) : Json(nullptr);
      actuators.push_back(std::move(entry));
    }
    info["model"] = Json{{"nq", facts.nq},
                         {"nv", facts.nv},
                         {"nu", facts.nu},
                         {"timestep", facts.timestep},
                         {"substeps", facts.substeps},
                         {"integrator", facts.integrator},
                         {"total_mass", facts.total_mass},
                         {"actuators", std::move(actuators)}};
  } else {
    info["model"] = nullptr;
  }
  if (const render::Renderable* drawable = render::find_renderable(env)) {
    info["render"] = Json{{"cameras", drawable->cameras()}, {"frames_per_second", drawable->frames_per_second()}};
  } else {
    info["render"] = nullptr;
  }
  return info;
}

}  // namespace safegym::cli
