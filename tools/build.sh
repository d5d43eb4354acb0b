#!/usr/bin/env bash
# Installs the dependencies (idempotent) and builds Starling into build/ (Release).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" 2>&1 | tee -a build.log | grep -E "error|warning|Linking CXX executable" || true
[ "${PIPESTATUS[0]}" -eq 0 ] || { echo "build failed (see build.log)"; exit 1; }
