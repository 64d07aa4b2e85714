#!/usr/bin/env bash
# make tradeoff: the cheap headline observables against each accuracy knob on its own, with the cost
# of every run (wall time from the output's wall_time_s attribute, energy+gradient evaluations where
# the task counts them). Rows (TSV on stdout):
#   observable  knob  knob_value  resolution  value  wall_s  evaluations
# `resolution` is the knob's step size h (the error should fall as h^p): 1/n_B, d_alpha, grad_tol,
# delta_max, 1/steps. Times are wall-clock on whatever machine runs it (a shared 2-core machine for
# the committed table). Analysis (converged value, errors, observed order): tests/bench/tradeoff-analyse.awk.
#   usage: tests/bench/tradeoff.sh > data/tradeoff-runs.tsv
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${SD_BIN:-bin/snapdisk}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
attr() { h5dump -a "/$2" "$1" | awk '/\(0\)/ {print $2; exit}'; }
printf '# observable\tknob\tknob_value\tresolution\tvalue\twall_s\tevaluations\n'

# alpha_c,e at gamma_FvK = 600 (fig 5's material, k_in/k_out = 0.24): the critical task
crit() { # knob value resolution n_B grad_tol crit_tol
  cat > "$tmp/c.cfg" <<EOF
task = "critical";
mesh = { R_in = 0.5; };
relax = { grad_tol = $5; max_iter = 200000; };
critical = { n_B = [$4]; gamma_FvK = [600.0]; k_in_over_k_out = [0.24]; kappa_from = ["k_out"]; alpha_hi = 1.5; tol = $6; };
EOF
  "$bin" run "$tmp/c.cfg" -o "$tmp/c.h5" --quiet --threads 1
  local v e
  v=$("$bin" results "$tmp/c.h5" | awk -F'\t' '$1 == "alpha_c_e_g600_k0.24" {print $2}')
  e=$("$bin" export "$tmp/c.h5" critical | awk '!/^#/ {print $7}')
  printf 'alpha_c_e_g600\t%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$v" "$(attr "$tmp/c.h5" wall_time_s)" "$e"
}
for nb in 24 40 60 90 120 180 240; do crit n_B "$nb" "$(awk -v n=$nb 'BEGIN {print 1 / n}')" "$nb" 1e-9 1e-9; done
for gt in 1e-5 1e-6 1e-7 1e-8 1e-10; do crit grad_tol "$gt" "$gt" 60 "$gt" 1e-9; done

# alpha_c,f and alpha_c2,f of fig 8 (its draft-size meshes): the sweep task, Hessian off (alpha_c,f
# is the flat state's root, found apart from the sweep)
sweep8() { # knob value resolution sets...
  local knob=$1 val=$2 res=$3; shift 3
  "$bin" run figures/fig-8/scene.cfg -o "$tmp/s.h5" --quiet --threads 1 --quality draft --set sweep.hessian=false --set sweep.save_shapes=false "$@" 2> "$tmp/s.err" ||
    { cat "$tmp/s.err" >&2; return 1; }
  local e w
  e=$(for g in sweep_e_up sweep_e_down; do "$bin" export "$tmp/s.h5" $g; done | awk '!/^#/ {s += $NF} END {print s}')
  w=$(attr "$tmp/s.h5" wall_time_s)
  "$bin" results "$tmp/s.h5" | awk -F'\t' -v k="$knob" -v x="$val" -v r="$res" -v w="$w" -v e="$e" \
    '$1 == "alpha_c_f" || $1 == "alpha_c2_f" {printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", $1, k, x, r, $2, w, e}'
}
for nb in 24 32 40 60 80; do sweep8 n_B "$nb" "$(awk -v n=$nb 'BEGIN {print 1 / n}')" --set mesh.n_B=$nb; done
for da in 0.004 0.002 0.001 0.0005 0.00025; do sweep8 d_alpha "$da" "$da" --set sweep.d_alpha=$da; done
for gt in 1e-5 1e-6 1e-7 1e-8 1e-9; do sweep8 grad_tol "$gt" "$gt" --set relax.grad_tol=$gt; done
for dm in 1e-3 3e-4 1e-4 3e-5 1e-5; do sweep8 delta_max "$dm" "$dm" --set relax.delta_max=$dm; done

# the 9-bead swimmer's net displacement per cycle (fig 13) against its integration steps per phase
for st in 12 25 50 100 200 400 800; do
  "$bin" run figures/fig-13/scene.cfg -o "$tmp/b.h5" --quiet --threads 1 --set beads9.steps=$st
  printf 'bead9_dz_per_cycle\tsteps\t%s\t%s\t%s\t%s\t\n' "$st" "$(awk -v n=$st 'BEGIN {print 1 / n}')" \
    "$("$bin" results "$tmp/b.h5" | awk -F'\t' '$1 == "dz_com_per_cycle" {print $2}')" "$(attr "$tmp/b.h5" wall_time_s)"
done
