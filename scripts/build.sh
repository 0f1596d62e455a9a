#!/usr/bin/env bash
# Configures and builds Onlooker into build/ (or $ONLOOKER_BUILD). Extra args go to cmake.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ONLOOKER_BUILD:-$root/build}
bash "$root/scripts/deps.sh"
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
fi
# ONLOOKER_TARGETS limits the build to some targets (the fuzz stage of scripts/test.sh).
targets=(); [ -n "${ONLOOKER_TARGETS:-}" ] && for t in $ONLOOKER_TARGETS; do targets+=(--target "$t"); done
cmake --build "$build" -j "$(nproc)" "${targets[@]}"
