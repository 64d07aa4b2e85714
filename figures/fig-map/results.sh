#!/usr/bin/env bash
# fig-map's results (make fig-map): the designer's keys, from the map's tables, the curves' results,
# fig-thermal's results and the published values.
# Usage: results.sh DIR PUBLISHED THERMAL.tsv OUT.tsv 'EPS...' 'H...' PAPER_EPS PAPER_H
#   DIR        the map's folder: map.tsv, map-results.tsv (table.sh), curve-results.tsv (curve.sh)
#              and the dynamic runs rate-e<EPS>-h<H>.h5
#   PUBLISHED  data/published.tsv (the published net per cycle: fig10_dz_com_all_cycles_abs / fig10_cycles)
#   THERMAL    fig-thermal's results: the headline disk's net under noise and rate together
#              (net_per_cycle_noise_rate_Y10kPa, its _err, sweep_n_B) and the noiseless net at the
#              same period (net_per_cycle_rate_only_Y10kPa)
#   EPS, H     the grid's tokens as in figures.mk (MAP_EPS, MAP_H): map.tsv's rows in that order
#   PAPER_EPS, PAPER_H   the cell that is fig 10's disk (its scene's frame.epsilon, h/R = 0.1)
# The best disk is the cell of largest |net per cycle| among the cells without a flag (map.tsv,
# table.sh's flags: a flagged cell has no snap down, no periodic cycle, no snap, its band no reading
# or its instability near alpha_max); the largest over all cells is written beside it (_any_cell).
# OUT.tsv: key, value, unit, description. A key whose inputs lack it is written as nan, and its
# description says why.
set -euo pipefail
dir=${1:?usage: results.sh DIR PUBLISHED THERMAL.tsv OUT.tsv 'EPS...' 'H...' PAPER_EPS PAPER_H}
pub=${2:?}; thermal=${3:?}; out=${4:?}; eps_list=${5:?}; h_list=${6:?}; peps=${7:?}; ph=${8:?}
map=$dir/map.tsv; mres=$dir/map-results.tsv; cres=$dir/curve-results.tsv
for f in "$pub" "$thermal" "$map" "$mres" "$cres"; do [ -r "$f" ] || { echo "results.sh: no $f" >&2; exit 1; }; done
rm -f "$out.tmp"
trap 'rm -f "$out.tmp"' EXIT
# the best cell's tokens (map.tsv's rows run over H, then EPS, as listed) and its patch radius
tok=$(awk -F'\t' -v el="$eps_list" -v hl="$h_list" '
  BEGIN { ne = split(el, E, " "); nh = split(hl, H, " ") }
  /^#/ || !NF { next }
  { r++; i = int((r - 1) / ne) + 1; j = (r - 1) % ne + 1
    if ($15 == "-" && $8 != "nan") { a = $8 < 0 ? -$8 : $8; if (!f || a > b) { b = a; t = "e" E[j] "-h" H[i]; f = 1 } } }
  END { if (r != ne * nh) { printf "results.sh: %d rows in map.tsv, the grid has %d cells\n", r, ne * nh > "/dev/stderr"; exit 1 }
        print f ? t : "" }' "$map")
rc=nan
if [ -n "$tok" ]; then
  h5=$dir/rate-$tok.h5
  [ -r "$h5" ] || { echo "results.sh: no $h5 (the best cell's dynamic run)" >&2; exit 1; }
  rc=$(h5dump -m %.17g -a /frame.R_c "$h5" | awk '/\(0\)/ {print $2; exit}')
fi
phv=$(bash "$(dirname "$0")/gamma.sh" h "$ph")
awk -F'\t' -v out="$out.tmp" -v pubf="$pub" -v thf="$thermal" -v mresf="$mres" -v cresf="$cres" -v rc="$rc" \
    -v peps="$peps" -v ph="$phv" '
  FILENAME == pubf { if (!/^#/) P[$1] = $2; next }
  FILENAME == thf { if (!/^#/) T[$1] = $2; next }
  FILENAME == mresf { M[$1] = $2; next }
  FILENAME == cresf { C[$1] = $2; next }
  /^#/ || !NF { next }
  { n++; if ($8 != "nan") nnet++
    a = $8 < 0 ? -$8 : $8
    if ($8 != "nan" && (!fa || a > ba)) { fa = 1; ba = a; bna = $8; bea = $1; bha = $2; bfa = $15 }
    if ($15 == "-" && $8 != "nan" && (!fb || a > bb)) { fb = 1; bb = a; bn = $8; be = $1; bh = $2; bs = $9; bmax = $4; bacf = $5; bdl = $10; bbw = $7 }
    if ($5 != "nan" && (!fc || $5 > acfmax)) { fc = 1; acfmax = $5; acfe = $1; acfh = $2; acfam = $4 }
    if ($1 + 0 == peps + 0 && ($2 - ph < 1e-9 && ph - $2 < 1e-9)) { pnet = $8; pfl = $15; pfound = 1 } }
  function kv(k, v, u, d) { printf "%s\t%s\t%s\t%s\n", k, v, u, d > out }
  function abs(x) { return x < 0 ? -x : x }
  END {
    pubnet = ("fig10_dz_com_all_cycles_abs" in P && "fig10_cycles" in P) ? P["fig10_dz_com_all_cycles_abs"] / P["fig10_cycles"] : "nan"
    if (pubnet == "nan") { print "results.sh: data/published.tsv lacks fig10_dz_com_all_cycles_abs or fig10_cycles" > "/dev/stderr"; exit 1 }
    # where the band closes, and its power law (make curves)
    kv("cusp_epsilon", ("cusp_epsilon" in C) ? C["cusp_epsilon"] : "nan", "k_out R^-2", "where the band closes along epsilon (the epsilon curve: 0 when the bifurcation stays subcritical at every point and the band vanishes only as epsilon -> 0)")
    if ("cusp_gamma_FvK" in C) kv("cusp_gamma_FvK", C["cusp_gamma_FvK"], "1", "where the initial direction of the bifurcating branch changes sign along the gamma_FvK curve")
    else kv("cusp_gamma_FvK", "nan", "1", sprintf("the band does not close along gamma_FvK: its initial direction keeps its sign on the whole curve (%s changes of sign, gamma_FvK %s .. %s at fig 10 epsilon); the curve meets the mode crossing at gamma_FvK = %s (h/R = %s), past which a non-axisymmetric mode goes unstable first", \
      ("direction_sign_changes_gamma_FvK" in C) ? C["direction_sign_changes_gamma_FvK"] : "nan", 96, "1e5", ("mode_crossing_gamma_FvK" in C) ? C["mode_crossing_gamma_FvK"] : "nan", ("mode_crossing_h_over_R" in C) ? C["mode_crossing_h_over_R"] : "nan"))
    kv("band_exponent_epsilon", ("band_exponent_epsilon" in C) ? C["band_exponent_epsilon"] : "nan", "1", "k in band_width ~ epsilon^k over the two decades above the smallest epsilon of the epsilon curve (curve-results.tsv)")
    kv("band_width_at_paper", ("band_width_at_paper" in C) ? C["band_width_at_paper"] : "nan", "1", "alpha_c,f - alpha_c3,f of fig 10 disk (its epsilon, h/R = 0.1) on the map mesh, from the epsilon curve")
    # the best disk
    if (!fb) { print "results.sh: no cell of the map has a net per cycle without a flag" > "/dev/stderr"; exit 1 }
    kv("best_net_per_cycle", bn, "R", "the largest |net per cycle| among the map cells without a flag, with its sign (the dynamic protocol at the paper period for Y = 10 kPa: the rate picks the snap point)")
    kv("best_epsilon", be, "k_out R^-2", "its cell: frame.epsilon")
    kv("best_h_over_R", bh, "1", "its cell: h/R")
    kv("best_R_c", sprintf("%.10g", rc), "R", "its cell: frame.R_c (the radius of the attracted patch, as in fig 10, in every cell)")
    kv("best_alpha_snap", bs, "1", "its snap up alpha_snap_up")
    kv("best_alpha_c_f", bacf, "1", "its flat state instability alpha_c,f")
    kv("best_band_width", bbw, "1", "its band width alpha_c,f - alpha_c3,f (kramers)")
    kv("best_snap_stroke_fraction", sprintf("%.4g", (bs - 1) / (bmax - 1)), "1", sprintf("(alpha_snap - 1) / (alpha_max - 1) of the best disk: how far into the swelling stroke (alpha_max = %.10g) it snaps", bmax))
    kv("best_delay", bdl, "1", "its delay (alpha_snap_up - alpha_c,f) / (alpha_c,f - 1)")
    kv("best_net_per_cycle_any_cell", bna, "R", sprintf("the largest |net per cycle| over all cells, flags or not (epsilon = %s, h/R = %s, flags %s)", bea, bha, bfa))
    kv("best_any_cell_epsilon", bea, "k_out R^-2", "its cell: frame.epsilon")
    kv("best_any_cell_h_over_R", bha, "1", "its cell: h/R")
    kv("net_at_paper_disk", pfound ? pnet : "nan", "R", sprintf("the net per cycle of the map cell that is fig 10 disk (epsilon = %s, h/R = %s; flags %s)", peps, ph, pfound ? pfl : "none: no such cell"))
    if (pfound && pnet != "nan" && pnet != 0) kv("best_over_paper_disk", sprintf("%.4g", abs(bn) / abs(pnet)), "1", "|best net| / |net of fig 10 disk| on the map")
    kv("net_published_per_cycle", sprintf("%.6g", pubnet), "R", "the published net per cycle (data/published.tsv: fig10_dz_com_all_cycles_abs / fig10_cycles)")
    kv("reaches_published", abs(bn) >= pubnet ? 1 : 0, "1", "1 when |best_net_per_cycle| >= the published net per cycle")
    kv("reaches_published_any_cell", abs(bna) >= pubnet ? 1 : 0, "1", "the same for the largest |net| over all cells")
    kv("published_over_best", sprintf("%.4g", pubnet / abs(bn)), "1", "the published net per cycle over |best_net_per_cycle|")
    kv("alpha_c_f_max", acfmax, "1", sprintf("the latest instability of the grid (epsilon = %s, h/R = %s; alpha_max = %.10g)", acfe, acfh, acfam))
    kv("alpha_c_f_max_stroke_fraction", sprintf("%.4g", (acfmax - 1) / (acfam - 1)), "1", "(alpha_c,f - 1) / (alpha_max - 1) there")
    kv("map_points", n, "1", "cells of the map grid (epsilon x h/R), a kramers and a dynamic run each")
    kv("map_points_with_net", nnet + 0, "1", "cells whose dynamic run ended ok")
    kv("map_n_B", M["map_n_B"], "1", "the map mesh (mesh.n_B of its runs)")
    kv("net_spread_epsilon", ("net_spread_epsilon" in M) ? M["net_spread_epsilon"] : "nan", "1", "the attraction lever: the largest max/min |net| along epsilon at one thickness (cells without a flag)")
    kv("net_spread_h", ("net_spread_h" in M) ? M["net_spread_h"] : "nan", "1", "the thickness lever: the largest max/min |net| along h/R at one epsilon (cells without a flag)")
    kv("cost_two_param_over_one_param", ("cost_two_param_over_one_param" in C) ? C["cost_two_param_over_one_param"] : "nan", "1", "the wall time of the curves over the one-parameter bands at the same points, same runs (curve-results.tsv)")
    kv("wall_map_total", M["wall_map_total"], "s", "the grid run time, summed over its runs (map-results.tsv)")
    # the proxy: the rate alone against noise and rate together, on fig 10 disk (fig-thermal)
    if ("net_per_cycle_noise_rate_Y10kPa" in T && "net_per_cycle_noise_rate_Y10kPa_err" in T && "net_per_cycle_rate_only_Y10kPa" in T) {
      nr = T["net_per_cycle_noise_rate_Y10kPa"]; ne_ = T["net_per_cycle_noise_rate_Y10kPa_err"]; ro = T["net_per_cycle_rate_only_Y10kPa"]
      # the rate alone on the sweeps mesh: the map cell of fig 10 disk when the map has that mesh
      same = ("sweep_n_B" in T) && M["map_n_B"] + 0 == T["sweep_n_B"] + 0 && pfound && pnet != "nan"
      ref = same ? pnet : ro
      refw = same ? "the map cell of the disk of fig 10, the same mesh" : "fig-thermal net_per_cycle_rate_only_Y10kPa, fig-rate mesh"
      d = nr - ref; band = abs(d) + 2 * ne_
      kv("proxy_diff_noise_rate", sprintf("%.4g", d), "R", sprintf("fig 10 disk at the paper period for Y = 10 kPa: the net under noise and rate together (fig-thermal Brownian sweeps, n_B = %s) less the net of the rate alone (the map proxy: %s)", ("sweep_n_B" in T) ? T["sweep_n_B"] : "nan", refw))
      kv("proxy_same_mesh", same ? 1 : 0, "1", "1 when the proxy difference compares runs of one mesh (map_n_B = fig-thermal sweep_n_B)")
      kv("proxy_diff_over_err", (ne_ > 0 ? sprintf("%.3g", abs(d) / ne_) : "nan"), "1", "|that difference| over the standard error of the Brownian sweeps mean")
      kv("proxy_agreement_band", sprintf("%.4g", band), "R", "the band within which the proxy agrees with noise and rate together: |difference| + 2 standard errors")
      kv("proxy_agreement_band_over_published", sprintf("%.4g", band / pubnet), "1", "that band over the published net per cycle")
      kv("reaches_published_within_band", abs(bn) + band >= pubnet ? 1 : 0, "1", "1 when |best_net_per_cycle| + proxy_agreement_band >= the published net per cycle")
      if (pfound && pnet != "nan") kv("paper_disk_map_over_thermal_rate_only", sprintf("%.4g", pnet / ro), "1", "the net of the map cell of the disk of fig 10 over the rate-only net of fig-thermal (independent runs; the map gamma_FvK is 1066.67 against 1066 in the scene, the meshes map_n_B and fig-thermal)")
    } else
      kv("proxy_agreement_band", "nan", "R", "fig-thermal results lack net_per_cycle_noise_rate_Y10kPa, its _err or net_per_cycle_rate_only_Y10kPa")
  }' "$pub" "$thermal" "$mres" "$cres" "$map"
mv "$out.tmp" "$out"
