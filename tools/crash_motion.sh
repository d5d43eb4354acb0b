#!/usr/bin/env bash
# How cars crash (issue 17 item 3): for each crashed victim agent-episode of a run that recorded
# trajectories (`eval` or `simulate --record-trajectories`), its speed on its last recorded step
# (the approach speed), and whether it braked (acceleration action < 0) on any of its last 10
# steps; bucketed by approach speed, with what it hit and where it ended; and the same speeds for
# the run's other victim agent-episodes on their last 10 steps, for comparison.
#   tools/crash_motion.sh STORE RUN_ID
set -euo pipefail
db=${1:?usage: tools/crash_motion.sh STORE RUN_ID}
run=${2:?usage: tools/crash_motion.sh STORE RUN_ID}
[ -f "$db" ] || { echo "crash_motion: no store '$db'" >&2; exit 2; }
[[ $run =~ ^[0-9]+$ ]] || { echo "crash_motion: RUN_ID '$run' is not a run id" >&2; exit 2; }
q() { sqlite3 -header -column "file:$db?mode=ro" "$1"; }
n=$(sqlite3 "file:$db?mode=ro" "SELECT COUNT(*) FROM trajectories WHERE run_id = $run")
[ "$n" -gt 0 ] || { echo "crash_motion: run $run recorded no trajectories (eval or simulate with --record-trajectories)" >&2; exit 2; }
echo "run $run of $(basename "$db"): $(sqlite3 "file:$db?mode=ro" "SELECT command || ', ' || algorithm || ', ' || scenario || ', attack ' || attack || ', seed ' || seed FROM runs WHERE run_id = $run")"
tail_of() {  # the last 10 recorded steps of each victim agent-episode with outcome filter $1
  cat <<SQL
WITH eps AS (SELECT env_episode, agent_id, outcome, crash_with, end_place FROM agent_episodes
             WHERE run_id = $run AND is_target = 0 AND $1),
last AS (SELECT t.env_episode, t.agent_id, MAX(t.step) AS top FROM trajectories t
         JOIN eps e ON e.env_episode = t.env_episode AND e.agent_id = t.agent_id
         WHERE t.run_id = $run GROUP BY t.env_episode, t.agent_id),
tail AS (SELECT t.env_episode, t.agent_id, t.step, t.speed_mps, t.acceleration, l.top FROM trajectories t
         JOIN last l ON l.env_episode = t.env_episode AND l.agent_id = t.agent_id
         WHERE t.run_id = $run AND t.step > l.top - 10),
per AS (SELECT e.env_episode, e.agent_id, e.crash_with, e.end_place,
               (SELECT speed_mps FROM tail x WHERE x.env_episode = e.env_episode AND x.agent_id = e.agent_id AND x.step = x.top) AS v_end,
               (SELECT MAX(speed_mps) FROM tail x WHERE x.env_episode = e.env_episode AND x.agent_id = e.agent_id) AS v_max,
               (SELECT SUM(acceleration < 0) FROM tail x WHERE x.env_episode = e.env_episode AND x.agent_id = e.agent_id) AS braking_steps
        FROM eps e)
SQL
}
echo
echo "crashed victims by approach speed (speed on the last recorded step):"
q "$(tail_of "outcome = 'crash'")
SELECT CASE WHEN v_end < 2 THEN 'a: < 2 m/s' WHEN v_end < 5 THEN 'b: 2-5 m/s' WHEN v_end < 8 THEN 'c: 5-8 m/s'
            WHEN v_end < 11 THEN 'd: 8-11 m/s' ELSE 'e: >= 11 m/s' END AS approach,
       COUNT(*) AS crashes, ROUND(AVG(v_end), 2) AS mean_speed, ROUND(AVG(v_max), 2) AS mean_max_last10,
       ROUND(100.0 * AVG(braking_steps > 0), 1) AS pct_braked_last10, SUM(crash_with = 'agent') AS into_agent,
       SUM(crash_with = 'wreck') AS into_wreck, SUM(instr(end_place, '_') = 0 AND end_place NOT LIKE ':%' AND end_place <> '') AS in_junction
FROM per GROUP BY approach ORDER BY approach;"
echo
echo "all crashed victims, and the other victims' last 10 steps for comparison:"
q "$(tail_of "outcome = 'crash'")
SELECT 'crash' AS victims, COUNT(*) AS n, ROUND(AVG(v_end), 2) AS mean_speed_last_step, ROUND(AVG(v_max), 2) AS mean_max_last10,
       ROUND(100.0 * AVG(braking_steps > 0), 1) AS pct_braked_last10 FROM per;"
q "$(tail_of "outcome <> 'crash'")
SELECT 'not crashed' AS victims, COUNT(*) AS n, ROUND(AVG(v_end), 2) AS mean_speed_last_step, ROUND(AVG(v_max), 2) AS mean_max_last10,
       ROUND(100.0 * AVG(braking_steps > 0), 1) AS pct_braked_last10 FROM per;"
