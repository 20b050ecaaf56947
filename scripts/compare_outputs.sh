#!/usr/bin/env bash
# Runs every built-in case for a few steps with two sphase binaries and compares their output
# files byte for byte (snapshots, walls, diagnostics): the check that a change which keeps the
# arithmetic order keeps the results to the last bit.
#   scripts/compare_outputs.sh OLD_BINARY NEW_BINARY [STEPS] [THREADS]
set -euo pipefail
old=$1; new=$2; steps=${3:-30}; threads=${4:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$(dirname "$0")/.."
status=0
for f in cases/*.toml; do
  c=$(basename "$f" .toml)
  for which in old new; do
    bin=$old; [ $which = new ] && bin=$new
    "$bin" run "$c" --quiet --threads "$threads" --output "$work/$which/$c" \
      --set time.max_steps="$steps" --set output.interval=1e-4 >/dev/null 2>"$work/$which.$c.err" || true
  done
  differ=""
  for o in "$work"/old/"$c"/*.vtp "$work"/old/"$c"/diagnostics.csv; do
    [ -e "$o" ] || continue
    cmp -s "$o" "$work/new/$c/$(basename "$o")" || differ="$differ $(basename "$o")"
  done
  n=$(ls "$work"/old/"$c"/*.vtp 2>/dev/null | wc -l)
  if [ -z "$differ" ] && [ "$n" -gt 0 ]; then echo "identical  $c ($n .vtp files + diagnostics.csv, $steps steps, $threads threads)"
  else echo "DIFFERENT  $c:$differ"; status=1; fi
done
exit $status
