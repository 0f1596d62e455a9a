#!/usr/bin/env bash
# A two-player end-to-end case over several recorded games: render each seed's game (two
# hands, sensor noise) -> vision extract (--drawn where the game ended drawn, as a user who
# watched it says) -> ilp learn over all the clause sets at once -> games check: the learned
# legal moves and outcomes must equal the model's in every reachable state (a sample for
# Connect Four), no move or outcome wrong or missed.
#
#   run_two_player_many.sh NAME GAME "GAME OPTIONS" "RENDER OPTIONS" SEED...
#
# Environment (set by tests/e2e/CMakeLists.txt): GAMES VISION ILP SRC WORK. Every stage's
# output is kept in $WORK/NAME; the frames are deleted once extracted.
set -u -o pipefail
name=$1 game=$2 gopts=$3 ropts=$4
shift 4
for v in GAMES VISION ILP SRC WORK; do
  if [ -z "${!v:-}" ]; then echo "run_two_player_many.sh: $v is not set" >&2; exit 2; fi
done
[ $# -ge 1 ] || { echo "run_two_player_many.sh: no seeds" >&2; exit 2; }
dir=$WORK/$name
rm -rf "$dir" && mkdir -p "$dir" || exit 2
# shellcheck source=stages.sh
source "$(dirname "$0")/stages.sh"
sets=()
for seed in "$@"; do
  rec=$dir/rec$seed obs=$dir/obs$seed
  # shellcheck disable=SC2086  # options are word lists on purpose
  stage "render seed $seed" "$dir/render$seed.log" "$GAMES" render "$game" $gopts $ropts --seed "$seed" \
    --out "$rec" --quiet
  drawn=()
  grep -q '"outcome": *"draw"' "$rec/truth.json" && drawn=(--drawn)
  stage "vision extract seed $seed" "$dir/extract$seed.log" "$VISION" extract "$rec" -o "$obs" "${drawn[@]}"
  rm -rf "$rec"
  sets+=("$obs/clauses.json")
done
stage "ilp learn" "$dir/learn.log" "$ILP" learn "$SRC/kb/games.pl" "${sets[@]}" -o "$dir/theory.pl"
grep -v '^%' "$dir/theory.pl"
# shellcheck disable=SC2086
stage "games check" "$dir/check.log" "$GAMES" check "$game" "$dir/theory.pl" $gopts --kb "$SRC/kb/games.pl"
grep -E '^(states|moves|outcomes)' "$dir/check.log"
# Both the moves' and the outcomes' line must count nothing wrong and nothing missed.
[ "$(grep -cE '^(moves|outcomes) .*fp 0, fn 0$' "$dir/check.log")" = 2 ] ||
  fail "the rules learned from $# recordings are not the game's"
echo "E2E OK [$name]"
