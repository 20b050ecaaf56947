#!/usr/bin/env bash
# Boiling at full resolution, plots into docs/validation/: the Stefan problem of evaporation
# (Welch & Wilson 2000) at the case's dx = 10 µm (CTest) and at 5 µm, with the paper's pushing
# and the mass-conserving model (about 7 min on 2 threads).
source "$(dirname "$0")/_preamble.sh" "$@"
run() {  # validation, tag, then --set arguments
  local name=$1 tag=$2; shift 2
  $S validate "$name" --overwrite --output "$out/$tag" "$@" || status=$?
  cp "$out/$tag/phase_change.png" "docs/validation/$tag.png" || status=$?
}
fine=(--set "domain.max=[6.0e-5, 6.0e-4]" --set "region[0].max=[6.0e-5, 3.0e-4]" --set "region[1].max=[6.0e-5, 1.0e-4]")
run stefan_evaporation stefan_evaporation_10um
run stefan_evaporation stefan_evaporation_10um_mass_conserving --set boiling.model=mass_conserving
run stefan_evaporation stefan_evaporation_5um "${fine[@]}"
run stefan_evaporation stefan_evaporation_5um_mass_conserving "${fine[@]}" --set boiling.model=mass_conserving
exit $status
