#!/usr/bin/env bash
# A two-player game from its traces to play, through the command-line tools as a user runs
# them: `games traces` (seeded random games of the model), `ilp learn kb/games.pl` (the
# generic background kb/grid.pl and kb/bias/two_player.pl only), the learned theory compared
# with the stored one (tests/gdl/two_player/, which games.gdl.* gives clingo), `games check`
# at precision and recall 1 (moves and outcomes), and `games play` over the learned rules
# alone, refereed by the model.
#
#   two_player_pipeline.sh GAME "TRACES OPTIONS" "GAME OPTIONS" EXPECTED.pl "CHECK OPTIONS"
#                          "PLAY OPTIONS" "OPPONENTS" "NO LOSS AGAINST"
# TRACES OPTIONS: the learning games (--games N --seed S, and the board they are played on);
# GAME OPTIONS: the board checked and played on. OPPONENTS: random and/or perfect, a few
# games a side each; against the perfect player no forced win may be thrown; NO LOSS
# AGAINST: the opponents the learned player must never lose to.
# Environment: GAMES ILP SRC WORK (set by tests/CMakeLists.txt).
set -u -o pipefail
game=$1 topts=$2 gopts=$3 expected=$4 copts=$5 popts=$6 opponents=$7 no_loss=$8
for v in GAMES ILP SRC WORK; do
  if [ -z "${!v:-}" ]; then echo "two_player_pipeline.sh: $v is not set" >&2; exit 2; fi
done
fail() { echo "PIPELINE FAIL [$game] $*"; exit 1; }
dir=$WORK/two-player-$game
rm -rf "$dir" && mkdir -p "$dir" || exit 2
kb=$SRC/kb/games.pl

# shellcheck disable=SC2086  # option lists are word lists
"$GAMES" traces "$game" $topts -o "$dir/traces" || fail "games traces"
"$ILP" learn "$kb" "$dir/traces/clauses.json" -o "$dir/theory.pl" > "$dir/learn.log" 2>&1 ||
  { cat "$dir/learn.log"; fail "ilp learn"; }
grep -v '^%' "$dir/theory.pl"
diff <(grep -v '^%' "$expected" | sort) <(grep -v '^%' "$dir/theory.pl" | sort) ||
  fail "the learned theory is not $expected (above: < expected, > learned)"

# shellcheck disable=SC2086
"$GAMES" check "$game" "$dir/theory.pl" $gopts $copts --kb "$kb" --min-precision 1 \
  --min-recall 1 > "$dir/check.log" || { cat "$dir/check.log"; fail "games check below 1"; }
grep -E '^(states|moves|outcomes|overlaps) ' "$dir/check.log"

for opp in $opponents; do
  # shellcheck disable=SC2086
  "$GAMES" play "$game" "$dir/theory.pl" $gopts $popts --kb "$kb" --opponent "$opp" --games 3 \
    > "$dir/play-$opp.log" || { cat "$dir/play-$opp.log"; fail "games play against $opp"; }
  rows=$(grep -c " against $opp: 3 games," "$dir/play-$opp.log")
  [ "$rows" = 2 ] || { cat "$dir/play-$opp.log"; fail "games play against $opp: $rows sides played"; }
  grep " against $opp: " "$dir/play-$opp.log"
  if [ "$opp" = perfect ] && grep " against perfect: " "$dir/play-$opp.log" | grep -qv 'thrown 0$'; then
    fail "a forced win thrown against the perfect player"
  fi
  if [[ " $no_loss " == *" $opp "* ]] && grep " against $opp: " "$dir/play-$opp.log" | grep -qv ', 0 lost'; then
    fail "lost a game against $opp"
  fi
done
echo "PIPELINE PASS [$game]"
