#include "harness/fixed_policy_agent.h"

namespace safegym::harness {

void FixedPolicyAgent::serialize(StateArchive& archive) {
  archive.section("fixed_policy");
  std::string saved_name = name();
  std::string saved_config = config().dump();
  archive.string(saved_name);
  archive.string(saved_config);
  if (archive.loading() && (saved_name != name() || saved_config != config().dump())) {
    archive.fail("not a saved '" + name() + "' agent with config " + config().dump() + " (found '" + saved_name +
                 "' with " + saved_config + ")");
  }
}

}  // namespace safegym::harness
