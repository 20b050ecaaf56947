#!/usr/bin/env bash
# The paper's air bubble in water (Fig. 3): Re = 1000, Eo = 200, density ratio 1000, at the
# paper's 120 x 200 particles, at half that and at twice that (240 x 400), plots into
# docs/validation/. Prints the validation lines; about 10 min on 2 threads for the first two and
# about 50 min for 240 x 400 (RES="60 120" leaves it out).
source "$(dirname "$0")/_preamble.sh" "$@"
for n in ${RES:-60 120 240}; do
  tag=rising_bubble_paper_$n
  $S validate rising_bubble_paper --overwrite --output "$out/$tag" --set particles.resolution=$n || status=$?
  cp "$out/$tag/rising_bubble_paper.png" "docs/validation/$tag.png" || status=$?
done
# The outlines against Sussman et al. (1994) at t = 2.8, 4.0, 4.8, 6.0 (targets at 120 x 200
# and finer: mean distance below 2 spacings up to t = 4, the top within 2 %).
runs=()
for n in ${RES:-60 120 240}; do runs+=("${n}x$((n * 5 / 3))=$out/rising_bubble_paper_$n"); done
$PY validation/plots/sussman_outlines.py --plot docs/validation/rising_bubble_paper_sussman.png "${runs[@]}" || status=$?
exit $status
