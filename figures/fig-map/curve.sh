#!/usr/bin/env bash
# The band's two ends as curves (make map): the tables and the results of the two curve runs
# (swim.integrator = "curve", docs/continuation.md), one in frame.epsilon, one in material.gamma_FvK.
# Usage: curve.sh EPS.h5 GAMMA.h5 EPS.txt GAMMA.txt RESULTS.tsv
#   EPS.txt, GAMMA.txt   each run's curve/ series as text columns (snapdisk export), for the figure
#   RESULTS.tsv          key, value, unit, description (docs/map.md lists the keys)
# The low-epsilon power law is fitted over the points within two decades of the curve's smallest
# epsilon, the upper one over those within two decades of its largest; the local exponent is the
# slope between the two smallest. A key whose run has no such number is left out.
set -euo pipefail
eh5=${1:?usage: curve.sh EPS.h5 GAMMA.h5 EPS.txt GAMMA.txt RESULTS.tsv}; gh5=${2:?}; etxt=${3:?}; gtxt=${4:?}; out=${5:?}
bin=./bin/snapdisk
for f in "$eh5" "$gh5"; do [ -r "$f" ] || { echo "curve.sh: no run $f" >&2; exit 1; }; done
par() { "$bin" results "$1" | awk -F'\t' -v k="$2" '$1 == k {print $2; f = 1} END {exit !f}'; }
[ "$(par "$eh5" curve_parameter)" = 0 ] || { echo "curve.sh: $eh5 is not a curve in frame.epsilon (curve_parameter)" >&2; exit 1; }
[ "$(par "$gh5" curve_parameter)" = 1 ] || { echo "curve.sh: $gh5 is not a curve in material.gamma_FvK (curve_parameter)" >&2; exit 1; }
rm -f "$etxt.tmp" "$gtxt.tmp" "$out.tmp"
"$bin" export "$eh5" curve > "$etxt.tmp"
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
  get "$eh5" band_width_start band_width_at_paper 1 'the band width at the epsilon curve'"'"'s start (fig 10'"'"'s scene epsilon)'
  get "$eh5" alpha_c_f_start alpha_c_f_at_paper 1 'alpha_c,f there'
  get "$eh5" alpha_c3_f_start alpha_c3_f_at_paper 1 'alpha_c3,f there'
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
  # both runs together
  ne=$(par "$eh5" curve_points); ng=$(par "$gh5" curve_points)
  awk -v ne="$ne" -v ng="$ng" \
      -v d1="$(par "$eh5" max_diff_alpha_c_f)" -v d2="$(par "$gh5" max_diff_alpha_c_f)" \
      -v f1="$(par "$eh5" max_diff_alpha_c3_f)" -v f2="$(par "$gh5" max_diff_alpha_c3_f)" \
      -v r1="$(par "$eh5" cost_two_param_over_one_param)" -v r2="$(par "$gh5" cost_two_param_over_one_param)" \
      -v w1="$(par "$eh5" wall_one_param)" -v w2="$(par "$gh5" wall_one_param)" \
      -v c1="$(par "$eh5" wall_curve)" -v c2="$(par "$gh5" wall_curve)" \
      -v k1="$(par "$eh5" one_param_failed)" -v k2="$(par "$gh5" one_param_failed)" 'BEGIN {
    printf "curve_points\t%d\t1\tpoints of both curves\n", ne + ng
    printf "curve_max_diff_alpha_c_f\t%.6g\t1\tthe largest |alpha_c,f - the one-parameter band'"'"'s| over both curves (points with a band)\n", (d1 > d2 ? d1 : d2)
    printf "curve_max_diff_alpha_c3_f\t%.6g\t1\tthe same for alpha_c3,f\n", (f1 > f2 ? f1 : f2)
    printf "curve_one_param_compared\t%d\t1\tpoints compared (the one-parameter protocol finds a band)\n", ne + ng - k1 - k2
    printf "cost_two_param_over_one_param\t%.6g\t1\tthe curves'"'"' wall time over the one-parameter bands'"'"' at the same points, in the same runs\n", (r1 * w1 + r2 * w2) / (w1 + w2)
    printf "wall_curves\t%.6g\ts\tthe two curves'"'"' locations\n", c1 + c2
    printf "wall_one_param_bands\t%.6g\ts\tthe one-parameter bands at the compared points\n", w1 + w2
  }'
} > "$out.tmp"
mv "$etxt.tmp" "$etxt"; mv "$gtxt.tmp" "$gtxt"; mv "$out.tmp" "$out"
echo "curve.sh: $out ($(wc -l < "$out") keys)" >&2
