#!/usr/bin/env bash
# The validations of interfaces in motion, at full resolution, with their plots into
# docs/validation/ (docs/validation.md; 2 threads each, about 35 min in all on 2 cores):
#  - the small-amplitude Rayleigh-Taylor growth against exact linear theory at 60, 120 and 240
#    per wavelength with the case's difference pressure term, and at 60 and 120 with the paper's
#    eq. (15) (240: 115,200 particles, about 5 min);
#  - the oscillating drop at 80 x 80 and 160 x 160, and at 160 with the difference form;
#  - Hysing's test case 2 at 1/40 with eq. (15), the density-weighted term (the case) and the
#    difference form, and the case at 1/80 (about 15 min);
#  - the paper's Rayleigh-Taylor case with the difference form at 120 x 240.
# Every run prints its validation lines; a miss does not stop the others (exit status 1 at the end).
source "$(dirname "$0")/_preamble.sh" "$@"
v() { local tag=$1; shift; $S validate "$@" --overwrite --threads 2 --output "$out/$tag" || status=$?; }
eq15=(--set particles.pressure_term=hu_adams2006 --set particles.shifting=none)
diff=(--set particles.pressure_term=difference --set particles.shifting=fickian)
for n in 60 120 240; do v rt_growth_$n rayleigh_taylor_growth --set particles.resolution=$n; done
for n in 60 120; do v rt_growth_${n}_eq15 rayleigh_taylor_growth --set particles.resolution=$n "${eq15[@]}"; done
cp "$out/rt_growth_120/timeseries.png" docs/validation/rayleigh_taylor_growth.png || status=$?
v drop_80 oscillating_drop --set particles.resolution=80
v drop_160 oscillating_drop
v drop_160_difference oscillating_drop "${diff[@]}"
cp "$out/drop_160/timeseries.png" docs/validation/oscillating_drop_160.png || status=$?
v hysing_case2_40 hysing_case2
v hysing_case2_40_eq15 hysing_case2 --set particles.pressure_term=hu_adams2006
v hysing_case2_40_difference hysing_case2 --set particles.pressure_term=difference
v hysing_case2_80 hysing_case2 --set particles.resolution=80
$PY validation/plots/hysing_case2.py --out docs/validation/hysing_case2_40.png "eq. (15) (the paper's)=$out/hysing_case2_40_eq15" \
  "density-weighted (the case)=$out/hysing_case2_40" "difference + shifting=$out/hysing_case2_40_difference" || status=$?
$PY validation/plots/hysing_case2.py --out docs/validation/hysing_case2_convergence.png "1/40=$out/hysing_case2_40" \
  "1/80=$out/hysing_case2_80" || status=$?
v rayleigh_taylor_120_difference rayleigh_taylor --set particles.resolution=120 "${diff[@]}"
cp "$out/rayleigh_taylor_120_difference/rayleigh_taylor.png" docs/validation/rayleigh_taylor_120x240_difference.png || status=$?
exit $status
