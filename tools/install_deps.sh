#!/usr/bin/env bash
# Installs Starling's build and run dependencies from Debian 12's own packages. Idempotent:
# packages already present are skipped, so running it twice costs one dpkg query.
set -euo pipefail
packages=(cmake g++ make git sqlite3 sumo sumo-tools libtorch-dev libopenblas0-pthread libeigen3-dev
          libboost-program-options-dev libgtest-dev libbenchmark-dev libsqlite3-dev zlib1g-dev
          pybind11-dev python3-dev python3-numpy python3-pytest xvfb xauth ffmpeg gnuplot-nox python3-scipy
          slurm-wlm munge chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"
