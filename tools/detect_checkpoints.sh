#!/usr/bin/env bash
# Scores the detectors (starling detect, docs/defence.md) on a grid's trained flocks: every
# committed seed-1 checkpoint (RESULTS/checkpoints/SWEEP/<run>.ckpt) is evaluated again with
# trajectories, under exactly the settings its sweep's own eval ran with (that eval's runs.config_ini
# from the committed parts: the arm's attack, target, threshold, recording, the env), and each such
# eval is scored by `starling detect`. A grid's evals cannot record trajectories themselves (eval's
# --record-trajectories is no train setting), hence this second pass. Resumable: a checkpoint whose
# eval and scores are already in OUT is skipped. `starling report --db OUT` then draws the
# Detection section (ROC curves, AUC, false flags).
#
# Usage: tools/detect_checkpoints.sh STARLING RESULTS SWEEP OUT.sqlite [EPISODES]
#   STARLING  the binary to evaluate with: the build of the grid's tag (results/dose/TAG), e.g.
#             ../starling-study-dose-v1/build/src/starling, so the detection runs share its commit
#   RESULTS   the folder of the grid's results, e.g. results/dose
#   SWEEP     the grid's [sweep] name, e.g. dose
#   OUT       the run store to write (created if missing)
#   EPISODES  env episodes per checkpoint (default: as many as the sweep's eval ran)
# Run from the repository's top (the recorded configurations name repository-relative scenarios).
set -euo pipefail
die() { echo "detect_checkpoints: $*" >&2; exit 2; }
[ $# -ge 4 ] && [ $# -le 5 ] || die "usage: tools/detect_checkpoints.sh STARLING RESULTS SWEEP OUT.sqlite [EPISODES]"
bin=$1 results=$2 sweep=$3 out=$4 episodes=${5:-}
[ -x "$bin" ] || die "STARLING '$bin' is not an executable (build the grid's tag first)"
[[ $sweep =~ ^[A-Za-z0-9_.-]+$ ]] || die "SWEEP '$sweep' must be a grid's [sweep] name"
[ -z "$episodes" ] || [[ $episodes =~ ^[1-9][0-9]{0,3}$ ]] || die "EPISODES '$episodes' must be a whole number in 1..9999"
command -v sqlite3 > /dev/null || die "needs the sqlite3 command (apt-get install sqlite3)"
ckpts=("$results/checkpoints/$sweep"/*.ckpt)
[ -f "${ckpts[0]}" ] || die "no checkpoints in $results/checkpoints/$sweep/ (a part copies seed 1's there)"
parts=("$results/$sweep"/part-*.sqlite)
[ -f "${parts[0]}" ] || die "no committed parts in $results/$sweep/ (part-*.sqlite)"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Every checkpoint's eval configuration first: a missing one stops the pass before any eval runs.
for ck in "${ckpts[@]}"; do
  run=$(basename "$ck" .ckpt)
  [[ $run =~ ^[A-Za-z0-9_.-]+$ ]] || die "checkpoint $ck: '$run' is no run name"
  for p in "${parts[@]}"; do
    sqlite3 "file:$p?immutable=1" "SELECT config_ini FROM runs WHERE command = 'eval' AND status = 'completed'
                                    AND run_name = '$run' ORDER BY run_id LIMIT 1" > "$tmp/$run.ini"
    [ -s "$tmp/$run.ini" ] && break
  done
  [ -s "$tmp/$run.ini" ] || die "checkpoint $ck: no committed part in $results/$sweep/ holds a completed eval named $run"
done
n=0
for ck in "${ckpts[@]}"; do
  run=$(basename "$ck" .ckpt)
  n=$((n + 1))
  if [ -f "$out" ] && [ "$(sqlite3 "file:$out?mode=ro" "SELECT COUNT(*) FROM runs r JOIN detector_runs d USING (run_id)
        WHERE r.command = 'eval' AND r.status = 'completed' AND r.run_name = '$run'" 2> /dev/null || echo 0)" -gt 0 ]; then
    echo "detect_checkpoints: [$n/${#ckpts[@]}] $run: already evaluated and scored in $out"
    continue
  fi
  echo "detect_checkpoints: [$n/${#ckpts[@]}] $run: eval with trajectories, then detect"
  # The sweep's eval configuration, with this checkpoint, this store and trajectories on (flags
  # win over --config). A half-done eval of an earlier pass is replaced: its rows are deleted first.
  if [ -f "$out" ]; then
    sqlite3 "$out" "PRAGMA foreign_keys = ON; DELETE FROM runs WHERE command = 'eval' AND run_name = '$run'" 2> /dev/null || true
  fi
  args=(eval --config "$tmp/$run.ini" --checkpoint "$ck" --db "$out" --record-trajectories --quiet)
  [ -z "$episodes" ] || args+=(--episodes "$episodes")
  "$bin" "${args[@]}" > "$tmp/eval.log" 2>&1 || { cat "$tmp/eval.log" >&2; echo "detect_checkpoints: the eval of $ck failed (above)" >&2; exit 1; }
  id=$(sqlite3 "file:$out?mode=ro" "SELECT MAX(run_id) FROM runs WHERE command = 'eval' AND run_name = '$run' AND status = 'completed'")
  "$bin" detect --db "$out" --run "$id" --quiet || { echo "detect_checkpoints: detect on run $id ($run) failed" >&2; exit 1; }
done
echo "detect_checkpoints: ${#ckpts[@]} checkpoints evaluated and scored in $out; \`$bin report --db $out\` draws the Detection section"
