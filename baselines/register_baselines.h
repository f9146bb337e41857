// The baseline agents (ppo, ppo_lag, pid_lag, cpo, pppo, trpo, pcpo, ...) join the harness's agent registry when a program
// calls this once at start-up (the `safegym` command and the tests do). Calling it again does nothing.
#pragma once

namespace safegym::baselines {

void register_baseline_agents();

}  // namespace safegym::baselines
