#!/usr/bin/env bash
# `games export gdl` of a learned state-reading theory, read by clingo: gdl_clingo_check
# translates the description to ASP, enumerates the states clingo's own init, legal and next
# reach, and compares legal moves, successors, goal and terminal in each with the game model.
#
#   gdl_clingo.sh [--summary] NAME GAME "GAME OPTIONS" THEORY [OBS] [--expect-different [SED]]
# THEORY: a .pl file, or learn:DIR to learn it first (`ilp learn kb/games.pl DIR/clauses.json`,
# a stored recording). OBS: the `vision extract` folder whose vocabulary the theory speaks
# ("" = the game model's facts). --expect-different: the theory is wrong on purpose, or the
# sed script SED breaks the exported description, and clingo must find it different from
# the model.
# --summary (the e2e scripts' stage): the output goes to WORK/gdl-NAME.log and one line
# "gdl: ..." is printed; a missing clingo is a skip there, not a failure (exit 0).
# Two-player games: clingo is asked about the model's states (every reachable one, or a
# sample: CHECK_OPTS="--sample N"), compared with the model and with the theory's own rules
# (which a wrong theory's export must still match).
# Environment: GAMES ILP CHECK SRC WORK (set by tests/CMakeLists.txt or tests/e2e/*.sh),
# CHECK_OPTS (more options for gdl_clingo_check).
set -u -o pipefail
if [ "${1:-}" = --summary ]; then
  shift
  log=$WORK/gdl-$1.log
  bash "${BASH_SOURCE[0]}" "$@" > "$log" 2>&1
  rc=$?
  if [ $rc = 77 ]; then
    echo "gdl: skipped, $(grep -m1 SKIP "$log")"
  elif [ $rc != 0 ]; then
    tail -n 20 "$log"
    exit 1
  else
    echo "gdl: $(grep -E ': identical$' "$log")"
  fi
  exit 0
fi
name=$1 game=$2 gopts=$3 theory=$4 obs=${5:-} expect=${6:-} edit=${7:-}
for v in GAMES CHECK SRC WORK; do
  if [ -z "${!v:-}" ]; then echo "gdl_clingo.sh: $v is not set" >&2; exit 2; fi
done
fail() { echo "GDL FAIL [$name] $*"; exit 1; }
if ! command -v clingo > /dev/null; then
  echo "SKIP: clingo not found (Debian's gringo package; scripts/deps.sh installs it)"
  exit 77
fi
dir=$WORK/gdl-$name
rm -rf "$dir" && mkdir -p "$dir" || exit 2
kb=$SRC/kb/games.pl
if [ "${theory#learn:}" != "$theory" ]; then
  data=${theory#learn:}
  "$ILP" learn "$kb" "$data/clauses.json" -o "$dir/theory.pl" > "$dir/learn.log" 2>&1 ||
    { cat "$dir/learn.log"; fail "ilp learn $data/clauses.json"; }
  theory=$dir/theory.pl
fi
grep '^legal(' "$theory" | sed 's/^/legal\/4: /'
obsarg=()
[ -n "$obs" ] && obsarg=(--obs "$obs")
# shellcheck disable=SC2086  # game options are a word list
"$GAMES" export gdl "$game" "$theory" $gopts "${obsarg[@]}" --kb "$kb" -o "$dir/game.kif" ||
  fail "games export gdl"
grep -qE '^\(<= \(legal(_move| player \(move_piece)' "$dir/game.kif" || fail "legal is not the theory's legal/4"
for rel in '(role ' '(init ' '(<= (next ' '(<= (goal ' '(<= terminal'; do
  grep -qF "$rel" "$dir/game.kif" || fail "no $rel in the description"
done
if [ -n "$edit" ]; then
  cp "$dir/game.kif" "$dir/exported.kif"
  sed -e "$edit" "$dir/exported.kif" > "$dir/game.kif" || exit 2
  ! cmp -s "$dir/exported.kif" "$dir/game.kif" || fail "the sed script changed nothing: $edit"
fi
# shellcheck disable=SC2086
"$CHECK" "$dir/game.kif" "$game" "$theory" $gopts "${obsarg[@]}" --kb "$kb" ${CHECK_OPTS:-} > "$dir/check.log" 2>&1
rc=$?
cat "$dir/check.log"
if [ "$expect" = --expect-different ]; then
  [ $rc = 1 ] && grep -q 'DIFFERENT' "$dir/check.log" || fail "clingo did not find the wrong description different (exit $rc)"
  # A two-player theory wrong on purpose: its export must still be the theory's own rules.
  if [ -z "$edit" ] && grep -q 'against its learned rules' "$dir/check.log"; then
    grep -q 'against its learned rules.*: identical$' "$dir/check.log" ||
      fail "the description of the wrong theory is not the theory's rules"
  fi
else
  [ $rc = 77 ] && exit 77
  [ $rc = 0 ] && ! grep -q 'DIFFERENT' "$dir/check.log" && grep -q ': identical$' "$dir/check.log" ||
    fail "clingo and the model differ (exit $rc)"
fi
echo "GDL PASS [$name]"
