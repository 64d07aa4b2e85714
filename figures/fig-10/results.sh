#!/usr/bin/env bash
# fig-10-results.tsv: the default run's results (the flat state released at alpha_c,f), then each
# reading's net per cycle under its own key, the eps = 0 control and the observed order of the net in
# the alpha step (from the runs with 1, 1/2 and 1/4 of the steps: p = log2 |N4 - N2| / |N2 - N1|, and
# the Richardson estimate N1 + (N1 - N2) / (2^p - 1)). Usage: results.sh DATA_DIR
set -euo pipefail
d=$1
sd=./bin/snapdisk
for r in release-max paper release-c2f eps0 eps-area da2 da4 max-nonaxi cycles2; do
  [ -f "$d/fig-10-$r.h5" ] || { echo "figures/fig-10/results.sh: $d/fig-10-$r.h5 is missing" >&2; exit 1; }
done
val() { "$sd" results "$d/fig-10-$1.h5" | awk -F'\t' -v k="$2" '$1 == k {print $2; f = 1} END {if (!f) exit 1}'; }
"$sd" results "$d/fig-10.h5"
n1=$("$sd" results "$d/fig-10.h5" | awk -F'\t' '$1 == "dz_com_per_cycle" {print $2}')
# every reading must be there and give its number: a missing one stops the table (no empty values)
row() { [ -n "$2" ] || { echo "figures/fig-10/results.sh: no value for $1" >&2; exit 1; }; printf '%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4"; }
row dz_com_per_cycle_instability "$n1" R "net displacement per cycle, the flat state released at its instability alpha_c,f (the default reading)"
row dz_com_per_cycle_release_max "$(val release-max dz_com_per_cycle)" R "net displacement per cycle, released at alpha_max"
row dz_com_per_cycle_release_c2f "$(val release-c2f dz_com_per_cycle)" R "net displacement per cycle, released where the paper protocol snaps on this disk (alpha_release_c2f)"
row dz_com_per_cycle_release_max_nonaxisymmetric "$(val max-nonaxi dz_com_per_cycle)" R "net displacement per cycle, released at alpha_max and seeded along its least axisymmetric unstable mode"
row seed_axisymmetry_nonaxisymmetric "$(val max-nonaxi seed_axisymmetry)" 1 "the axisymmetric fraction of that seed"
row seed_axisymmetry_release_max "$(val release-max seed_axisymmetry)" 1 "the axisymmetric fraction of the seed released at alpha_max (the most axisymmetric of its unstable modes)"
row unstable_modes_release_max "$(val release-max unstable_modes_at_release)" 1 "negative Hessian eigenvalues of the flat state at alpha_max (of the $(val release-max modes_computed) lowest computed)"
row seed_axisymmetry_release_c2f "$(val release-c2f seed_axisymmetry)" 1 "the axisymmetric fraction of the seed released where the paper protocol snaps"
row alpha_release_c2f "$(val release-c2f alpha_release)" 1 "the release point of that reading: the paper protocol's alpha_snap"
row dz_com_per_cycle_paper "$(val paper dz_com_per_cycle)" R "net displacement per cycle, the paper's protocol (kicks, relaxation to sum |f| < force_tol; mean of cycles 2..N)"
row alpha_snap_paper "$(val paper alpha_snap)" 1 "where the paper protocol's first cycle snaps"
# the paper protocol's cycles 2..N: their spread (the protocol is kicked: every cycle differs)
row dz_com_per_cycle_paper_sd "$("$sd" export "$d/fig-10-paper.h5" cycles | awk '!/^#/ && $1 > 1 {n++; s += $2; q += $2 * $2} END {if (n > 1) printf "%.10g", sqrt((q - s * s / n) / (n - 1))}')" R \
  "standard deviation of the paper protocol's net over cycles 2..N (the spread of dz_com_per_cycle_paper's cycles)"
row dz_com_per_cycle_eps_area "$(val eps-area dz_com_per_cycle)" R "net displacement per cycle, the other reading of eps (5e-8 per unit area), released at its alpha_c,f"
for r in release-max release-c2f; do
  row "dz_snap_${r//-/_}" "$(val $r dz_snap)" R "shape height right after the snap up, reading $r"
done
row dz_com_cycle2_minus_cycle1 "$(val cycles2 dz_com_cycle2_minus_cycle1)" R "cycle 2 minus cycle 1 of the default reading, both integrated (swim.periodic = false; the scene's own run repeats cycle 1)"
e0=$(val eps0 dz_com_per_cycle)
row net_eps0_per_cycle "$e0" R "net displacement per cycle of the same disk without attraction (eps = 0: no hysteresis, so none is expected)"
awk -v a="$e0" -v b="$n1" 'BEGIN {printf "net_eps0_ratio\t%.10g\t1\t|net without attraction| / |net of the default reading| at the same resolution\n", (a < 0 ? -a : a) / (b < 0 ? -b : b)}'
n2=$(val da2 dz_com_per_cycle); n4=$(val da4 dz_com_per_cycle)
awk -v n1="$n1" -v n2="$n2" -v n4="$n4" 'function abs(x) {return x < 0 ? -x : x} BEGIN {
  p = log(abs(n4 - n2) / abs(n2 - n1)) / log(2); r = n1 + (n1 - n2) / (2 ^ p - 1)
  printf "dz_com_per_cycle_half_steps\t%.10g\tR\tthe default reading with half the alpha steps\n", n2
  printf "dz_com_per_cycle_quarter_steps\t%.10g\tR\tthe default reading with a quarter of the alpha steps\n", n4
  printf "dalpha_order\t%.10g\t1\tobserved order of the net per cycle in the alpha step\n", p
  printf "dalpha_richardson\t%.10g\tR\tRichardson estimate of the net per cycle at dalpha -> 0\n", r
  printf "dalpha_rel_error\t%.10g\t1\t|net - Richardson| / |Richardson| at the scene'"'"'s alpha step\n", abs(n1 - r) / abs(r)
}'
# the first cycle's net split by phase (continuation readings): each step between two rows of swim/
# counted for the phase of the row it ends at: the snap up and the snap down (branch 2, the way up or
# down), the dome growing and deflating (branch 1, alpha rising or falling), the flat branch (0)
phases() {  # FILE SUFFIX WORDS
  "$sd" export "$1" swim | awk -v sfx="$2" -v w="$3" '!/^#/ {
      t = $1; a = $2; z = $3; b = $9
      if (t > 1 + 1e-9) next
      if (n++) {
        dz = z - zp
        if (b == 2) p = (t <= 0.5 ? "snap_up" : "snap_down"); else if (b == 1) p = (a > ap ? "dome_up" : "dome_down"); else p = "flat"
        s[p] += dz
      }
      zp = z; ap = a
    } END {
      split("snap_up dome_up dome_down snap_down flat", P, " ")
      split("the snap up|the dome growing to alpha_max|the dome deflating to its fold|the snap down|the flat branch, both ways", D, "|")
      for (i = 1; i <= 5; i++) printf "dz_phase_%s%s\t%.10g\tR\tthe first cycle'"'"'s net during %s, %s\n", P[i], sfx, s[P[i]] + 0, D[i], w
    }'
}
phases "$d/fig-10.h5" "" "released at alpha_c,f"
phases "$d/fig-10-release-c2f.h5" _release_c2f "released where the paper protocol snaps"
phases "$d/fig-10-release-max.h5" _release_max "released at alpha_max"
