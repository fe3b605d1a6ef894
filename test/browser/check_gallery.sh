#!/usr/bin/env bash
# Loads the demo gallery in headless Chromium and checks that it renders:
# the page is not blank, every morph has its filmstrip and its animation in
# the DOM, and every SVG file the demo wrote parses as SVG.
# Usage: check_gallery.sh FUZZYMORPH WORK_DIR. Exit 77 (skipped) when Chromium
# is missing, except in CI, where that is a failure.
set -euo pipefail
fuzzymorph=$1
work=$2

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  if [ "${CI:-}" = "true" ]; then
    echo "FAILED: chromium is not installed (run .ci/install-dependencies --dev)" >&2
    exit 1
  fi
  echo "SKIPPED: chromium is not installed; apt-get install chromium (or .ci/install-dependencies --dev)"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work"
"$fuzzymorph" demo --out "$work/gallery" > "$work/demo.log"

run_browser() {
  local profile
  profile=$(mktemp -d "$work/profile.XXXXXX")
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$profile" "$@" 2>> "$work/browser.log"
}

page="file://$work/gallery/index.html"
run_browser --dump-dom "$page" > "$work/dom.html"
run_browser --window-size=1400,2000 --screenshot="$work/screenshot.png" "$page" > /dev/null

sections=$(grep -c '<section id=' "$work/dom.html" || true)
animations=$(grep -o '<animate attributeName="d"' "$work/dom.html" | wc -l)
filmstrips=$(grep -o '<div class="filmstrip">' "$work/dom.html" | wc -l)
echo "gallery: $sections sections, $filmstrips filmstrips, $animations animations"
[ "$sections" -ge 9 ] || { echo "FAILED: expected 9 sections in the rendered page" >&2; exit 1; }
[ "$animations" -eq "$sections" ] || { echo "FAILED: an animation is missing" >&2; exit 1; }
[ "$filmstrips" -eq "$sections" ] || { echo "FAILED: a filmstrip is missing" >&2; exit 1; }

# A blank white page compresses to a few kilobytes; the gallery is far larger.
size=$(stat -c %s "$work/screenshot.png")
echo "screenshot: $size bytes"
[ "$size" -gt 30000 ] || { echo "FAILED: the screenshot looks blank ($size bytes)" >&2; exit 1; }

# Each SVG on its own: Chromium shows a parser error page for malformed XML.
count=0
for svg in "$work"/gallery/*/*.svg; do
  run_browser --dump-dom "file://$svg" > "$work/svg.dom"
  if grep -q -i 'parsererror\|This page contains the following errors' "$work/svg.dom"; then
    echo "FAILED: $svg does not parse" >&2
    exit 1
  fi
  grep -q '<svg' "$work/svg.dom" || { echo "FAILED: $svg has no svg element" >&2; exit 1; }
  count=$((count + 1))
done
echo "$count SVG files parse"
[ "$count" -ge 12 ] || { echo "FAILED: expected 12 SVG files, found $count" >&2; exit 1; }
