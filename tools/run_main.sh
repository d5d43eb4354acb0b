#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the main job: set up, build, then run the study's
# setting on the intersection (a lane-keeper fleet, clean and with the anti-correlated attacker) and
# print both runs' outcome rates. Results go to results/main.sqlite.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
mkdir -p results
db=results/main.sqlite
for attack in benign anti-correlated; do
  echo "== intersection, lane-keeper fleet, attack: $attack"
  build/src/starling simulate --config configs/main.ini --attack "$attack" --db "$db"
done
echo
echo "== victims' outcome rates by run (target excluded):"
sqlite3 -header -column "$db" "SELECT run_id, attack, victim_episodes, round(success_rate,3) AS success, round(crash_rate,3) AS crash, round(out_rate,3) AS out FROM run_summary ORDER BY run_id DESC LIMIT 2;" || true
echo "Query more with: sqlite3 $db  (docs/results-schema.md lists the tables and example queries)"
