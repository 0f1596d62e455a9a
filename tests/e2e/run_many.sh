#!/usr/bin/env bash
# An end-to-end case over several recordings: render one short game per seed (GNU parallel),
# extract them all with scripts/extract_all.sh, learn from every clause set at once (each
# recording's pieces and states kept apart), and assert that the learned theory is the
# expected one, learned the same from the clause sets in the reverse order, and that
# `games check --use legal/4` (no filter) gives precision = recall = 1; for a puzzle,
# `games play --use legal/4` solves it; with GOAL=model in the environment the learned goal/1
# and start/1 must be the model's, and with GDL_CHECK the GDL export is checked by clingo
# (tests/gdl/gdl_clingo.sh); a broken recording is named by extract_all.sh, which
# exits 1. Prints a figures row.
#
#   run_many.sh NAME GAME "GAME OPTIONS" EXPECTED.pl puzzle|free "RENDER OPTIONS" SEED...
# Environment (tests/e2e/CMakeLists.txt): GAMES VISION ILP THEORY_EQUAL SRC WORK; GOAL=model
# (see below), EXTRACT_OPTS (passed on to every `vision extract`, e.g. --no-goal) and
# GDL_CHECK (tests/gdl/gdl_clingo_check).
set -u -o pipefail
name=$1 game=$2 gopts=$3 expected=$4 kind=$5 ropts=$6
shift 6
seeds=("$@")
for v in GAMES VISION ILP THEORY_EQUAL SRC WORK; do
  if [ -z "${!v:-}" ]; then echo "run_many.sh: $v is not set" >&2; exit 2; fi
done
dir=$WORK/$name
rm -rf "$dir" && mkdir -p "$dir/rec" || exit 2
kb=$SRC/kb/games.pl
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
fail() { echo "E2E FAIL [$name] $*"; exit 1; }

t0=$(now)
# shellcheck disable=SC2086  # options are word lists on purpose
parallel --jobs "$(nproc)" --halt now,fail=1 "$GAMES" render "$game" $gopts $ropts --seed {} \
  --threads 1 --quiet --out "$dir/rec/$game-{}" ::: "${seeds[@]}" > "$dir/render.log" 2>&1 ||
  { tail -n 20 "$dir/render.log"; fail "games render"; }
t1=$(now)
# shellcheck disable=SC2086  # EXTRACT_OPTS is a word list
VISION=$VISION ILP=$ILP bash "$SRC/scripts/extract_all.sh" --kb "$kb" --learn "$dir/theory.pl" \
  "$dir/rec" "$dir/obs" -- ${EXTRACT_OPTS:-} > "$dir/extract.log" 2>&1 || { tail -n 20 "$dir/extract.log"; fail "extract_all.sh"; }
t2=$(now)
# A recording that cannot be read is named and makes the script fail.
mkdir -p "$dir/bad/broken" && echo "not a point cloud" > "$dir/bad/broken/frame_000000.pcd"
VISION=$VISION bash "$SRC/scripts/extract_all.sh" "$dir/bad" "$dir/bad_obs" > "$dir/bad.log" 2>&1 &&
  fail "extract_all.sh exited 0 with a broken recording"
grep -q '^  broken (' "$dir/bad.log" || { cat "$dir/bad.log"; fail "extract_all.sh did not name the broken recording"; }
sets=()
for s in "${seeds[@]}"; do sets+=("$dir/obs/$game-$s/clauses.json"); done
[ ${#sets[@]} -ge 2 ] || fail "give two seeds or more"
echo "recordings: ${#sets[@]}"
echo "learned:"
grep -v '^%' "$dir/theory.pl" | sed 's/^/  /'
rules=$(grep -vc '^%' "$dir/theory.pl")
"$THEORY_EQUAL" "$dir/theory.pl" "$expected" > "$dir/equal.log" 2>&1 || { cat "$dir/equal.log"; fail "not the expected theory"; }
# The same clause sets in the reverse order: the same theory.
reversed=()
for ((i = ${#sets[@]} - 1; i >= 0; i--)); do reversed+=("${sets[$i]}"); done
"$ILP" learn "$kb" "${reversed[@]}" -o "$dir/theory_reversed.pl" -q > "$dir/learn_reversed.log" 2>&1 ||
  { tail -n 20 "$dir/learn_reversed.log"; fail "ilp learn (reversed)"; }
diff "$dir/theory.pl" "$dir/theory_reversed.pl" > /dev/null || fail "the reverse order of the clause sets learns another theory"
t3=$(now)

# The theory names no piece: it is checked in the vocabulary of any one recording.
obs=$dir/obs/$game-${seeds[0]}
# shellcheck disable=SC2086
"$GAMES" check "$game" "$dir/theory.pl" $gopts --obs "$obs" --kb "$kb" --use legal/4 \
  --max-candidates 1000000 --min-precision 1 --min-recall 1 > "$dir/check_legal.log" 2>&1 ||
  { cat "$dir/check_legal.log"; fail "games check (legal/4)"; }
lprec=$(sed -nE 's/^precision +([0-9.]+)/\1/p' "$dir/check_legal.log")
lrec=$(sed -nE 's/^recall +([0-9.]+)/\1/p' "$dir/check_legal.log")
echo "check (legal/4, no filter): precision $lprec recall $lrec"
# The goal and start learned from every recording's final and first states. Where each
# recording ends where the game is won (GOAL=model), they must be the model's in every
# reachable state; otherwise they are printed only (short random games end anywhere).
echo "goal: $(sed -nE 's/^goal +//p' "$dir/check_legal.log")"
echo "start: $(sed -nE 's/^start +//p' "$dir/check_legal.log")"
if [ "${GOAL:-}" = model ]; then
  grep -qE "^goal +learned goal/1 agrees with the model's goal in all [0-9]+ reachable states" "$dir/check_legal.log" ||
    fail "the learned goal/1 is not the model's goal"
  grep -qE "^start +learned start/1 agrees with the model's start state in all [0-9]+ reachable states" \
    "$dir/check_legal.log" || fail "the learned start/1 is not the model's start state"
fi
if [ "$kind" = free ]; then  # free play (chess): no goal to compare with; the start is the model's
  grep -qE "^goal +$game has no goal \(free play\)" "$dir/check_legal.log" ||
    fail "the goal of free play is not reported as the model having none"
  grep -qE "^start +learned start/1 agrees with the model's start state in all " "$dir/check_legal.log" ||
    fail "the learned start/1 is not the model's start state"
fi
# GDL read by clingo (as in run_case.sh): the learned theory exported as a whole game, its
# reachable states, legal moves, successors, goal and terminal against the model's. The
# export's goal is the learned one, so only where that is the model's (GOAL=model) or the
# game has none (free play); short random games of a puzzle end anywhere.
if [ -n "${GDL_CHECK:-}" ]; then
  if [ "${GOAL:-}" = model ] || [ "$kind" = free ]; then
    CHECK=$GDL_CHECK WORK=$dir bash "$SRC/tests/gdl/gdl_clingo.sh" --summary "$name" "$game" "$gopts" \
      "$dir/theory.pl" "$obs" || fail "gdl (clingo)"
  else
    echo "gdl: not checked (the learned goal/1 need not be the model's goal)"
  fi
fi
solution="-"
if [ "$kind" = puzzle ]; then
  # shellcheck disable=SC2086
  "$GAMES" play "$game" "$dir/theory.pl" $gopts --obs "$obs" --kb "$kb" --use legal/4 > "$dir/play_legal.log" 2>&1 ||
    { cat "$dir/play_legal.log"; fail "games play (legal/4)"; }
  solution=$(grep -cE '^[0-9]+\. ' "$dir/play_legal.log")
  echo "play (legal/4): $(grep -E '^% solved' "$dir/play_legal.log")"
fi
t4=$(now)

# The extract column holds extract_all.sh's extraction and first learning, the learn column
# the second learning (the reverse order).
states=0
for s in "${seeds[@]}"; do states=$((states + $(grep -c '^state(' "$dir/obs/$game-$s/clauses.pl"))); done
row="| $name (${#sets[@]} recordings) | - | $states | - | $rules | - | $lprec / $lrec | $solution | $(secs "$t0" "$t1") | $(secs "$t1" "$t2") | $(secs "$t2" "$t3") | $(secs "$t3" "$t4") |"
echo "$row" > "$dir/figures.md"
echo "figures: $row"
rm -rf "$dir/rec"
echo "E2E PASS [$name]"
