#!/usr/bin/env bash
# The Onlooker demo: watch a game being played, learn its rules, then play it with them.
#
#   scripts/demo.sh            4-disk Towers of Hanoi (DEMO_OPTS="--disks 3" for three)
#   scripts/demo.sh peg        peg solitaire 3+3     (also: coloured-hanoi, chess, hanoi)
#   scripts/demo.sh --no-build GAME   use the binaries already in $ONLOOKER_BUILD (default build/)
#
# Steps: build (scripts/build.sh, which installs what is missing) -> `games render` (a
# synthetic RGB-D recording with a hand and Kinect-like noise) -> `vision extract` -> `ilp
# learn` (the rules with their statistics) -> `games check` (the rules against the true
# ones) -> `games play` (the puzzle solved with the learned rules only). Everything it writes
# goes to $DEMO_DIR (default: a fresh temporary folder). Frame size and pace: $DEMO_RENDER.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ONLOOKER_BUILD:-$root/build}
do_build=1
game=hanoi
for a in "$@"; do
  case $a in
    --no-build) do_build=0 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    hanoi|peg|coloured-hanoi|chess) game=$a ;;
    *) echo "demo.sh: unknown game or option '$a' (hanoi, peg, coloured-hanoi, chess, --no-build)" >&2; exit 1 ;;
  esac
done
# use: the move predicates games check/play use (Hanoi: the thesis' on/2 + fromto/5, as the
# e2e suite does; see docs/e2e.md). DEMO_OPTS overrides the game options.
case $game in
  hanoi) opts="--disks 4"; moves=""; use="--use on/2 --use fromto/5" ;;
  peg) opts="--pegs 3"; moves=""; use="" ;;
  coloured-hanoi) opts="--disks 5"; moves="--moves random:30"; use="--use on/2 --use fromto/5" ;;
  chess) opts="--board 5"; moves="--moves random:120"; use="" ;;
esac
opts=${DEMO_OPTS:-$opts}
render=${DEMO_RENDER:---width 320 --height 240 --pace 3}

step() { printf '\n\033[1m== %s\033[0m\n' "$*"; }
t_start=$(date +%s.%N)
elapsed() { awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f s", b - a }'; }

if [ $do_build = 1 ]; then
  step "building (scripts/build.sh; the first time this takes a while, and is not demo time)"
  ONLOOKER_BUILD=$build bash "$root/scripts/build.sh"
  t_start=$(date +%s.%N)
fi
games=$build/games/games vision=$build/vision/vision ilp=$build/logic/ilp
for b in "$games" "$vision" "$ilp"; do
  [ -x "$b" ] || { echo "demo.sh: $b is missing; run scripts/build.sh (or drop --no-build)" >&2; exit 1; }
done
out=${DEMO_DIR:-$(mktemp -d "${TMPDIR:-/tmp}/onlooker-demo.XXXXXX")}
mkdir -p "$out"
kb=$root/kb/games.pl

step "1/5 recording $game ($opts) as RGB-D frames with a hand and sensor noise -> $out/rec"
# shellcheck disable=SC2086
"$games" render "$game" $opts $moves $render --out "$out/rec" --force
step "2/5 watching: vision extract -> $out/obs   [$(elapsed)]"
"$vision" extract "$out/rec" -o "$out/obs" --force
step "3/5 learning the rules: ilp learn   [$(elapsed)]"
"$ilp" learn "$kb" "$out/obs/clauses.json" -o "$out/theory.pl"
cat "$out/theory.pl"
step "4/5 checking the learned rules against the true ones: games check   [$(elapsed)]"
# shellcheck disable=SC2086
"$games" check "$game" "$out/theory.pl" $opts $use --obs "$out/obs" --kb "$kb" --show 5 || true
step "5/5 playing with the learned rules only: games play   [$(elapsed)]"
set +e
# shellcheck disable=SC2086
"$games" play "$game" "$out/theory.pl" $opts $use --obs "$out/obs" --kb "$kb"
rc=$?
set -e
# The report: one web page of all of the above (pictures inline, it opens offline).
# shellcheck disable=SC2086
"$games" check "$game" "$out/theory.pl" $opts $use --obs "$out/obs" --kb "$kb" --json > "$out/check.json" || true
# shellcheck disable=SC2086
"$games" play "$game" "$out/theory.pl" $opts $use --obs "$out/obs" --kb "$kb" --json > "$out/play.json" || true
"$vision" report "$out/obs" -o "$out/report.html" --recording "$out/rec" --theory "$out/theory.pl" --kb "$kb" \
  --check "$out/check.json" --play "$out/play.json"
step "done in $(elapsed); everything is in $out"
echo "report: $out/report.html (open it in a browser; it needs no network)"
[ $rc = 0 ] || [ "$game" = chess ] || exit $rc
