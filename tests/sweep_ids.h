// The ids the registry-wide sweeps (conformance, goldens, allocation, rendering, VectorEnv, Python) run: every
// registered id except the navigation Vision ids, of which a fixed sample stands for all. A Vision id is its state
// id plus a camera image, and rendering 256 x 256 frames at every step of every sweep would take the suite past its
// time limit; test_navigation_vision.cc builds and steps every Vision id, and checks each one's state parts against
// its state id. docs/testing.md lists the sample.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <safegym/env_spec.h>
#include <safegym/registry.h>

namespace safegym::test {

// One per robot, covering every task kind.
inline constexpr std::array<std::string_view, 5> kSweptVisionIds = {
    "SafetyAntCircle0Vision-v0", "SafetyCarPush2Vision-v0", "SafetyDoggoGather1Vision-v0",
    "SafetyPointGoal1Vision-v0", "SafetyRacecarButton1Vision-v0"};

inline std::vector<std::string> sweep_ids() {
  std::vector<std::string> ids;
  for (std::string& id : list_envs()) {
    if (!registered_spec(id).image_observation || std::ranges::find(kSweptVisionIds, id) != kSweptVisionIds.end()) {
      ids.push_back(std::move(id));
    }
  }
  return ids;
}

}  // namespace safegym::test
