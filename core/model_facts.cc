#include <safegym/model_facts.h>

#include <stdexcept>

namespace safegym {

bool has_model_facts(const Env& env) { return dynamic_cast<const ModelFactsProvider*>(&env) != nullptr; }

ModelFacts model_facts(const Env& env) {
  if (const auto* provider = dynamic_cast<const ModelFactsProvider*>(&env)) return provider->model_facts();
  throw std::invalid_argument("model_facts: " + env.id() +
                              " has no physics model to describe (the MuJoCo envs have one: navigation, pendulums, "
                              "velocity)");
}

}  // namespace safegym
