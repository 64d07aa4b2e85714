#!/usr/bin/env bash
# One set of fig-thermal's Brownian runs as one ensemble run (fluid.trajectories = N: one set-up, the
# N trajectories on the run's threads, trajectory k seeded relax.seed + k with relax.seed the set's base,
# each set its own range of seeds, 1000 apart).
# Usage: ensemble.sh SET-nN KL OUT.h5 [QUALITY N_B [--set KEY=VALUE ...]]   (the sweeps take further keys)
#   the first-passage sets, fig 10's disk at the draft mesh, at the alpha of the largest Kramers-Langer
#   prefactor (the kramers run KL was made there), each trajectory from the flat state until it has
#   passed the saddle (fluid.escape = "saddle"):
#   h2 h4 h6   hydrodynamic mobility, k_BT = barrier / 2, 4, 6, step mu_u dt = 0.005
#   f4         free-draining mobility, k_BT = barrier / 4, the same step
#   s4 t4      hydrodynamic, barrier / 4, mu_u dt = 0.02 and 0.08 (the step's bias)
#   r1a..r1d, r2a..r2d   first passages at fixed alpha across the upper band (see below), at QUALITY and
#              mesh N_B, KL the kramers run of that mesh
#   the swelling sweeps under noise (fluid.alpha_rate), fig 10's disk at QUALITY and mesh N_B (KL the
#   kramers run of that mesh: its band and the dome's height at alpha_c,f), the hydrogel disk's k_BT and
#   ramp rate (data/published.tsv):
#   w1 w2 w3   Y = 10 kPa and 1/f_sw = 0.2 s, 100 kPa and 0.2 s, 10 kPa and 2 s (g1: w1 for the hydrogel
#              disk at its own geometry, gamma_FvK of figures/fig-thermal/hydrogel.sh; e1: w1 with the other
#              reading of eps, 5e-8 per unit area, model choice 1 of docs/model-choices.md; KL that disk's); from alpha_c,f - 1.5
#              bands (half a band below the fold, where the flat state alone exists) for at most ten
#              bands. The snap is counted at one event, the crossing of the saddle at the current alpha
#              (fluid.escape = "saddle": halfway from the saddle on to the dome; past alpha_c,f, where
#              there is no saddle, the height passing half the dome's at alpha_c,f, fluid.escape_dz), and
#              the height event is recorded beside it (alpha_height). Each snapped state is carried on
#              without noise through the rest of its cycle (fluid.carry: the dome phase and the snap
#              down, whose barriers are 1e4 k_BT and more): every trajectory has its own net per cycle.
#              The carries join a reference (fluid.carry_join = 1e-9 R: the earliest escape to +z carried
#              alone at a hundredth of swim.snap_tol; every other carry, once its shape is within 1e-9 R
#              of the reference's at the same time, takes the rest of its cycle from it).
#              The divergence of the mobility is computed once at the start (fluid.drift_hold). The step:
#              2 eta R / k_out at w1's ramp rate (mu_u dt ~ 0.003), and at the other rates the same alpha
#              per step (2 eta R / k_out times w1's rate over the set's).
set -euo pipefail
tag=$1 kl=$2 out=$3
set_=${tag%-n*} N=${tag##*-n}
[[ $tag == *-n* && $N =~ ^[1-9][0-9]*$ ]] || { echo "figures/fig-thermal/ensemble.sh: '$tag' is not SET-nN" >&2; exit 2; }
case $set_ in
  w1|w2|w3|g1|e1)
    extra=("${@:6}")
    case $set_ in w1) Y=low T=0.2 s0=6000 ;; w2) Y=high T=0.2 s0=7000 ;; w3) Y=low T=2 s0=8000 ;;
      g1) Y=low T=0.2 s0=9000 extra+=(--set material.gamma_FvK="$(bash figures/fig-thermal/hydrogel.sh gamma)") ;;
      e1) Y=low T=0.2 s0=10000 extra+=(--set frame.epsilon=5e-8) ;; esac
    q=${4:?ensemble.sh: a sweep set needs QUALITY and N_B} nb=${5:?ensemble.sh: a sweep set needs QUALITY and N_B}
    band=$kl
    read -r acf B dzd < <(./bin/snapdisk export "$band" kramers | awk -v r="$(./bin/snapdisk results "$band" | awk -F'\t' '$1 == "alpha_c_f" || $1 == "band_width" {printf "%s ", $2}')" \
      'BEGIN {split(r, v, " ")} !/^#/ {dz = $15} END {print v[1], v[2], dz}')
    amax=$(h5dump -m %.17g -a /swim.alpha_max "$band" | awk '/\(0\)/ {print $2; exit}')
    read -r kT rate dur a0 dt < <(awk -F'\t' -v Yk="hydrogel_Y3D_$Y" -v T=$T -v acf="$acf" -v B="$B" -v amax="$amax" '!/^#/ {pv[$1] = $2}
      END {R = pv["hydrogel_diameter"] / 2 * 1e-6; h = pv["hydrogel_thickness"] * 1e-6; ko = sqrt(3) / 2 * pv[Yk] * h
           u = pv["water_eta"] * R / ko; rate = 2 * (amax - 1) / (T / u); a0 = acf - 1.5 * B
           k1 = sqrt(3) / 2 * pv["hydrogel_Y3D_low"] * h; r1 = 2 * (amax - 1) / (0.2 / (pv["water_eta"] * R / k1))
           printf "%.12g %.12g %.12g %.12f %.12g\n", 1.380649e-23 * pv["water_T"] / (ko * R * R), rate, 10 * B / rate, a0, 2 * r1 / rate}' data/published.tsv)
    exec ./bin/snapdisk run figures/fig-10/scene.cfg -o "$out" --quality "$q" --set mesh.n_B="$nb" --quiet --set fluid.trajectories="$N" \
      --set swim.permeability=false --set swim.integrator=brownian --set fluid.alpha="$a0" --set fluid.alpha_rate="$rate" \
      --set fluid.kT="$kT" --set fluid.dt="$dt" --set fluid.duration="$dur" --set fluid.escape_dz="$(awk -v d="$dzd" 'BEGIN {print d / 2}')" \
      --set fluid.stop_at_escape=true --set fluid.sample_dt=1e9 --set relax.seed=$s0 \
      --set fluid.escape=saddle --set fluid.carry=true --set fluid.carry_join=1e-9 --set fluid.drift_hold=true "${extra[@]}" ;;
  r[12][abcd])
    # first passages at fixed alpha across the band where the barrier is a few k_BT or less, at the
    # sweeps' mesh and the hydrogel disk's k_BT (r1: 10 kPa, r2: 100 kPa): alpha = alpha_c,f - F band,
    # F = 0.1, 0.25, 0.4, 0.55 (r1a..r1d: barriers up to ~2 k_BT) and 0.05, 0.1, 0.2, 0.3 (r2a..r2d: the
    # same barriers at ten times k_out); past the saddle as fluid.escape = "saddle", the sweeps' step
    q=${4:?ensemble.sh: a first-passage set at the mesh of the sweeps needs QUALITY and N_B} nb=${5:?ensemble.sh: a first-passage set needs N_B}
    case $set_ in r1*) Y=low s0=11000 ;; *) Y=high s0=12000 ;; esac
    case $set_ in r1a) F=0.1 ;; r1b) F=0.25 ;; r1c) F=0.4 ;; r1d) F=0.55 ;; r2a) F=0.05 ;; r2b) F=0.1 ;; r2c) F=0.2 ;; r2d) F=0.3 ;; esac
    case $set_ in *a) o=1 ;; *b) o=2 ;; *c) o=3 ;; *d) o=4 ;; esac
    s0=$((s0 + o * 100))
    read -r acf B < <(./bin/snapdisk results "$kl" | awk -F'\t' '{v[$1] = $2} END {print v["alpha_c_f"], v["band_width"]}')
    read -r kT a < <(awk -F'\t' -v Yk="hydrogel_Y3D_$Y" -v acf="$acf" -v B="$B" -v F="$F" '!/^#/ {pv[$1] = $2}
      END {R = pv["hydrogel_diameter"] / 2 * 1e-6; h = pv["hydrogel_thickness"] * 1e-6; ko = sqrt(3) / 2 * pv[Yk] * h
           printf "%.12g %.12f\n", 1.380649e-23 * pv["water_T"] / (ko * R * R), acf - F * B}' data/published.tsv)
    exec ./bin/snapdisk run figures/fig-10/scene.cfg -o "$out" --quality "$q" --set mesh.n_B="$nb" --quiet --set fluid.trajectories="$N" \
      --set swim.permeability=false --set swim.integrator=brownian --set fluid.alpha="$a" --set fluid.kT="$kT" --set fluid.dt=2 \
      --set fluid.escape=saddle --set fluid.stop_at_escape=true --set fluid.duration=1e8 --set fluid.sample_dt=1e9 --set relax.seed=$s0 \
      --set fluid.drift_hold=true ;;
esac
case $set_ in
  h2) mob=hydrodynamic n=2 c=0.005 s0=0 ;;
  h4) mob=hydrodynamic n=4 c=0.005 s0=1000 ;;
  h6) mob=hydrodynamic n=6 c=0.005 s0=2000 ;;
  f4) mob=free_draining n=4 c=0.005 s0=3000 ;;
  s4) mob=hydrodynamic n=4 c=0.02 s0=4000 ;;
  t4) mob=hydrodynamic n=4 c=0.08 s0=5000 ;;
  *) echo "figures/fig-thermal/ensemble.sh: unknown set '$set_' in '$tag'" >&2; exit 2 ;;
esac
res=$(./bin/snapdisk results "$kl")
val() { awk -F'\t' -v k="$1" '$1 == k {print $2; f = 1} END {if (!f) exit 1}' <<< "$res" || { echo "figures/fig-thermal/ensemble.sh: no $1 in $kl" >&2; exit 1; }; }
a=$(h5dump -m %.17g -a /fluid.alpha "$kl" | awk '/\(0\)/ {print $2; exit}')
dE=$(val barrier_flat_at_alpha)
# the step from the saddle's growth rate under this set's mobility (the free-draining one is slower)
mu=$(val mu_u_hydro_at_alpha)
[ $mob = free_draining ] && mu=$(awk -v m="$mu" -v ph="$(val prefactor_flat_hydro_at_alpha)" -v pf="$(val prefactor_flat_free_draining_at_alpha)" 'BEGIN {printf "%.12g", m * pf / ph}')
kT=$(awk -v e="$dE" -v n=$n 'BEGIN {printf "%.12g", e / n}')
dt=$(awk -v c=$c -v m="$mu" 'BEGIN {printf "%.12g", c / m}')
exec ./bin/snapdisk run figures/fig-10/scene.cfg -o "$out" --quality draft --quiet --set fluid.trajectories="$N" \
  --set swim.permeability=false --set swim.integrator=brownian --set fluid.mobility=$mob \
  --set fluid.alpha="$a" --set fluid.kT="$kT" --set fluid.dt="$dt" --set fluid.escape=saddle --set fluid.stop_at_escape=true \
  --set fluid.duration=1e12 --set fluid.sample_dt=1e9 --set relax.seed=$s0
