#!/usr/bin/env bash
# Installs the Debian packages Onlooker builds with, if any are missing.
# apt-get as root, sudo otherwise. Safe to run again: installs nothing when all are present.
set -euo pipefail
packages=(cmake g++ make ninja-build pkg-config
          libeigen3-dev libpcl-dev liboctomap-dev libpng-dev nlohmann-json3-dev libcli11-dev doctest-dev
          swi-prolog-nox clang libclang-rt-14-dev
          parallel   # GNU parallel: scripts/extract_all.sh runs `vision extract` over many recordings
          chromium   # chromium: the browser test of `vision report` (skipped without it)
          gringo)    # gringo: clingo, the reasoner the GDL export is checked with (skipped without it)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "deps: installing ${missing[*]} (libpcl-dev alone takes a few minutes)" >&2
if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
