#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the main job: set up, build, then the reduced study
# (configs/reduced.ini): the study's intersection, victims IPPO-local and CoPO, all four target
# actions, 3 seeds, 24 runs of 32 iterations two at a time (about 25 minutes on 2 cores), each final
# checkpoint evaluated; then the report (tables with intervals, plots, one HTML page). Resumable:
# run it again after a stop and it continues where it was.
# The whole script is one compound command, read before any of it runs: a checkout updated while
# it runs (git pull, a new commit) cannot change what the running script does next.
{
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
build/src/starling sweep configs/reduced.ini
build/src/starling report --db results/sweeps/reduced/sweep.sqlite --out results/sweeps/reduced/report
echo
echo "The report: results/sweeps/reduced/report/report.md (tables), report.html (everything, with plots),"
echo "*.csv (every table), *.png and *.svg (learning curves). The records: results/sweeps/reduced/sweep.sqlite"
echo "(docs/results-schema.md); every run's state: build/src/starling sweep configs/reduced.ini --status"
exit
}
