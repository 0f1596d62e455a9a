#!/usr/bin/env bash
# run_cli_checks.sh GAMES VISION WORK
# `vision extract` through the real CLI on a recording rendered by `games render`:
#  - determinism: -j 1, -j 2 and -j 3 write byte-identical states.json and clauses.json;
#  - safety: -o equal to, inside or containing the recording is refused (non-zero exit,
#    both folders named) even with --force, and the recording is left as it was; --force
#    does not replace a folder vision extract did not write.
set -u -o pipefail
games=$1 vision=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 2
fail() { echo "FAIL: $*"; exit 1; }
"$games" render hanoi --disks 3 --width 320 --height 240 --pace 3 --seed 1 --noise 1 --out "$work/rec" --quiet ||
  fail "render"
sums() { (cd "$work/rec" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }
before=$(sums)

for j in 1 2 3; do
  "$vision" extract "$work/rec" -o "$work/obs$j" -j $j -q || fail "extract -j $j"
done
for f in states.json clauses.json clauses.pl; do
  cmp "$work/obs1/$f" "$work/obs2/$f" || fail "$f differs between -j 1 and -j 2"
  cmp "$work/obs1/$f" "$work/obs3/$f" || fail "$f differs between -j 1 and -j 3"
done
grep -q '"moves": \[$' "$work/obs1/states.json" || fail "no moves in states.json"
echo "determinism: -j 1, 2, 3 byte-identical ($(grep -c '"frame_name"' "$work/obs1/states.json") states)"

refuse() {  # refuse WHAT OUT [more flags]
  local what=$1 out=$2
  shift 2
  if "$vision" extract "$work/rec" -o "$out" "$@" -q > "$work/err.txt" 2>&1; then
    fail "$what was accepted"
  fi
  grep -q "$what" "$work/err.txt" || { cat "$work/err.txt"; fail "message does not say '$what'"; }
  echo "refused: $(cat "$work/err.txt")"
}
refuse "is the recording" "$work/rec" --force
refuse "is the recording" "$work/rec/" --force
refuse "lies inside the recording" "$work/rec/obs" --force
refuse "contains the recording" "$work" --force
grep -q "$work/rec" "$work/err.txt" || fail "the message does not name the recording"
mkdir -p "$work/mine" && echo keep > "$work/mine/notes.txt"
refuse "not written by vision extract" "$work/mine" --force
[ -f "$work/mine/notes.txt" ] || fail "a foreign folder was replaced"
[ "$(sums)" = "$before" ] || fail "the recording changed"
# An earlier output folder is replaced with --force.
"$vision" extract "$work/rec" -o "$work/obs1" -q --force || fail "--force over an earlier output"
cmp "$work/obs1/states.json" "$work/obs2/states.json" || fail "states.json differs after --force"
rm -rf "$work"
echo "PASS"
