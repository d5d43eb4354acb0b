#!/usr/bin/env bash
# Prints each evidence run's curve: success / crash / out by tenth of training (mean over the
# iterations of that tenth, per agent-episode rates as the iterations table records them), the mean
# active and wreck counts, and the progress-invariant check. Usage: tools/learning_table.sh DIR RUN...
# (RUN = scenario:algo:seed, as tools/learning_evidence.sh names them).
set -euo pipefail
out=$1
shift
for run in "$@"; do
  IFS=: read -r scenario algo seed <<< "$run"
  db="$out/${scenario}_${algo}_s${seed}.sqlite"
  [ -f "$db" ] || { echo "no $db"; continue; }
  echo "== $scenario $algo seed $seed ($db)"
  sqlite3 -header -column "$db" "
    SELECT MAX(env_steps) AS env_steps, ROUND(AVG(success_rate),3) AS success, ROUND(AVG(crash_rate),3) AS crash,
           ROUND(AVG(out_rate),3) AS out, ROUND(AVG(timeout_rate),3) AS timeout,
           ROUND(AVG(mean_active_agents),1) AS active, ROUND(AVG(mean_wrecks),1) AS wrecks
    FROM iterations
    GROUP BY (iteration - 1) * 10 / (SELECT MAX(iteration) FROM iterations) ORDER BY 1;"
  sqlite3 -header -column "$db" "
    SELECT COUNT(*) AS agent_episodes,
           SUM(route_progress_m - spawn_s_m > distance_m + 1e-3) AS progress_violations,
           ROUND(AVG(CASE WHEN outcome = 'success' THEN distance_m END), 1) AS success_mean_distance_m,
           ROUND(MIN(CASE WHEN outcome = 'success' THEN distance_m END), 1) AS success_min_distance_m
    FROM agent_episodes;"
  sqlite3 -header -column "$db" "
    SELECT crash_with, COUNT(*) AS crashes FROM agent_episodes WHERE outcome = 'crash' GROUP BY crash_with;"
done
