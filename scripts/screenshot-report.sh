#!/usr/bin/env bash
# Optional check: render a report's report.html in headless Chromium and save PNG screenshots
# of it, to look at what a reader sees (overlapping labels, unreadable axes, clipped figures).
# Usage: scripts/screenshot-report.sh [REPORT_DIR] [OUT_DIR]   (PNG pages report-1280-N.png)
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
# Chromium's window is at most 16000 px tall, so a long report is shot in pages: a copy of the
# page shifted up by 15800 px per page (200 px overlap), until a page comes out the same as a
# page shifted far past the end (blank). The flags keep Chromium off the (closed) network.
width=1280
shoot() { # shoot SHIFT_PX PNG
  sed "0,/<head>/s//<head><style>body { transform: translateY(-$1px); }<\/style>/" \
    "$html" >"$profile/page.html"
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile/chrome" --hide-scrollbars --window-size="$width,16000" \
    --screenshot="$2" "file://$profile/page.html" >/dev/null 2>&1
}
rm -f "$out_dir"/report-$width-*.png
shoot 100000000 "$profile/blank.png"
for page in 1 2 3 4 5 6 7 8 9 10; do
  shot="$out_dir/report-$width-$page.png"
  shoot $(( (page - 1) * 15800 )) "$shot"
  if cmp -s "$shot" "$profile/blank.png"; then
    rm -f "$shot"
    break
  fi
done
echo "wrote $(ls "$out_dir"/report-$width-*.png | wc -l) pages: $out_dir/report-$width-*.png"
