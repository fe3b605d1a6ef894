#!/usr/bin/env bash
# Runs the libFuzzer targets of a fuzz build (the `fuzz` preset).
#
#   test/fuzz/run_fuzzers.sh BUILD_DIR SECONDS [TARGET...]
#
# TARGETs are wkt, geojson, svg_path, pipeline, pairs_file and multipolygon (default: all). For each:
# 1. the saved crash inputs of test/fuzz/regressions/TARGET/ run once each
#    (a regression that crashes again fails at once, with its file name);
# 2. the target fuzzes for SECONDS (-max_total_time), starting from the
#    corpus it kept in BUILD_DIR/fuzzing/corpus/TARGET plus seeds copied from
#    test/data. SECONDS 0 only replays the regressions and the corpus.
# Crash inputs go to BUILD_DIR/fuzzing/artifacts/TARGET/, logs to
# BUILD_DIR/fuzzing/logs/. One summary line per target; the exit status is
# non-zero when any target crashed, leaked, hung or ran out of memory.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BUILD_DIR SECONDS [wkt|geojson|svg_path|pipeline|pairs_file|multipolygon ...]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
seconds=$2
shift 2
case "$seconds" in
  ''|*[!0-9]*) echo "run_fuzzers: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;;
esac
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
data="$source_dir/test/data"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(wkt geojson svg_path pipeline pairs_file multipolygon)

# Seeds: the test inputs of each format (valid and malformed). Globs, not
# folders, so each target starts from its own format only.
seeds_of() {
  case "$1" in
    wkt) printf '%s\n' "$data"/*.wkt "$data"/io/*.wkt "$data"/bad/*.wkt "$data"/multi/*.wkt ;;
    geojson) printf '%s\n' "$data"/io/*.geojson "$data"/bad/*.geojson ;;
    svg_path) printf '%s\n' "$data"/*.svgpath "$data"/io/*.svgpath "$data"/io/*.svg "$data"/bad/*.svgpath ;;
    pipeline) ;;  # binary input, see make_pipeline_seeds
    pairs_file) printf '%s\n' "$data"/batch/*.tsv ;;
    multipolygon) ;;  # binary input, see make_multipolygon_seeds
  esac
}

# Pipeline seeds (see fuzz_pipeline.cpp for the layout): a count byte
# (3 + b % 22 vertices), int16 little-endian x y per vertex, for each polygon.
make_pipeline_seeds() {
  local dir=$1
  # A square (4) into a triangle (3).
  printf '\x01\x00\x00\x00\x00\x64\x00\x00\x00\x64\x00\x64\x00\x00\x00\x64\x00''\x00\x00\x00\x00\x00\xc8\x00\x00\x00\x64\x00\x64\x00' >"$dir/square_triangle"
  # A concave hexagon (an L, 6) into a pentagon (5), with a hint of 1:1.
  printf '\x03\x00\x00\x00\x00\x64\x00\x00\x00\x64\x00\x32\x00\x32\x00\x32\x00\x32\x00\x64\x00\x00\x00\x64\x00''\x02\x00\x00\x00\x00\x50\x00\x00\x00\x64\x00\x3c\x00\x32\x00\x64\x00\x00\x00\x3c\x00''\x20\x01\x01' >"$dir/l_hexagon_pentagon"
  # The same two with the default morph (method byte 0x01), and with the physical
  # correspondence and fuzzy-intrinsic in-betweens (0x27).
  printf '\x01\x00\x00\x00\x00\x64\x00\x00\x00\x64\x00\x64\x00\x00\x00\x64\x00''\x00\x00\x00\x00\x00\xc8\x00\x00\x00\x64\x00\x64\x00''\x00\x01' >"$dir/square_triangle_default"
  printf '\x03\x00\x00\x00\x00\x64\x00\x00\x00\x64\x00\x32\x00\x32\x00\x32\x00\x32\x00\x64\x00\x00\x00\x64\x00''\x02\x00\x00\x00\x00\x50\x00\x00\x00\x64\x00\x3c\x00\x32\x00\x64\x00\x00\x00\x3c\x00''\x20\x01\x01\x27' >"$dir/l_hexagon_pentagon_physical"
}

# Multipolygon seeds (see fuzz_multipolygon.cpp): a square with a square hole
# and a square beside it, into one square with a hole (a part shrinks), and
# the reverse with the toward-nearest rule.
make_multipolygon_seeds() {
  local dir=$1
  local shell='\x01\x00\x00\x00\x00\x64\x00\x00\x00\x64\x00\x64\x00\x00\x00\x64\x00'
  local hole='\x01\x14\x00\x14\x00\x14\x00\x28\x00\x28\x00\x28\x00\x28\x00\x14\x00'
  local beside='\x01\xc8\x00\x00\x00\xf4\x01\x00\x00\xf4\x01\x64\x00\xc8\x00\x64\x00'
  printf "\x01${shell}\x01${hole}${beside}\x00""\x00${shell}\x01${hole}" >"$dir/two_parts_to_one"
  printf "\x00${shell}\x00""\x01${shell}\x01${hole}${beside}\x00""\x01" >"$dir/one_to_two_toward_nearest"
}

max_len_of() {
  case "$1" in
    pipeline) echo 256 ;;  # two polygons of 24 vertices and the options take 198 bytes
    multipolygon) echo 600 ;;  # the largest layout takes about 1,060 bytes; most inputs are far below
    *) echo 4096 ;;        # parsers: long enough for every grammar rule, short enough to stay fast
  esac
}

# A value of libFuzzer's -print_final_stats report in log $1, e.g. peak_rss_mb.
final_stat() { sed -n "s/^stat::$2: *//p" "$1" | tail -n 1; }

# Undefined behaviour aborts (-fno-sanitize-recover); the report should say where.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

work="$build/fuzzing"
mkdir -p "$work/logs"
status=0
for target in "${targets[@]}"; do
  binary="$build/test/fuzz/fuzz_$target"
  if [ ! -x "$binary" ]; then
    echo "run_fuzzers: no $binary (build the fuzz preset: cmake --preset fuzz && cmake --build --preset fuzz)" >&2
    exit 2
  fi
  corpus="$work/corpus/$target"
  seeds="$work/seeds/$target"
  artifacts="$work/artifacts/$target"
  log="$work/logs/$target.log"
  rm -rf "$seeds"
  mkdir -p "$corpus" "$seeds" "$artifacts"
  while IFS= read -r seed; do
    if [ -f "$seed" ]; then cp "$seed" "$seeds/"; fi  # an unmatched glob stays a pattern
  done < <(seeds_of "$target")
  if [ "$target" = pipeline ]; then make_pipeline_seeds "$seeds"; fi
  if [ "$target" = multipolygon ]; then make_multipolygon_seeds "$seeds"; fi
  common=(-max_len="$(max_len_of "$target")" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artifacts/")

  regressions=()
  if [ -d "$source_dir/test/fuzz/regressions/$target" ]; then
    while IFS= read -r -d '' file; do regressions+=("$file"); done \
      < <(find "$source_dir/test/fuzz/regressions/$target" -type f -print0 | sort -z)
  fi
  if [ ${#regressions[@]} -gt 0 ]; then
    # Files (not folders) as arguments: each runs once, then libFuzzer exits.
    if ! "$binary" "${common[@]}" "${regressions[@]}" >"$work/logs/$target.regressions.log" 2>&1; then
      echo "fuzz_$target: FAILED on a saved regression input (log: $work/logs/$target.regressions.log)"
      grep -E "^Running: |ERROR|SUMMARY|fuzz finding" "$work/logs/$target.regressions.log" | tail -n 5 || true
      status=1
      continue
    fi
  fi

  # -runs=0 with SECONDS 0: load (run) every corpus and seed input once.
  limits=(-max_total_time="$seconds")
  if [ "$seconds" -eq 0 ]; then limits=(-runs=0); fi
  result=ok
  started=$SECONDS
  if ! "$binary" "${common[@]}" "${limits[@]}" -print_final_stats=1 "$corpus" "$seeds" >"$log" 2>&1; then
    result=FAILED
    status=1
  fi
  runs=$(final_stat "$log" number_of_executed_units)
  speed=$(final_stat "$log" average_exec_per_sec)
  files=$(find "$corpus" -type f | wc -l)
  echo "fuzz_$target: $result, ${runs:-?} runs in $((SECONDS - started)) s, ${speed:-?} exec/s," \
       "corpus $files inputs, peak RSS $(final_stat "$log" peak_rss_mb) MB, ${#regressions[@]} regressions replayed"
  if [ "$result" != ok ]; then
    grep -E "ERROR|SUMMARY|fuzz finding|Test unit written" "$log" | tail -n 8 || true
    echo "  log: $log"
  fi
done
exit $status
