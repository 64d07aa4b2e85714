#!/usr/bin/env bash
# One first-passage trajectory of fig-thermal's check: fig 10's disk at the draft mesh, Brownian
# dynamics at the alpha of the largest Kramers-Langer prefactor (the kramers run KL_AT was made
# there), from the flat state until it has passed the saddle (fluid.escape = "saddle").
# Usage: trajectory.sh SET-SEED KL_AT OUT.h5, SET one of
#   h2 h4 h6   hydrodynamic mobility, k_BT = barrier / 2, 4, 6, step mu_u dt = 0.005
#   f4         free-draining mobility, k_BT = barrier / 4, the same step
#   s4 t4      hydrodynamic, barrier / 4, mu_u dt = 0.02 and 0.08 (the step's bias)
# The seed (relax.seed) is SEED; each set has its own range of seeds (1000 apart).
set -euo pipefail
tag=$1 kl=$2 out=$3
set_=${tag%-*} seed=${tag##*-}
case $set_ in
  h2) mob=hydrodynamic n=2 c=0.005 s0=0 ;;
  h4) mob=hydrodynamic n=4 c=0.005 s0=1000 ;;
  h6) mob=hydrodynamic n=6 c=0.005 s0=2000 ;;
  f4) mob=free_draining n=4 c=0.005 s0=3000 ;;
  s4) mob=hydrodynamic n=4 c=0.02 s0=4000 ;;
  t4) mob=hydrodynamic n=4 c=0.08 s0=5000 ;;
  *) echo "figures/fig-thermal/trajectory.sh: unknown set '$set_' in '$tag'" >&2; exit 2 ;;
esac
res=$(./bin/snapdisk results "$kl")
val() { awk -F'\t' -v k="$1" '$1 == k {print $2; f = 1} END {if (!f) exit 1}' <<< "$res" || { echo "figures/fig-thermal/trajectory.sh: no $1 in $kl" >&2; exit 1; }; }
a=$(h5dump -m %.17g -a /fluid.alpha "$kl" | awk '/\(0\)/ {print $2; exit}')
dE=$(val barrier_flat_at_alpha)
# the step from the saddle's growth rate under this set's mobility (the free-draining one is slower)
mu=$(val mu_u_hydro_at_alpha)
[ $mob = free_draining ] && mu=$(awk -v m="$mu" -v ph="$(val prefactor_flat_hydro_at_alpha)" -v pf="$(val prefactor_flat_free_draining_at_alpha)" 'BEGIN {printf "%.12g", m * pf / ph}')
kT=$(awk -v e="$dE" -v n=$n 'BEGIN {printf "%.12g", e / n}')
dt=$(awk -v c=$c -v m="$mu" 'BEGIN {printf "%.12g", c / m}')
exec ./bin/snapdisk run figures/fig-10/scene.cfg -o "$out" --quality draft --threads 1 --quiet \
  --set swim.permeability=false --set swim.integrator=brownian --set fluid.mobility=$mob \
  --set fluid.alpha="$a" --set fluid.kT="$kT" --set fluid.dt="$dt" --set fluid.escape=saddle --set fluid.stop_at_escape=true \
  --set fluid.duration=1e12 --set fluid.sample_dt=1e9 --set relax.seed=$((s0 + seed))
