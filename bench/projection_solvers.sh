#!/usr/bin/env bash
# The Poisson solvers of the projection schemes side by side: for each method and size, the
# throughput of `sphase bench` and the Poisson statistics (iterations, residual, seconds per
# solve), on the paper's Rayleigh-Taylor case (2-D, 60x120 to 240x480) and the cube-to-sphere
# droplet (3-D, 20^3 to 40^3). Usage: bench/projection_solvers.sh SPHASE [STEPS] [THREADS]
# (RES_2D and RES_3D replace the lists of resolutions: RES_2D= RES_3D="50 60" for the 3-D
# sizes 50^3 and 60^3 alone).
set -euo pipefail
SPHASE=${1:?usage: $0 SPHASE [STEPS] [THREADS]}
STEPS=${2:-20}
THREADS=${3:-2}
SCHEME=${SCHEME:-isph_gps}
METHODS=${METHODS:-"bicgstab_ilut bicgstab_jacobi gmres_ilut sparse_lu bicgstab_boomeramg"}
RES_2D=${RES_2D-"60 120 240"}
RES_3D=${RES_3D-"20 30 40"}
run() {  # case resolution method
  "$SPHASE" bench "$1" --steps "$STEPS" --threads "$THREADS" --set scheme.name="$SCHEME" \
    --set particles.resolution="$2" --set scheme.pressure_solver.method="$3" 2>/dev/null |
    sed -n 's/^bench //p' | tr '\n' ' '
  echo
}
echo "# uptime: $(uptime)"
for res in $RES_2D; do
  for m in $METHODS; do
    [ "$m" = sparse_lu ] && [ "$res" -gt 120 ] && continue
    echo "rayleigh_taylor res=$res $(run rayleigh_taylor "$res" "$m")"
  done
done
for res in $RES_3D; do
  for m in $METHODS; do
    [ "$m" = sparse_lu ] && [ "$res" -gt 30 ] && continue
    echo "cube_to_sphere res=$res $(run cube_to_sphere "$res" "$m")"
  done
done
