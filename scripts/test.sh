#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test (ctest), then
# rebuilds logic/ with AddressSanitizer + UBSan and runs its tests again, then builds the
# libFuzzer targets (clang) and replays their corpora.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
bash "$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j "$jobs" --timeout 1200)
echo "== logic/ under AddressSanitizer + UndefinedBehaviorSanitizer =="
ONLOOKER_BUILD="$root/build-asan" bash "$root/scripts/build.sh" \
  -DONLOOKER_SANITIZE=ON -DONLOOKER_WITH_GAMES=OFF -DONLOOKER_WITH_VISION=OFF -DONLOOKER_BENCH=OFF
(cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j "$jobs" -L logic --timeout 1200)
echo "== libFuzzer targets (reader, JSON clause sets, solver): corpus replay =="
ONLOOKER_BUILD="$root/build-fuzz" ONLOOKER_TARGETS="fuzz_reader fuzz_clause_set_json fuzz_solver" \
  bash "$root/scripts/build.sh" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DONLOOKER_FUZZ=ON -DONLOOKER_WITH_GAMES=OFF -DONLOOKER_WITH_VISION=OFF -DONLOOKER_BENCH=OFF
(cd "$root/build-fuzz" && ctest --output-on-failure -R logic.fuzz_replay --timeout 600)
