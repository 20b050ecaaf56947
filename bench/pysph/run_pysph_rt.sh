#!/usr/bin/env bash
# PySPH baseline: throughput of PySPH's own Rayleigh-Taylor example
# (pysph/examples/rayleigh_taylor.py, TVF scheme, 50x100 = 5000 fluid
# particles, fixed dt) with --openmp, in fluid particle-steps per second.
#
# Usage:  bench/pysph/run_pysph_rt.sh [TF]
#   TF                  simulated end time of the timed run (default 0.3,
#                       ~10100 steps; ~2 min at 2 threads on a 2-core box)
# Environment:
#   OMP_NUM_THREADS     OpenMP threads (default 2)
#   PYTHON              interpreter with pysph (default /usr/bin/python3)
#   PYSPH_EXAMPLE       path of the example (default: Debian's python3-pysph)
#   PYSPH_CACHE_HOME    used as HOME for PySPH, which keeps its compiled
#                       Cython modules in $HOME/.pysph (default
#                       ${XDG_CACHE_HOME:-$HOME/.cache}/sphase-pysph)
#   KEEP_OUTPUT=1       keep the temporary output directories
#
# Two runs are made: a warm-up run (--max-steps 2) that compiles the generated
# Cython/C++ (or finds it in the cache), and the timed run, which reuses the
# build.  wall_s is PySPH's own "Run took: X secs" from the timed run's .log:
# the wall time of Solver.solve() (initial acceleration + time-step loop + the
# initial and final output dumps), excluding setup/compilation.  steps is the
# solver's iteration count stored in the final output (.npz, or .hdf5 when h5py
# is installed; bench/pysph/last_output.py finds it), N_fluid the sizes
# of the fluid1 + fluid2 arrays in that file.
#
# The timing is only meaningful on an otherwise idle machine (with OpenMP a
# thread that loses its core stalls the others at every barrier: a busy box
# gave 3-10x lower numbers).  The script therefore compares the machine-wide busy
# CPU time (/proc/stat) during the timed run with the run's own user+sys time
# and prints, on stderr, how much CPU other processes took, with a WARNING if
# that exceeds 5% of the run's wall time.
#
# Prints one line:
#   pysph rayleigh_taylor N_fluid=<n> steps=<s> wall_s=<t> fluid_particle_steps_per_s=<v> threads=<k>
set -euo pipefail

TF="${1:-0.3}"
PY="${PYTHON:-/usr/bin/python3}"
EXAMPLE="${PYSPH_EXAMPLE:-$("$PY" -c 'import pysph.examples.rayleigh_taylor as m; print(m.__file__)')}"
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-2}"

CACHE_HOME="${PYSPH_CACHE_HOME:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/sphase-pysph}"
if ! mkdir -p "$CACHE_HOME" 2>/dev/null || [ ! -w "$CACHE_HOME" ]; then
    CACHE_HOME="$(mktemp -d -t sphase-pysph-home.XXXXXX)"
fi

WORK="$(mktemp -d -t sphase-pysph-rt.XXXXXX)"
cleanup() { if [ "${KEEP_OUTPUT:-0}" != 1 ]; then rm -rf "$WORK"; else echo "output kept in $WORK" >&2; fi; }
trap cleanup EXIT

run_example() {  # $1 = output dir, rest = extra args
    local out="$1"; shift
    ( cd "$WORK" && HOME="$CACHE_HOME" /usr/bin/time -f "%U %S" -o "$out.cpu" \
        "$PY" "$EXAMPLE" --openmp -q \
        -d "$out" --logfile "$out/rt.log" "$@" ) >"$out.stdout" 2>&1 || {
        echo "PySPH run failed; last output:" >&2; tail -n 40 "$out.stdout" >&2; exit 1; }
}

mkdir -p "$WORK/warmup" "$WORK/timed"
echo "[pysph] warm-up/compile run (cache: $CACHE_HOME) ..." >&2
run_example "$WORK/warmup" --max-steps 2 --tf 1
echo "[pysph] timed run: --tf $TF, OMP_NUM_THREADS=$OMP_NUM_THREADS ..." >&2
head -n1 /proc/stat >"$WORK/stat.before"
# pfreq large: only the initial and the final dumps are written
run_example "$WORK/timed" --tf "$TF" --pfreq 100000000
head -n1 /proc/stat >"$WORK/stat.after"

LAST="$("$PY" "$(dirname "$0")/last_output.py" "$WORK/timed")"
"$PY" - "$WORK/timed" "$OMP_NUM_THREADS" "$WORK" "$(getconf CLK_TCK)" "$LAST" <<'EOF'
import os, re, sys
from pysph.solver.utils import load
out, threads = sys.argv[1], sys.argv[2]
log = open(os.path.join(out, "rt.log")).read()
if "Compiling code" in log:
    sys.exit("timed run recompiled; cache not reused")
m = re.findall(r"Run took: ([0-9.eE+-]+) secs", log)
if not m:
    sys.exit("no 'Run took' line in the PySPH log")
wall = float(m[-1])
d = load(sys.argv[5])  # .npz, or .hdf5 where h5py is installed
steps = int(d["solver_data"]["count"])
nfluid = sum(d["arrays"][n].get_number_of_particles() for n in ("fluid1", "fluid2"))
# CPU time used by other processes (and VM steal) while the timed run ran:
# machine-wide busy time from /proc/stat minus the run's own user+sys time.
work, tck = sys.argv[3], float(sys.argv[4])
busy = lambda f: (lambda v: (sum(v[:3]) + sum(v[5:8])) / tck)(
    [int(x) for x in open(os.path.join(work, f)).read().split()[1:9]])
own = sum(float(x) for x in open(out + ".cpu").read().split()[-2:])
other = busy("stat.after") - busy("stat.before") - own
print("[pysph] run CPU %.1f s; other processes/steal %.1f CPU-s during the run%s"
      % (own, other, "  <-- WARNING: machine was not idle, timing unreliable"
         if other > 0.05 * wall else ""), file=sys.stderr)
print("pysph rayleigh_taylor N_fluid=%d steps=%d wall_s=%.2f "
      "fluid_particle_steps_per_s=%.0f threads=%s"
      % (nfluid, steps, wall, nfluid * steps / wall, threads))
EOF
