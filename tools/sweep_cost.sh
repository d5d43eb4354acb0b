#!/usr/bin/env bash
# What a grid costs at the throughput a finished sweep measured: core-seconds per env step of each
# algorithm (wall time of its iterations, one core per run, scaled to a scenario by its agent
# count), then the core-hours of configs/study.ini and the cores that finish it in a day.
#   tools/sweep_cost.sh [SWEEP_DB]   (default results/sweeps/reduced/sweep.sqlite)
set -euo pipefail
cd "$(dirname "$0")/.."
db=${1:-results/sweeps/reduced/sweep.sqlite}
[ -f "$db" ] || { echo "no database $db; run a sweep first (e.g. starling sweep configs/reduced.ini)" >&2; exit 2; }
agents() { sed -n 's/^agents *= *\([0-9]*\).*/\1/p' "sumo_scenarios/$1/scenario.ini"; }
echo "Measured in $db (completed train runs; wall time of their iterations, 1 LibTorch thread each):"
sqlite3 -header -column "$db" "
WITH t AS (SELECT r.run_id, r.algorithm, r.scenario, SUM(i.sim_s + i.inference_s + i.update_s) AS secs,
                  MAX(i.env_steps) AS steps, MAX(i.agent_steps) AS agent_steps
           FROM runs r JOIN iterations i USING (run_id)
           WHERE r.command = 'train' AND r.status = 'completed' GROUP BY r.run_id)
SELECT algorithm, scenario, COUNT(*) AS runs, MAX(steps) AS env_steps, ROUND(AVG(secs), 1) AS s_per_run,
       ROUND(1e6 * SUM(secs) / SUM(steps), 1) AS us_per_env_step, ROUND(SUM(agent_steps) / SUM(secs)) AS agent_steps_per_s
FROM t GROUP BY algorithm, scenario;"
# Seconds per env step of an algorithm on the measured scenario.
per_step() {
  sqlite3 "$db" "WITH t AS (SELECT r.run_id, SUM(i.sim_s + i.inference_s + i.update_s) AS secs, MAX(i.env_steps) AS steps
                            FROM runs r JOIN iterations i USING (run_id)
                            WHERE r.command = 'train' AND r.status = 'completed' AND r.algorithm = '$1' GROUP BY r.run_id)
                 SELECT SUM(secs) / SUM(steps) FROM t;"
}
measured_scenario=$(sqlite3 "$db" "SELECT scenario FROM runs WHERE command = 'train' LIMIT 1")
base_agents=$(agents "$measured_scenario")
ippo=$(per_step ippo-local)
copo=$(per_step copo)
echo
echo "configs/study.ini: 3 scenarios x (copo 1M, ippo-local 1M, mfpo 0.8M env steps) x 4 attacks x 8 seeds."
echo "MFPO is costed as IPPO-local (the same networks and update; its mean-field input is a cheap per-step sum);"
echo "other scenarios scale with their agent count (agent-steps per env step) relative to $measured_scenario ($base_agents agents)."
total=0
for s in intersection roundabout bottleneck; do
  a=$(agents "$s")
  line=$(awk -v a="$a" -v b="$base_agents" -v i="$ippo" -v c="$copo" -v s="$s" 'BEGIN {
    f = a / b; h = 32 * (c * 1e6 + i * 1e6 + i * 0.8e6) * f / 3600;
    printf "%s (%d agents): %.0f core-hours\n", s, a, h }')
  echo "  $line"
  total=$(awk -v t="$total" -v a="$a" -v b="$base_agents" -v i="$ippo" -v c="$copo" 'BEGIN { print t + 32 * (c * 1e6 + i * 1e6 + i * 0.8e6) * (a / b) / 3600 }')
done
awk -v t="$total" 'BEGIN { printf "total: %.0f core-hours = %.1f core-days; finished in a day on %d cores (one run per core; 288 runs)\n", t, t / 24, int(t / 24 + 0.999) }'
