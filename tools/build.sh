#!/usr/bin/env bash
# Installs the dependencies (idempotent) and builds Starling into build/ (Release).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" > build.log 2>&1 || { cat build.log; exit 1; }
# The full compiler output goes to build.log; the terminal shows errors, warnings and links.
if ! cmake --build build -j"$(nproc)" >> build.log 2>&1; then
  grep -E "error|Error" build.log | head -n 40
  echo "build failed (full output in build.log)"
  exit 1
fi
grep -E "warning|Linking CXX executable" build.log || true
