#!/usr/bin/env bash
# tools/out_anatomy.py against the environment's own out decisions: random drivers on the
# roundabout (one env episode with trajectories). The tool must count the run's out victim
# agent-episodes as the store holds them, and its rebuilt drivable area must agree with the
# environment's on the step before each out (every corner of every car still inside: a car the
# environment let drive on cannot have a corner off the tool's area), and find a corner off the
# area, or the centre-line rule, at each out.
# Usage: tests/tools/out_anatomy_test.sh STARLING SOURCE_DIR
set -uo pipefail
. "$(dirname "$0")/harness.sh" "$@"
"$bin" simulate --scenario sumo_scenarios/roundabout --driver random --episodes 1 --seed 3 \
  --record-trajectories --db "$tmp/r.sqlite" -q > "$tmp/sim.log" 2>&1 || { cat "$tmp/sim.log"; echo "FAIL: simulate"; exit 1; }
outs=$(sqlite3 "$tmp/r.sqlite" "SELECT COUNT(*) FROM agent_episodes WHERE run_id = 1 AND outcome = 'out' AND is_target = 0")
/usr/bin/python3 tools/out_anatomy.py "$tmp/r.sqlite" 1 sumo_scenarios/roundabout/roundabout.net.xml > "$tmp/a.txt" 2>&1
rc=$?
check "exits 0 (got $rc)" '[ $rc -eq 0 ] || cat "$tmp/a.txt"; [ $rc -eq 0 ]'
check "random drivers go out ($outs)" '[ "$outs" -ge 5 ]'
check "counts the store's $outs outs" 'grep -q "^run 1: $outs out victim agent-episodes" "$tmp/a.txt"'
check "every corner inside on the step before each out" 'grep -q "every corner inside the area for $outs of $outs;" "$tmp/a.txt"'
# An out with every corner on the road is the centre-line rule's: on the roundabout only the legs
# (in_*, out_*) have oncoming lanes beside them, so such a car's centre is on a leg, never the ring.
/usr/bin/python3 tools/out_anatomy.py "$tmp/r.sqlite" 1 sumo_scenarios/roundabout/roundabout.net.xml --list 1000 > "$tmp/list.txt" 2>&1
awk '/^ep /{if (place != "" && !off) print place; place = $0; sub(/.*centre in /, "", place); sub(/;.*/, "", place); off = 0; next}
     /corner .* off/{off = 1} /^run /{if (place != "" && !off) print place; place = ""}' "$tmp/list.txt" > "$tmp/centre_line.txt"
n_cl=$(wc -l < "$tmp/centre_line.txt")
check "the centre-line outs ($n_cl) are all on legs" '[ "$n_cl" -ge 1 ] && ! grep -qv "^lane \(in\|out\)_" "$tmp/centre_line.txt" || cat "$tmp/centre_line.txt"; [ "$n_cl" -ge 1 ] && ! grep -qv "^lane \(in\|out\)_" "$tmp/centre_line.txt"'
/usr/bin/python3 tools/out_anatomy.py "$tmp/r.sqlite" 99 sumo_scenarios/roundabout/roundabout.net.xml > "$tmp/bad.txt" 2>&1
rc=$?
check "a run without outs is refused by name (exit $rc)" '[ $rc -ne 0 ] && grep -q "run 99" "$tmp/bad.txt"'
harness_end
