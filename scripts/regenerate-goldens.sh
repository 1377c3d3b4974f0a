#!/usr/bin/env bash
# Regenerates tests/golden/*.csv from the built hic-sim. NEVER part of the test run.
# Run it only when the physics or numerics changed on purpose, and say in the commit message
# what changed and why every affected trace moved (docs/golden-traces.md).
#   scripts/regenerate-goldens.sh [SCENARIO_NAME...]     (default: all scenarios)
set -euo pipefail
cd "$(dirname "$0")/.."
hic_sim=${HIC_SIM:-build/src/cli/hic-sim}
[ -x "$hic_sim" ] || { echo "build hic-sim first (scripts/build.sh)"; exit 2; }
every=$(cat tests/golden/EVERY)
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for s in scenarios/*.json; do names+=("$(basename "$s" .json)"); done
fi
for n in "${names[@]}"; do
  "$hic_sim" run "scenarios/$n.json" --every "$every" -o "tests/golden/$n.csv" > /dev/null
  echo "regenerated tests/golden/$n.csv"
done
echo "Now explain in the commit message what physics changed, trace by trace."
