#!/usr/bin/env bash
# make bench, whole runs: rates of one 9-bead cycle (fig 13, 400 steps per phase), one disk swelling
# cycle at n_B = 60 (fig 10's disk, draft-length cycle: 2 x 50 alpha steps), and a fig-5 sweep point
# (draft and paper meshes, the minimisation and the Hessian at every point), each with the wall time
# the run records (wall_time_s) and what it counted. Rates, never pass/fail. Appended to bench.tsv.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${SD_BIN:-bin/snapdisk}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
attr() { h5dump -a "/$2" "$1" | awk '/\(0\)/ {print $2; exit}'; }
printf '# run\tthreads\twall_s\tper_s\twork\n'
"$bin" run figures/fig-13/scene.cfg -o "$tmp/b.h5" --quiet --threads 1
w=$(attr "$tmp/b.h5" wall_time_s)
awk -v w="$w" 'BEGIN {printf "bead9_cycle\t1\t%.4g\t%.4g\tone cycle, 3 phases x 400 steps (cycles per second)\n", w, 1 / w}'
# one disk cycle at n_B = 60 (2 x 50 alpha steps), the continuation protocol and the paper's (kicks,
# relaxation; ~3 min), side by side in one run
for proto in continuation paper; do
  "$bin" run figures/fig-10/scene.cfg -o "$tmp/d.h5" --quiet --threads 1 --quality draft --set mesh.n_B=60 --set swim.cycles=1 \
    $([ $proto = paper ] && echo --set swim.release=paper)
  w=$(attr "$tmp/d.h5" wall_time_s)
  "$bin" results "$tmp/d.h5" | awk -F'\t' -v w="$w" -v p=$proto '{v[$1] = $2} END {
    steps = p == "paper" ? v["integrator_steps"] " integrator steps" : v["hessians"] " Hessians, " v["bdf_steps"] " BDF steps, " v["jacobians"] " Jacobians"
    printf "disk_swelling_cycle_nB60_%s\t1\t%.4g\t%.4g\tone cycle of 2 x 50 alpha steps (cycles per second); %s, %s mobility products\n",
      p, w, 1 / w, steps, v["mobility_products"]}'
done
# one cycle of the dynamic protocol at n_B = 60 (fig-rate's disk and tolerance, T = 1e5): GSL's
# standard step control (swim.bdf_hold = 1) and the held one (the scene's default), and their ratio
for hold in 1 default; do
  "$bin" run figures/fig-10/scene.cfg -o "$tmp/y.h5" --quiet --threads 1 --quality draft --set mesh.n_B=60 --set swim.permeability=false \
    --set swim.integrator=dynamic --set swim.snap_tol=1e-12 --set swim.cycles=1 --set swim.snap_frame_dt=0 --set swim.steps=50 --set swim.T_sw=1e5 \
    $([ $hold = default ] || echo --set swim.bdf_hold=$hold)
  w=$(attr "$tmp/y.h5" wall_time_s)
  "$bin" results "$tmp/y.h5" | awk -F'\t' -v w="$w" -v hd=$hold '{v[$1] = $2} END {
    printf "dynamic_cycle_nB60_hold_%s\t1\t%.4g\t%.4g\tone cycle of the dynamic protocol (cycles per second); %s BDF steps, %s step changes, %s Jacobians\n",
      hd, w, 1 / w, v["bdf_steps"], v["bdf_step_changes"], v["jacobians"]}'
  [ $hold = default ] && awk -v a="$wd1" -v b="$w" 'BEGIN {printf "dynamic_cycle_hold_ratio\t1\t-\t%.3g\twall time with the standard control of GSL over the held one\n", a / b}' || wd1=$w
done
for q in draft paper; do
  "$bin" run figures/fig-5/scene.cfg -o "$tmp/s.h5" --quiet --threads 1 --quality $q --set sweep.alpha_max=1.02 --set sweep.alpha_min=1
  w=$(attr "$tmp/s.h5" wall_time_s)
  "$bin" export "$tmp/s.h5" sweep_e_up | awk -v w="$w" -v q=$q '!/^#/ {n++; e += $NF} END {}
    END {printf "fig5_sweep_point_%s\t1\t%.4g\t%.4g\tper sweep point (points per second): kick, minimisation (%.0f evaluations per point), Hessian\n", q, w / (2 * n - 1), (2 * n - 1) / w, e / n}'
done
# the OpenBLAS kernel families: one disk cycle at n_B = 60 of the continuation protocol (its snaps
# factor and multiply dense matrices of ~10^3 unknowns) with the family this machine's OpenBLAS
# picks and with its oldest x86-64 one (Prescott, what it falls back to on a CPU it does not know;
# snapdisk then picks a newer one itself, docs/reproducibility.md). Rates and their ratio.
for k in detected Prescott; do
  if [ $k = detected ]; then envk=(env -u OPENBLAS_CORETYPE); else envk=(env OPENBLAS_CORETYPE=$k); fi
  "${envk[@]}" SNAPDISK_BLAS_CORE=openblas "$bin" run figures/fig-10/scene.cfg -o "$tmp/k.h5" --quiet --threads 1 --quality draft \
    --set mesh.n_B=60 --set swim.cycles=1 --set swim.permeability=false
  w=$(attr "$tmp/k.h5" wall_time_s); c=$(h5dump -a /blas_core "$tmp/k.h5" | awk -F'"' '/\(0\)/ {print $2}')
  printf 'blas_kernels_%s\t1\t%.4g\t%.4g\tthe continuation cycle above with the %s kernels (cycles per second)\n' "$c" "$w" "$(awk -v w="$w" 'BEGIN {print 1 / w}')" "$c"
  [ $k != detected ] && awk -v a="$w0" -v b="$w" -v c="$c0" 'BEGIN {printf "blas_kernels_ratio\t1\t-\t%.3g\twall time with Prescott over %s\n", b / a, c}' || { w0=$w; c0=$c; }
done
# fig-thermal's Brownian ensembles at the paper sweeps' mesh (fig 10's disk, n_B = 40, paper quality),
# one thread, as figures/fig-thermal/ensemble.sh runs them: a swelling sweep under noise (w1, four
# trajectories, each carried on through its cycle) and a fixed-alpha first-passage set (r1c, four).
# The set-up's parts (the band's states; the mobility's divergence, in closed form), the noisy steps
# per second and the carry's cost per trajectory.
"$bin" run figures/fig-10/scene.cfg -o "$tmp/kl.h5" --quiet --threads 1 --quality paper --set mesh.n_B=40 --set swim.permeability=false --set swim.integrator=kramers
for set_ in w1 r1c; do
  OMP_NUM_THREADS=1 bash figures/fig-thermal/ensemble.sh $set_-n4 "$tmp/kl.h5" "$tmp/e.h5" paper 40
  dt=$(h5dump -a /fluid.dt "$tmp/e.h5" | awk '/\(0\)/ {print $2; exit}')
  steps=$(h5dump -d /trajectories/first_passage_time "$tmp/e.h5" | awk '/DATA \{/ {f = 1; next} f && /\}/ {exit} f {gsub(/\([0-9,]*\):|,/, " "); for (i = 1; i <= NF; i++) s += $i} END {print s}')
  "$bin" results "$tmp/e.h5" | awk -F'\t' -v s="$set_" -v st="$steps" -v dt="$dt" '{v[$1] = $2} END {
    n = v["trajectories"]; c = v["wall_carry_sum"] + 0; noisy = v["wall_trajectories_sum"] - c
    printf "bd_%s_nB40_setup_band\t1\t%.4g\t-\tthe band states of the set-up (fluid.escape = saddle), seconds\n", s, v["wall_setup_band"]
    printf "bd_%s_nB40_setup_divergence\t1\t%.4g\t-\tthe mobility divergence at the start (fluid.drift_hold, closed form), seconds\n", s, v["wall_setup_divergence"]
    printf "bd_%s_nB40_noisy_steps\t1\t%.4g\t%.4g\tthe noisy phase: %d steps of %d trajectories (steps per second)\n", s, noisy, st / dt / noisy, st / dt, n
    if (c > 0) printf "bd_%s_nB40_carry\t1\t%.4g\t%.4g\tthe carry per trajectory over the set (the reference carry at swim.snap_tol / 100 among them; fluid.carry_join), seconds (trajectories per second); %.0f BDF steps each on average\n", s, c / n, n / c, v["carry_steps_mean"]}'
done
