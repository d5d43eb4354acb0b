#!/usr/bin/env bash
# tools/study_part.sh and tools/study_report.sh refuse bad arguments with one message and exit 2
# before anything is built or written: a bad DEADLINE (0, a fraction, beyond a year, beyond bash's
# integers), a malformed TASKS list, a missing TAG, an unknown config; a failed build of the tag is
# a failure with the build log named (exit 1), not a silent stop. It runs in a clone of the
# repository whose tagged commit's tools/build.sh is a stub, so nothing is ever built or run.
# Usage: tests/tools/study_scripts_test.sh SOURCE_DIR   (a git checkout of Starling)
set -uo pipefail
src=${1:?usage: study_scripts_test.sh SOURCE_DIR}
command -v git > /dev/null || { echo "skipped: git is not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git clone -q "$src" "$tmp/repo" || { echo "FAIL: cannot clone $src"; exit 1; }
cd "$tmp/repo" || exit 1
cp "$src/tools/study_part.sh" "$src/tools/study_report.sh" "$src/tools/part_rate.sh" tools/
printf '#!/usr/bin/env bash\necho "STUB BUILD" >&2\nexit 3\n' > tools/build.sh
g() { git -c user.name=test -c user.email=test@example.invalid "$@"; }
g commit -qam "stub build" && g tag test-study || { echo "FAIL: cannot commit the stub"; exit 1; }
echo "test-study $(git rev-parse HEAD)" > results/study/TAG
g commit -qam "TAG" || exit 1
export STUDY_WORKTREE=$tmp/wt
failures=0
# expect STATUS PHRASE COMMAND...: the exit status, the phrase in stderr, one line of stderr
# starting with the script's name, and no build.
expect() {
  local want=$1 phrase=$2
  shift 2
  "$@" > "$tmp/out" 2> "$tmp/err"
  local got=$?
  local ok=1
  [ "$got" -eq "$want" ] || ok=0
  grep -qF -- "$phrase" "$tmp/err" || ok=0
  if [ "$want" -eq 2 ]; then
    [ "$(grep -c . "$tmp/err")" -eq "$(grep -c '^study_' "$tmp/err")" ] || ok=0   # only the script's own lines
    ! grep -q "STUB BUILD" "$tmp/err" || ok=0
  fi
  if [ $ok -eq 1 ]; then
    echo "ok: $* -> $got"
  else
    echo "FAIL: $* -> exit $got (want $want, '$phrase')"
    sed 's/^/    /' "$tmp/err"
    failures=$((failures + 1))
  fi
}
cfg=configs/study_intersection.ini
expect 2 "usage: tools/study_part.sh" tools/study_part.sh
expect 2 "usage: tools/study_part.sh" tools/study_part.sh "$cfg"
expect 2 "usage: tools/study_part.sh" tools/study_part.sh "$cfg" 10 0 extra
for d in 0 -5 abc 1.5 " 10" 600000 99999999999999999999 ""; do
  expect 2 "DEADLINE_MINUTES '$d' must be a whole number of minutes in 1..525600" tools/study_part.sh "$cfg" "$d"
done
for t in 3-1 1, ,1 1,,2 x 0-2-3 " 1" ""; do
  expect 2 "TASKS '$t'" tools/study_part.sh "$cfg" 10 "$t"
done
[ ! -e "$STUDY_WORKTREE" ] || { echo "FAIL: a refused call checked out the tag"; failures=$((failures + 1)); }
expect 2 "configs/no_such.ini is not in the tag test-study" tools/study_part.sh configs/no_such.ini 10
mv results/study/TAG "$tmp/TAG"
expect 2 "results/study/TAG is missing" tools/study_part.sh "$cfg" 10
mv "$tmp/TAG" results/study/TAG
# STUDY_RESULTS (e.g. the dose grid's results/dose): its own TAG, a folder inside the repository.
STUDY_RESULTS=results/no_grid expect 2 "results/no_grid/TAG is missing" tools/study_part.sh "$cfg" 10
STUDY_RESULTS=../elsewhere expect 2 "STUDY_RESULTS '../elsewhere' must be a folder inside the repository" tools/study_part.sh "$cfg" 10
STUDY_RESULTS=results/no_grid expect 2 "no committed parts under results/no_grid/*/part-*.sqlite yet" tools/study_report.sh /bin/true
for v in 0 0.0 -3 abc 1e3 ""; do
  STUDY_THROUGHPUT=$v expect 2 "STUDY_THROUGHPUT '$v' must be a positive number of env steps per second" tools/study_part.sh "$cfg" 10
done
# tools/part_rate.sh, the rate a part plans with: against the same sums computed here by Python
# from the committed parts (train runs' last env steps over the sum of their iterations' wall times,
# each iteration's new agent steps over its agent_steps_per_s; per cell, the slowest).
if command -v sqlite3 > /dev/null && [ -x /usr/bin/python3 ]; then
  for grid in study_intersection study_bottleneck; do
    [ -n "$(ls results/study/$grid/part-*.sqlite 2> /dev/null)" ] || continue
    want=$(/usr/bin/python3 - "results/study/$grid" "$grid" <<'PY'
import glob, sqlite3, sys
folder, name = sys.argv[1], sys.argv[2]
steps, secs = {}, {}
for path in sorted(glob.glob(folder + "/part-*.sqlite")):
    db = sqlite3.connect("file:" + path + "?immutable=1", uri=True)
    cells = dict(((r, (s, a)) for r, s, a in db.execute(
        "SELECT t.run_name, t.scenario, t.algorithm FROM sweep_runs t JOIN sweeps w USING (sweep_id) WHERE w.name = ?", (name,))))
    for run_id, run_name in db.execute("SELECT run_id, run_name FROM runs WHERE command = 'train' AND status = 'completed'"):
        if run_name not in cells:
            continue
        its = db.execute("SELECT env_steps, agent_steps, agent_steps_per_s FROM iterations WHERE run_id = ? ORDER BY iteration",
                         (run_id,)).fetchall()
        wall, before = 0.0, 0
        for _, agent_steps, rate in its:
            if rate > 0:
                wall += (agent_steps - before) / rate
            before = agent_steps
        c = cells[run_name]
        steps[c] = steps.get(c, 0) + its[-1][0]
        secs[c] = secs.get(c, 0) + wall
    # the ippo-local cells (tasks 0-11 of the study's grids) are the ones measured
print("%.1f" % min(steps[c] / secs[c] for c in steps if c[1] == "ippo-local"))
PY
)
    got=$(tools/part_rate.sh "results/study/$grid" "$grid" "0 1 2" 2> /dev/null)
    if [ "$got" = "$want" ]; then echo "ok: part_rate $grid -> $got"; else echo "FAIL: part_rate $grid -> '$got', want '$want'"; failures=$((failures + 1)); fi
  done
  # A task no committed part names (the grid has 24): exit 3, named, no rate.
  tools/part_rate.sh results/study/study_intersection study_intersection "0,99" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ $rc -eq 3 ] && grep -q "task 99 is named by no committed part" "$tmp/err" && [ ! -s "$tmp/out" ]; then
    echo "ok: part_rate with an unmeasured cell -> 3"
  else
    echo "FAIL: part_rate with an unmeasured cell -> $rc"; sed 's/^/    /' "$tmp/err"; failures=$((failures + 1))
  fi
  for bad in "x" "1-3" ""; do
    tools/part_rate.sh results/study/study_intersection study_intersection "$bad" > /dev/null 2>&1
    rc=$?
    if [ $rc -eq 2 ]; then echo "ok: part_rate TASKS '$bad' -> 2"; else echo "FAIL: part_rate TASKS '$bad' -> $rc"; failures=$((failures + 1)); fi
  done
fi
# Everything right: the (stub) build of the tag fails, named as a failure with its log.
expect 1 "the build of test-study in $STUDY_WORKTREE failed; see $STUDY_WORKTREE/build.log" tools/study_part.sh "$cfg" 10 0-1
expect 2 "one argument at most" tools/study_report.sh build/src/starling extra
tools/study_report.sh --help > "$tmp/out" 2>&1 && grep -q "usage: tools/study_report.sh" "$tmp/out" ||
  { echo "FAIL: study_report.sh --help"; failures=$((failures + 1)); }
# Nothing was written into the committed results by the refused calls.
[ -z "$(git status --porcelain results)" ] || { echo "FAIL: results/ changed:"; git status --porcelain results; failures=$((failures + 1)); }
[ ! -e results/study/study_intersection-part ] || failures=$((failures + 1))
git worktree remove --force "$STUDY_WORKTREE" 2> /dev/null
if [ $failures -gt 0 ]; then echo "$failures failed"; exit 1; fi
echo "all passed"
