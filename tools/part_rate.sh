#!/usr/bin/env bash
# The env steps per second a new part of a grid can plan with, measured by the parts already
# committed (tools/study_part.sh passes it to `starling sweep --deadline` as --throughput, since a
# part's own store is new and has measured nothing yet).
#
# For each (scenario, algorithm) of the TASKS asked for: the env steps of the committed parts'
# completed train runs of that cell over their training time, summed over the runs as `sweep
# --deadline` sums its own store's (src/sweep/pool.cpp measured_rates). A run's training time is the
# sum of its iterations' own wall times (each iteration's agent steps over its agent_steps_per_s),
# not ended_at - started_at, which for a run stopped and resumed would count the time it stood
# still. The runs were timed as they ran, beside whatever shared the cores then. Prints one line per cell on
# stderr and, on stdout, the slowest cell's rate (the part's runs are planned at the slowest).
#
# Usage: tools/part_rate.sh COMMITTED_DIR SWEEP_NAME TASKS
#   COMMITTED_DIR  the folder of the grid's committed parts, e.g. results/study/study_bottleneck
#   SWEEP_NAME     the grid's [sweep] name
#   TASKS          task indices, space- or comma-separated (no ranges)
# Exit status: 0 with a rate; 3 when a cell of TASKS has no completed train run in the committed
# parts (or no part names the task): nothing to measure, the caller must say what to assume;
# 2 for bad arguments.
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: tools/part_rate.sh COMMITTED_DIR SWEEP_NAME TASKS" >&2; exit 2; }
dir=$1 name=$2 tasks=${3//,/ }
[[ $name =~ ^[A-Za-z0-9_.-]+$ ]] || { echo "part_rate: SWEEP_NAME '$name' must be a grid's [sweep] name (letters, digits, _ . -)" >&2; exit 2; }
for t in $tasks; do
  [[ $t =~ ^[0-9]+$ ]] || { echo "part_rate: TASKS holds '$t', not a task index" >&2; exit 2; }
done
[ -n "${tasks// /}" ] || { echo "part_rate: TASKS is empty" >&2; exit 2; }
command -v sqlite3 > /dev/null || { echo "part_rate: needs the sqlite3 command (apt-get install sqlite3)" >&2; exit 2; }
parts=("$dir"/part-*.sqlite)
[ -f "${parts[0]}" ] || { echo "part_rate: no committed parts in $dir (part-*.sqlite): nothing measured yet" >&2; exit 3; }

# Per part: task -> cell, and per cell the env steps and seconds of its completed train runs.
cells="" sums=""
for p in "${parts[@]}"; do
  cells+=$(sqlite3 -separator '|' "file:$p?immutable=1" "
    SELECT t.task, t.scenario, t.algorithm FROM sweep_runs t JOIN sweeps w ON w.sweep_id = t.sweep_id
    WHERE w.name = '$name';")$'\n'
  sums+=$(sqlite3 -separator '|' "file:$p?immutable=1" "
    WITH it AS (SELECT run_id, env_steps, agent_steps_per_s,
                       agent_steps - LAG(agent_steps, 1, 0) OVER (PARTITION BY run_id ORDER BY iteration) AS d
                FROM iterations)
    SELECT t.scenario, t.algorithm, MAX(it.env_steps), SUM(CASE WHEN it.agent_steps_per_s > 0 THEN it.d / it.agent_steps_per_s END)
    FROM runs r JOIN sweep_runs t ON t.run_name = r.run_name
         JOIN sweeps w ON w.sweep_id = t.sweep_id AND w.name = '$name'
         JOIN it ON it.run_id = r.run_id
    WHERE r.command = 'train' AND r.status = 'completed'
    GROUP BY r.run_id;")$'\n'
done
awk -F'|' -v want="$tasks" '
  BEGIN { n = split(want, w, " "); for (k = 1; k <= n; ++k) wanted[w[k]] = 1 }
  FNR == NR { if ($1 != "") cell[$1] = $2 " " $3; next }
  $1 != "" && $4 > 0 { steps[$1 " " $2] += $3; secs[$1 " " $2] += $4; runs[$1 " " $2] += 1 }
  END {
    min = -1; missing = 0
    for (t in wanted) {
      if (!(t in cell)) { printf "part_rate: task %s is named by no committed part\n", t > "/dev/stderr"; missing = 1; continue }
      c = cell[t]; need[c] = 1
    }
    for (c in need) {
      if (!(c in secs)) { printf "part_rate: %s has no completed train run in the committed parts\n", c > "/dev/stderr"; missing = 1; continue }
      rate = steps[c] / secs[c]
      printf "part_rate: %s: %.1f env steps/s (%d completed runs)\n", c, rate, runs[c] > "/dev/stderr"
      if (min < 0 || rate < min) min = rate
    }
    if (missing) exit 3
    printf "%.1f\n", min
  }' <(printf '%s' "$cells") <(printf '%s' "$sums")
