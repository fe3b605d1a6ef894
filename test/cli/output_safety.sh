#!/usr/bin/env bash
# Failed writes keep what was there: a write past the file size limit, a full
# file system (where one can be mounted), batch asked to write over its
# inputs; a replaced file keeps its mode, a link stays a link.
# Usage: output_safety.sh FUZZYMORPH DATA_DIR WORK_DIR
set -euo pipefail
program=$1 data=$2 work=$3
E=$data/glyph_sans_E.wkt F=$data/glyph_sans_F.wkt
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAILED: $*" >&2; exit 1; }
no_temporaries() {
  local left
  left=$(find "$1" -name '.*.tmp' | wc -l)
  [ "$left" -eq 0 ] || fail "$left temporary files left in $1"
}

# 1. A write that fails midway (past ulimit -f: EFBIG) keeps the old file.
printf 'KEEP\n' > "$work/existing.wkt"
status=0
(ulimit -f 4; "$program" morph "$E" "$F" --frames 200 -o "$work/existing.wkt") 2> "$work/err.txt" || status=$?
[ "$status" -eq 4 ] || fail "past the file size limit: exit $status, expected 4"
grep -q "cannot write '$work/existing.wkt': File too large (nothing was changed)" "$work/err.txt" ||
  fail "past the file size limit: $(cat "$work/err.txt")"
[ "$(cat "$work/existing.wkt")" = KEEP ] || fail "the existing file was changed"
no_temporaries "$work"

# 2. A full file system, where this machine lets us mount one.
mkdir -p "$work/small"
if mount -t tmpfs -o size=16k tmpfs "$work/small" 2> /dev/null; then
  trap 'umount "$work/small"' EXIT
  printf 'KEEP\n' > "$work/small/existing.wkt"
  status=0
  "$program" morph "$E" "$F" --frames 200 -o "$work/small/existing.wkt" 2> "$work/err.txt" || status=$?
  [ "$status" -eq 4 ] || fail "full disk: exit $status, expected 4"
  grep -q "No space left on device (nothing was changed)" "$work/err.txt" || fail "full disk: $(cat "$work/err.txt")"
  [ "$(cat "$work/small/existing.wkt")" = KEEP ] || fail "full disk: the existing file was changed"
  no_temporaries "$work/small"
  echo "full file system: checked"
else
  echo "full file system: not checked (cannot mount a tmpfs here)"
fi

# 3. batch never writes over an input: --out is the input folder, and a
#    pair_id is a source's stem.
mkdir -p "$work/inputs"
cp "$E" "$F" "$work/inputs/"
printf 'pair_id\tsource_file\ttarget_file\nfirst\tglyph_sans_E.wkt\tglyph_sans_F.wkt\nglyph_sans_F\tglyph_sans_E.wkt\tglyph_sans_F.wkt\n' \
  > "$work/inputs/pairs.tsv"
status=0
"$program" batch "$work/inputs/pairs.tsv" --out "$work/inputs" 2> "$work/err.txt" > /dev/null || status=$?
[ "$status" -eq 2 ] || fail "output over an input: exit $status, expected 2"
grep -q "line 3: pair 'glyph_sans_F' would write .*glyph_sans_F.wkt, which is the target_file of line 2" "$work/err.txt" ||
  fail "output over an input: $(cat "$work/err.txt")"
cmp -s "$F" "$work/inputs/glyph_sans_F.wkt" || fail "the input was changed"
[ ! -e "$work/inputs/first.wkt" ] || fail "batch wrote a file before refusing"
# The same through a link to the input folder.
ln -s "$work/inputs" "$work/link"
status=0
"$program" batch "$work/inputs/pairs.tsv" --out "$work/link" 2> /dev/null > /dev/null || status=$?
[ "$status" -eq 2 ] || fail "output over an input through a link: exit $status, expected 2"
cmp -s "$F" "$work/inputs/glyph_sans_F.wkt" || fail "the input was changed through a link"

# 4. A replaced file keeps its mode; a link keeps pointing at its file.
printf 'OLD\n' > "$work/mode.wkt"
chmod 640 "$work/mode.wkt"
"$program" morph "$E" "$F" --frames 2 -o "$work/mode.wkt"
[ "$(stat -c %a "$work/mode.wkt")" = 640 ] || fail "mode changed to $(stat -c %a "$work/mode.wkt")"
grep -q '^POLYGON' "$work/mode.wkt" || fail "the file was not replaced"
printf 'OLD\n' > "$work/real.wkt"
ln -s real.wkt "$work/alias.wkt"
"$program" morph "$E" "$F" --frames 2 -o "$work/alias.wkt"
[ -L "$work/alias.wkt" ] || fail "the link was replaced by a file"
grep -q '^POLYGON' "$work/real.wkt" || fail "the linked file was not written"
no_temporaries "$work"
echo "failed writes keep the files: all checks passed"
