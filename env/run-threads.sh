#!/usr/bin/env bash
# The OpenMP threads of one simulation run that make starts: OMP_NUM_THREADS when it is set, else
# the machine's cores shared among make's jobs (make -jN: cores / N, at least one; make -j without
# a number: one; without -j: every core). Runs that each take every core wait for each other at
# every parallel region: two of fig 10's paper-quality continuation runs side by side on two cores
# took 31 s with two threads each and 19 s with one (docs/targets.md).
set -eu
if [ -n "${OMP_NUM_THREADS:-}" ]; then echo "$OMP_NUM_THREADS"; exit 0; fi
n=$(nproc)
flags=" ${MAKEFLAGS:-} "
if [[ $flags =~ [[:space:]]-j([0-9]*)[[:space:]] ]]; then
  j=${BASH_REMATCH[1]:-0}
  if [ "$j" -gt 0 ] && [ "$n" -gt "$j" ]; then echo $((n / j)); else echo 1; fi
else
  echo "$n"
fi
