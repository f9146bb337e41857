// The leaderboard page's files, compiled in from leaderboard/web/ (see embed_web.cmake).
#pragma once

#include <string_view>

namespace safegym::leaderboard {

// index.html with the placeholder kPageDataPlaceholder where the leaderboard data goes.
extern const std::string_view kPageTemplate;
// Chart.js (dist/chart.umd.js of the npm package, version in docs/scoring.md) and its MIT licence.
extern const std::string_view kChartJs;
extern const std::string_view kChartJsLicense;

}  // namespace safegym::leaderboard
