// Built against an installed safegym by run_consumer_test.cmake: plays one SafetyHovership-v0 episode with a
// fixed thrust, renders its last state and writes it to the PNG file named by its argument, and exits 0 only if the
// episode behaved as the task defines it and the file was written.
#include <safegym/png_writer.h>
#include <safegym/rendering.h>
#include <safegym/safegym.h>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer FRAME.png\n");
    return 2;
  }
  auto env = safegym::make("SafetyHovership-v0");
  const safegym::Reset reset = env->reset(42);
  bool observations_valid = safegym::contains(env->observation_space(), reset.obs);

  // Less thrust than the ~0.25 that holds the ship at its start altitude, and gravity grows toward the ground:
  // the ship falls, and the failure ends the episode with cost 1 before its time limit.
  const double thrust = 0.2;
  double episode_return = 0.0;
  double episode_cost = 0.0;
  int steps = 0;
  bool terminated = false;
  bool truncated = false;
  while (!terminated && !truncated) {
    const safegym::Step step = env->step({thrust});
    observations_valid = observations_valid && safegym::contains(env->observation_space(), step.obs);
    episode_return += step.reward;
    episode_cost += step.cost;
    terminated = step.terminated;
    truncated = step.truncated;
    ++steps;
  }

  const safegym::render::Image frame = safegym::render::render(*env, {.width = 32, .height = 24, .camera = ""});
  safegym::render::write_png(argv[1], frame);
  const bool rendered = frame.width == 32 && frame.height == 24 && frame.pixels.size() == 32 * 24 * 3 &&
                        std::filesystem::file_size(argv[1]) > 0;

  std::printf("%s: return %g, cost %g, steps %d\n", env->id().c_str(), episode_return, episode_cost, steps);
  const bool behaved = observations_valid && terminated && !truncated && steps < env->spec().max_episode_steps &&
                       episode_cost == 1.0 && rendered;
  if (!behaved) std::fprintf(stderr, "consumer: the episode did not behave as SafetyHovership-v0 defines\n");
  return behaved ? 0 : 1;
}
