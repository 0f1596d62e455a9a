#!/usr/bin/env bash
# run_truth.sh GAMES VISION CHECK WORK GAME "GAME OPTIONS" "RENDER OPTIONS"
# Renders a recording, extracts it, and compares the extraction with the truth. The
# recording is deleted when the case passes (kept for a look when it fails).
set -u -o pipefail
games=$1 vision=$2 check=$3 work=$4 game=$5 gopts=$6 ropts=$7
rm -rf "$work" && mkdir -p "$work" || exit 2
# shellcheck disable=SC2086  # option lists on purpose
"$games" render "$game" $gopts $ropts --out "$work/rec" --quiet || { echo "render failed"; exit 1; }
if ! "$vision" extract "$work/rec" -o "$work/obs" -v > "$work/extract.log" 2>&1; then
  cat "$work/extract.log"
  echo "vision extract failed"
  exit 1
fi
tail -n 1 "$work/extract.log"
if "$check" "$work/rec/truth.json" "$work/obs/states.json"; then
  rm -rf "$work/rec"
  exit 0
fi
cat "$work/extract.log"
exit 1
