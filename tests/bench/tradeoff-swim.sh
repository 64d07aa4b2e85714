#!/usr/bin/env bash
# The swimming disk's net displacement per cycle against the integrator, its accuracy knobs and the
# drive, with the cost of each (wall time, integrator steps, mobility products), on the small scene
# tests/scenes/swim_small.cfg (n_B = 16, two cycles of 2 x 30 alpha steps), or on the scene and
# quality given as arguments (e.g. figures/fig-10/scene.cfg --quality draft: fig 10's disk at n_B = 24).
# Writes a TSV to stdout.
#   usage: tests/bench/tradeoff-swim.sh [SCENE.cfg [snapdisk run options...]]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${SD_BIN:-bin/snapdisk}
scene=${1:-tests/scenes/swim_small.cfg}
shift $(( $# > 0 ? 1 : 0 ))
extra=("$@")
# a configuration that has not finished after this many seconds is reported as such
limit=${SD_TRADEOFF_LIMIT:-600}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '# config\tdz_com_per_cycle[R]\tdz_com_cycle1[R]\twall_s\tintegrator_steps\tmobility_products\n'
run() {
  local name=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  local rc=0
  timeout "$limit" "$bin" run "$scene" -o "$tmp/o.h5" --quiet --threads 1 ${extra[@]+"${extra[@]}"} "$@" || rc=$?
  t1=$(date +%s.%N)
  if [ "$rc" -eq 124 ]; then
    printf '%s\tnot finished in %s s\t\t%s\t\t\n' "$name" "$limit" "$limit"
    return 0
  fi
  [ "$rc" -eq 0 ] || { echo "tradeoff-swim: $name failed (exit $rc)" >&2; exit 1; }
  "$bin" results "$tmp/o.h5" | awk -F'\t' -v n="$name" -v w="$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')" \
    '{v[$1]=$2} END {printf "%s\t%s\t%s\t%.2f\t%s\t%s\n", n, v["dz_com_per_cycle"], v["dz_com_cycle1"], w, v["integrator_steps"], v["mobility_products"]}'
  rm -f "$tmp/o.h5"
}
# the continuation protocol: the snap point is a reading, the numerics converge
run continuation_instability --set swim.integrator=continuation --set swim.release=instability
run continuation_steps100 --set swim.integrator=continuation --set swim.release=instability --set swim.steps=100
run continuation_bdf1e-8 --set swim.integrator=continuation --set swim.release=instability --set swim.snap_tol=1e-8
run continuation_seed1e-4 --set swim.integrator=continuation --set swim.release=instability --set swim.seed_amp=1e-4
run continuation_release_max --set swim.integrator=continuation --set swim.release=max
# the quasi-static protocol with kicks (the paper's reading) and the dynamical integrators
run quasistatic --set swim.integrator=quasistatic
run quasistatic_snap_arrive --set swim.integrator=quasistatic --set swim.snap=arrive
run quasistatic_snap_tolerance --set swim.integrator=quasistatic --set swim.snap=tolerance
run quasistatic_rkf45tol1e-9 --set swim.integrator=quasistatic --set swim.rk_tol=1e-9
run rkf45_ftol1e-4 --set swim.integrator=rkf45 --set swim.force_tol=1e-4
run rkf45_ftol1e-5 --set swim.integrator=rkf45 --set swim.force_tol=1e-5
run rkf45_ftol1e-6 --set swim.integrator=rkf45 --set swim.force_tol=1e-6
run euler_dt0.01_ftol1e-4 --set swim.integrator=euler --set swim.dt=0.01 --set swim.force_tol=1e-4
run euler_dt0.005_ftol1e-4 --set swim.integrator=euler --set swim.dt=0.005 --set swim.force_tol=1e-4
run euler_dt0.01_ftol1e-5 --set swim.integrator=euler --set swim.dt=0.01 --set swim.force_tol=1e-5
run driven_Tsw3000 --set swim.T_sw=3000
run driven_Tsw10000 --set swim.T_sw=10000
[ ${#extra[@]} -gt 0 ] || run driven_Tsw30000 --set swim.T_sw=30000
