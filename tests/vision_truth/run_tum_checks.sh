#!/usr/bin/env bash
# run_tum_checks.sh GAMES VISION WORK
# TUM RGB-D folders through the real CLI, on a play `games render --format tum` recorded:
#  - the folder: rgb.txt and depth.txt list every PNG, camera.json and groundtruth.txt;
#  - the same play as PCD frames extracts to the same clauses (the depth is whole
#    millimetres, which 1/5000 m steps hold exactly); -j 2 and -j 3 give the same states;
#  - bad input names the file (and the line of a list) and exits non-zero: no rgb.txt, a
#    malformed line, --format pcd on a TUM folder, both kinds in one folder; a corrupt or
#    8-bit depth image is a warning naming it (an error with --strict);
#  - vision inspect reads frame N of a TUM folder, with its camera (and --focal, --depth-noise).
set -u -o pipefail
games=$1 vision=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 2
fail() { echo "FAIL: $*"; exit 1; }
size="--width 320 --height 240 --pace 3 --seed 1 --noise 1"
# shellcheck disable=SC2086  # option lists on purpose
"$games" render hanoi --disks 3 $size --format tum --out "$work/tum" --quiet || fail "render --format tum"
# shellcheck disable=SC2086
"$games" render hanoi --disks 3 $size --out "$work/pcd" --quiet || fail "render --format pcd"

t=$work/tum
for f in rgb.txt depth.txt camera.json groundtruth.txt truth.json; do [ -f "$t/$f" ] || fail "no $f"; done
frames=$(ls "$work/pcd"/*.pcd | wc -l)
[ "$(grep -vc '^#' "$t/rgb.txt")" = "$frames" ] || fail "rgb.txt does not list $frames frames"
[ "$(grep -vc '^#' "$t/depth.txt")" = "$frames" ] || fail "depth.txt does not list $frames frames"
[ "$(ls "$t/rgb" | wc -l)" = "$frames" ] || fail "rgb/ does not hold $frames images"
[ "$(ls "$t/depth" | wc -l)" = "$frames" ] || fail "depth/ does not hold $frames images"
grep -q '"fx"' "$t/camera.json" || fail "camera.json has no fx"
echo "folder: $frames frames, $(du -sh "$t" | cut -f1) (PCD: $(du -sh "$work/pcd" | cut -f1))"

"$vision" extract "$t" -o "$work/obs_tum" -q || fail "extract the TUM folder"
"$vision" extract "$work/pcd" -o "$work/obs_pcd" -q || fail "extract the PCD folder"
for f in clauses.json clauses.pl; do
  cmp "$work/obs_tum/$f" "$work/obs_pcd/$f" || fail "$f differs between the TUM and the PCD recording"
done
echo "same clauses from TUM and PCD ($(grep -c '"frame_name"' "$work/obs_tum/states.json") states)"
"$vision" extract "$t" -o "$work/obs_tum3" -q -j 3 || fail "extract the TUM folder -j 3"
cmp "$work/obs_tum/states.json" "$work/obs_tum3/states.json" || fail "states.json differs between -j 2 and -j 3"

"$vision" inspect "$t" --frame 5 > "$work/inspect.txt" || fail "inspect --frame 5"
grep -q "^rgb/0.166667.png: 320x240" "$work/inspect.txt" || { cat "$work/inspect.txt"; fail "inspect output"; }
# inspect measures the camera scale as extract does: with the recording's camera, --focal
# and --depth-noise.
grep -q "^camera scale: focal length [0-9]* px (the recording's camera, " "$work/inspect.txt" ||
  { cat "$work/inspect.txt"; fail "inspect does not use the recording's camera"; }
"$vision" inspect "$t" --frame 5 --focal 400 --depth-noise 2e-3 > "$work/inspect_flags.txt" || fail "inspect --focal"
grep -q "focal length 400 px ([^)]*--focal).*2.00e-03 z^2 (--depth-noise)" "$work/inspect_flags.txt" ||
  { cat "$work/inspect_flags.txt"; fail "inspect ignores --focal or --depth-noise"; }

expect_error() {  # expect_error WHAT FOLDER [flags]: fails, and says WHAT
  local what=$1 dir=$2
  shift 2
  if "$vision" extract "$dir" -o "$work/out" -q "$@" > "$work/err.txt" 2>&1; then fail "accepted: $what"; fi
  grep -qF -- "$what" "$work/err.txt" || { cat "$work/err.txt"; fail "message does not say '$what'"; }
  echo "refused: $(head -n 1 "$work/err.txt")"
}
b=$work/bad
cp -r "$t" "$b" && rm "$b/rgb.txt"
expect_error "$b/rgb.txt: missing" "$b" --format tum
expect_error "has depth.txt but no rgb.txt" "$b"
cp "$t/rgb.txt" "$b/rgb.txt" && sed -i '5s/.*/0.1/' "$b/depth.txt"
expect_error "$b/depth.txt:5: expected 'timestamp filename'" "$b"
cp "$t/depth.txt" "$b/depth.txt"
expect_error "no .pcd frames" "$b" --format pcd
cp "$work/pcd/frame_000000.pcd" "$b/"
expect_error "say which with --format pcd or --format tum" "$b"
rm "$b/frame_000000.pcd"
# A corrupt depth image and an 8-bit one: skipped with warnings naming them; --strict stops.
second=$(grep -v '^#' "$b/depth.txt" | sed -n 2p | cut -d' ' -f2)
third=$(grep -v '^#' "$b/depth.txt" | sed -n 3p | cut -d' ' -f2)
head -c 100 "$t/$second" > "$b/$second"
cp "$t/$(grep -v '^#' "$b/rgb.txt" | sed -n 3p | cut -d' ' -f2)" "$b/$third"
"$vision" extract "$b" -o "$work/obs_bad" > "$work/warn.txt" 2>&1 || { cat "$work/warn.txt"; fail "extract with two bad frames"; }
grep -qF "warning: $second: corrupt PNG" "$work/warn.txt" || { cat "$work/warn.txt"; fail "no warning for $second"; }
grep -qF "warning: $third: 8-bit RGB; a depth image must be 16-bit grey" "$work/warn.txt" ||
  { cat "$work/warn.txt"; fail "no warning for $third"; }
grep -q "(2 skipped)" "$work/warn.txt" || { cat "$work/warn.txt"; fail "skipped frames not counted"; }
expect_error "$second: corrupt PNG" "$b" --strict
rm -rf "$work"
echo "PASS"
