#!/usr/bin/env bash
# run_matrix.sh GAMES VISION CHECK CONFIGS WORK SEED COUNT JOBS [MIN_EXACT [MAX_MPIXELS]]
# Draws COUNT recorder configurations from SEED (vision_matrix_configs, at most MAX_MPIXELS
# million recorded pixels each; 0 = no cap), renders, extracts and checks each against its
# truth (tests/vision_truth/run_truth.sh), JOBS at a time, then prints the exact rate
# overall and by factor. A configuration is exact (the check passed), refused (vision
# extract stopped with "refused:" because a piece would be seen in too few points, and the
# truth agrees: its least visible piece has fewer than 20 pixels) or wrong (anything else,
# a refusal the truth does not bear out too). Each wrong one is listed with the checks it
# failed (render, extract, refused-visible, pieces, places, state-count, states, move-count,
# moves, colour, size, height), and the failures are counted by check. Exit 1 when fewer
# than MIN_EXACT (default: all; "-": no floor, a measurement) configurations are exact;
# each failure's log stays in WORK/<name>.log. The result does not depend on JOBS:
# rendering and extraction are deterministic.
#   run_matrix.sh --summary WORK [TITLE [EXACT]]
# prints the same table for the configurations a run cut short had finished (a prefix of
# its sample, but for the JOBS that were under way); TITLE (default "vision matrix") and
# EXACT (what exact means, default "exact") head it (bench_pipeline --matrix: the learned
# rules).
set -u -o pipefail
# The exact rate overall and by factor, from WORK/results.txt.
summary() {
  awk -F'|' '
    function add(k) { tot[k]++; ex[k] += ok; rf[k] += refused }
    { ok = ($1 == "exact"); refused = ($1 == "refused"); n++; e += ok; r += refused
      split($5, w, " ")
      for (i = 1; i in w; i++) {
        if (w[i] == "--fps") add("fps " (w[i+1] < 23 ? "15-22" : "23-30"))
        else if (w[i] == "--pace") add("pace " w[i+1])
        else if (w[i] == "--noise") add("noise " w[i+1])
        else if (w[i] == "--width") add("resolution " w[i+1] "x" (w[i+1] * 3 / 4))
        else if (w[i] == "--cam-distance") add("distance " (w[i+1] < 1.0 ? "0.6-0.9 m" : (w[i+1] < 1.5 ? "1.0-1.4 m" : "1.5-2.0 m")))
        else if (w[i] == "--cam-pitch") add("pitch " (w[i+1] < 40 ? "20-35" : (w[i+1] <= 60 ? "40-60" : "65-80")))
        else if (w[i] == "--focal") add("focal " (w[i+1] < 600 ? "400-550" : (w[i+1] <= 750 ? "600-750" : "800-900")))
      }
      add(($5 ~ /--no-hand/) ? "hand off" : "hand on")
      split($4, gw, " ")
      add("game " $3 " " gw[2])
      if ($1 == "FAIL") {
        print "not exact: " $2 " [" $6 "] (" $3 " " $4 " " $5 ")"
        nc = split($6, c, ",")
        for (i = 1; i <= nc; i++) failed[c[i]]++
      }
      if (refused) print "refused:   " $2 " (" $3 " " $4 " " $5 ")"
    }
    END {
      printf "%s: %d of %d configurations %s (%.1f%%), %d refused (a piece under 20 pixels), %d wrong\n",
             title, e, n, exact, n ? 100 * e / n : 0, r, n - e - r
      printf "| factor | configs | exact | refused | wrong |\n|---|---|---|---|---|\n"
      printf "| all | %d | %d | %d | %d |\n", n, e, r, n - e - r
      for (k in tot) printf "| %s | %d | %d | %d | %d |\n", k, tot[k], ex[k], rf[k], tot[k] - ex[k] - rf[k] | "sort -V"
      close("sort -V")
      sep = ""
      printf "wrong configurations by failed check (one may fail several):"
      for (k in failed) { printf "%s %s %d", sep, k, failed[k]; sep = "," }
      printf "%s\n", sep == "" ? " none" : ""
    }' title="${title:-vision matrix}" exact="${exact_means:-exact}" "$work/results.txt"
}
if [ "${1:-}" = --summary ]; then
  [ $# -ge 2 ] && [ $# -le 4 ] && [ -f "$2/results.partial" ] ||
    { echo "usage: run_matrix.sh --summary WORK [TITLE [EXACT]] (after a run)" >&2; exit 2; }
  work=$2 title=${3:-} exact_means=${4:-}
  sort -t'|' -k2 "$work/results.partial" > "$work/results.txt" && summary
  exit
fi
games=$1 vision=$2 check=$3 configs=$4 work=$5 seed=$6 count=$7 jobs=$8 min_exact=${9:-$7} cap=${10:-0}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work" || exit 2
# Two runs in one WORK folder would overwrite each other's recordings and results: the
# second one stops instead (the lock goes with this process).
exec 9> "$work/.lock"
flock -n 9 || { echo "run_matrix.sh: another run is using $work; give this one its own WORK folder" >&2; exit 2; }
list=$work/configs.txt
"$configs" "$seed" "$count" "$cap" > "$list" || exit 2
export games vision check work here
# The checks a failed configuration's log shows failing, comma-separated.
failed_checks() {
  local log=$1
  if grep -q '^render failed' "$log"; then echo render; return; fi
  if grep -q '^vision extract failed' "$log"; then echo extract; return; fi
  sed -n 's/^  FAIL  //p' "$log" | while read -r what; do
    case $what in
      pieces:*) echo pieces ;;
      places:*) echo places ;;
      states:*) echo state-count ;;
      "states equal"*) echo states ;;
      moves:*) echo move-count ;;
      "moves equal"*) echo moves ;;
      colours*) echo colour ;;
      "size order"*) echo size ;;
      "height order"*) echo height ;;
      *) echo other ;;
    esac
  done | paste -sd, -
}
one() {
  IFS='|' read -r name game gopts ropts <<< "$1"
  if bash "$here/../vision_truth/run_truth.sh" "$games" "$vision" "$check" "$work/$name" \
       "$game" "$gopts" "$ropts" > "$work/$name.log" 2>&1; then
    echo "exact|$1|"
    rm -rf "$work/$name"
  elif grep -q '^vision: error: .*refused:' "$work/$name.log"; then
    # The fewest points vision takes for a piece (vision's --min-piece-points default).
    least=$("$check" --visibility "$work/$name/rec/truth.json" 2>/dev/null || echo -1)
    if [ "$least" -ge 0 ] && [ "$least" -lt 20 ]; then
      echo "refused|$1|"
      rm -rf "$work/$name"
    else
      echo "FAIL|$1|refused-visible"
      echo "refused, but the least visible piece has $least pixels" >> "$work/$name.log"
    fi
  else
    echo "FAIL|$1|$(failed_checks "$work/$name.log")"
  fi
  # A failure keeps its log, truth.json and what vision wrote; its frames only with
  # VISION_MATRIX_KEEP=1 (hundreds of configurations would fill the disk).
  [ "${VISION_MATRIX_KEEP:-0}" = 1 ] || rm -rf "$work/$name/rec"/*.pcd "$work/$name/rec/rgb" "$work/$name/rec/depth"
}
export -f one failed_checks
# Each configuration's line is written as it ends (WORK/results.partial: a run cut short
# still shows what it did), then sorted by name.
xargs -d '\n' -P "$jobs" -I{} bash -c 'one "$@"' _ {} < "$list" > "$work/results.partial"
sort -t'|' -k2 "$work/results.partial" > "$work/results.txt"
summary
exact=$(grep -c '^exact' "$work/results.txt")
[ "$min_exact" = - ] && exit 0
if [ "$exact" -lt "$min_exact" ]; then
  echo "vision matrix: FAIL: $exact exact, fewer than the $min_exact this sample reached before"
  exit 1
fi
[ "$exact" -gt "$min_exact" ] && [ "$min_exact" -lt "$count" ] &&
  echo "vision matrix: improved: $exact exact where $min_exact were; raise VISION_MATRIX_MIN_EXACT"
exit 0
