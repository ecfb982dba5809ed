#!/usr/bin/env bash
# Optional check: render a report's report.html in headless Chromium and save PNG screenshots
# of it, to look at what a reader sees (overlapping labels, unreadable axes, clipped figures).
# Usage: scripts/screenshot-report.sh [REPORT_DIR] [OUT_DIR]
#   REPORT_DIR defaults to results/kim2020, OUT_DIR to /tmp/towfish-report-shots.
# Installs Debian's chromium when it is missing (needs root and apt).
set -euo pipefail
report_dir=${1:-results/kim2020}
out_dir=${2:-/tmp/towfish-report-shots}
html="$(cd "$report_dir" && pwd)/report.html"
[ -f "$html" ] || { echo "no report.html in $report_dir (run: towfish-opt report)" >&2; exit 2; }
if ! command -v chromium >/dev/null 2>&1; then
  log=${TMPDIR:-/tmp}/towfish-chromium-install.log
  echo "installing Debian's chromium (apt output in $log)"
  if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; } \
    >"$log" 2>&1; then
    echo "installing chromium failed; see $log" >&2
    exit 1
  fi
fi
mkdir -p "$out_dir"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
# A tall window captures the whole page; the flags keep Chromium off the (closed) network.
for width in 1280; do
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --hide-scrollbars --window-size="$width,16000" \
    --screenshot="$out_dir/report-$width.png" "file://$html" >/dev/null 2>&1
done
echo "wrote $out_dir/report-1280.png"
