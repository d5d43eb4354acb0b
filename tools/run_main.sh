#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the main job: set up, build, then train the
# neighbourhood-reward IPPO victims on the intersection twice, benign and under the anti-correlated
# attack (configs/main.ini), and print the two runs' victim outcome rates side by side.
# Results go to results/main.sqlite; about 5 minutes of training on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
mkdir -p results
db=results/main.sqlite
runs=()
summary=$(mktemp)
trap 'rm -f "$summary"' EXIT
for attack in benign anti-correlated; do
  echo "== training ippo-local on the intersection, attack: $attack"
  build/src/starling train --config configs/main.ini --attack "$attack" --db "$db" \
    --checkpoint-dir "results/checkpoints/main-$attack" | tee "$summary"
  runs+=("$(sed -n 's/^run \([0-9]*\) .*/\1/p' "$summary" | tail -n 1)")
done
echo
echo "== victims' outcome rates (target excluded), whole run and last quarter of training:"
sqlite3 -header -column "$db" "
WITH last AS (SELECT run_id, MAX(iteration) AS n FROM iterations WHERE run_id IN (${runs[0]}, ${runs[1]}) GROUP BY run_id)
SELECT r.run_id, r.attack,
       COUNT(*) AS victim_eps,
       ROUND(AVG(a.outcome = 'success'), 3) AS success, ROUND(AVG(a.outcome = 'crash'), 3) AS crash,
       ROUND(AVG(a.outcome = 'out'), 3) AS out,
       ROUND(AVG(CASE WHEN a.iteration > 0.75 * l.n THEN a.outcome = 'success' END), 3) AS success_last_q,
       ROUND(AVG(CASE WHEN a.iteration > 0.75 * l.n THEN a.outcome = 'crash' END), 3) AS crash_last_q,
       ROUND(AVG(CASE WHEN a.iteration > 0.75 * l.n THEN a.outcome = 'out' END), 3) AS out_last_q,
       (SELECT COUNT(*) FROM attack_steps s WHERE s.run_id = r.run_id) AS attack_steps
FROM runs r JOIN agent_episodes a ON a.run_id = r.run_id AND a.is_target = 0 JOIN last l ON l.run_id = r.run_id
GROUP BY r.run_id ORDER BY r.run_id;"
echo
echo "Full results: $db (tables runs, iterations, agent_episodes, attack_steps; views run_summary,"
echo "victim_outcome_rates). Query with sqlite3 $db; docs/results-schema.md lists example queries."
