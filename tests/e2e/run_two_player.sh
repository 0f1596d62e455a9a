#!/usr/bin/env bash
# One two-player end-to-end case: render one game (two hands from opposite sides, sensor
# noise) -> vision extract -> the extraction must equal the recorder's truth (pieces, grid,
# supplies and put-aside places, every state and move, owners, turns and movers) -> ilp learn
# on vision's clause set must give the expected theory (the one `games traces` of the same
# game gives: the same vocabulary).
#
#   run_two_player.sh NAME GAME "RENDER OPTIONS" EXPECTED.pl ["EXTRACT OPTIONS"]
#
# Environment (set by tests/e2e/CMakeLists.txt): GAMES VISION ILP THEORY_EQUAL TRUTH_CHECK SRC
# WORK. Every stage's output is kept in $WORK/NAME (the frames too when the case fails).
set -u -o pipefail
name=$1 game=$2 ropts=$3 expected=$4 xopts=${5:-}
for v in GAMES VISION ILP THEORY_EQUAL TRUTH_CHECK SRC WORK; do
  if [ -z "${!v:-}" ]; then echo "run_two_player.sh: $v is not set" >&2; exit 2; fi
done
dir=$WORK/$name
rm -rf "$dir" && mkdir -p "$dir" || exit 2
# shellcheck source=stages.sh
source "$(dirname "$0")/stages.sh"
# shellcheck disable=SC2086  # options are word lists on purpose
stage render "$dir/render.log" "$GAMES" render "$game" $ropts --out "$dir/rec" --quiet
# shellcheck disable=SC2086
stage "vision extract" "$dir/extract.log" "$VISION" extract "$dir/rec" -o "$dir/obs" $xopts
tail -n 1 "$dir/extract.log"
stage "truth check" "$dir/truth.log" "$TRUTH_CHECK" "$dir/rec/truth.json" "$dir/obs/states.json"
stage "ilp learn" "$dir/learn.log" "$ILP" learn "$SRC/kb/games.pl" "$dir/obs/clauses.json" -o "$dir/theory.pl"
tail -n 1 "$dir/learn.log"
stage "theory" "$dir/theory_equal.log" "$THEORY_EQUAL" "$dir/theory.pl" "$expected"
grep -v '^%' "$dir/theory.pl"
rm -rf "$dir/rec"
echo "E2E OK [$name]"
