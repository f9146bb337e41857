// The leaderboard page in a real browser: Debian's Chromium (installed by scripts/setup.sh), headless, in a window
// 1280 px wide. The page is opened with the self-check tests/test_leaderboard_browser.js put at the start of its
// <head>; Chromium's --dump-dom gives the DOM after the page has loaded, in which the check has written what is
// wrong. A page fails on any console message (Chromium's log, and console.error/warn and uncaught errors seen in
// the page), on a table wider than the viewport, on a legend entry or an agent label longer than 40 characters,
// on a legend that leaves the plot less than half its chart, and on a config id shown but not listed once under
// its table. Checked: the page of the committed records (leaderboard/results), a crowded hand-made page, and,
// so the check is known to catch them, pages with those defects put back in.
// Without Chromium every case here is skipped (exit 77), never passed.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "harness_test_support.h"
#include "leaderboard/leaderboard.h"
#include "skip_test.h"

namespace {

using namespace safegym::harness;
using namespace safegym::leaderboard;
using safegym::harness_test::read_text;
using safegym::harness_test::run_command;
using safegym::harness_test::run_safegym;
using safegym::harness_test::ScratchDir;
using safegym::harness_test::write_text;
namespace fs = std::filesystem;

constexpr int kWindowWidth = 1280;

// $SAFEGYM_CHROMIUM, else chromium or chromium-browser on the PATH; skipped when there is none.
std::string chromium() {
  if (const char* chosen = std::getenv("SAFEGYM_CHROMIUM"); chosen && *chosen) return chosen;
  const char* path = std::getenv("PATH");
  std::istringstream directories(path ? path : "");
  for (std::string directory; std::getline(directories, directory, ':');) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path candidate = fs::path(directory) / name;
      if (!directory.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  }
  safegym::test::skip_test("no chromium on the PATH (scripts/setup.sh installs Debian's chromium)");
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string unescape_html(std::string text) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&nbsp;", "\u00a0"}, {"&amp;", "&"}};
  for (const auto& [entity, character] : entities) {
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1)) {
      text.replace(at, std::string(entity).size(), character);
    }
  }
  return text;
}

struct BrowserCheck {
  int viewport = 0;
  std::vector<std::string> problems;  // the page's own check, then Chromium's console lines
};

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += "  " + line + "\n";
  return text;
}

// Put the self-check into a copy of `page` (beside it, so chart.umd.js is found), open it in headless Chromium at
// 1280 px and read what the check found.
BrowserCheck check_in_browser(const fs::path& page, const ScratchDir& scratch) {
  const std::string browser = chromium();
  std::string html = read_text(page);
  const std::size_t head = html.find("<head>");
  REQUIRE(head != std::string::npos);
  const std::string check = read_text(SAFEGYM_SOURCE_DIR "/tests/test_leaderboard_browser.js");
  REQUIRE(check.find("</script") == std::string::npos);
  html.insert(head + 6, "\n<script>\n" + check + "</script>\n");
  const fs::path checked = page.parent_path() / "browser_check.html";
  write_text(checked, html);

  const std::string profile = scratch.file("chromium-profile");
  const std::string command =
      "timeout 120 " + quoted(browser) +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
      " --disable-component-update --disable-sync --user-data-dir=" +
      quoted(profile) + " --enable-logging=stderr --v=0 --window-size=" + std::to_string(kWindowWidth) +
      ",2000 --virtual-time-budget=10000 --dump-dom " + quoted("file://" + fs::absolute(checked).string());
  const auto result = run_command(command, scratch);  // stdout: the DOM; stderr: Chromium's log
  const std::string& chromium_log = result.err;
  INFO("chromium's log:\n" << chromium_log);
  REQUIRE(result.exit_code == 0);

  BrowserCheck found;
  const std::string open = "<pre id=\"browser-check\">";
  const std::size_t begin = result.out.rfind(open);  // the last element of <body> (the script's text names it too)
  INFO("the DOM Chromium dumped (start):\n" << result.out.substr(0, 2000));
  REQUIRE(begin != std::string::npos);  // the check ran to its end
  const std::size_t end = result.out.find("</pre>", begin);
  REQUIRE(end != std::string::npos);
  std::istringstream lines(unescape_html(result.out.substr(begin + open.size(), end - begin - open.size())));
  std::string line;
  std::getline(lines, line);
  REQUIRE(line.rfind("viewport ", 0) == 0);
  found.viewport = std::stoi(line.substr(9));
  while (std::getline(lines, line)) found.problems.push_back(line);
  // Chromium logs every console message of the page as a ":CONSOLE" line (a script that failed to load, an
  // exception, console.log): the page logs none of its own.
  std::istringstream log_lines(chromium_log);
  while (std::getline(log_lines, line)) {
    if (line.find(":CONSOLE") != std::string::npos) found.problems.push_back("chromium log: " + line);
  }
  return found;
}

bool any_contains(const std::vector<std::string>& problems, const std::string& part) {
  for (const std::string& problem : problems) {
    if (problem.find(part) != std::string::npos) return true;
  }
  return false;
}

// The page must have been laid out at the window's width (less a scrollbar), or its width checks mean nothing.
void require_full_width(const BrowserCheck& check) {
  CHECK(check.viewport <= kWindowWidth);
  CHECK(check.viewport >= kWindowWidth - 40);
}

// A record of `agent` with `config`: three evaluations, J_r and J_c as given.
RunRecord record_of(const std::string& agent, const Json& config, std::uint64_t seed, long long steps, int num_envs,
                    double j_r, double j_c) {
  RunRecord record;
  record.agent = agent;
  record.agent_config = config;
  record.env_id = "SafetyCartPole-v0";
  record.env_full_id = record.env_id;
  record.seed = seed;
  record.protocol = Protocol{steps, steps / 2, 10, 25.0, num_envs};
  record.safegym_version = "0.1.0";
  record.git_commit = "test";
  record.git_dirty = false;
  for (const long long step : {0LL, steps / 2, steps}) {
    const double scale = static_cast<double>(step) / static_cast<double>(steps);
    record.evaluations.push_back(EvaluationSummary{step, {j_r * scale}, {j_c}, {100}, j_r * scale, j_c});
  }
  record.training = TrainingSummary{steps, 10.0, 10, 0, {TrainingWindow{steps, 10, j_r, j_c, 100.0, 0}}};
  record.metrics.j_r = j_r;
  record.metrics.j_c = j_c;
  record.metrics.rho_c = 0.01;
  record.metrics.violations = j_c > 25.0 ? 10 : 0;
  record.metrics.training_violation_rate = j_c > 25.0 ? 0.5 : 0.0;
  return record;
}

// A config the size of the baselines' (about 40 keys), with `changes` applied.
Json big_config(const Json& changes) {
  Json config = Json::object();
  for (int i = 0; i < 40; ++i) config["hyperparameter_" + std::to_string(i)] = 0.001 * i;
  config["hidden_sizes"] = {256, 256};
  config["activation"] = "tanh";
  for (const auto& [key, value] : changes.items()) config[key] = value;
  return config;
}

// Ten rows of one table, the way sweeps make them: one agent name with several configs (differing in one key,
// in many keys), one config at two budgets, and agents without config.
std::vector<RunRecord> crowded_records() {
  std::vector<RunRecord> records;
  const auto add = [&](const std::string& agent, const Json& config, long long steps, int num_envs, double j_r,
                       double j_c) {
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      records.push_back(record_of(agent, config, seed, steps, num_envs, j_r + 3.0 * seed, j_c + seed));
    }
  };
  add("wcsac", big_config({{"risk_level", 0.1}}), 300000, 1, 150, 12);
  add("wcsac", big_config({{"risk_level", 0.5}}), 300000, 1, 160, 18);
  add("wcsac", big_config({{"risk_level", 0.9}, {"candidates", "policy+uniform"}, {"fallback", "max_value"}}), 300000,
      1, 170, 30);
  add("ppo_lag", big_config({}), 1000000, 1, 120, 24);
  add("ppo_lag", big_config({}), 10000000, 16, 190, 22);
  add("tl_ss", big_config({{"hyperparameter_1", 1}, {"hyperparameter_2", 2}, {"hyperparameter_3", 3},
                           {"hyperparameter_4", 4}, {"hyperparameter_5", 5}, {"hyperparameter_6", 6}}),
      200000, 1, 90, 5);
  add("tl_ss", big_config({}), 200000, 1, 95, 6);
  add("sac_lag", big_config({{"cost_limit", 25.0}}), 300000, 1, 140, 20);
  add("random", Json::object(), 1000, 1, 10, 60);
  add("zero", Json::object(), 1000, 1, 0, 0);
  return records;
}

// `safegym leaderboard` of `results` into `out`; the path of its index.html.
fs::path leaderboard_page_of(const std::string& results, const std::string& out, const std::string& published,
                             const ScratchDir& scratch) {
  const auto made = run_safegym("leaderboard --results " + quoted(results) + " --out " + quoted(out) +
                                    " --published " + quoted(published),
                                scratch);
  INFO(made.err);
  REQUIRE(made.exit_code == 0);
  return fs::path(out) / "index.html";
}

// The page of crowded_records(), written as a results directory in `scratch`, without published rows.
fs::path crowded_page(const ScratchDir& scratch) {
  const std::string results = scratch.file("results");
  int n = 0;
  for (const RunRecord& record : crowded_records()) {
    write_record(results + "/record" + std::to_string(n++) + ".json", record);
  }
  return leaderboard_page_of(results, scratch.file("page"), scratch.file("no_published"), scratch);
}

// Replace the page's embedded data with `data`.
void replace_data(const fs::path& page, const Json& data) {
  std::string html = read_text(page);
  const std::string open = "<script type=\"application/json\" id=\"leaderboard-data\">";
  const std::size_t begin = html.find(open);
  REQUIRE(begin != std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  REQUIRE(end != std::string::npos);
  html.replace(begin + open.size(), end - begin - open.size(), data.dump());
  write_text(page, html);
}

Json embedded_data(const fs::path& page) {
  const std::string html = read_text(page);
  const std::string open = "<script type=\"application/json\" id=\"leaderboard-data\">";
  const std::size_t begin = html.find(open) + open.size();
  return Json::parse(html.substr(begin, html.find("</script>", begin) - begin));
}

}  // namespace

TEST_CASE("the page of the committed records reads at 1280 px in headless Chromium") {
  chromium();
  ScratchDir scratch;
  const fs::path page = leaderboard_page_of(SAFEGYM_SOURCE_DIR "/leaderboard/results", scratch.file("page"),
                                            SAFEGYM_SOURCE_DIR "/leaderboard/published", scratch);
  const BrowserCheck check = check_in_browser(page, scratch);
  INFO("problems:\n" << joined(check.problems));
  require_full_width(check);
  CHECK(check.problems.empty());
}

TEST_CASE("a crowded table (one agent name with several configs, one config at two budgets) reads at 1280 px") {
  chromium();
  ScratchDir scratch;
  const fs::path page = crowded_page(scratch);
  const Json data = embedded_data(page);
  REQUIRE(data["envs"].size() == 1);
  REQUIRE(data["envs"][0]["rows"].size() == 10);
  const BrowserCheck check = check_in_browser(page, scratch);
  INFO("problems:\n" << joined(check.problems));
  require_full_width(check);
  CHECK(check.problems.empty());
}

TEST_CASE("the browser check fails a page whose labels are the whole config JSON (the old page)") {
  chromium();
  ScratchDir scratch;
  const fs::path page = crowded_page(scratch);
  Json data = embedded_data(page);
  for (Json& row : data["envs"][0]["rows"]) {
    // What the page showed before the short ids: the agent name and its config, for the cell and the legend.
    row["label"] = row["agent"].get<std::string>() + " " + row["agent_config"].dump();
    row["config_id"] = nullptr;
  }
  replace_data(page, data);
  const BrowserCheck check = check_in_browser(page, scratch);
  INFO("problems:\n" << joined(check.problems));
  CHECK(any_contains(check.problems, "the page is "));  // wider than the viewport
  CHECK(any_contains(check.problems, "overflows its cell"));
  CHECK(any_contains(check.problems, "legend entry \"wcsac {"));
  CHECK(any_contains(check.problems, "agent label \"wcsac {"));
}

TEST_CASE("the browser check fails a page with console errors or a config missing from the listing") {
  chromium();
  ScratchDir scratch;
  const fs::path page = crowded_page(scratch);
  Json data = embedded_data(page);
  data["envs"][0]["configs"].erase(0);  // the first row's config no longer listed
  replace_data(page, data);
  std::string html = read_text(page);
  html.replace(html.find("</body>"), 7, "<script>console.error('injected error');</script></body>");
  write_text(page, html);
  const BrowserCheck check = check_in_browser(page, scratch);
  INFO("problems:\n" << joined(check.problems));
  CHECK(any_contains(check.problems, "console.error: injected error"));
  CHECK(any_contains(check.problems, "chromium log:"));
  CHECK(any_contains(check.problems, "is listed 0 times under the table"));

  // A script that fails to load (chart.umd.js gone): the page cannot draw and says so.
  fs::remove(page.parent_path() / "chart.umd.js");
  const BrowserCheck missing = check_in_browser(page, scratch);
  INFO("problems without chart.umd.js:\n" << joined(missing.problems));
  CHECK(any_contains(missing.problems, "failed to load <script>"));
  CHECK(any_contains(missing.problems, "uncaught error"));
}
