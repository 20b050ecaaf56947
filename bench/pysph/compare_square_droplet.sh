#!/usr/bin/env bash
# Square-to-circle droplet, 80 x 80 particles, t = 1: spurious currents (max |u| at t = 1) and
# throughput (fluid particle-steps/s) of PySPH's own Morris-CSF example
# (pysph/examples/surface_tension/square_droplet.py, Debian python3-pysph, --scheme morris,
# Cython backend, --openmp) and of sphase (cases/square_droplet.toml with the example's
# kinematic viscosity nu = 0.2 and end time 1), side by side in one command.
#
# Usage:  bench/pysph/compare_square_droplet.sh
# Environment:
#   OMP_NUM_THREADS   threads of both codes (default 1)
#   SPHASE            the sphase binary (default build/release/apps/sphase/sphase)
#   PYTHON            interpreter with pysph (default /usr/bin/python3)
#   PYSPH_CACHE_HOME  HOME for PySPH's compiled modules (default ~/.cache/sphase-pysph)
#   KEEP_OUTPUT=1     keep the temporary output folders
#
# The set-ups differ where each code has its own method: PySPH's example uses the quintic spline
# with h = 1.3 dx, the transport-velocity integrator (PEC), p = c0^2 rho0 (rho/rho0 - 1) and a
# fixed dt = 1.49e-4; sphase the Wendland C2 with h = 1.5 dx, Hu & Adams number-density
# summation, Tait (gamma = 7, background pressure 10), velocity Verlet with the adaptive step.
# Both: dx = 0.0125, sigma = 1, rho = 1, c0 = 20, nu = 0.2, periodic unit box, the same square.
# PySPH's wall_s is its own "Run took" (the time-step loop with the first and last dumps);
# sphase's the time-step loop of `sphase run` (no .vtp output). On a machine shared with other
# work the wall times mislead; cpu_s is the CPU time of the stepping: PySPH's timed run less its
# warm-up run (2 steps, the same start-up and setup), sphase's run less a run of 1 step (both
# user + system). Throughput is given per wall second and per CPU second.
#
# Prints two lines:
#   pysph  square_droplet N_fluid=<n> steps=<s> wall_s=<t> cpu_s=<c> fluid_particle_steps_per_s=<v> (per cpu s <w>) max_speed_t1=<u> threads=<k>
#   sphase square_droplet ... the same fields
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
PY="${PYTHON:-/usr/bin/python3}"
SPHASE="${SPHASE:-$ROOT/build/release/apps/sphase/sphase}"
EXAMPLE="$("$PY" -c 'import pysph.examples.surface_tension.square_droplet as m; print(m.__file__)')"
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
CACHE_HOME="${PYSPH_CACHE_HOME:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/sphase-pysph}"
mkdir -p "$CACHE_HOME"
WORK="$(mktemp -d -t sphase-droplet.XXXXXX)"
cleanup() { if [ "${KEEP_OUTPUT:-0}" != 1 ]; then rm -rf "$WORK"; else echo "output kept in $WORK" >&2; fi; }
trap cleanup EXIT

run_pysph() {  # $1 = output dir, rest = extra args
    local out="$1"; shift
    mkdir -p "$out"
    ( cd "$WORK" && HOME="$CACHE_HOME" /usr/bin/time -f "%U %S" -o "$out.cpu" "$PY" "$EXAMPLE" --openmp -q --scheme morris \
        -d "$out" --logfile "$out/run.log" "$@" ) >"$out.stdout" 2>&1 || {
        echo "PySPH run failed; last output:" >&2; tail -n 40 "$out.stdout" >&2; exit 1; }
}

echo "[pysph] warm-up/compile run (cache: $CACHE_HOME) ..." >&2
run_pysph "$WORK/warmup" --max-steps 2 --tf 1
echo "[pysph] timed run to t = 1, OMP_NUM_THREADS=$OMP_NUM_THREADS ..." >&2
run_pysph "$WORK/pysph" --tf 1 --pfreq 100000000
LAST="$("$PY" "$ROOT/bench/pysph/last_output.py" "$WORK/pysph")"
"$PY" - "$WORK/pysph" "$LAST" "$OMP_NUM_THREADS" "$WORK/warmup" <<'PYEOF'
import os, re, sys
import numpy as np
from pysph.solver.utils import load
out, last, threads, warm = sys.argv[1:5]
cpu = lambda p: sum(float(x) for x in open(p + ".cpu").read().split()[-2:])
log = open(os.path.join(out, "run.log")).read()
wall = float(re.findall(r"Run took: ([0-9.eE+-]+) secs", log)[-1])
d = load(last)
t = float(d["solver_data"]["t"])
steps = int(d["solver_data"]["count"])
f = d["arrays"]["fluid"]
speed = np.sqrt(f.u**2 + f.v**2)
n = f.get_number_of_particles()
cpu_s = cpu(out) - cpu(warm)
print("pysph  square_droplet N_fluid=%d steps=%d wall_s=%.2f cpu_s=%.2f fluid_particle_steps_per_s=%.0f (per cpu s %.0f) "
      "max_speed_t1=%.5g threads=%s (t=%.6g)" % (n, steps, wall, cpu_s, n * steps / wall, n * steps / cpu_s, speed.max(), threads, t))
PYEOF

echo "[sphase] run to t = 1 ..." >&2
run_sphase() {  # $1 = output dir, rest = extra --set
    local out="$1"; shift
    /usr/bin/time -f "%U %S" -o "$out.cpu" "$SPHASE" run square_droplet --quiet --output "$out" --set output.vtk=false \
        --set 'phase[0].kinematic_viscosity=0.2' --set 'phase[1].kinematic_viscosity=0.2' "$@" >"$out.stdout" 2>&1 || {
        echo "sphase run failed:" >&2; tail -n 20 "$out.stdout" >&2; exit 1; }
}
run_sphase "$WORK/sphase0" --set time.max_steps=1
run_sphase "$WORK/sphase" --set time.end=1
"$PY" - "$WORK/sphase" "$WORK/sphase.stdout" "$OMP_NUM_THREADS" "$WORK/sphase0" <<'PYEOF'
import csv, re, sys
out, log, threads, zero = sys.argv[1:5]
cpu = lambda p: sum(float(x) for x in open(p + ".cpu").read().split()[-2:])
rows = list(csv.DictReader(open(out + "/diagnostics.csv")))
m = re.search(r"finished at t=\S+ after (\d+) steps in ([0-9.]+) s: (\d+) fluid", open(log).read())
steps, wall, n = int(m.group(1)), float(m.group(2)), int(m.group(3))
cpu_s = cpu(out) - cpu(zero)
print("sphase square_droplet N_fluid=%d steps=%d wall_s=%.2f cpu_s=%.2f fluid_particle_steps_per_s=%.0f (per cpu s %.0f) "
      "max_speed_t1=%.5g threads=%s (t=%s)" % (n, steps, wall, cpu_s, n * steps / wall, n * steps / cpu_s,
                                              float(rows[-1]["max_speed"]), threads, rows[-1]["time"]))
PYEOF
