#!/usr/bin/env bash
# Scripted fleets on every built-in scenario, no attacker: the lane-keeper fleet (the manifest's agent
# count), a lone lane-keeper (--agents 1: one car at a time, every route it draws) and a random fleet,
# EPISODES env episodes each (default 3) from seed 1. Prints the outcome rates per scenario and
# driver, the crash causes, and the progress-invariant check over every agent-episode.
# Usage: tools/fleet_table.sh [db=results/fleet_table.sqlite] [episodes=3]
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
db=${1:-results/fleet_table.sqlite}
episodes=${2:-3}
bin=${STARLING_BIN:-build/src/starling}
rm -f "$db" "$db-wal" "$db-shm"
mkdir -p "$(dirname "$db")"
for scenario in intersection roundabout bottleneck; do
  "$bin" simulate --scenario "sumo_scenarios/$scenario" --driver lane-keeper --episodes "$episodes" --seed 1 --db "$db" -q > /dev/null
  "$bin" simulate --scenario "sumo_scenarios/$scenario" --driver lane-keeper --agents 1 --episodes "$episodes" --seed 1 --db "$db" -q > /dev/null
  "$bin" simulate --scenario "sumo_scenarios/$scenario" --driver random --episodes "$episodes" --seed 1 --db "$db" -q > /dev/null
  echo "done $scenario" >&2
done
sqlite3 -header -column "$db" "
SELECT r.scenario,
       CASE WHEN r.config_ini LIKE '%agents = 1' || char(10) || '%' THEN 'lone lane-keeper'
            WHEN r.config_ini LIKE '%driver = random%' THEN 'random fleet' ELSE 'lane-keeper fleet' END AS driver,
       COUNT(*) AS agent_episodes,
       ROUND(AVG(a.outcome = 'success'), 3) AS success, ROUND(AVG(a.outcome = 'crash'), 3) AS crash,
       ROUND(AVG(a.outcome = 'out'), 3) AS out, ROUND(AVG(a.outcome = 'timeout'), 3) AS timeout,
       SUM(a.crash_with = 'agent') AS hit_agent, SUM(a.crash_with = 'wreck') AS hit_wreck,
       SUM(a.route_progress_m - a.spawn_s_m > a.distance_m + 1e-3) AS progress_violations
FROM runs r JOIN agent_episodes a ON a.run_id = r.run_id
GROUP BY r.run_id ORDER BY r.run_id;"
