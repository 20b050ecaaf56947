#!/usr/bin/env bash
# Default thread count on a shared machine: `sphase run` with its default threads against
# --threads 1 and --threads 2, on the idle machine and beside one CPU-bound process, runs
# alternated so that all see the same machine (check that it is otherwise idle with `uptime`
# / `top` first). Prints fluid particle-steps/s (best and median of REPEATS) and the thread
# count the default chose.
#   bench/shared_machine.sh SPHASE [REPEATS] [CASE ARGS...]
set -euo pipefail
bin=$1; repeats=${2:-3}; shift 2 || true
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(rayleigh_taylor --set time.max_steps=1500)
work=$(mktemp -d)
trap 'rm -rf "$work"; [ -n "${load_pid:-}" ] && kill "$load_pid" 2>/dev/null || true' EXIT
one() {  # threads option ("" = default): prints "particle_steps_per_s threads_used"
  local out
  # shellcheck disable=SC2086
  out=$("$bin" run "${args[@]}" --set output.vtk=false --quiet --overwrite --output "$work/out" $1 2>&1)
  local used
  used=$(echo "$out" | sed -n 's/.*running on \([0-9]*\) thread.*/\1/p')
  echo "$(echo "$out" | sed -n 's/.* \([0-9.e+]*\) fluid particle-steps\/s.*/\1/p') ${used:-all}"
}
stats() { sort -g | awk '{a[NR]=$1} END {printf "best %.4g M  median %.4g M", a[NR]/1e6, a[int((NR+1)/2)]/1e6}'; }
printf "%-8s %-14s %-34s %s\n" "load" "threads" "fluid particle-steps/s" "threads used by the default"
for load in 0 1; do
  load_pid=""
  if [ "$load" = 1 ]; then ( while :; do :; done ) & load_pid=$!; sleep 1; fi
  : > "$work/d"; : > "$work/t1"; : > "$work/t2"
  for k in $(seq "$repeats"); do
    one "" >> "$work/d"; one "--threads 1" >> "$work/t1"; one "--threads 2" >> "$work/t2"
  done
  [ -n "$load_pid" ] && kill "$load_pid" && wait "$load_pid" 2>/dev/null || true
  for f in d t1 t2; do
    name=$([ $f = d ] && echo default || ([ $f = t1 ] && echo "--threads 1" || echo "--threads 2"))
    printf "%-8s %-14s %-34s %s\n" "$([ "$load" = 1 ] && echo "1 busy" || echo idle)" "$name" \
      "$(cut -d' ' -f1 "$work/$f" | stats)" "$([ $f = d ] && cut -d' ' -f2 "$work/d" | sort | uniq -c | tr '\n' ' ')"
  done
done
