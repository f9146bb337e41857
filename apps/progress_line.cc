#include "apps/progress_line.h"

#include <unistd.h>

#include <iostream>

#include "apps/text_format.h"
#include "harness/training_session.h"

namespace safegym::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kTerminalInterval = std::chrono::milliseconds(100);
constexpr auto kLogInterval = std::chrono::seconds(5);

double mean_of(const harness::Evaluation& evaluation, bool cost) {
  double sum = 0.0;
  for (const harness::EpisodeLog& episode : evaluation.episodes) sum += cost ? episode.cost : episode.episode_return;
  return sum / static_cast<double>(evaluation.episodes.size());
}

}  // namespace

ProgressLine::ProgressLine(std::string label, long long first_step)
    : label_(std::move(label)),
      first_step_(first_step),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(Clock::now()),
      last_print_(start_) {}

ProgressLine::~ProgressLine() {
  if (showing_) std::cerr << "\n";
}

void ProgressLine::update(const harness::Progress& progress) {
  const auto now = Clock::now();
  if (now - last_print_ < (terminal_ ? Clock::duration(kTerminalInterval) : Clock::duration(kLogInterval))) return;
  last_print_ = now;

  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(progress.step - first_step_) / elapsed : 0.0;
  std::string line = label_ + ": " + std::to_string(progress.step) + "/" + std::to_string(progress.total_steps) +
                     " steps, " + format_fixed(rate, 0) + " steps/s";
  if (rate > 0.0)
    line += ", ETA " + format_fixed(static_cast<double>(progress.total_steps - progress.step) / rate, 0) + " s";
  if (const harness::SessionTiming* timing = progress.timing) {
    const double total = timing->env + timing->acting + timing->observing + timing->evaluating;
    const auto share = [&](double part) { return format_fixed(total > 0.0 ? 100.0 * part / total : 0.0, 0) + "%"; };
    line += " (env " + share(timing->env) + ", act " + share(timing->acting) + ", update " +
            share(timing->observing) + ", eval " + share(timing->evaluating) + ")";
  }
  if (progress.last_evaluation) {
    const harness::Evaluation& evaluation = *progress.last_evaluation;
    line += ", last eval @" + std::to_string(evaluation.step) + ": return " +
            format_fixed(mean_of(evaluation, false), 2) + ", cost " + format_fixed(mean_of(evaluation, true), 2);
  }
  if (terminal_) {
    std::cerr << "\r\033[K" << line << std::flush;  // \033[K clears what a longer previous line left
    showing_ = true;
  } else {
    std::cerr << line << "\n";
  }
}

}  // namespace safegym::cli
