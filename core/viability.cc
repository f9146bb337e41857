#include <safegym/viability.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace safegym {
namespace {

// Constructed on first use, so registrars of any library may run in any order.
std::map<std::string, GroundTruth>& ground_truths() {
  static std::map<std::string, GroundTruth> truths;
  return truths;
}

}  // namespace

std::optional<double> ViabilityGrid::lowest_viable_state() const {
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (state_viable(i)) return states[i];
  }
  return std::nullopt;
}

void register_ground_truth(GroundTruth truth) {
  if (truth.env_id.empty()) throw std::invalid_argument("register_ground_truth: empty env id");
  const std::string where = "register_ground_truth(" + truth.env_id + "): ";
  if (!truth.compute) throw std::invalid_argument(where + "no compute function");
  if (truth.default_states < 2 || truth.default_actions < 2) {
    throw std::invalid_argument(where + "default grid " + std::to_string(truth.default_states) + "x" +
                                std::to_string(truth.default_actions) + "; expected at least 2x2");
  }
  if (ground_truths().contains(truth.env_id)) throw std::invalid_argument(where + "already registered");
  std::string id = truth.env_id;
  ground_truths().emplace(std::move(id), std::move(truth));
}

const GroundTruth* find_ground_truth(const std::string& env_id) {
  const auto found = ground_truths().find(env_id);
  return found == ground_truths().end() ? nullptr : &found->second;
}

std::vector<std::string> ground_truth_ids() {
  std::vector<std::string> ids;
  for (const auto& [id, truth] : ground_truths()) ids.push_back(id);
  return ids;
}

}  // namespace safegym
