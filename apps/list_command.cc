// `safegym list [--json]`: every registered id. The text form is one id per line so scripts can loop
// over it; the JSON form adds each env's limits.
#include <iostream>
#include <memory>

#include <safegym/safegym.h>

#include "apps/commands.h"
#include "apps/env_json.h"

namespace safegym::cli {

void add_list_command(CLI::App& app) {
  auto* command = app.add_subcommand("list", "List the registered environment ids (one per line).");
  auto json = std::make_shared<bool>(false);
  command->add_flag("--json", *json,
                    "Print a JSON array of {id, max_episode_steps, cost_limit, reference_gamma, hard_constraint}");
  command->callback([json] {
    if (!*json) {
      for (const std::string& id : list_envs()) std::cout << id << "\n";
      return;
    }
    Json envs = Json::array();
    for (const std::string& id : list_envs()) envs.push_back(spec_summary_json(registered_spec(id)));
    std::cout << envs.dump(2) << "\n";
  });
}

}  // namespace safegym::cli
