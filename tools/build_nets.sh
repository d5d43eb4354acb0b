#!/usr/bin/env bash
# Rebuilds every sumo_scenarios/<name>/<name>.net.xml from its plain-XML sources.
# All netconvert options live in each scenario's <name>.netccfg (fixed, deterministic);
# this script adds nothing to them except the SUMO_HOME default.
# Usage: tools/build_nets.sh [scenario-dir ...]   (default: every scenario)
set -euo pipefail
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dirs=("$@")
if [ ${#dirs[@]} -eq 0 ]; then
  dirs=("$root"/sumo_scenarios/*/)
fi
for d in "${dirs[@]}"; do
  d="${d%/}"
  name="$(basename "$d")"
  cfg="$d/$name.netccfg"
  if [ ! -f "$cfg" ]; then
    echo "build_nets: $name: missing $cfg" >&2
    exit 1
  fi
  echo "build_nets: $name"
  (cd "$d" && netconvert -c "$name.netccfg" >/dev/null)
done
