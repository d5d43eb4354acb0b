#!/usr/bin/env bash
# Where crashes come from (issue 17 item 3): the crashes of a run store's agent-episodes broken down
# by what they hit (crash_with: agent / wreck / background) and where they ended (end_place: a
# junction's area (a junction id: no '_'), a junction-internal lane, an entry ('in*') or exit
# ('out*') lane of the shipped scenarios, off every lane), for the train
# runs' last FRACTION of iterations (default 0.1) or an eval run's whole.
#   tools/crash_breakdown.sh STORE [RUN_ID] [FRACTION]
set -euo pipefail
db=${1:?usage: tools/crash_breakdown.sh STORE [RUN_ID] [FRACTION]}
run=${2:-}
frac=${3:-0.1}
[ -f "$db" ] || { echo "crash_breakdown: no store '$db'" >&2; exit 2; }
where="1"
[ -n "$run" ] && where="a.run_id = $run"
sqlite3 -header -column "file:$db?mode=ro" <<SQL
WITH last AS (SELECT run_id, MAX(iteration) AS top FROM iterations GROUP BY run_id),
chosen AS (
  SELECT a.* FROM agent_episodes a LEFT JOIN last USING (run_id)
  WHERE $where AND (last.top IS NULL OR a.iteration > last.top - CAST(last.top * $frac AS INTEGER))),
placed AS (
  SELECT outcome, crash_with,
         CASE WHEN end_place = '' THEN 'off every lane'
              WHEN end_place LIKE ':%' THEN 'junction-internal lane'
              WHEN instr(end_place, '_') = 0 THEN 'junction area'
              WHEN end_place LIKE 'in%' THEN 'entry lane'
              WHEN end_place LIKE 'out%' THEN 'exit lane'
              ELSE 'lane' END AS place
  FROM chosen)
SELECT outcome, crash_with, place, COUNT(*) AS n,
       ROUND(100.0 * COUNT(*) / (SELECT COUNT(*) FROM placed), 1) AS pct_of_agent_episodes
FROM placed WHERE outcome IN ('crash', 'out') GROUP BY outcome, crash_with, place ORDER BY outcome, n DESC;
SQL
