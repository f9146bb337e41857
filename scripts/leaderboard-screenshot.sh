#!/usr/bin/env bash
# Render a leaderboard page (the index.html `safegym leaderboard` writes) to a PNG with Debian's headless Chromium, and
# fail if the page did not draw its charts.
#
#   scripts/leaderboard-screenshot.sh results/leaderboard/index.html [OUT.png]   (default OUT: next to the page)
#
# Two checks, since a screenshot alone cannot tell a drawn chart from an empty canvas:
#  1. Chromium's log (--enable-logging=stderr) has no CONSOLE line: the page itself logs nothing, so any console
#     message (an uncaught exception, a failed script load, console.error) is an error.
#  2. The DOM after the scripts ran (--dump-dom) has the marker data-charts-rendered="N" with N > 0, which the page
#     sets once every chart has been drawn, and no data-render-error, which its error handler sets.
# scripts/setup.sh installs Chromium (test_leaderboard_browser uses it too); the script asks for it when it is missing.
set -euo pipefail

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 PAGE.html [OUT.png]" >&2
  exit 2
fi
page="$(realpath "$1")"
out="${2:-$(dirname "$page")/leaderboard.png}"
if [ ! -f "$page" ]; then
  echo "$0: no page at $page (run 'safegym leaderboard' first)" >&2
  exit 1
fi
if ! command -v chromium >/dev/null 2>&1; then
  echo "$0: needs Debian's chromium: sudo apt-get install chromium" >&2
  exit 1
fi

profile="$(mktemp -d)"
log="$(mktemp)"
trap 'rm -rf "$profile" "$log"' EXIT
chromium_flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
                --disable-component-update --disable-sync --user-data-dir="$profile" --enable-logging=stderr --v=0
                "--window-size=1280,2000")

dom="$(timeout 120 chromium "${chromium_flags[@]}" --dump-dom "file://$page" 2>"$log")"
timeout 120 chromium "${chromium_flags[@]}" --screenshot="$out" "file://$page" 2>>"$log" >/dev/null

if grep -q ':CONSOLE' "$log"; then
  echo "$0: the page logged console messages (errors):" >&2
  grep ':CONSOLE' "$log" | sed 's/^\[[^]]*\] */  /' >&2
  exit 1
fi
# The markers are attributes of the <html> element (the page's script text mentions them too).
html_tag="$(grep -o '<html[^>]*>' <<<"$dom" | head -1 || true)"
if grep -q 'data-render-error' <<<"$html_tag"; then
  echo "$0: the page reported an error: $html_tag" >&2
  exit 1
fi
charts="$(grep -o 'data-charts-rendered="[0-9]*"' <<<"$html_tag" | grep -o '[0-9][0-9]*' || true)"
if [ -z "$charts" ] || [ "$charts" -eq 0 ]; then
  echo "$0: the page drew no charts (no data-charts-rendered marker, or 0)" >&2
  exit 1
fi
if [ ! -s "$out" ]; then
  echo "$0: chromium wrote no screenshot to $out" >&2
  exit 1
fi
echo "$out: $charts charts"
