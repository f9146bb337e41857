// The registry of environments: ids, their specs and factories. Each family registers its envs with a
// static EnvRegistrar in its own .cc, so adding an env changes nothing outside its folder.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <safegym/env.h>
#include <safegym/env_spec.h>
#include <safegym/params.h>

namespace safegym {

struct EnvRegistration {
  // Everything but `params`, which make() resolves. A `max_episode_steps` parameter (default
  // spec.max_episode_steps) is added to every env.
  EnvSpec spec;
  // Builds an env from the resolved spec.
  std::function<std::unique_ptr<Env>(const EnvSpec&)> factory;
};

// Add an env; throws std::logic_error on a duplicate id.
void register_env(EnvRegistration registration);

struct EnvRegistrar {
  explicit EnvRegistrar(EnvRegistration registration) { register_env(std::move(registration)); }
};

// Build an env from "Name-vN" or "Name-vN(key=value,...)". Unknown ids name the closest registered ids;
// unknown keys, wrong types and bad values name the key and what was expected (std::invalid_argument).
std::unique_ptr<Env> make(const std::string& id);
// The same with parameters given as values; keys may not be given both ways.
std::unique_ptr<Env> make(const std::string& id, const Params& params);

// Every registered id, sorted.
std::vector<std::string> list_envs();

// The registered spec of an id (defaults in `params`), without building the env.
EnvSpec registered_spec(const std::string& id);

// The spec make(id, params) would build the env from (every parameter parsed, checked against its declared type
// and range, defaults filled in), without building it: a cheap check of an id with parameters. The same errors as
// make() gives before it builds (an env may check combinations of parameters when it is built).
EnvSpec resolve_spec(const std::string& id, const Params& params = {});

}  // namespace safegym
