#!/usr/bin/env bash
# The designer's map's tables (make map), from the cell records of figures/fig-map/cell.sh.
# Usage: table.sh DIR PUBLISHED MAP.tsv RESULTS.tsv 'EPS...' 'H...'
#   DIR        the runs' folder: kramers-e<EPS>-h<H>.tsv and rate-e<EPS>-h<H>.tsv for every cell
#   PUBLISHED  data/published.tsv (the published net per cycle: fig10_dz_com_all_cycles_abs / fig10_cycles)
# MAP.tsv: one row per cell (thickness, then epsilon, as listed), nan where a value does not exist:
#   alpha_c_f      the kramers run's; where it found no band, the dynamic run's own (both locate the
#                  flat branch's instability by Brent on lambda_min on the same mesh)
#   alpha_c3_f     the fold of the dome branch (the band's lower end), kramers
#   band_width     alpha_c_f - alpha_c3_f; 0 where the kramers run found no band (status no_band) at an
#                  axisymmetric first instability; nan where the first instability is not axisymmetric
#                  (flag first_mode_nonaxisymmetric: the kramers run follows the branch of that mode,
#                  which does not turn back, and the dome's band lies beyond; its no_band is no reading)
#   net_per_cycle_rate_Y10kPa, alpha_snap_up_rate_Y10kPa   the dynamic run's dz_com_per_cycle, alpha_snap_up
#   delay          (alpha_snap_up - alpha_c_f) / (alpha_c_f - 1), the dynamic run's alpha_c_f
#   wall_*         each run's wall time [s] (cell.sh: the whole snapdisk run)
#   status_*       cell.sh's status of each run (ok, no_band, mesh_folded, failed)
#   flags          comma separated, '-' for none:
#                  acf_near_alpha_max   alpha_c_f - 1 > ACF_NEAR (alpha_max - 1): the band sits in the
#                                       last quarter of the swelling range
#                  snap_near_alpha_max  alpha_snap_up - 1 > SNAP_NEAR (alpha_max - 1)
#                  no_snap              the dynamic run ended ok without a snap up
#                  not_periodic         no cycle of the dynamic run returned to its start (periodic_reached 0)
#                  no_snap_down         the dynamic run ended ok without a snap down (no alpha_snap_down)
#                  first_mode_nonaxisymmetric   the flat state's first unstable mode at alpha_c_f is not
#                                       axisymmetric (the dynamic run's critical_mode_axisymmetry < AXI_MIN)
# RESULTS.tsv: key, value, unit, description (see the descriptions).
set -euo pipefail
dir=${1:?usage: table.sh DIR PUBLISHED MAP.tsv RESULTS.tsv 'EPS...' 'H...'}; pub=${2:?}; map=${3:?}; res=${4:?}
eps_list=${5:?}; h_list=${6:?}
files=()
for h in $h_list; do for e in $eps_list; do
  for p in kramers rate; do f=$dir/$p-e$e-h$h.tsv; [ -r "$f" ] || { echo "table.sh: no $f" >&2; exit 1; }; files+=("$f"); done
done; done
awk -F'\t' -v map="$map.tmp" -v res="$res.tmp" -v eps_list="$eps_list" -v h_list="$h_list" -v pubf="$pub" \
    -v ACF_NEAR=0.75 -v SNAP_NEAR=0.9 -v AXI_MIN=0.5 '
  FILENAME == pubf { if (!/^#/) pub[$1] = $2; next }
  { f = FILENAME; sub(/.*\//, "", f); sub(/\.tsv$/, "", f); v[f, $1] = $2; seen[f, $1] = 1 }
  function get(f, k) { return ((f, k) in seen && v[f, k] != "") ? v[f, k] : "nan" }
  function num(s) { return s == "nan" ? 0 : s + 0 }
  function isnum(s) { return s != "nan" && s != "" }
  function g(x) { return x == "nan" ? "nan" : sprintf("%.10g", x) }
  END {
    ne = split(eps_list, E, " "); nh = split(h_list, H, " ")
    print "# epsilon[k_out R^-2]\th_over_R\tgamma_FvK\talpha_max\talpha_c_f\talpha_c3_f\tband_width\tnet_per_cycle_rate_Y10kPa[R]\talpha_snap_up_rate_Y10kPa\tdelay\twall_kramers[s]\twall_rate_Y10kPa[s]\tstatus_kramers\tstatus_rate_Y10kPa\tflags" > map
    nc = 0; nbad = 0; nflag = 0; nnoband = 0; nnonaxi = 0; nkok = 0; wk = 0; wr = 0; wmax = 0; best = -1; ubest = -1
    for (i = 1; i <= nh; i++) for (j = 1; j <= ne; j++) {
      k = "kramers-e" E[j] "-h" H[i]; r = "rate-e" E[j] "-h" H[i]; nc++
      sk = get(k, "status"); sr = get(r, "status")
      acf = (sk == "ok") ? get(k, "alpha_c_f") : get(r, "alpha_c_f")
      ac3 = (sk == "ok") ? get(k, "alpha_c3_f") : "nan"
      ax = get(r, "critical_mode_axisymmetry"); nonaxi = isnum(ax) && ax + 0 < AXI_MIN
      bw = (sk == "ok") ? get(k, "band_width") : (sk == "no_band" && !nonaxi ? 0 : "nan")
      amax = get(r, "alpha_max"); if (amax == "nan") amax = get(k, "alpha_max")
      net = (sr == "ok") ? get(r, "dz_com_per_cycle") : "nan"
      asu = (sr == "ok") ? get(r, "alpha_snap_up") : "nan"
      acfr = get(r, "alpha_c_f")
      dl = (isnum(asu) && isnum(acfr)) ? (asu - acfr) / (acfr - 1) : "nan"
      fl = ""
      if (isnum(acf) && isnum(amax) && acf - 1 > ACF_NEAR * (amax - 1)) fl = fl ",acf_near_alpha_max"
      if (isnum(asu) && isnum(amax) && asu - 1 > SNAP_NEAR * (amax - 1)) fl = fl ",snap_near_alpha_max"
      if (sr == "ok" && !isnum(asu)) fl = fl ",no_snap"
      if (sr == "ok" && get(r, "periodic_reached") == "0") fl = fl ",not_periodic"
      if (sr == "ok" && isnum(asu) && !isnum(get(r, "alpha_snap_down"))) fl = fl ",no_snap_down"
      if (nonaxi) fl = fl ",first_mode_nonaxisymmetric"
      fl = (fl == "") ? "-" : substr(fl, 2)
      if (fl != "-") nflag++
      if ((sk != "ok" && sk != "no_band") || sr != "ok") nbad++
      if (sk == "no_band" && !nonaxi) nnoband++
      if (nonaxi) nnonaxi++
      if (sk == "ok") nkok++
      a = num(get(k, "wall_run")); b = num(get(r, "wall_run")); wk += a; wr += b; if (a + b > wmax) wmax = a + b
      printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", E[j], get(k, "h_over_R"), get(k, "gamma_FvK"), amax, acf, ac3, \
        bw == "nan" ? "nan" : g(bw), net, asu, g(dl), get(k, "wall_run"), get(r, "wall_run"), sk, sr, fl > map
      if (isnum(net) && (best < 0 || (net < 0 ? -net : net) > best)) { best = net < 0 ? -net : net; bn = net; be = E[j]; bh = get(k, "h_over_R"); bs = asu; bd = dl; bf = fl }
      if (isnum(net) && fl == "-" && (ubest < 0 || (net < 0 ? -net : net) > ubest)) { ubest = net < 0 ? -net : net; ubn = net; ube = E[j]; ubh = get(k, "h_over_R"); ubs = asu; ubd = dl }
      NET[i, j] = (fl == "-") ? net : "nan"; BW[i, j] = bw; SK[i, j] = nonaxi ? "nonaxi" : sk; nb = get(r, "n_B"); if (nb == "nan") nb = get(k, "n_B"); if (nb != "nan") NB = nb
      if (get(r, "period") != "nan") TSW = get(r, "period")
    }
    o = res
    printf "map_cells\t%d\t1\tcells of the map (epsilon x h/R): %d x %d\n", nc, ne, nh > o
    printf "map_n_B\t%s\t1\tmesh.n_B of the runs\n", NB > o
    printf "map_T_sw\t%s\teta R / k_out\tthe period swim.T_sw of the dynamic runs (the paper period at Y = 10 kPa of the disk of fig 10, RATE_T_PAPER_Y10KPA)\n", TSW > o
    printf "map_cells_band\t%d\t1\tcells whose kramers run found a band (status ok)\n", nkok > o
    printf "map_cells_no_band\t%d\t1\tcells whose kramers run found no band (a supercritical bifurcation: band_width 0)\n", nnoband > o
    printf "map_cells_nonaxisymmetric\t%d\t1\tcells whose first instability is not axisymmetric (flag first_mode_nonaxisymmetric: no band reading)\n", nnonaxi > o
    printf "map_cells_failed\t%d\t1\tcells with a run that failed or folded its mesh (status failed or mesh_folded; its values nan)\n", nbad > o
    printf "map_cells_flagged\t%d\t1\tcells with a flag (map.tsv column flags, e.g. acf_near_alpha_max)\n", nflag > o
    if (best >= 0) {
      printf "net_abs_max\t%.10g\tR\tthe largest |net per cycle| of the map (dynamic protocol at T_sw, the rate picks the snap point)\n", best > o
      printf "net_abs_max_signed\t%s\tR\tthat net with its sign (negative: towards -z)\n", bn > o
      printf "net_abs_max_epsilon\t%s\tk_out R^-2\tits cell: frame.epsilon\n", be > o
      printf "net_abs_max_h_over_R\t%s\t1\tits cell: h/R\n", bh > o
      printf "net_abs_max_alpha_snap_up\t%s\t1\tits alpha_snap_up\n", bs > o
      printf "net_abs_max_delay\t%s\t1\tits delay (alpha_snap_up - alpha_c_f) / (alpha_c_f - 1)\n", g(bd) > o
      printf "net_abs_max_flags\t%s\t\tits flags (map.tsv)\n", bf > o
    }
    if (ubest >= 0) {
      printf "net_abs_max_unflagged\t%.10g\tR\tthe largest |net per cycle| among the cells without a flag\n", ubest > o
      printf "net_abs_max_unflagged_signed\t%s\tR\tthat net with its sign\n", ubn > o
      printf "net_abs_max_unflagged_epsilon\t%s\tk_out R^-2\tits cell: frame.epsilon\n", ube > o
      printf "net_abs_max_unflagged_h_over_R\t%s\t1\tits cell: h/R\n", ubh > o
      printf "net_abs_max_unflagged_alpha_snap_up\t%s\t1\tits alpha_snap_up\n", ubs > o
      printf "net_abs_max_unflagged_delay\t%s\t1\tits delay\n", g(ubd) > o
    }
    if ("fig10_dz_com_all_cycles_abs" in pub && "fig10_cycles" in pub)
      printf "net_published_per_cycle\t%.10g\tR\tthe published net per cycle: fig10_dz_com_all_cycles_abs / fig10_cycles of data/published.tsv\n", pub["fig10_dz_com_all_cycles_abs"] / pub["fig10_cycles"] > o
    # where the band closes along epsilon at each thickness: the bracket (the largest epsilon without a
    # band below the smallest with one) and the zero of the line through the two smallest epsilons with a band
    for (i = 1; i <= nh; i++) {
      lo = "nan"; hi = "nan"; e1 = ""; e2 = ""
      for (j = 1; j <= ne; j++) if (SK[i, j] == "ok" && BW[i, j] != "nan") { if (e1 == "") e1 = j; else if (e2 == "") e2 = j; if (hi == "nan") hi = E[j] }
      if (hi != "nan") for (j = 1; j <= ne; j++) if (SK[i, j] == "no_band" && E[j] + 0 < hi + 0) lo = E[j]
      hh = get("kramers-e" E[1] "-h" H[i], "h_over_R")
      for (j = 1; j <= ne; j++) if (SK[i, j] == "nonaxi") {
        printf "band_reading_ends_h%s\t%s\tk_out R^-2\th/R = %s: the smallest epsilon whose first instability is not axisymmetric (no band reading from there on)\n", H[i], E[j], hh > o; break }
      if (hi == "nan") {
        printf "band_closes_h%s\tnan\tk_out R^-2\th/R = %s: no band at any epsilon of the grid\n", H[i], hh > o; continue }
      if (lo == "nan") {
        printf "band_closes_h%s\tnan\tk_out R^-2\th/R = %s: the band is open at every epsilon of the grid from %s on (it does not close within the grid)\n", H[i], hh, hi > o; continue }
      printf "band_closes_above_h%s\t%s\tk_out R^-2\th/R = %s: the largest epsilon without a band (the bifurcation supercritical) below the smallest with one\n", H[i], lo, hh > o
      printf "band_closes_below_h%s\t%s\tk_out R^-2\th/R = %s: the smallest epsilon with a band\n", H[i], hi, hh > o
      if (e2 != "") {
        x1 = E[e1] + 0; x2 = E[e2] + 0; y1 = BW[i, e1] + 0; y2 = BW[i, e2] + 0
        if (y2 != y1) printf "band_closes_line_h%s\t%.6g\tk_out R^-2\th/R = %s: where the line through band_width at epsilon = %s and %s reaches 0\n", H[i], x1 - y1 * (x2 - x1) / (y2 - y1), hh, E[e1], E[e2] > o
        if (y1 > 0) printf "band_width_slope_h%s\t%.6g\tR^2 k_out^-1\th/R = %s: band_width / epsilon at epsilon = %s\n", H[i], y1 / x1, hh, E[e1] > o
      }
    }
    # the levers: the spread of |net| along each axis of the grid (max over min of |net| among a row
    # of cells with a value and no flag), the largest over the rows of each axis
    re = 0; rh = 0
    for (i = 1; i <= nh; i++) { mx = 0; mn = -1; for (j = 1; j <= ne; j++) if (isnum(NET[i, j])) { a = NET[i, j] < 0 ? -NET[i, j] : NET[i, j]; if (a > mx) mx = a; if (mn < 0 || a < mn) mn = a }
      if (mn > 0 && mx / mn > re) { re = mx / mn; reh = get("kramers-e" E[1] "-h" H[i], "h_over_R") } }
    for (j = 1; j <= ne; j++) { mx = 0; mn = -1; for (i = 1; i <= nh; i++) if (isnum(NET[i, j])) { a = NET[i, j] < 0 ? -NET[i, j] : NET[i, j]; if (a > mx) mx = a; if (mn < 0 || a < mn) mn = a }
      if (mn > 0 && mx / mn > rh) { rh = mx / mn; rhe = E[j] } }
    if (re > 0) printf "net_spread_epsilon\t%.6g\t1\tthe largest max |net| / min |net| along epsilon at one thickness, cells without a flag (at h/R = %s)\n", re, reh > o
    if (rh > 0) printf "net_spread_h\t%.6g\t1\tthe largest max |net| / min |net| along h/R at one epsilon, cells without a flag (at epsilon = %s)\n", rh, rhe > o
    printf "wall_map_total\t%.1f\ts\tthe grid run time: the sum of the wall times of all runs (kramers and dynamic, one run after another)\n", wk + wr > o
    printf "wall_map_kramers\t%.1f\ts\tthe sum over the kramers runs\n", wk > o
    printf "wall_map_rate\t%.1f\ts\tthe sum over the dynamic runs\n", wr > o
    printf "wall_map_cell_max\t%.1f\ts\tthe costliest cell (its two runs)\n", wmax > o
  }' "$pub" "${files[@]}"
mv "$map.tmp" "$map"
mv "$res.tmp" "$res"
