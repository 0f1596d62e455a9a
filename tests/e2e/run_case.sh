#!/usr/bin/env bash
# One end-to-end case: render a game (hand + sensor noise) -> vision extract -> ilp learn ->
# the learned theory must be the expected one, `games check` must give precision and recall
# 1.0, and `games play` must solve the puzzle (where the game is one) — first with the
# state-free rules (USE, the model's filter of candidates), then with the state-reading
# legal/4 alone (`--use legal/4`: every (piece, from, to), no filter); the learned goal/1 and
# start/1 must be the model's goal and start state in every reachable state (chess: start/1,
# and the goal reported as the model having none), and play must stop at the learned goal.
# Prints a figures row.
#
#   run_case.sh NAME GAME "GAME OPTIONS" EXPECTED.pl puzzle|free "RENDER OPTIONS" ["USE"]
#   run_case.sh --tracking-error NAME GAME "GAME OPTIONS" EXPECTED.pl "RENDER OPTIONS" ["USE"]
# USE: the move predicates games check/play generate moves from (e.g. "--use on/2 --use
# fromto/5", the thesis' Hanoi rules); default every one the theory defines.
#
# Environment (set by tests/e2e/CMakeLists.txt): GAMES VISION ILP THEORY_EQUAL SRC WORK, and
# MIN_PRECISION (default 1) where the expected rule itself is less precise than the game;
# GDL_CHECK (tests/gdl/gdl_clingo_check) to check the GDL export with clingo.
# Every stage's output is kept in $WORK/NAME (the frames too when the case fails).
set -u -o pipefail

tracking=0
if [ "${1:-}" = "--tracking-error" ]; then
  tracking=1
  shift
fi
name=$1 game=$2 gopts=$3 expected=$4
lopts=""
if [ $tracking = 1 ]; then kind=puzzle; ropts=$5; use=${6:-}; else kind=$5; ropts=$6; use=${7:-}; fi
for v in GAMES VISION ILP THEORY_EQUAL SRC WORK; do
  if [ -z "${!v:-}" ]; then echo "run_case.sh: $v is not set" >&2; exit 2; fi
done
dir=$WORK/$name
rm -rf "$dir" && mkdir -p "$dir" || exit 2
kb=$SRC/kb/games.pl

now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
# shellcheck source=stages.sh
source "$(dirname "$0")/stages.sh"

t0=$(now)
# shellcheck disable=SC2086
stage render "$dir/render.log" "$GAMES" render "$game" $gopts $ropts --out "$dir/rec" --quiet
t1=$(now)
stage "vision extract" "$dir/extract.log" "$VISION" extract "$dir/rec" -o "$dir/obs"
t2=$(now)
summary=$(grep -E '^[0-9]+ frames' "$dir/extract.log" | tail -n 1)
echo "vision: $summary"
frames=$(echo "$summary" | sed -nE 's/^([0-9]+) frames.*/\1/p')
states=$(echo "$summary" | sed -nE 's/.* ([0-9]+) states,.*/\1/p')
places=$(echo "$summary" | sed -nE 's/.*board with ([0-9]+ x [0-9]+) places.*/\1/p')

learn_in=$dir/obs/clauses.json
if [ $tracking = 1 ]; then
  # Inject one tracking error: the largest disk seen resting on the smallest one.
  big=$(grep -E '^size\(' "$dir/obs/clauses.pl" | sed -E 's/^size\(([^,]+),([0-9]+)\)\./\2 \1/' | sort -n | tail -n 1 | cut -d' ' -f2)
  small=$(grep -E '^size\(' "$dir/obs/clauses.pl" | sed -E 's/^size\(([^,]+),([0-9]+)\)\./\2 \1/' | sort -n | head -n 1 | cut -d' ' -f2)
  [ -n "$big" ] && [ -n "$small" ] || fail "no size/2 facts in $dir/obs/clauses.pl to build the wrong example from"
  wrong="on($big,$small)."
  cp "$dir/obs/clauses.pl" "$dir/obs_wrong.pl" && echo "$wrong" >> "$dir/obs_wrong.pl"
  echo "injected tracking error: $wrong"
  learn_in=$dir/obs_wrong.pl
  # The noise setting for learning from positives alone: a clause must explain two
  # observations, so one wrong observation cannot earn a rule of its own.
  lopts="--set minpos=2"
fi
# shellcheck disable=SC2086
stage "ilp learn" "$dir/learn.log" "$ILP" learn "$kb" "$learn_in" $lopts -o "$dir/theory.pl"
t3=$(now)
echo "learned:"
grep -v '^%' "$dir/theory.pl" | sed 's/^/  /'
rules=$(grep -vc '^%' "$dir/theory.pl")
stage "theory_equal" "$dir/equal.log" "$THEORY_EQUAL" "$dir/theory.pl" "$expected"
if [ $tracking = 1 ]; then
  uncovered=$(sed -n '/uncovered positives/,$p' "$dir/theory.pl" "$dir/learn.log" | grep -F "%   $wrong" | head -n 1)
  [ -n "$uncovered" ] || fail "the injected example $wrong is not reported uncovered"
  echo "reported uncovered: ${uncovered#%   }"
fi

# shellcheck disable=SC2086
stage "games check" "$dir/check.log" "$GAMES" check "$game" "$dir/theory.pl" $gopts --obs "$dir/obs" --kb "$kb" \
  $use --min-precision "${MIN_PRECISION:-1}" --min-recall 1
t4=$(now)
prec=$(sed -nE 's/^precision +([0-9.]+)/\1/p' "$dir/check.log")
rec=$(sed -nE 's/^recall +([0-9.]+)/\1/p' "$dir/check.log")
cands=$(sed -nE 's/^candidates +([0-9]+) .*/\1/p' "$dir/check.log")
echo "check: precision $prec recall $rec over $cands candidate moves"

# The state-reading theory: legal/4 alone, no filter, exact.
# shellcheck disable=SC2086
stage "games check (legal/4)" "$dir/check_legal.log" "$GAMES" check "$game" "$dir/theory.pl" $gopts --obs "$dir/obs" \
  --kb "$kb" --use legal/4 --max-candidates 1000000 --min-precision 1 --min-recall 1
grep -q '^% moves: legal/4 reads the state' "$dir/check_legal.log" || fail "games check did not read the state"
# Deterministic: a second run prints the same (but for its time).
# shellcheck disable=SC2086
"$GAMES" check "$game" "$dir/theory.pl" $gopts --obs "$dir/obs" --kb "$kb" --use legal/4 --max-candidates 1000000 > "$dir/check_legal2.log" 2>&1
diff <(grep -v ' s$' "$dir/check_legal.log") <(grep -v ' s$' "$dir/check_legal2.log") > /dev/null ||
  fail "games check --use legal/4 printed something else the second time"
lprec=$(sed -nE 's/^precision +([0-9.]+)/\1/p' "$dir/check_legal.log")
lrec=$(sed -nE 's/^recall +([0-9.]+)/\1/p' "$dir/check_legal.log")
lcands=$(sed -nE 's/^candidates +([0-9]+) .*/\1/p' "$dir/check_legal.log")
echo "check (legal/4, no filter): precision $lprec recall $lrec over $lcands candidate moves"

# Where play begins and ends: start/1 and goal/1, learned from the recording's first and
# final states (against every other state), against the model's start state and goal test in
# every state games check examined. A puzzle's recording ends where it is won: the learned goal
# must be the model's; chess is free play, and the model has no goal to compare with.
grep -q '^goal(' "$dir/theory.pl" || fail "no goal/1 learned"
grep -q '^start(' "$dir/theory.pl" || fail "no start/1 learned"
goal_line=$(sed -nE 's/^goal +//p' "$dir/check_legal.log")
start_line=$(sed -nE 's/^start +//p' "$dir/check_legal.log")
echo "goal: $goal_line"
echo "start: $start_line"
if [ "$kind" = puzzle ]; then
  case $goal_line in
    "learned goal/1 agrees with the model's goal in all "*" reachable states"*) ;;
    *) fail "the learned goal/1 is not the model's goal: $goal_line" ;;
  esac
  case $start_line in
    "learned start/1 agrees with the model's start state in all "*" reachable states"*) ;;
    *) fail "the learned start/1 is not the model's start state: $start_line" ;;
  esac
else
  case $goal_line in
    "$game has no goal (free play)"*) ;;
    *) fail "the goal of free play is not reported as the model having none: $goal_line" ;;
  esac
  case $start_line in
    "learned start/1 agrees with the model's start state in all "*) ;;
    *) fail "the learned start/1 is not the model's start state: $start_line" ;;
  esac
fi

# GDL read by clingo: the learned theory exported as a whole game (games export gdl),
# clingo's reachable states, legal moves, successors, goal and terminal against the model's.
if [ -n "${GDL_CHECK:-}" ]; then
  CHECK=$GDL_CHECK WORK=$dir bash "$SRC/tests/gdl/gdl_clingo.sh" --summary "$name" "$game" "$gopts" \
    "$dir/theory.pl" "$dir/obs" || fail "gdl (clingo)"
fi

solution="-"
if [ "$kind" = puzzle ]; then
  # shellcheck disable=SC2086
  stage "games play" "$dir/play.log" "$GAMES" play "$game" "$dir/theory.pl" $gopts --obs "$dir/obs" --kb "$kb" $use
  solution=$(grep -cE '^[0-9]+\. ' "$dir/play.log")
  echo "play: $(grep -E '^% solved' "$dir/play.log")"
  # shellcheck disable=SC2086
  stage "games play (legal/4)" "$dir/play_legal.log" "$GAMES" play "$game" "$dir/theory.pl" $gopts --obs "$dir/obs" \
    --kb "$kb" --use legal/4
  [ "$(grep -cE '^[0-9]+\. ' "$dir/play_legal.log")" = "$solution" ] || fail "legal/4 plays a different length"
  echo "play (legal/4): $(grep -E '^% solved' "$dir/play_legal.log")"
  grep -q '^% solved .*ending in the learned goal, a goal of the model.s too' "$dir/play_legal.log" ||
    fail "games play did not stop at the learned goal"
  grep -q "^% goal: learned goal/1 agrees with the model's goal in all " "$dir/play_legal.log" ||
    fail "games play: $(grep '^% goal:' "$dir/play_legal.log")"
  grep -q "^% start: learned start/1 agrees with the model's start state in all " "$dir/play_legal.log" ||
    fail "games play: $(grep '^% start:' "$dir/play_legal.log")"
fi
t5=$(now)

row="| $name | $frames | $states | $places | $rules | $prec / $rec | $lprec / $lrec | $solution | $(secs "$t0" "$t1") | $(secs "$t1" "$t2") | $(secs "$t2" "$t3") | $(secs "$t3" "$t5") |"
echo "$row" > "$dir/figures.md"
echo "figures: $row"
rm -rf "$dir/rec"  # the frames are the bulk (100+ MB); a failing case keeps them
echo "E2E PASS [$name]"
