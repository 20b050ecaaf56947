#!/usr/bin/env bash
# Square-to-circle droplet (surface tension, Laplace law) at 80 x 80: CSF at density ratio 1 and
# 1000 and the capillary-stress model at ratio 1 (all three are also CTest validations): the
# validation lines, and the plots copied into docs/validation/.
source "$(dirname "$0")/_preamble.sh" "$@"
for name in square_droplet square_droplet_ratio1000 square_droplet_capillary_stress; do
  $S validate $name --overwrite --output "$out/$name" || status=$?
  cp "$out/$name/square_droplet.png" "docs/validation/$name.png" || status=$?
done
exit $status
