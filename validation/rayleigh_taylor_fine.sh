#!/usr/bin/env bash
# The paper's Rayleigh-Taylor case at 120x240 to t = 5 (the coarse 60x120 run is a CTest
# validation). Prints the validation lines, the wall time, and writes the plot.
set -euo pipefail
cd "$(dirname "$0")/.."
make -s build >/dev/null
out=${1:-output/validate/rayleigh_taylor_120x240}
start=$(date +%s)
status=0
build/release/apps/sphase/sphase validate rayleigh_taylor --set particles.resolution=120 --output "$out" || status=$?
echo "rayleigh_taylor 120x240 wall time: $(( $(date +%s) - start )) s on $(nproc) cores"
exit $status
