#!/usr/bin/env bash
# The study's report from what is committed: every part of each study grid (results/study/<sweep>/
# part-*.sqlite, written by tools/study_part.sh) merged into one store per grid (merged.sqlite, not
# committed), then `starling report` on it into results/study/<sweep>/report/. The merged store is
# rebuilt from the parts every time (the parts are the record), so running it again after a new part
# is committed gives the report of everything so far.
# Usage: tools/study_report.sh [path/to/starling]   (default build/src/starling, this checkout's build)
# Environment: STUDY_RESULTS (default results/study; results/dose for the dose/defence grid of issue 20).
set -euo pipefail
cd "$(dirname "$0")/.."
usage="usage: tools/study_report.sh [path/to/starling]"
case ${1:-} in -h|--help) echo "$usage"; exit 0 ;; esac
[ $# -le 1 ] || { echo "study_report: one argument at most, the starling binary; $usage" >&2; exit 2; }
bin=${1:-build/src/starling}
[ -x "$bin" ] || { echo "study_report: $bin is not built; run tools/build.sh first" >&2; exit 2; }
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
results=${STUDY_RESULTS:-results/study}
shopt -s nullglob
grids=()
for dir in "$results"/*/; do
  parts=("$dir"part-*.sqlite)
  [ ${#parts[@]} -gt 0 ] || continue
  name=$(basename "$dir")
  grids+=("$name")
  dir=${dir%/}
  merged="$dir/merged.sqlite"
  rm -f "$merged"
  "$bin" merge "$merged" "${parts[@]}"
  "$bin" report --db "$merged" --out "$dir/report"
done
[ ${#grids[@]} -gt 0 ] || { echo "study_report: no committed parts under $results/*/part-*.sqlite yet" >&2; exit 2; }
echo "study_report: reports of ${grids[*]} under $results/<grid>/report/ (merged stores: $results/<grid>/merged.sqlite, not committed)"
