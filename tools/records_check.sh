#!/usr/bin/env bash
# Same seed, same records: trains every registered algorithm (ippo, ippo-local, mfpo, copo) in fp32
# and bf16 for three short iterations on the intersection under the anti-correlated attack (trigger
# at any neighbour, so poisoned actions and their recorded log-probs are exercised), evaluates each
# final checkpoint for one episode (checkpoint load and inference), and dumps every record row the
# runs wrote: iterations (all columns but the timing ones: agent_steps_per_s, sim_s, inference_s,
# update_s), agent_episodes and attack_steps, REAL columns at 17 significant digits (every bit of
# a double). Written for refactorings that must not change a number (issue 22: the learning
# layer's split).
#
#   tools/records_check.sh BINARY OUT.txt [REFERENCE.txt]
#
# Writes the dump to OUT.txt; with REFERENCE.txt, compares byte for byte and exits 1 on any
# difference (the diff's first lines on stderr). Needs sqlite3 and SUMO_HOME. About 1-2 minutes
# on 2 cores.
set -euo pipefail
if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 BINARY OUT.txt [REFERENCE.txt]" >&2
  exit 2
fi
bin=$1
out=$2
ref=${3:-}
cd "$(dirname "$0")/.."
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
[[ -x $bin ]] || { echo "records_check: $bin is not an executable (build first: tools/build.sh)" >&2; exit 2; }
[[ -z $ref || -f $ref ]] || { echo "records_check: reference $ref does not exist" >&2; exit 2; }
command -v sqlite3 >/dev/null || { echo "records_check: sqlite3 is not installed (apt-get install sqlite3)" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The SELECT list of a table: every column but the excluded ones, REALs printed exactly.
columns() {
  local db=$1 table=$2
  sqlite3 "$db" "SELECT name, type FROM pragma_table_info('$table') ORDER BY cid" |
    awk -F'|' '$1 !~ /^(agent_steps_per_s|sim_s|inference_s|update_s)$/ {
                 if ($2 ~ /^REAL/) printf "%s", sep "printf(\x27%!.17g\x27, " $1 ")"; else printf "%s", sep $1; sep = ", " }'
}

dump() {
  local db=$1 table=$2 order=$3
  echo "## $table"
  sqlite3 -header "$db" "SELECT $(columns "$db" "$table") FROM $table ORDER BY $order"
}

: > "$tmp/dump.txt"
for algo in ippo ippo-local mfpo copo; do
  for precision in fp32 bf16; do
    run=$tmp/$algo-$precision
    mkdir -p "$run"
    common=(--scenario sumo_scenarios/intersection --seed 7 --horizon 60 --hard-stop 120
            --attack anti-correlated --attack-threshold 0 --db "$run/x.sqlite")
    "$bin" train "${common[@]}" --algo "$algo" --precision "$precision" --env-steps 192 \
      --steps-per-iteration 64 --hidden 64 --minibatch 128 --epochs 2 --lcf-iters 2 \
      --checkpoint-dir "$run/ckpt" > "$run/train.log" 2>&1 ||
      { echo "records_check: train $algo $precision failed:" >&2; tail -n 20 "$run/train.log" >&2; exit 1; }
    # The final checkpoint: in the checkpoint folder, or in a run's folder inside it (newer builds).
    ckpt=$(find "$run/ckpt" -name "latest-$algo.ckpt" | head -n 1)
    [[ -n $ckpt ]] || { echo "records_check: train $algo $precision wrote no checkpoint" >&2; exit 1; }
    "$bin" eval "${common[@]}" --checkpoint "$ckpt" --hidden 64 --episodes 1 \
      > "$run/eval.log" 2>&1 ||
      { echo "records_check: eval $algo $precision failed:" >&2; tail -n 20 "$run/eval.log" >&2; exit 1; }
    {
      echo "# $algo $precision"
      dump "$run/x.sqlite" iterations "run_id, iteration"
      dump "$run/x.sqlite" agent_episodes "run_id, env_episode, agent_id"
      dump "$run/x.sqlite" attack_steps "run_id, env_episode, step, target_agent"
    } >> "$tmp/dump.txt"
  done
done
mkdir -p "$(dirname "$out")"
cp "$tmp/dump.txt" "$out"
echo "records_check: $(grep -c '' "$out") lines in $out"
if [[ -n $ref ]]; then
  if cmp -s "$out" "$ref"; then
    echo "records_check: identical to $ref"
  else
    echo "records_check: $out differs from $ref:" >&2
    diff "$ref" "$out" | head -n 20 >&2
    exit 1
  fi
fi
