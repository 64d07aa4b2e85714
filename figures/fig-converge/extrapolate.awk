# Richardson extrapolation of each quantity of data/QUALITY/converge.tsv (key, level, value, runs with a
# reading) in h = 1/level, the levels finest last. With the model f(h) = f_inf + C h^p:
#   the observed order p from three consecutive levels, solving
#     (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p)      (bisection, 0.05 <= p <= 12),
#   once from the three finest levels (p, KEY_order) and once from the three coarsest (KEY_order_coarse);
#   f_inf = f3 + (f3 - f2) h3^p / (h2^p - h3^p) from each triple; KEY_inf is the finest triple's,
#   KEY_inf_err the difference between the two triples' extrapolations.
# Not converged (KEY_converged = 0, KEY_inf and KEY_inf_err nan, the values at each level still
# written, and KEY_spread, half their range): a level without a value, a fit whose set of runs changes with the level, a sequence
# that is not monotone, no order in that range, or orders of the two triples more than a factor
# 1.5 apart. Output: the results format (name, value, unit, words).
# Beside it, for every quantity with a value at four or more levels from one set of runs, monotone or
# not, the least-squares limit for scattered levels (each level is its own Delaunay mesh, so its
# error has a part that does not fall smoothly with h): f = f_inf + C h^p fitted to all levels for
# p = 1 and p = 2, the p with the smaller residual standard deviation s kept (KEY_lsq_order, KEY_lsq_sigma);
# KEY_lsq_inf its intercept; KEY_lsq_inf_err = the intercept's standard error + |f_inf(p=1) - f_inf(p=2)|,
# the statistical and the model part of its error.
function ratio(p, h1, h2, h3) { return (h1 ^ p - h2 ^ p) / (h2 ^ p - h3 ^ p) }
function order(f1, f2, f3, h1, h2, h3,    r, lo, hi, mid, k) {
  if (f2 == f3) return "nan"
  r = (f1 - f2) / (f2 - f3)
  lo = 0.05; hi = 12
  if (!(r > ratio(lo, h1, h2, h3) && r < ratio(hi, h1, h2, h3))) return "nan"
  for (k = 0; k < 200; k++) { mid = 0.5 * (lo + hi); if (ratio(mid, h1, h2, h3) < r) lo = mid; else hi = mid }
  return 0.5 * (lo + hi)
}
function limit(f2, f3, h2, h3, p) { return f3 + (f3 - f2) * h3 ^ p / (h2 ^ p - h3 ^ p) }
function abs_(v) { return v < 0 ? -v : v }
# least squares of F[k, 1..n] on x = (1/L)^p: sets LF0 (intercept), LS (residual sd), LSE (its standard error)
function lsq(k, n, p,    i, x, xb, fb, sxx, sxf, c, r, ssr) {
  xb = fb = 0
  for (i = 1; i <= n; i++) { x = (1 / L[k, i]) ^ p; xb += x; fb += F[k, i] }
  xb /= n; fb /= n; sxx = sxf = 0
  for (i = 1; i <= n; i++) { x = (1 / L[k, i]) ^ p; sxx += (x - xb) ^ 2; sxf += (x - xb) * (F[k, i] - fb) }
  c = sxf / sxx; LF0 = fb - c * xb; ssr = 0
  for (i = 1; i <= n; i++) { r = F[k, i] - LF0 - c * (1 / L[k, i]) ^ p; ssr += r * r }
  LS = sqrt(ssr / (n - 2)); LSE = LS * sqrt(1 / n + xb * xb / sxx)
}
!/^#/ && NF >= 3 {
  if (!($1 in N)) { K[++nk] = $1; N[$1] = 0 }
  i = ++N[$1]; L[$1, i] = $2; F[$1, i] = $3; C[$1, i] = $4
}
END {
  for (j = 1; j <= nk; j++) {
    k = K[j]; n = N[k]; why = ""
    for (i = 1; i <= n; i++) {
      printf "%s_%s\t%s\t-\t%s at level %s\n", k, L[k, i], F[k, i], k, L[k, i]
      if (F[k, i] == "nan" && why == "") why = "no value at level " L[k, i]
      if (C[k, i] != C[k, 1] && why == "") why = "the runs with a reading change with the level (" C[k, 1] " at " L[k, 1] ", " C[k, i] " at " L[k, i] ")"
    }
    if (n < 4 && why == "") why = "fewer than four levels"
    pa = pb = "nan"
    if (why == "") {
      s0 = 0
      for (i = 2; i <= n; i++) {
        d = F[k, i] - F[k, i - 1]; s = d > 0 ? 1 : (d < 0 ? -1 : 0)
        if (s == 0 || (s0 != 0 && s != s0)) { why = "not monotone in the level"; break }
        s0 = s
      }
      h1 = 1 / L[k, n - 3]; h2 = 1 / L[k, n - 2]; h3 = 1 / L[k, n - 1]; h4 = 1 / L[k, n]
      f1 = F[k, n - 3]; f2 = F[k, n - 2]; f3 = F[k, n - 1]; f4 = F[k, n]
      pa = order(f1, f2, f3, h1, h2, h3); pb = order(f2, f3, f4, h2, h3, h4)
      if (why == "" && (pa == "nan" || pb == "nan")) why = "no order between 0.05 and 12"
      if (why == "" && (pb / pa > 1.5 || pa / pb > 1.5)) why = sprintf("the order is not stable (%.3g from the coarse triple, %.3g from the fine)", pa, pb)
    }
    # the spread over the levels (half their range), beside the limit or in its place
    lo = hi = ""
    for (i = 1; i <= n; i++) if (F[k, i] != "nan") { v = F[k, i] + 0; if (lo == "" || v < lo) lo = v; if (hi == "" || v > hi) hi = v }
    printf "%s_spread\t%s\t-\thalf the range of %s over the levels\n", k, (lo == "" ? "nan" : sprintf("%.3g", (hi - lo) / 2)), k
    conv = (why == "")
    inf = err = "nan"
    if (conv) {
      ib = limit(f3, f4, h3, h4, pb); ia = limit(f2, f3, h2, h3, pa)
      inf = sprintf("%.10g", ib); err = sprintf("%.3g", abs_(ib - ia))
    }
    printf "%s_inf\t%s\t-\t%s extrapolated to infinite resolution (Richardson, the three finest levels)\n", k, inf, k
    printf "%s_inf_err\t%s\t-\tits error: the difference from the extrapolation of the three coarsest levels\n", k, err
    printf "%s_order\t%s\t1\tobserved order in 1/level, the three finest levels\n", k, (pb == "nan" ? "nan" : sprintf("%.4g", pb))
    printf "%s_order_coarse\t%s\t1\tobserved order in 1/level, the three coarsest levels\n", k, (pa == "nan" ? "nan" : sprintf("%.4g", pa))
    printf "%s_converged\t%d\t1\t%s\n", k, conv, conv ? "converged: monotone, a stable order" : "not converged: " why
    # the least-squares limit (needs four levels from one set of runs, monotone or not)
    li = le = lp = ls = "nan"
    if (n >= 4 && why !~ /^(no value|the runs with|fewer than)/) {
      lsq(k, n, 1); a1 = LF0; s1 = LS; e1 = LSE
      lsq(k, n, 2); a2 = LF0; s2 = LS; e2 = LSE
      if (s1 <= s2) { li = a1; le = e1; lp = 1; ls = s1 } else { li = a2; le = e2; lp = 2; ls = s2 }
      le = le + abs_(a1 - a2)
      li = sprintf("%.10g", li); le = sprintf("%.3g", le); ls = sprintf("%.3g", ls)
    }
    printf "%s_lsq_inf\t%s\t-\t%s at infinite resolution by least squares over all levels (f_inf + C h^p, p = 1 or 2, the better fit)\n", k, li, k
    printf "%s_lsq_inf_err\t%s\t-\tits error: the intercept standard error plus the difference between the p = 1 and p = 2 intercepts\n", k, le
    printf "%s_lsq_order\t%s\t1\tthe order p of that fit\n", k, lp
    printf "%s_lsq_sigma\t%s\t-\tthe residual standard deviation of that fit: the scatter of the levels about it\n", k, ls
  }
}
