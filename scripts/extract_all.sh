#!/usr/bin/env bash
# Runs `vision extract` over every recording in a folder, several at once with GNU parallel,
# then (with --learn) `ilp learn` over all their clause sets. docs/many-recordings.md.
set -u -o pipefail

usage() {
  cat <<'EOF'
Usage: scripts/extract_all.sh [options] RECORDINGS OUT

Extracts every recording in RECORDINGS (each sub-folder holding .pcd frames or a TUM RGB-D
folder) with `vision extract`, GNU parallel running --jobs of them at once. Recording NAME
is written to OUT/NAME/ (clauses.json, states.json, ...), its log to OUT/logs/NAME.log.
Recordings that fail are named at the end and the exit status is 1; the others are kept.

Options:
  -j, --jobs N         recordings extracted at once (default: the cores, `nproc`)
  --threads N          threads of each `vision extract` (default 1)
  --learn THEORY.pl    then learn from all the clause sets: ilp learn KB OUT/*/clauses.json
                       -o THEORY.pl (each recording's pieces and states kept apart)
  --kb FILE            background for --learn (default: kb/games.pl of this checkout)
  --vision PATH        the vision binary (default: $VISION, else build/vision/vision, else
                       `vision` on PATH); --ilp PATH likewise ($ILP, build/logic/ilp)
  --force              replace earlier outputs in OUT
  -h, --help           this text
  -- ARGS...           passed on to every `vision extract` (e.g. -- --frames 0:600)

Exit status: 0 all extracted (and learned); 1 some recording failed (named on stderr) or
learning failed; 2 bad usage.
Example: scripts/extract_all.sh --jobs 4 --learn theory.pl recordings/ obs/
EOF
}

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(dirname "$here")

# One recording (parallel calls the script back with --one): output and log of its own.
if [ "${1:-}" = "--one" ]; then
  shift
  vision=$1 out=$2 threads=$3 force=$4 rec=$5
  shift 5
  name=$(basename "$rec")
  fopt=()
  [ "$force" = 1 ] && fopt=(--force)
  exec "$vision" extract "$rec" -o "$out/$name" --threads "$threads" --quiet "${fopt[@]}" "$@" \
    > "$out/logs/$name.log" 2>&1
fi

jobs="" threads=1 learn="" kb="$root/kb/games.pl" force=0
vision=${VISION:-} ilp=${ILP:-}
extra=() pos=()
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) usage; exit 0 ;;
    -j|--jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    --threads) threads=${2:?--threads needs a number}; shift 2 ;;
    --learn) learn=${2:?--learn needs a file}; shift 2 ;;
    --kb) kb=${2:?--kb needs a file}; shift 2 ;;
    --vision) vision=${2:?--vision needs a path}; shift 2 ;;
    --ilp) ilp=${2:?--ilp needs a path}; shift 2 ;;
    --force) force=1; shift ;;
    --) shift; extra=("$@"); break ;;
    -*) echo "extract_all.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) pos+=("$1"); shift ;;
  esac
done
if [ ${#pos[@]} -ne 2 ]; then
  echo "extract_all.sh: give RECORDINGS and OUT (see --help)" >&2
  exit 2
fi
recordings=${pos[0]} out=${pos[1]}
[ -n "$jobs" ] || jobs=$(nproc)
for n in "$jobs" "$threads"; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "extract_all.sh: --jobs and --threads take a positive number, not '$n'" >&2; exit 2; }
done
pick() {  # pick GIVEN BUILT NAME: the binary to run
  if [ -n "$1" ]; then echo "$1"; elif [ -x "$2" ]; then echo "$2"; else command -v "$3"; fi
}
vision=$(pick "$vision" "$root/build/vision/vision" vision)
[ -n "$vision" ] || { echo "extract_all.sh: no vision binary (build it, or give --vision)" >&2; exit 2; }
command -v parallel > /dev/null || { echo "extract_all.sh: GNU parallel is missing (scripts/deps.sh installs it)" >&2; exit 2; }
[ -d "$recordings" ] || { echo "extract_all.sh: $recordings is not a folder" >&2; exit 2; }

# The recordings: sub-folders with .pcd frames or a TUM rgb.txt, in name order.
recs=()
while IFS= read -r -d '' d; do
  if [ -f "$d/rgb.txt" ] || compgen -G "$d/*.pcd" > /dev/null; then recs+=("$d"); fi
done < <(find "$recordings" -mindepth 1 -maxdepth 1 -type d -print0 | sort -z)
if [ ${#recs[@]} -eq 0 ]; then
  echo "extract_all.sh: no recordings in $recordings (sub-folders of .pcd frames or TUM folders)" >&2
  exit 2
fi
mkdir -p "$out/logs" || exit 2
joblog="$out/logs/joblog.tsv"
echo "extract_all.sh: ${#recs[@]} recordings, $jobs at a time, into $out" >&2
# -q: the command's words go to the job as they are (no shell in between), {} is a recording.
parallel --jobs "$jobs" --joblog "$joblog" --halt never -q \
  bash "$here/extract_all.sh" --one "$vision" "$out" "$threads" "$force" {} "${extra[@]}" ::: "${recs[@]}"

# The job log's columns: Seq Host Starttime JobRuntime Send Receive Exitval Signal Command.
failed=()
for i in "${!recs[@]}"; do
  status=$(awk -F'\t' -v seq=$((i + 1)) 'NR > 1 && $1 == seq { print $7 ":" $8 }' "$joblog")
  if [ "$status" != "0:0" ]; then failed+=("$(basename "${recs[$i]}")"); fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "extract_all.sh: ${#failed[@]} of ${#recs[@]} recordings failed:" >&2
  for f in "${failed[@]}"; do
    echo "  $f ($out/logs/$f.log: $(tail -n 1 "$out/logs/$f.log" 2>/dev/null))" >&2
  done
  exit 1
fi
echo "extract_all.sh: all ${#recs[@]} extracted" >&2

if [ -n "$learn" ]; then
  ilp=$(pick "$ilp" "$root/build/logic/ilp" ilp)
  [ -n "$ilp" ] || { echo "extract_all.sh: no ilp binary (build it, or give --ilp)" >&2; exit 2; }
  sets=()
  for r in "${recs[@]}"; do sets+=("$out/$(basename "$r")/clauses.json"); done
  "$ilp" learn "$kb" "${sets[@]}" -o "$learn" --quiet 2> "$out/logs/learn.log" ||
    { echo "extract_all.sh: ilp learn failed ($out/logs/learn.log)" >&2; tail -n 20 "$out/logs/learn.log" >&2; exit 1; }
  echo "extract_all.sh: learned from ${#sets[@]} clause sets into $learn" >&2
fi
