#!/usr/bin/env bash
# The state-reading theory from a stored recording, without rendering: `ilp learn
# kb/games.pl DATA/clauses.json` (vision's output of an e2e case, tests/data/games/states/)
# must give the expected legal/4 rules, and `games check --use legal/4` (every piece, from
# and to in every reachable state, no filter) precision = recall = 1, printed the same twice.
#
#   learn_states.sh NAME GAME "GAME OPTIONS" EXPECTED.pl
# Environment: GAMES ILP THEORY_EQUAL SRC WORK (set by tests/e2e/CMakeLists.txt).
set -u -o pipefail
name=$1 game=$2 gopts=$3 expected=$4
for v in GAMES ILP THEORY_EQUAL SRC WORK; do
  if [ -z "${!v:-}" ]; then echo "learn_states.sh: $v is not set" >&2; exit 2; fi
done
data=$SRC/tests/data/games/states/$name
dir=$WORK/states-$name
rm -rf "$dir" && mkdir -p "$dir" || exit 2
kb=$SRC/kb/games.pl
fail() { echo "E2E FAIL [states-$name] $*"; exit 1; }

"$ILP" learn "$kb" "$data/clauses.json" -o "$dir/theory.pl" > "$dir/learn.log" 2>&1 || { cat "$dir/learn.log"; fail "ilp learn"; }
grep '^legal(' "$dir/theory.pl" | sed 's/^/learned: /'
"$THEORY_EQUAL" "$dir/theory.pl" "$expected" || fail "not the expected theory"
for run in 1 2; do
  # shellcheck disable=SC2086
  "$GAMES" check "$game" "$dir/theory.pl" $gopts --obs "$data" --kb "$kb" --use legal/4 \
    --min-precision 1 --min-recall 1 > "$dir/check$run.log" 2>&1 || { cat "$dir/check$run.log"; fail "games check"; }
done
grep -E '^(states|candidates|precision|recall)' "$dir/check1.log"
grep -q '^% moves: legal/4 reads the state' "$dir/check1.log" || fail "games check did not read the state"
diff <(grep -v ' s$' "$dir/check1.log") <(grep -v ' s$' "$dir/check2.log") ||
  fail "games check printed something else the second time"
# The same theory as a whole GDL game, read by clingo (tests/gdl/gdl_clingo.sh).
if [ -n "${GDL_CHECK:-}" ]; then
  CHECK=$GDL_CHECK WORK=$dir bash "$SRC/tests/gdl/gdl_clingo.sh" --summary "$name" "$game" "$gopts" \
    "$dir/theory.pl" "$data" || fail "gdl (clingo)"
fi
echo "E2E PASS [states-$name]"
