#!/usr/bin/env bash
# The band's two ends as curves (make map): the tables and the results of the two curve runs
# (swim.integrator = "curve", docs/continuation.md), one in frame.epsilon, one in material.gamma_FvK.
# Usage: curve.sh EPS.h5 EPSUP.h5 GAMMA.h5 EPS.txt EPSUP.txt GAMMA.txt RESULTS.tsv [MAP.tsv [FIG8.h5 FIG8EPS.tsv]]
#   EPS.h5     the curve in epsilon down from fig 10's value (the limit epsilon -> 0)
#   EPSUP.h5   the curve in epsilon up from it (the map's range)
#   GAMMA.h5   the curve in gamma_FvK
#   *.txt      each run's curve/ series as text columns (snapdisk export), for the figure
#   MAP.tsv    the map's table (table.sh): the epsilon curves' points at its cells (same epsilon and
#              gamma_FvK, to 1e-9 relative) are compared with its kramers runs (map_cells_compared,
#              map_max_diff_alpha_c_f, map_max_diff_alpha_c3_f)
#   FIG8.h5    a curve in epsilon on fig 8's disk, FIG8EPS.tsv fig-8-eps's table (epsilon, alpha_c_f,
#              alpha_c3_f_fold, ...): its rows at the curve's points compared (fig8_eps_compared,
#              fig8_eps_max_diff_alpha_c_f, fig8_eps_max_diff_alpha_c3_f)
#   RESULTS.tsv          key, value, unit, description (docs/map.md lists the keys)
# The low-epsilon power law is fitted over the points within two decades of the curve's smallest
# epsilon, the upper one over those within two decades of its largest; the local exponent is the
# slope between the two smallest. A key whose run has no such number is left out.
set -euo pipefail
eh5=${1:?usage: curve.sh EPS.h5 EPSUP.h5 GAMMA.h5 EPS.txt EPSUP.txt GAMMA.txt RESULTS.tsv}; uh5=${2:?}; gh5=${3:?}
etxt=${4:?}; utxt=${5:?}; gtxt=${6:?}; out=${7:?}; map=${8:-}; f8h5=${9:-}; f8tab=${10:-}
bin=./bin/snapdisk
for f in "$eh5" "$uh5" "$gh5"; do [ -r "$f" ] || { echo "curve.sh: no run $f" >&2; exit 1; }; done
par() { "$bin" results "$1" | awk -F'\t' -v k="$2" '$1 == k {print $2; f = 1} END {exit !f}'; }
[ "$(par "$eh5" curve_parameter)" = 0 ] || { echo "curve.sh: $eh5 is not a curve in frame.epsilon (curve_parameter)" >&2; exit 1; }
[ "$(par "$uh5" curve_parameter)" = 0 ] || { echo "curve.sh: $uh5 is not a curve in frame.epsilon (curve_parameter)" >&2; exit 1; }
[ "$(par "$gh5" curve_parameter)" = 1 ] || { echo "curve.sh: $gh5 is not a curve in material.gamma_FvK (curve_parameter)" >&2; exit 1; }
rm -f "$etxt.tmp" "$utxt.tmp" "$gtxt.tmp" "$out.tmp"
"$bin" export "$eh5" curve > "$etxt.tmp"
"$bin" export "$uh5" curve > "$utxt.tmp"
"$bin" export "$gh5" curve > "$gtxt.tmp"
sigma=$(h5dump -m %.17g -a /frame.sigma "$eh5" | awk '/\(0\)/ {print $2; exit}')
{
  # the epsilon curve: columns by the export header (p alpha_c_f alpha_c3_f band_width ... direction dz_fold)
  awk -v sigma="$sigma" '
    /^# p\[/ { for (i = 2; i <= NF; i++) { n = $i; sub(/\[.*/, "", n); c[n] = i - 1 } next }
    /^#/ || !NF { next }
    { m++; P[m] = $c["p"]; B[m] = $c["band_width"]; D[m] = $c["direction"]; Z[m] = $c["dz_fold"] }
    function fit(lo, hi, Y, absy,   i, x, y, n, sx, sy, sxx, sxy) {
      for (i = 1; i <= m; i++) {
        if (P[i] < lo || P[i] > hi) continue
        y = absy ? (Y[i] < 0 ? -Y[i] : Y[i]) : Y[i]
        if (!(P[i] > 0 && y > 0)) continue
        x = log(P[i]); y = log(y); n++; sx += x; sy += y; sxx += x * x; sxy += x * y
      }
      return n < 2 ? "nan" : (n * sxy - sx * sy) / (n * sxx - sx * sx)
    }
    END {
      lo = hi = P[1]; ilo = 1
      for (i = 1; i <= m; i++) { if (P[i] < lo) { lo = P[i]; ilo = i } if (P[i] > hi) hi = P[i] }
      j = 0; for (i = 1; i <= m; i++) if (i != ilo && (j == 0 || P[i] < P[j])) j = i
      printf "band_exponent_epsilon\t%.6g\t1\tk in band_width ~ epsilon^k, least squares in ln-ln over the curve points within two decades of its smallest epsilon (%g .. %g)\n", fit(lo, 100.000001 * lo, B, 0), lo, 100 * lo
      printf "band_exponent_epsilon_upper\t%.6g\t1\tthe same over the points within two decades of its largest epsilon (%g .. %g)\n", fit(hi / 100.000001, hi, B, 0), hi / 100, hi
      printf "band_exponent_epsilon_local_min\t%.6g\t1\tthe slope of ln band_width against ln epsilon between the two smallest epsilon (%g, %g)\n", log(B[j] / B[ilo]) / log(P[j] / P[ilo]), P[ilo], P[j]
      printf "direction_exponent_epsilon\t%.6g\t1\tk in |direction| ~ epsilon^k over the points within two decades of the smallest epsilon (1: the cubic coefficient is the attraction'"'"'s, linear in epsilon)\n", fit(lo, 100.000001 * lo, D, 1)
      printf "epsilon_min\t%.6g\tk_out R^-2\tthe curve'"'"'s smallest epsilon\n", lo
      printf "band_width_at_epsilon_min\t%.6g\t1\tthe band width there\n", B[ilo]
      printf "dz_fold_over_sigma_at_epsilon_min\t%.6g\t1\tthe fold state'"'"'s height over frame.sigma there (the normal form of the bifurcation holds where it is << 1)\n", Z[ilo] / sigma
      printf "dz_fold_over_sigma_at_epsilon_max\t%.6g\t1\tthe same at the largest epsilon\n", Z[1] / sigma
    }' "$etxt.tmp"
  get() { local v; if v=$(par "$1" "$2"); then printf '%s\t%s\t%s\t%s\n' "$3" "$v" "$4" "$5"; fi; }
  get "$eh5" cusp_epsilon cusp_epsilon 'k_out R^-2' 'where the band closes in epsilon (the curve run: subcritical at every point, the band'"'"'s power law vanishing at epsilon = 0 gives 0)'
  get "$eh5" direction_sign_changes direction_sign_changes_epsilon 1 'changes of sign of the initial direction along the epsilon curve'
  get "$eh5" band_width_start band_width_at_paper 1 'the band width at the epsilon curve'"'"'s start: fig 10'"'"'s scene epsilon at the map'"'"'s h/R = 0.1'
  get "$eh5" alpha_c_f_start alpha_c_f_at_paper 1 'alpha_c,f there'
  get "$eh5" alpha_c3_f_start alpha_c3_f_at_paper 1 'alpha_c3,f there'
  get "$uh5" alpha_c_f_end alpha_c_f_at_epsilon_up_end 1 'alpha_c,f at the upward epsilon curve'"'"'s end'
  get "$uh5" alpha_c3_f_end alpha_c3_f_at_epsilon_up_end 1 'alpha_c3,f there'
  get "$uh5" band_width_end band_width_at_epsilon_up_end 1 'the band width there'
  get "$uh5" direction_sign_changes direction_sign_changes_epsilon_up 1 'changes of sign of the initial direction along the upward epsilon curve'
  get "$gh5" cusp_p cusp_gamma_FvK 1 'where the initial direction changes sign along the gamma_FvK curve'
  get "$gh5" direction_sign_changes direction_sign_changes_gamma_FvK 1 'changes of sign of the initial direction along the gamma_FvK curve'
  get "$gh5" mode_crossing_p mode_crossing_gamma_FvK 1 'gamma_FvK beyond which another (non-axisymmetric) mode loses stability before the followed one: the one-parameter protocol finds no band there'
  if mc=$(par "$gh5" mode_crossing_p); then
    awk -v g="$mc" 'BEGIN {printf "mode_crossing_h_over_R\t%.6g\t1\tthe same as h/R = sqrt(12 (1 - nu^2) / gamma_FvK), nu = 1/3\n", sqrt(12 * (1 - 1.0 / 9) / g)}'
  fi
  get "$gh5" points_not_first points_not_first_gamma_FvK 1 'points of the gamma_FvK curve past that crossing'
  get "$gh5" band_width_start band_width_at_gamma_start 1 'the band width at the gamma_FvK curve'"'"'s start'
  get "$gh5" band_width_end band_width_at_gamma_end 1 'the band width (of the followed mode) at its end'
  get "$gh5" alpha_c_f_start alpha_c_f_at_gamma_start 1 'alpha_c,f at the gamma_FvK curve'"'"'s start'
  get "$gh5" alpha_c_f_end alpha_c_f_at_gamma_end 1 'alpha_c,f (of the followed mode) at its end'
  # one more point against one more one-parameter band (each curve without its first point)
  awk '/^# p\[/ { for (i = 2; i <= NF; i++) { n = $i; sub(/\[.*/, "", n); c[n] = i - 1 } r = 0; next }
       /^#/ || !NF { next }
       { r++; if (r > 1 && c["wall_kramers"] && $c["wall_kramers"] > 0) { w += $c["wall_point"]; k += $c["wall_kramers"] } }
       END { if (k > 0) printf "cost_continued_point_over_one_param\t%.6g\t1\tthe same without each curve first point (whose start is a one-parameter band): one more point of a curve against one more one-parameter band\n", w / k }' \
      "$etxt.tmp" "$utxt.tmp" "$gtxt.tmp"
  # the epsilon curves at the map's cells
  if [ -n "$map" ]; then
    [ -r "$map" ] || { echo "curve.sh: no map table $map" >&2; exit 1; }
    for f in "$eh5" "$uh5"; do
      g=$(h5dump -m %.17g -a /material.gamma_FvK "$f" | awk '/\(0\)/ {print $2; exit}')
      "$bin" export "$f" curve | awk -v g="$g" '!/^#/ && NF {print g "\t" $1 "\t" $2 "\t" $3}'
    done | awk -F'\t' -v map="$map" '
      function near(a, b) { return (a - b <= 1e-9 * (a > 0 ? a : -a)) && (b - a <= 1e-9 * (a > 0 ? a : -a)) }
      BEGIN { while ((getline line < map) > 0) { if (line ~ /^#/) continue; split(line, f, "\t"); if (f[7] + 0 > 0) { n++; E[n] = f[1]; G[n] = f[3]; A[n] = f[5]; B[n] = f[6] } } }
      { for (i = 1; i <= n; i++) if (near($1 + 0, G[i] + 0) && near($2 + 0, E[i] + 0)) {
          m++; d = $3 - A[i]; d = d < 0 ? -d : d; dc = d > dc ? d : dc; d = $4 - B[i]; d = d < 0 ? -d : d; df = d > df ? d : df } }
      END {
        printf "map_cells_compared\t%d\t1\tthe map cells (with a band) that are points of the epsilon curves\n", m
        if (m) {
          printf "map_max_diff_alpha_c_f\t%.6g\t1\tthe largest |alpha_c,f of the curve - the map cell kramers run| there\n", dc
          printf "map_max_diff_alpha_c3_f\t%.6g\t1\tthe same for alpha_c3,f\n", df
        }
      }'
  fi
  # fig 8's disk against fig-8-eps (same epsilon to 1e-9 relative)
  if [ -n "$f8h5" ]; then
    [ -r "$f8h5" ] && [ -r "$f8tab" ] || { echo "curve.sh: no $f8h5 or $f8tab" >&2; exit 1; }
    "$bin" export "$f8h5" curve | awk -v tab="$f8tab" '
      function near(a, b) { return (a - b <= 1e-9 * (a > 0 ? a : -a)) && (b - a <= 1e-9 * (a > 0 ? a : -a)) }
      BEGIN { while ((getline line < tab) > 0) { if (line ~ /^#/) continue; split(line, f, "\t"); n++; E[n] = f[1]; A[n] = f[2]; B[n] = f[3] } }
      !/^#/ && NF { for (i = 1; i <= n; i++) if (near($1 + 0, E[i] + 0)) {
          m++; d = $2 - A[i]; d = d < 0 ? -d : d; dc = d > dc ? d : dc; d = $3 - B[i]; d = d < 0 ? -d : d; df = d > df ? d : df } }
      END {
        printf "fig8_eps_compared\t%d\t1\tfig-8-eps rows (its one-parameter continuations of fig 8 disk) that are points of the curve on that disk\n", m
        if (m) {
          printf "fig8_eps_max_diff_alpha_c_f\t%.6g\t1\tthe largest |alpha_c,f of the curve - the fig-8-eps row| there (the table prints 10 digits)\n", dc
          printf "fig8_eps_max_diff_alpha_c3_f\t%.6g\t1\tthe same for alpha_c3,f against the rows alpha_c3_f_fold\n", df
        }
      }'
  fi
  # the three runs together
  for f in "$eh5" "$uh5" "$gh5"; do
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(par "$f" curve_points)" "$(par "$f" max_diff_alpha_c_f)" "$(par "$f" max_diff_alpha_c3_f)" \
      "$(par "$f" cost_two_param_over_one_param)" "$(par "$f" wall_one_param)" "$(par "$f" wall_curve)" "$(par "$f" one_param_failed)"
  done | awk -F'\t' '{ n += $1; d = $2 > d ? $2 : d; f = $3 > f ? $3 : f; cw += $4 * $5; w += $5; c += $6; k += $7 }
    END {
      printf "curve_points\t%d\t1\tpoints of the three curves\n", n
      printf "curve_max_diff_alpha_c_f\t%.6g\t1\tthe largest |alpha_c,f - the one-parameter band at the same point| over the curves (points with a band)\n", d
      printf "curve_max_diff_alpha_c3_f\t%.6g\t1\tthe same for alpha_c3,f\n", f
      printf "curve_one_param_compared\t%d\t1\tpoints compared (the one-parameter protocol finds a band there)\n", n - k
      printf "cost_two_param_over_one_param\t%s\t1\tthe wall time of the curves over the one-parameter bands at the same points, in the same runs\n", (w > 0 ? sprintf("%.6g", cw / w) : "nan")
      printf "wall_curves\t%.6g\ts\tthe locations of the curves (each start band included)\n", c
      printf "wall_one_param_bands\t%.6g\ts\tthe one-parameter bands at the compared points\n", w
    }'
} > "$out.tmp"
mv "$etxt.tmp" "$etxt"; mv "$utxt.tmp" "$utxt"; mv "$gtxt.tmp" "$gtxt"; mv "$out.tmp" "$out"
echo "curve.sh: $out ($(wc -l < "$out") keys)" >&2
