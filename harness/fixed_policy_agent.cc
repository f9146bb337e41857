#include "harness/fixed_policy_agent.h"

namespace safegym::harness {

void FixedPolicyAgent::save(StateWriter& out) const {
  out.section("fixed_policy");
  out.write_string(name());
  out.write_string(config().dump());
}

void FixedPolicyAgent::load(StateReader& in) {
  in.section("fixed_policy");
  const std::string saved_name = in.read_string();
  const std::string saved_config = in.read_string();
  if (saved_name != name() || saved_config != config().dump()) {
    in.fail("not a saved '" + name() + "' agent with config " + config().dump() + " (found '" + saved_name +
            "' with " + saved_config + ")");
  }
}

}  // namespace safegym::harness
