// The static HTML page: leaderboard/web/index.html with the data embedded as a JSON <script> element (so the page
// opens from file:// with no request), next to the vendored Chart.js that draws it.
#include <filesystem>
#include <stdexcept>

#include "harness/atomic_file.h"
#include "leaderboard/embedded_web.h"
#include "leaderboard/leaderboard.h"

namespace safegym::leaderboard {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPageDataPlaceholder = "{\"placeholder\": \"SAFEGYM_LEADERBOARD_DATA\"}";

// JSON inside <script> must not contain "</": it would end the element.
std::string script_safe(const std::string& json) {
  std::string safe;
  safe.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    safe += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') safe += '\\';
  }
  return safe;
}

}  // namespace

std::string leaderboard_page(const std::vector<EnvLeaderboard>& boards) {
  std::string page(kPageTemplate);
  const std::size_t at = page.find(kPageDataPlaceholder);
  if (at == std::string::npos) throw std::logic_error("leaderboard/web/index.html has no data placeholder");
  page.replace(at, kPageDataPlaceholder.size(), script_safe(leaderboard_json(boards).dump()));
  return page;
}

void write_leaderboard(const std::vector<EnvLeaderboard>& boards, const std::string& out_dir) {
  fs::create_directories(out_dir);
  const fs::path out(out_dir);
  write_file_atomically((out / "leaderboard.md").string(), leaderboard_markdown(boards));
  write_file_atomically((out / "chart.umd.js").string(), std::string(kChartJs));
  write_file_atomically((out / "chart.js.LICENSE.md").string(), std::string(kChartJsLicense));
  write_file_atomically((out / "index.html").string(), leaderboard_page(boards));
}

}  // namespace safegym::leaderboard
