#!/usr/bin/env bash
# Writes flubber 0.4.2's frames for the pairs of pairs.tsv as JSON, the
# optional "peer" row of `fuzzymorph bench-quality`.
#
#   test/benchmark/quality/flubber_frames.sh BUILD_DIR OUTPUT.json [PAIRS.tsv] [--frames N] [--all]
#
# PAIRS.tsv defaults to ../shared/shapes/pairs.tsv beside the repository root;
# N (frames per pair, t = k/(N-1)) defaults to 11; pairs whose note starts
# with "LARGE" are skipped unless --all. flubber is installed with npm into
# BUILD_DIR/flubber (once: an installed 0.4.2 is reused), then
# flubber_frames.js (beside this script) writes OUTPUT.json; see it for the
# JSON schema.
#
# Where node or npm is missing, or the install fails (no registry), one line
# on stderr says so and the script exits 0 without writing OUTPUT.json: the
# caller tells by whether OUTPUT.json exists. Bad arguments or bad input exit
# non-zero.
set -euo pipefail

usage() {
  echo "usage: $0 BUILD_DIR OUTPUT.json [PAIRS.tsv] [--frames N] [--all]" >&2
  exit 2
}

script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$script_dir/../../.." && pwd)

positional=()
js_options=()
while [ $# -gt 0 ]; do
  case "$1" in
    --frames)
      [ $# -ge 2 ] || usage
      case "$2" in
        ''|*[!0-9]*) echo "flubber_frames: --frames needs a whole number, got '$2'" >&2; exit 2 ;;
      esac
      [ "$2" -ge 2 ] || { echo "flubber_frames: --frames needs at least 2, got '$2'" >&2; exit 2; }
      js_options+=(--frames "$2")
      shift 2
      ;;
    --all) js_options+=(--all); shift ;;
    -h|--help) usage ;;
    --*) echo "flubber_frames: unknown option '$1'" >&2; usage ;;
    *) positional+=("$1"); shift ;;
  esac
done
if [ ${#positional[@]} -lt 2 ] || [ ${#positional[@]} -gt 3 ]; then usage; fi
build_dir=${positional[0]}
output=${positional[1]}
pairs=${positional[2]:-$root/../shared/shapes/pairs.tsv}
[ -f "$pairs" ] || { echo "flubber_frames: no pairs file '$pairs'" >&2; exit 2; }

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "flubber_frames: node/npm not found; the flubber peer row is skipped" >&2
  exit 0
fi

mkdir -p "$build_dir/flubber"
prefix=$(cd "$build_dir/flubber" && pwd)
package_json="$prefix/node_modules/flubber/package.json"

installed_version() {
  [ -f "$package_json" ] || return 0
  node -e 'try { console.log(require(process.argv[1]).version) } catch (e) {}' "$package_json"
}

if [ "$(installed_version)" != "0.4.2" ]; then
  # Another version (or a broken copy) would pass for up to date with npm.
  rm -rf "$prefix/node_modules/flubber"
  log="$prefix/npm-install.log"
  if ! npm install --no-audit --no-fund --prefix "$prefix" flubber@0.4.2 >"$log" 2>&1 \
     || [ "$(installed_version)" != "0.4.2" ]; then
    echo "flubber_frames: npm install flubber@0.4.2 failed (no npm registry?), see $log; the flubber peer row is skipped" >&2
    exit 0
  fi
fi

mkdir -p "$(dirname "$output")"
NODE_PATH="$prefix/node_modules" node "$script_dir/flubber_frames.js" "$pairs" "$output" ${js_options[@]+"${js_options[@]}"}
