#!/usr/bin/env bash
# Heat transfer validations at full resolution, plots into docs/validation/:
#   the slabs (25, 50, 100 particles across), the vertical slot with and without particle
#   shifting, the heated cavity at 60x60 (the paper's 3,600 particles) and 120x120, with the
#   Boussinesq and the non-Boussinesq term (120x120 with steady windows of 0.05 L^2/a, the
#   case's 0.2 at 60x60). Prints the validation lines; about 20 min on 2 threads.
source "$(dirname "$0")/_preamble.sh" "$@"
run() {  # validation, tag, plot file in its output folder, then --set arguments
  local name=$1 tag=$2 png=$3; shift 3
  $S validate "$name" --overwrite --output "$out/$tag" "$@" || status=$?
  cp "$out/$tag/$png" "docs/validation/$tag.png" || status=$?
}
run heat_slab heat_slab profile.png
run heat_slab_inhomogeneous heat_slab_inhomogeneous profile.png
run vertical_slot vertical_slot profile.png
run vertical_slot vertical_slot_no_shifting profile.png --set particles.shifting=none
run heated_cavity heated_cavity_60x60 heated_cavity.png
run heated_cavity heated_cavity_120x120 heated_cavity.png --set particles.resolution=120 --set time.steady_window=0.05
run heated_cavity_non_boussinesq heated_cavity_non_boussinesq_60x60 heated_cavity.png
run heated_cavity_non_boussinesq heated_cavity_non_boussinesq_120x120 heated_cavity.png --set particles.resolution=120 --set time.steady_window=0.05
exit $status
