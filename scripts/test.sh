#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test (ctest), then
# rebuilds logic/ with AddressSanitizer + UBSan and runs its tests again.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
bash "$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j "$jobs" --timeout 1200)
echo "== logic/ under AddressSanitizer + UndefinedBehaviorSanitizer =="
ONLOOKER_BUILD="$root/build-asan" bash "$root/scripts/build.sh" \
  -DONLOOKER_SANITIZE=ON -DONLOOKER_WITH_GAMES=OFF -DONLOOKER_WITH_VISION=OFF -DONLOOKER_BENCH=OFF
(cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j "$jobs" -L logic --timeout 1200)
