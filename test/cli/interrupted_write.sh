#!/usr/bin/env bash
# An interruption while batch writes its files: no partial file under a final
# name, no temporary file left, and a file that existed before is kept whole.
# Usage: interrupted_write.sh FUZZYMORPH DATA_DIR WORK_DIR SIGNAL
set -euo pipefail
set -m  # job control: the background job gets SIGINT like a foreground one
program=$1 data=$2 work=$3 signal=$4
rm -rf "$work" && mkdir -p "$work/out"
cp "$data/icon_cow.wkt" "$data/icon_deer.wkt" "$work/"
{
  printf 'pair_id\tsource_file\ttarget_file\n'
  for k in $(seq 1 30); do printf 'pair%s\ticon_cow.wkt\ticon_deer.wkt\n' "$k"; done
} > "$work/pairs.tsv"
# A file from an earlier run that the interrupted run would replace.
printf 'EARLIER RUN\n' > "$work/out/pair1.wkt"
frames=2000
# --no-fallback: the frames are cheap (no mending), so the run spends its time
# writing, also under the sanitizers.
"$program" batch "$work/pairs.tsv" --out "$work/out" --frames "$frames" --jobs 2 --no-fallback > /dev/null 2>&1 &
pid=$!
# Wait until a temporary file is being written, then interrupt.
for _ in $(seq 1 6000); do
  if compgen -G "$work/out/.*.tmp" > /dev/null; then break; fi
  sleep 0.01
done
if ! compgen -G "$work/out/.*.tmp" > /dev/null; then
  echo "no temporary file appeared while batch ran" >&2
  kill -9 "$pid" 2> /dev/null || true
  exit 1
fi
kill "-$signal" "$pid"
status=0
wait "$pid" || status=$?
if [ "$status" -eq 0 ]; then
  echo "batch finished before the signal reached it" >&2
  exit 1
fi
left=$(find "$work/out" -name '.*.tmp' | wc -l)
if [ "$left" -ne 0 ]; then
  echo "$left temporary files left after SIG$signal" >&2
  exit 1
fi
for file in "$work/out"/*.wkt; do
  lines=$(wc -l < "$file")
  if [ "$file" = "$work/out/pair1.wkt" ] && [ "$(cat "$file")" = "EARLIER RUN" ]; then continue; fi
  if [ "$lines" -ne "$frames" ]; then
    echo "$file is partial: $lines of $frames lines" >&2
    exit 1
  fi
done
echo "SIG$signal (exit $status): no temporary file left, $(ls "$work/out" | wc -l) whole files"
