// _safegym.score_run: one run of the scoring protocol (harness/run_loop.h) with a Python policy, its record
// written where `safegym score` writes it, so Python agents appear on the leaderboard. safegym.score (Python)
// loops over seeds and fills in the defaults.
#include <pybind11/stl.h>

#include <chrono>
#include <filesystem>

#include <safegym/safegym.h>

#include "harness/record.h"
#include "harness/run_loop.h"
#include "harness/run_store.h"
#include "python/src/bindings.h"
#include "python/src/python_policy_agent.h"

namespace safegym::python {
namespace {

// -> (record path, record as JSON text).
py::tuple score_run(const py::object& policy, const std::string& env_id, const py::handle& seed, long long steps,
                    long long eval_every, int eval_episodes, double cost_limit, const std::string& out_dir,
                    const std::string& agent_name, const std::string& agent_config) {
  const harness::RunRequest request{.agent = agent_name,
                                    .agent_config = harness::Json::parse(agent_config),
                                    .env_id = env_id,
                                    .seed = to_seed(seed, "seed"),
                                    .protocol = {.steps = steps,
                                                 .eval_every = eval_every,
                                                 .eval_episodes = eval_episodes,
                                                 .cost_limit = cost_limit}};
  const auto env = make(env_id);
  PythonPolicyAgent agent(policy, *env, agent_name, request.agent_config);
  const std::string path = harness::run_path(out_dir, request);
  harness::RunRecord record;
  {
    py::gil_scoped_release unlocked;
    const auto start = std::chrono::steady_clock::now();
    const harness::RunLog log = harness::run_protocol(agent, env_id, request.seed, request.protocol);
    const std::chrono::duration<double> wall_time = std::chrono::steady_clock::now() - start;
    record = harness::make_record(agent, env->spec(), request.seed, request.protocol, log, wall_time.count());
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    harness::write_record(path, record);
  }
  return py::make_tuple(path, harness::record_file_json(record).dump());
}

}  // namespace

void bind_score(py::module_& module) {
  module.def("score_run", &score_run, py::arg("policy"), py::arg("env_id"), py::arg("seed"), py::arg("steps"),
             py::arg("eval_every"), py::arg("eval_episodes"), py::arg("cost_limit"), py::arg("out_dir"),
             py::arg("agent_name"), py::arg("agent_config"),
             "Run the scoring protocol with policy(obs) -> action and write the record -> (path, record JSON).");
}

}  // namespace safegym::python
