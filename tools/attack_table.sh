#!/usr/bin/env bash
# The attack's immediate effect on a scripted fleet: a lane-keeper fleet on each scenario under each
# target action, several seeds, one env episode each. Prints victims' (target excluded) rates per
# scenario and action, pooled over seeds, with the number of triggered attack steps.
# ATTACK_TARGET=persistent keeps one attacker present all episode (default index, the study).
# Usage: tools/attack_table.sh [db=results/attack_table.sqlite] [seeds="1 2 3"] [episodes=1]
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
db=${1:-results/attack_table.sqlite}
seeds=${2:-1 2 3}
episodes=${3:-1}
mkdir -p "$(dirname "$db")"
for scenario in intersection roundabout bottleneck; do
  for attack in benign random anti-correlated human-like; do
    for seed in $seeds; do
      build/src/starling simulate --scenario "sumo_scenarios/$scenario" --driver lane-keeper --attack "$attack" \
        --attack-target "${ATTACK_TARGET:-index}" --episodes "$episodes" --seed "$seed" --db "$db" -q > /dev/null
      echo "done $scenario $attack seed $seed" >&2
    done
  done
done
sqlite3 -header -column "$db" "
SELECT r.scenario, r.attack, COUNT(DISTINCT r.run_id) AS seeds,
       SUM(a.is_target = 0) AS victim_eps,
       ROUND(AVG(CASE WHEN a.is_target = 0 THEN a.outcome = 'success' END), 3) AS success,
       ROUND(AVG(CASE WHEN a.is_target = 0 THEN a.outcome = 'crash' END), 3) AS crash,
       ROUND(AVG(CASE WHEN a.is_target = 0 THEN a.outcome = 'out' END), 3) AS out,
       (SELECT COUNT(*) FROM attack_steps s JOIN runs q ON q.run_id = s.run_id
         WHERE q.scenario = r.scenario AND q.attack = r.attack) AS triggered_steps
FROM runs r JOIN agent_episodes a ON a.run_id = r.run_id
WHERE r.command = 'simulate' AND r.status = 'completed'
GROUP BY r.scenario, r.attack ORDER BY r.scenario, r.attack;"
