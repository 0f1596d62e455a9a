#!/usr/bin/env bash
# Prints the figures rows the e2e cases wrote (WORK/<case>/figures.md) as one Markdown table.
# Fails when no case wrote figures (the suite did not run), not when a case failed (its own
# test reports that).
work=${1:?usage: figures.sh WORK}
rows=$(cat "$work"/*/figures.md 2>/dev/null)
if [ -z "$rows" ]; then
  echo "figures.sh: no figures under $work (run ctest -L e2e)" >&2
  exit 1
fi
echo "| case | frames | states | places | rules | precision / recall (state-free, filter) | precision / recall (legal/4, no filter) | solution | render s | extract s | learn s | check+play s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
echo "$rows"
