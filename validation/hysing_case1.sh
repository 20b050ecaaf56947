#!/usr/bin/env bash
# Hysing et al. (2009) test case 1 at particle spacings 1/40, 1/80 and 1/160, two sequences:
#  - the case's h = 2 dx at every spacing (about 16 min on 2 threads; 1/160: 51,200 particles,
#    43,068 steps, about 14 min);
#  - h/dx growing as dx^(-1/2), h = 1.5, 2.12 and 3 dx (h halves when dx falls by four; about
#    25 min, 1/160 with h = 3 dx 22 min), the sequence along which the SPH discretisation error
#    of a fixed h/dx vanishes as well (docs/validation.md).
# For each, the validation lines of every run, a table of the benchmark quantities with the
# observed order of convergence, and the plots into docs/validation/.
source "$(dirname "$0")/_preamble.sh" "$@"
dirs=()
for n in 40 80 160; do
  tag=hysing_case1_$n
  $S validate hysing_case1 --overwrite --output "$out/$tag" --set particles.resolution=$n || status=$?
  cp "$out/$tag/hysing_case1.png" "docs/validation/$tag.png" || status=$?
  dirs+=("$out/$tag")
done
$PY validation/plots/hysing_case1_convergence.py docs/validation/hysing_case1_convergence.png "${dirs[@]}" || status=$?
dirs=()
for run in "40 1.5" "80 2.1213203" "160 3.0"; do
  read -r n ratio <<<"$run"
  tag=hysing_case1_${n}_h_sqrt_dx
  $S validate hysing_case1 --overwrite --output "$out/$tag" --set particles.resolution=$n \
    --set particles.smoothing_length_ratio=$ratio || status=$?
  dirs+=("$out/$tag")
done
cp "$out/hysing_case1_160_h_sqrt_dx/hysing_case1.png" docs/validation/hysing_case1_160_h3dx.png || status=$?
$PY validation/plots/hysing_case1_convergence.py docs/validation/hysing_case1_convergence_h_sqrt_dx.png "${dirs[@]}" || status=$?
exit $status
