#!/usr/bin/env bash
# Throughput of two sphase binaries side by side (`sphase bench`), alternating runs so that
# both see the same machine: fluid particle-steps/s, best and median of REPEATS runs, per case
# and thread count, and the peak memory of each run (the machine should be otherwise idle:
# check with `uptime` / `top` first; set LOAD=1 to add one CPU-bound process throughout).
#   bench/compare_throughput.sh OLD_BINARY NEW_BINARY [REPEATS]
set -euo pipefail
old=$1; new=$2; repeats=${3:-3}
cd "$(dirname "$0")/.."
load_pid=""
if [ "${LOAD:-0}" = 1 ]; then
  ( while :; do :; done ) &
  load_pid=$!
  trap 'kill $load_pid 2>/dev/null' EXIT
fi
runs=(
  "rayleigh_taylor --steps 400"
  "rayleigh_taylor --set particles.resolution=120 --steps 200"
  "dam_break_3d --steps 20"
  "dam_break_3d --set particles.density=summation --steps 20"
)
one() {  # binary, threads, args...: prints "particle_steps_per_s max_rss_kB"
  local bin=$1 t=$2; shift 2
  local out
  out=$( { /usr/bin/time -f "rss_kB=%M" "$bin" bench "$@" --threads "$t"; } 2>&1 )
  echo "$(echo "$out" | sed -n 's/.*fluid_particle_steps_per_s=\([0-9.e+]*\).*/\1/p') $(echo "$out" | sed -n 's/.*rss_kB=\([0-9]*\).*/\1/p') $(echo "$out" | sed -n 's/.*N_fluid=\([0-9]*\).*/\1/p')"
}
stats() { sort -g | awk '{a[NR]=$1} END {printf "best %.4g M  median %.4g M", a[NR]/1e6, a[int((NR+1)/2)]/1e6}'; }
printf "%-62s %-8s %-36s %-36s %s\n" "case" "threads" "old" "new" "new/old (best)"
for t in 1 2; do
  for r in "${runs[@]}"; do
    : > /tmp/cmp_old.$$; : > /tmp/cmp_new.$$
    for k in $(seq "$repeats"); do
      # shellcheck disable=SC2086
      one "$old" "$t" $r >> /tmp/cmp_old.$$
      # shellcheck disable=SC2086
      one "$new" "$t" $r >> /tmp/cmp_new.$$
    done
    bo=$(cut -d' ' -f1 /tmp/cmp_old.$$ | sort -g | tail -1); bn=$(cut -d' ' -f1 /tmp/cmp_new.$$ | sort -g | tail -1)
    mo=$(cut -d' ' -f2 /tmp/cmp_old.$$ | sort -g | tail -1); mn=$(cut -d' ' -f2 /tmp/cmp_new.$$ | sort -g | tail -1)
    n=$(cut -d' ' -f3 /tmp/cmp_new.$$ | head -1)
    printf "%-62s %-8s %-36s %-36s %.3f  (peak RSS old %d kB, new %d kB, N_fluid %d)\n" "$r" "$t" \
      "$(cut -d' ' -f1 /tmp/cmp_old.$$ | stats)" "$(cut -d' ' -f1 /tmp/cmp_new.$$ | stats)" \
      "$(awk -v a="$bn" -v b="$bo" 'BEGIN {print a / b}')" "$mo" "$mn" "$n"
  done
done
rm -f /tmp/cmp_old.$$ /tmp/cmp_new.$$
