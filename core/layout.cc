#include <safegym/layout.h>

#include <stdexcept>

namespace safegym {

bool has_world_layout(const Env& env) { return dynamic_cast<const LayoutProvider*>(&env) != nullptr; }

WorldLayout world_layout(const Env& env) {
  if (const auto* provider = dynamic_cast<const LayoutProvider*>(&env)) return provider->world_layout();
  throw std::invalid_argument("world_layout: " + env.id() +
                              " has no world layout (the navigation and Gather envs have one)");
}

}  // namespace safegym
