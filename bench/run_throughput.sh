#!/usr/bin/env bash
# Throughput of `sphase bench` on the performance cases, 1 and 2 threads: one line each with
# N, dimension, threads, fluid particle-steps/s and pair interactions/s.
set -euo pipefail
cd "$(dirname "$0")/.."
make -s build >/dev/null
S=build/release/apps/sphase/sphase
for threads in 1 2; do
  $S bench rayleigh_taylor --steps 400 --threads $threads
  $S bench rayleigh_taylor --set particles.resolution=120 --steps 200 --threads $threads
  $S bench dam_break_3d --steps 20 --threads $threads
  $S bench dam_break_3d --set particles.density=summation --steps 20 --threads $threads
done
