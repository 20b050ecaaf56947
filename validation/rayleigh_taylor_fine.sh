#!/usr/bin/env bash
# The paper's Rayleigh-Taylor case at 60x120 and 120x240 to t = 5 (the coarse run is also a CTest
# validation): the validation lines of each, the wall time of the fine runs, and the tip
# convergence between coarse and fine (validation/rt_tip_convergence.py). The fine case twice:
# with the case's h = 2 dx, and with h/dx grown as dx^(-1/2), h = 2 sqrt(2) dx = 2.83 dx
# (docs/validation.md: only along such a sequence does the error of a fixed h/dx vanish too),
# whose plot is copied into docs/validation/.
source "$(dirname "$0")/_preamble.sh" "$@"
$S validate rayleigh_taylor --overwrite --output "$out/rayleigh_taylor_60x120" || status=$?
for run in "120x240 2.0" "120x240_h_sqrt_dx 2.8284271"; do
  read -r tag ratio <<<"$run"
  start=$(date +%s)
  $S validate rayleigh_taylor --overwrite --set particles.resolution=120 \
    --set particles.smoothing_length_ratio=$ratio --output "$out/rayleigh_taylor_$tag" || status=$?
  echo "rayleigh_taylor $tag wall time: $(( $(date +%s) - start )) s on $(nproc) cores"
  $PY validation/rt_tip_convergence.py "$out/rayleigh_taylor_60x120" 0.016666666666666666 \
    "$out/rayleigh_taylor_$tag" 0.008333333333333333 || status=$?
done
cp "$out/rayleigh_taylor_120x240_h_sqrt_dx/rayleigh_taylor.png" docs/validation/rayleigh_taylor_120x240_h_sqrt_dx.png || status=$?
exit $status
