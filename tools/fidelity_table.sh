#!/usr/bin/env bash
# Issue 17's closing tables from a store of benign train runs (configs/fidelity_300k.ini's sweep):
# for each scenario and algorithm, success and crash by tenth of training as the seeds' mean
# [min, max] (the iterations table's per-agent-episode rates, averaged over each tenth's
# iterations), then each seed's last tenth (success / crash / out / timeout) and the progress
# invariant over every agent-episode the run recorded (route progress never exceeds the distance
# driven; successes only after driving their route). Markdown on stdout.
#   tools/fidelity_table.sh STORE
set -euo pipefail
db=${1:?usage: tools/fidelity_table.sh STORE}
[ -f "$db" ] || { echo "fidelity_table: no store '$db'" >&2; exit 2; }
command -v sqlite3 > /dev/null || { echo "fidelity_table: needs the sqlite3 command (apt-get install sqlite3)" >&2; exit 2; }
q() { sqlite3 -separator ' | ' "file:$db?mode=ro" "$1"; }
cells=$(q "SELECT DISTINCT scenario || ' ' || algorithm FROM runs WHERE command = 'train' AND status = 'completed' ORDER BY 1")
[ -n "$cells" ] || { echo "fidelity_table: $db holds no completed train run" >&2; exit 2; }
# Each completed train run's iterations with their tenth (k = 0..9 of that run's own length).
tenths="WITH it AS (
  SELECT r.run_id, r.scenario, r.algorithm, r.seed, i.success_rate, i.crash_rate, i.out_rate, i.timeout_rate,
         (i.iteration - 1) * 10 / (SELECT MAX(iteration) FROM iterations WHERE run_id = r.run_id) AS k
  FROM runs r JOIN iterations i USING (run_id) WHERE r.command = 'train' AND r.status = 'completed'),
  per AS (SELECT run_id, scenario, algorithm, seed, k, AVG(success_rate) AS s, AVG(crash_rate) AS c,
                 AVG(out_rate) AS o, AVG(timeout_rate) AS t FROM it GROUP BY run_id, k)"
while read -r scenario algorithm; do
  where="scenario = '$scenario' AND algorithm = '$algorithm'"
  echo "### $scenario, $algorithm"
  echo
  echo "Seeds $(q "SELECT group_concat(seed, ', ') FROM (SELECT seed FROM runs WHERE command = 'train' AND status = 'completed' AND $where ORDER BY seed)"), $(q "SELECT MAX(env_steps) FROM iterations WHERE run_id IN (SELECT run_id FROM runs WHERE command = 'train' AND $where)") env steps, commit $(q "SELECT group_concat(DISTINCT git_commit) FROM runs WHERE command = 'train' AND status = 'completed' AND $where")."
  echo
  echo "| tenth | success: mean [min, max] | crash: mean [min, max] |"
  echo "|---|---|---|"
  q "$tenths SELECT k + 1, printf('%.3f [%.3f, %.3f]', AVG(s), MIN(s), MAX(s)), printf('%.3f [%.3f, %.3f]', AVG(c), MIN(c), MAX(c))
     FROM per WHERE $where GROUP BY k ORDER BY k" | sed 's/^/| /; s/$/ |/'
  echo
  echo "| seed | last tenth: success / crash / out / timeout | agent-episodes | progress violations | shortest success (m driven) |"
  echo "|---|---|---|---|---|"
  q "$tenths SELECT p.seed, printf('%.3f / %.3f / %.3f / %.3f', p.s, p.c, p.o, p.t),
       (SELECT COUNT(*) FROM agent_episodes a WHERE a.run_id = p.run_id),
       (SELECT COUNT(*) FROM agent_episodes a WHERE a.run_id = p.run_id AND a.route_progress_m - a.spawn_s_m > a.distance_m + 1e-3),
       (SELECT printf('%.1f', MIN(distance_m)) FROM agent_episodes a WHERE a.run_id = p.run_id AND a.outcome = 'success')
     FROM per p WHERE $where AND p.k = 9 ORDER BY p.seed" | sed 's/^/| /; s/$/ |/'
  echo
  echo "Mean of the seeds' last tenths: $(q "$tenths SELECT printf('success %.3f, crash %.3f, lowest seed %.3f', AVG(s), AVG(c), MIN(s)) FROM per WHERE $where AND k = 9")."
  echo
done <<< "$cells"
