#!/usr/bin/env bash
# Learning evidence: benign ippo and copo on the intersection, 2 seeds each, ENV_STEPS env steps
# (default 102400 = 100 iterations), two trainings at a time; then the success/crash/out curve by
# tenth of training for each run. Usage: tools/learning_evidence.sh [out_dir=results/learning]
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
out=${1:-results/learning}
steps=${ENV_STEPS:-102400}
bin=${STARLING_BIN:-build/src/starling}
mkdir -p "$out"
for algo in ippo copo; do
  for seed in 1 2; do
    "$bin" train --scenario sumo_scenarios/intersection --algo "$algo" --env-steps "$steps" --seed "$seed" \
      --db "$out/${algo}_s$seed.sqlite" --checkpoint-dir "$out/ck_${algo}_s$seed" > "$out/${algo}_s$seed.log" 2>&1 &
  done
  wait
done
for algo in ippo copo; do
  for seed in 1 2; do
    echo "== $algo seed $seed: env steps | success | crash | out (mean over each tenth of training)"
    sqlite3 -column "$out/${algo}_s$seed.sqlite" "SELECT MAX(env_steps), ROUND(AVG(success_rate),3), ROUND(AVG(crash_rate),3),
      ROUND(AVG(out_rate),3) FROM iterations GROUP BY (iteration - 1) * 10 / (SELECT MAX(iteration) FROM iterations)"
  done
done
