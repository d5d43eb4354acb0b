#!/usr/bin/env bash
# tools/detect_checkpoints.sh on a one-run "grid": the smoke grid's task 2 (ippo-local,
# anti-correlated, seed 1) trained and evaluated by `starling sweep`, exported as a committed part,
# its checkpoint copied where a part copies seed 1's. The pass must evaluate that checkpoint again
# with trajectories under the sweep's own eval settings (every config line the same but the
# checkpoint, the store, trajectories, the episodes and quiet), score it with both detectors, skip it on
# a second pass, and refuse a checkpoint no committed eval names before running anything.
# Usage: tests/tools/detect_checkpoints_test.sh STARLING SOURCE_DIR
set -uo pipefail
. "$(dirname "$0")/harness.sh" "$@"
run=intersection-ippo-local-anti-correlated-s1
"$bin" sweep configs/smoke.ini --jobs 1 --tasks 2 --out "$tmp/sweep" > "$tmp/sweep.log" 2>&1 ||
  { cat "$tmp/sweep.log"; echo "FAIL: the smoke sweep's task 2"; exit 1; }
mkdir -p "$tmp/res/smoke" "$tmp/res/checkpoints/smoke"
"$bin" export --db "$tmp/sweep/sweep.sqlite" --out "$tmp/res/smoke/part-test.sqlite" > /dev/null || { echo "FAIL: export"; exit 1; }
cp "$tmp/sweep/runs/$run/latest-ippo-local.ckpt" "$tmp/res/checkpoints/smoke/$run.ckpt"
out=$tmp/detect.sqlite
tools/detect_checkpoints.sh "$bin" "$tmp/res" smoke "$out" > "$tmp/first.log" 2>&1
rc=$?
check "first pass exits 0 (got $rc)" '[ $rc -eq 0 ] || sed "s/^/    /" "$tmp/first.log"; [ $rc -eq 0 ]'
q() { sqlite3 "file:$1?mode=ro" "$2"; }
check "one completed eval named $run" '[ "$(q "$out" "SELECT COUNT(*) FROM runs WHERE command = '"'eval'"' AND status = '"'completed'"' AND run_name = '"'$run'"'")" = 1 ]'
check "its trajectories were recorded" '[ "$(q "$out" "SELECT COUNT(*) FROM trajectories")" -gt 0 ]'
check "both detectors scored it" '[ "$(q "$out" "SELECT COUNT(DISTINCT detector) FROM detector_runs")" = 2 ]'
check "every car of the run was scored" '[ "$(q "$out" "SELECT COUNT(DISTINCT agent_id) FROM trajectories")" = "$(q "$out" "SELECT COUNT(DISTINCT agent_id) FROM detector_cars WHERE detector = '"'action'"'")" ]'
# The settings: the sweep's eval's configuration line by line, but for what the pass overrides.
strip() { grep -v -E '^(checkpoint|db|record-trajectories|episodes|quiet) = '; }
q "$tmp/res/smoke/part-test.sqlite" "SELECT config_ini FROM runs WHERE command = 'eval' AND run_name = '$run'" | strip > "$tmp/want.ini"
q "$out" "SELECT config_ini FROM runs WHERE command = 'eval'" | strip > "$tmp/got.ini"
check "the eval ran under the sweep's eval settings" 'diff "$tmp/want.ini" "$tmp/got.ini" > "$tmp/ini.diff" || { sed "s/^/    /" "$tmp/ini.diff"; false; }'
check "with the attack of its arm" 'grep -qx "attack = anti-correlated" "$tmp/got.ini" && grep -qx "attack-threshold = 4" "$tmp/got.ini"'
check "and trajectories on" '[ "$(q "$out" "SELECT config_ini FROM runs WHERE command = '"'eval'"'" | grep -c "^record-trajectories = true$")" = 1 ]'
before=$(q "$out" "SELECT COUNT(*) FROM runs")
tools/detect_checkpoints.sh "$bin" "$tmp/res" smoke "$out" > "$tmp/second.log" 2>&1
check "a second pass skips the scored checkpoint" 'grep -q "already evaluated and scored" "$tmp/second.log" && [ "$(q "$out" "SELECT COUNT(*) FROM runs")" = "$before" ]'
# A checkpoint that no committed eval names: refused before any eval, the store unchanged.
cp "$tmp/res/checkpoints/smoke/$run.ckpt" "$tmp/res/checkpoints/smoke/intersection-copo-benign-s1.ckpt"
tools/detect_checkpoints.sh "$bin" "$tmp/res" smoke "$out" > "$tmp/third.log" 2>&1
rc=$?
check "an unnamed checkpoint is refused (exit 2, got $rc)" '[ $rc -eq 2 ] && grep -q "no committed part in .* holds a completed eval named intersection-copo-benign-s1" "$tmp/third.log" && [ "$(q "$out" "SELECT COUNT(*) FROM runs")" = "$before" ]'
tools/detect_checkpoints.sh "$tmp/no-such-binary" "$tmp/res" smoke "$out" > /dev/null 2>&1
check "a missing binary is refused (exit 2)" '[ $? -eq 2 ]'
harness_end
