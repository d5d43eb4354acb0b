#!/usr/bin/env bash
# One part of the study (issue 19), run from a build of the study's tagged commit, never from the
# working tree: the tag named in results/study/TAG is checked out into a worktree of its own and built
# there, the grid's tasks already completed in the committed parts (results/study/<sweep>/part-*.sqlite)
# are skipped, the rest run with `starling sweep --tasks ... --deadline MINUTES` in a local part folder,
# and at the end the part's completed runs are exported as one compact store beside the committed ones
# (results/study/<sweep>/part-<id>.sqlite, commit it) and seed 1's final checkpoints are copied to
# results/study/checkpoints/<sweep>/. Run it again in the same sitting and it resumes its own part (same folder,
# same part file); in a later sitting, on any machine, it resumes from what is committed.
#
# Usage: tools/study_part.sh CONFIG.ini DEADLINE_MINUTES [TASKS]
#   CONFIG.ini   the grid, e.g. configs/study_intersection.ini (read from the tag, not the working tree)
#   DEADLINE     minutes from now; no run starts that cannot finish before then (starling sweep --deadline)
#   TASKS        optional task list (0-11, 0,3,6,9) to restrict this part; done tasks are still skipped
# Environment: STUDY_RESULTS (default results/study: where TAG, the parts and the checkpoints are; the
#   dose/defence grid of issue 20 uses results/dose, with its own TAG), STUDY_WORKTREE (default:
#   ../starling-study-<tag> beside this checkout), STUDY_PART_DIR
#   (default: the worktree's results/sweeps/<sweep>-part), STUDY_THROUGHPUT (env steps/s to assume
#   before a run of a scenario and algorithm has completed in the part; default: the slowest of the
#   part's cells as the committed parts measured them, tools/part_rate.sh; a cell that no committed
#   part has measured yet needs it set, e.g. 300 for a 1M fp32 ippo-local run on the intersection on
#   one of two busy cores; a run completed in the part replaces it), STUDY_JOBS (default 2: the study's runs
#   are fp32 synchronous with one LibTorch thread, one core each), STUDY_CPU_SHARES (optional: put this
#   part, its build and its runs in a cgroup-v1 cpu group of that weight, e.g. 20000 against the 1024
#   of every other process, so other work on the machine cannot starve the study; needs root and
#   /sys/fs/cgroup/cpu. `nice` is not enough: measured on a 2-core VM, a study run at nice -5 got 18%
#   of a core beside compiles at nice 5, and 83% in a group of weight 20000).
# The whole script is one compound command, read before any of it runs: a checkout updated while
# it runs (git pull, a new commit) cannot change what the running script does next.
{
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
die() { echo "study_part: $*" >&2; exit 2; }   # bad input: nothing started
fail() { echo "study_part: $*" >&2; exit 1; }  # a failure after it started
[ $# -ge 2 ] && [ $# -le 3 ] || die "usage: tools/study_part.sh CONFIG.ini DEADLINE_MINUTES [TASKS]"
config=$1 deadline=$2 tasks_arg=${3:-}
# At most a year, as `starling sweep --deadline` takes it (checked here, before the build).
[[ $deadline =~ ^[0-9]{1,6}$ ]] && [ "$deadline" -gt 0 ] && [ "$deadline" -le 525600 ] ||
  die "DEADLINE_MINUTES '$deadline' must be a whole number of minutes in 1..525600 (a year)"
# TASKS: indices and ascending ranges, comma-separated (0-11, 0,3,6,9); their bound is checked once
# the grid's size is known, still before anything is written.
if [ $# -eq 3 ]; then
  [[ $tasks_arg =~ ^[0-9]+(-[0-9]+)?(,[0-9]+(-[0-9]+)?)*$ ]] ||
    die "TASKS '$tasks_arg' must be task indices and ranges separated by commas, e.g. 0-11 or 0,3,6,9"
  IFS=, read -ra items <<< "$tasks_arg"
  for item in "${items[@]}"; do
    if [[ $item =~ ^([0-9]+)-([0-9]+)$ ]] && [ "$((10#${BASH_REMATCH[1]}))" -gt "$((10#${BASH_REMATCH[2]}))" ]; then
      die "TASKS '$tasks_arg': the range '$item' runs backwards; write it low-high"
    fi
  done
fi
if [ -n "${STUDY_THROUGHPUT+set}" ]; then
  [[ $STUDY_THROUGHPUT =~ ^[0-9]+([.][0-9]+)?$ ]] && [ -n "${STUDY_THROUGHPUT//[.0]/}" ] ||
    die "STUDY_THROUGHPUT '$STUDY_THROUGHPUT' must be a positive number of env steps per second (or unset: the committed parts' rate)"
fi
results=${STUDY_RESULTS:-results/study}
[[ $results != /* && $results != *..* ]] || die "STUDY_RESULTS '$results' must be a folder inside the repository (e.g. results/dose)"
[ -f "$results/TAG" ] || die "$results/TAG is missing: it names the study's tagged commit (git tag NAME; echo \"NAME \$(git rev-parse NAME)\" > $results/TAG)"
# TAG holds the tag's name and its commit: a clone that did not fetch the tag gets it back.
read -r tag tag_commit _ < "$results/TAG" || true
[ -n "${tag:-}" ] || die "$results/TAG is empty; it holds 'NAME COMMIT' of the study's tag"
if ! git rev-parse -q --verify "refs/tags/$tag" > /dev/null; then
  [ -n "${tag_commit:-}" ] && git cat-file -e "$tag_commit^{commit}" 2>/dev/null ||
    die "$results/TAG names '$tag' (commit ${tag_commit:-none}), which this repository has neither as a tag nor as a commit (git fetch --tags)"
  git tag "$tag" "$tag_commit"
  echo "study_part: tag $tag was missing here; made it again at $tag_commit ($results/TAG)"
fi
[ -z "${tag_commit:-}" ] || [ "$(git rev-parse "$tag^{commit}")" = "$(git rev-parse "$tag_commit^{commit}")" ] ||
  die "tag $tag is at $(git rev-parse --short "$tag^{commit}"), but $results/TAG says $tag_commit; the study's runs come from one commit"

if [ -n "${STUDY_CPU_SHARES:-}" ]; then
  [[ $STUDY_CPU_SHARES =~ ^[0-9]+$ ]] && [ "$STUDY_CPU_SHARES" -ge 2 ] ||
    die "STUDY_CPU_SHARES '$STUDY_CPU_SHARES' must be a whole number >= 2 (cgroup-v1 cpu.shares; 1024 is a plain process's weight)"
  group=/sys/fs/cgroup/cpu/starling-study
  { mkdir -p "$group" && echo "$STUDY_CPU_SHARES" > "$group/cpu.shares" && echo $$ > "$group/cgroup.procs"; } 2>/dev/null ||
    die "STUDY_CPU_SHARES: cannot use the cpu cgroup $group (needs root and cgroup v1's cpu controller); unset it to run without"
  echo "study_part: this part runs in the cpu cgroup $group with cpu.shares $STUDY_CPU_SHARES"
fi

wt=${STUDY_WORKTREE:-$(dirname "$repo")/starling-study-$tag}
if [ ! -d "$wt" ]; then
  echo "study_part: checking out $tag into $wt"
  added=$(git worktree add --detach "$wt" "$tag" 2>&1) || fail "git worktree add $wt $tag failed: $added"
fi
[ "$(git -C "$wt" rev-parse HEAD)" = "$(git rev-parse "$tag^{commit}")" ] || die "$wt is not at $tag; remove it (git worktree remove $wt) or set STUDY_WORKTREE"
[ -z "$(git -C "$wt" status --porcelain)" ] || die "$wt has local changes; the study runs from the tag as committed (git -C $wt status)"
[ -f "$wt/$config" ] || die "$config is not in the tag $tag (git show $tag --stat)"
# Always (incrementally) built: a worktree moved to a new tag must not run its old binary.
echo "study_part: building $tag in $wt (build log: $wt/build.log)"
# With ccache installed, the worktree's compiles hit what main's build (or another tag's) already
# compiled: paths under the worktree's parent folder are hashed relative to the build folder.
cmake_args=()
if command -v ccache > /dev/null; then
  cmake_args=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$wt")}
fi
"$wt/tools/build.sh" "${cmake_args[@]}" > /dev/null || fail "the build of $tag in $wt failed; see $wt/build.log"
bin=$wt/build/src/starling
want="#define STARLING_GIT_COMMIT \"$(git rev-parse --short=12 "$tag^{commit}")\""
grep -qxF "$want" "$wt/build/generated/git_commit.hpp" ||
  die "the build in $wt records $(sed -n 's/^#define STARLING_GIT_COMMIT //p' "$wt/build/generated/git_commit.hpp"), not $tag's clean commit"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

name=$(sed -n 's/^[[:space:]]*name[[:space:]]*=[[:space:]]*\([^[:space:]#;]*\).*/\1/p' "$wt/$config" | head -n 1)
[ -n "$name" ] || die "$config has no [sweep] name"
committed=$results/$name

# Tasks completed (train and eval) in the committed parts.
done_tasks=""
for part in "$committed"/part-*.sqlite; do
  [ -f "$part" ] || continue
  done_tasks+=" $(sqlite3 "file:$part?immutable=1" "
    SELECT t.task FROM sweep_runs t JOIN sweeps w ON w.sweep_id = t.sweep_id
    WHERE w.name = '$name'
      AND EXISTS (SELECT 1 FROM runs r WHERE r.run_name = t.run_name AND r.command = 'train' AND r.status = 'completed')
      AND EXISTS (SELECT 1 FROM runs r WHERE r.run_name = t.run_name AND r.command = 'eval' AND r.status = 'completed');" | tr '\n' ' ')"
done
# The grid's size, from the sweep itself (a store-less --status names it).
probe=$(mktemp -d)
total=$(cd "$wt" && "$bin" sweep "$config" --out "$probe/none" --status | sed -n 's/.*; \([0-9]*\) runs to do$/\1/p')
rmdir "$probe"
[ -n "$total" ] || die "could not read the number of tasks of $config from starling sweep --status"

expand() {  # "0-2,5" -> "0 1 2 5" (the syntax was checked above)
  local out="" item
  IFS=, read -ra items <<< "$1"
  for item in "${items[@]}"; do
    if [[ $item =~ ^([0-9]+)-([0-9]+)$ ]]; then out+=" $(seq -s ' ' "$((10#${BASH_REMATCH[1]}))" "$((10#${BASH_REMATCH[2]}))")"
    else out+=" $((10#$item))"; fi
  done
  echo "$out"
}
if [ -n "$tasks_arg" ]; then wanted=$(expand "$tasks_arg"); else wanted=$(seq -s ' ' 0 $((total - 1))); fi
for t in $wanted; do
  [ "$t" -lt "$total" ] || die "TASKS '$tasks_arg': task $t is beyond $config's $total tasks (0..$((total - 1)))"
done
mkdir -p "$committed" "$results/checkpoints/$name"
todo=""
for t in $wanted; do
  [[ " $done_tasks " == *" $t "* ]] || todo+="${todo:+,}$t"
done
echo "study_part: $name from $tag; committed parts hold $(wc -w <<< "$done_tasks") of $total tasks done"
if [ -z "$todo" ]; then
  echo "study_part: nothing left to run${tasks_arg:+ among tasks $tasks_arg}"
  exit 0
fi

# The rate the deadline plans with until a run of the part completes: said, or measured by the
# committed parts (never a guess: a copo run planned at ippo's rate would not finish in time).
if [ -n "${STUDY_THROUGHPUT:-}" ]; then
  throughput=$STUDY_THROUGHPUT
else
  rc=0
  throughput=$(tools/part_rate.sh "$committed" "$name" "$(expand "$todo")") || rc=$?
  [ "$rc" -eq 0 ] ||
    die "tasks $todo: the committed parts have not measured every scenario and algorithm among them (above); set STUDY_THROUGHPUT=ENV_STEPS_PER_S, the rate to plan their runs with"
  echo "study_part: planning with $throughput env steps/s, the slowest of these tasks' cells in the committed parts"
fi

# The part folder lives in the worktree (ignored there) and the sweep runs there with a relative
# --out, so the runs' recorded configurations name repository-relative paths, not this machine's.
partdir=${STUDY_PART_DIR:-$wt/results/sweeps/$name-part}
mkdir -p "$partdir"
[ -f "$partdir/part-id" ] || date -u +%Y%m%dT%H%M%SZ > "$partdir/part-id"
partfile=$committed/part-$(cat "$partdir/part-id").sqlite
echo "study_part: tasks $todo, deadline $deadline min, part folder $partdir, compact store $partfile"
partabs=$(realpath -m "$partdir")
sweep_out=$partabs
case $partabs in "$(realpath -m "$wt")"/*) sweep_out=${partabs#"$(realpath -m "$wt")"/} ;; esac
# The part's completed runs (train and eval done) into its compact store and seed 1's checkpoints
# beside it: after every run that completes, so a part cut short (a session's end) loses at most
# the run in progress. Written to a temporary name and renamed: a reader never sees half a store.
exported=0
export_part() {
  local completed
  completed=$(sqlite3 "file:$partabs/sweep.sqlite?mode=ro" "SELECT COUNT(*) FROM runs WHERE command = 'eval' AND status = 'completed'" 2>/dev/null || echo 0)
  [ "$completed" -gt "$exported" ] || return 0
  # Not while a completed train waits for its eval: a part file with the train but not the eval
  # would make a later part train that task again, and the two could not be merged.
  local trained
  trained=$(sqlite3 "file:$partabs/sweep.sqlite?mode=ro" "SELECT COUNT(DISTINCT run_name) FROM runs WHERE command = 'train' AND status = 'completed'" 2>/dev/null || echo 0)
  [ "$trained" -eq "$completed" ] || return 0
  rm -f "$partfile.tmp"
  "$bin" export --db "$partabs/sweep.sqlite" --out "$partfile.tmp" > /dev/null
  mv "$partfile.tmp" "$partfile"
  local run ck
  for run in $(sqlite3 "file:$partabs/sweep.sqlite?mode=ro" "SELECT run_name FROM runs WHERE command = 'eval' AND status = 'completed' AND run_name LIKE '%-s1'"); do
    for ck in "$partabs/runs/$run"/latest-*.ckpt; do
      [ -f "$ck" ] && cp "$ck" "$results/checkpoints/$name/$run.ckpt"
    done
  done
  exported=$completed
  echo "study_part: [$(date -u +%H:%M)] $completed evaluated runs exported to $partfile; commit $results/"
}
status=0
(cd "$wt" && exec "$bin" sweep "$config" --out "$sweep_out" --jobs "${STUDY_JOBS:-2}" --tasks "$todo" \
    --deadline "$deadline" --throughput "$throughput") &
sweep_pid=$!
trap 'kill -TERM "$sweep_pid" 2>/dev/null' TERM INT HUP
while kill -0 "$sweep_pid" 2>/dev/null; do
  sleep 30
  export_part
done
wait "$sweep_pid" || status=$?
# A training that ended after the deadline leaves its eval undone in a tag built before the sweep
# always started evals: those tasks' evals now (no deadline; their trains are complete).
stranded=""
if [ "$status" -eq 0 ]; then
  stranded=$(sqlite3 "file:$partabs/sweep.sqlite?mode=ro" "
    SELECT t.task FROM sweep_runs t JOIN sweeps w ON w.sweep_id = t.sweep_id WHERE w.name = '$name'
      AND EXISTS (SELECT 1 FROM runs r WHERE r.run_name = t.run_name AND r.command = 'train' AND r.status = 'completed')
      AND NOT EXISTS (SELECT 1 FROM runs r WHERE r.run_name = t.run_name AND r.command = 'eval' AND r.status = 'completed');" 2>/dev/null |
    paste -sd, -)
fi
if [ -n "$stranded" ]; then
  echo "study_part: tasks $stranded trained past the deadline; running their evals"
  (cd "$wt" && exec "$bin" sweep "$config" --out "$sweep_out" --jobs "${STUDY_JOBS:-2}" --tasks "$stranded") &
  sweep_pid=$!
  wait "$sweep_pid" || status=$?
fi
export_part
[ "$exported" -gt 0 ] || echo "study_part: no run of this part completed; nothing to commit"
exit "$status"
}
