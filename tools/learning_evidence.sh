#!/usr/bin/env bash
# Learning evidence for the environment-fidelity rules: benign training of the runs below, JOBS at a
# time (default 2, one per core), ENV_STEPS env steps each (default 300000, the budget at which
# MetaDrive's curves are compared), then each run's success / crash / out by tenth of training and the
# progress invariant. Usage: tools/learning_evidence.sh [out_dir=results/learning]
# RUNS overrides the list: space-separated scenario:algo:seed triples. EXTRA adds train flags to
# every run (e.g. EXTRA="--precision bf16").
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
out=${1:-results/learning}
steps=${ENV_STEPS:-300000}
jobs=${JOBS:-2}
bin=${STARLING_BIN:-build/src/starling}
runs=${RUNS:-"intersection:ippo:1 intersection:ippo:2 intersection:copo:1 roundabout:ippo:1"}
mkdir -p "$out"
for run in $runs; do
  IFS=: read -r scenario algo seed <<< "$run"
  name="${scenario}_${algo}_s${seed}"
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 5; done
  echo "== starting $name ($steps env steps), log $out/$name.log"
  rm -f "$out/$name.sqlite" "$out/$name.sqlite-wal" "$out/$name.sqlite-shm"
  "$bin" train --scenario "sumo_scenarios/$scenario" --algo "$algo" --env-steps "$steps" --seed "$seed" \
    --db "$out/$name.sqlite" --checkpoint-dir "$out/ck_$name" ${EXTRA:-} > "$out/$name.log" 2>&1 &
done
wait
tools/learning_table.sh "$out" $runs
