#!/usr/bin/env bash
# fig-rate: the dynamic protocol (swim.integrator = "dynamic") on fig 10's disk, against the swelling
# period. Usage: results.sh DATA_DIR TABLE RESULTS RUN...   with RUN = series:file.h5
# (series: scan, lowbias, bias, eps0, seed, sine, modes, and at the fast end rest, periodic, restb,
# sinerest, nftol, nfnb). Each run's period and imperfection are its own recorded attributes
# swim.T_sw and swim.bias, written in the table as mantissa e exponent (1e7, 3e2, 1e-10; the names
# of the results that carry them too). Writes TABLE (a row per run) and RESULTS (the laws).
# The continuation readings of the same disk and mesh come from fig-10-results.tsv (alpha_c,f, the
# fold alpha_c3,f, the nets released at alpha_c,f and at alpha_max); the hydrogel's units from
# data/published.tsv; T* from the bisections named in RATE_STARS (fig-rate-star-rest.tsv, and
# fig-rate-star-restb.tsv at ten times the bias where there is one).
set -euo pipefail
d=$1 table=$2 res=$3
shift 3
sd=./bin/snapdisk
pub=data/published.tsv
f10=$d/fig-10-results.tsv
[ -f "$f10" ] || { echo "figures/fig-rate/results.sh: $f10 is missing" >&2; exit 1; }
# a root attribute (a scene parameter the run used), every digit
attr() { h5dump -m %.17g -a "/$2" "$1" | awk '/\(0\)/ {print $2; f = 1; exit} END {if (!f) exit 1}' || { echo "figures/fig-rate/results.sh: no attribute $2 in $1" >&2; exit 1; }; }
# a number as mantissa e exponent, the mantissa without trailing zeros: 1e+07 -> 1e7, 300 -> 3e2
sci() { awk -v x="$1" 'BEGIN {s = sprintf("%.12e", x); split(s, p, "e"); m = p[1]; if (m ~ /\./) { sub(/0+$/, "", m); sub(/\.$/, "", m) }; printf "%se%d\n", m, p[2] + 0}'; }
key() { awk -F'\t' -v k="$2" '$1 == k {print $2; f = 1} END {if (!f) exit 1}' "$1" || { echo "figures/fig-rate/results.sh: no $2 in $1" >&2; exit 1; }; }
{
  printf '# series\tperiod\tbias\talpha_c_f\talpha_end_bias\talpha_snap_up\talpha_snap_down\tdz_com_per_cycle\tcycles_to_periodic\twall_cycle\tbdf_steps\tdz_max\tswelling_rate\talpha_snap_up_cycle1\talpha_exit_seed\tgrowth_slope\tshape_axisymmetry_alpha_max\tbias_force_max\tnewton_tol\tphase_snap_up\twall_time_s\tphase_snap_up_cycle1\tdz_min_periodic\tdz_max_periodic\tdz_top_periodic\tdz_end_periodic\tperiodic_reached\tdz_com_cycles_min\tdz_com_cycles_max\trest_return_error\tprofile\n'
  for r in "$@"; do
    IFS=: read -r s f <<< "$r"
    [ -f "$f" ] || { echo "figures/fig-rate/results.sh: $f is missing" >&2; exit 1; }
    T=$(sci "$(attr "$f" swim.T_sw)"); b=$(sci "$(attr "$f" swim.bias)")
    nt=$(h5dump -a /continuation.newton_tol "$f" | awk '/\(0\)/ {print $2; exit}')
    wt=$(h5dump -a /wall_time_s "$f" | awk '/\(0\)/ {print $2; exit}')
    pr=$(h5dump -a /swim.profile "$f" | awk -F'"' '/\(0\)/ {print $2; exit}')
    "$sd" results "$f" | awk -F'\t' -v s="$s" -v T="$T" -v b="$b" -v nt="$nt" -v wt="$wt" -v pr="$pr" '{v[$1] = $2}
      function g(k) {return (k in v) ? v[k] : "nan"}
      END {printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", s, T, b, g("alpha_c_f"), g("alpha_end_bias"), g("alpha_snap_up"), g("alpha_snap_down"),
           g("dz_com_per_cycle"), g("cycles_to_periodic"), g("wall_cycle"), g("bdf_steps"), g("dz_max"), g("swelling_rate"), g("alpha_snap_up_cycle1"), g("alpha_exit_seed"), g("growth_slope"), g("shape_axisymmetry_alpha_max"), g("bias_force_max"), nt, g("phase_snap_up"), wt,
           g("phase_snap_up_cycle1"), g("dz_min_periodic"), g("dz_max_periodic"), g("dz_top_periodic"), g("dz_end_periodic"), g("periodic_reached"), g("dz_com_cycles_min"), g("dz_com_cycles_max"), g("rest_return_error"), pr}'
  done
} > "$table"
# the periodic stroke's rises (series periodic): its last cycle's shape height dz(t), the fastest rise
# rate r_max and its sharpness S = r_max T / (dz range): a height that follows the triangle drive
# across its range in half a period has S = 2 (a sine 3.1), a snap (the instability's own fast rise)
# S >> 2 (from rest at T = 1e5: 124). One row per run: period, S.
sharp=$res.sharp.tmp
for r in "$@"; do
  IFS=: read -r s f <<< "$r"
  [ "$s" = periodic ] || continue
  T=$(sci "$(attr "$f" swim.T_sw)")
  N=$("$sd" results "$f" | awk -F'\t' '$1 == "cycles_integrated" {print $2}')
  "$sd" export "$f" swim | awk -v N="$N" -v T="$T" '!/^#/ && $1 >= N - 1 - 1e-12 && $1 <= N + 1e-12 {n++; t[n] = $2; z[n] = $5}
    END {lo = z[1]; hi = z[1]; b = 0; for (i = 2; i <= n; i++) {if (z[i] < lo) lo = z[i]; if (z[i] > hi) hi = z[i]; r = (z[i] - z[i - 1]) / (t[i] - t[i - 1]); if (r > b) b = r}
      printf "sharp\t%s\t%.6g\n", T, (hi > lo ? b * T / (hi - lo) : 0)}'
done > "$sharp"
acf=$(key "$f10" alpha_c_f); ac3=$(key "$f10" alpha_c3_f)
ninst=$(key "$f10" dz_com_per_cycle_instability); nmax=$(key "$f10" dz_com_per_cycle_release_max)
amax=$(h5dump -a /swim.alpha_max "$d/fig-10.h5" | awk '/\(0\)/ {print $2; exit}')
# the continuation's cost per cycle: fig 10's run of swim.cycles cycles, every one integrated (no permeability)
c2=$d/fig-10-cycles2.h5
wcont=$(awk -v w="$(attr "$c2" wall_time_s)" -v n="$(attr "$c2" swim.cycles)" 'BEGIN {printf "%.10g", w / n}')
awk -F'\t' -v pubf="$pub" -v nft="${RATE_NF_T:-nan}" -v wcont="$wcont" -v acf="$acf" -v ac3="$ac3" -v ninst="$ninst" -v nmax="$nmax" -v amax="$amax" -v pub="$pub" '
function abs(x) {return x < 0 ? -x : x}
# exchange runs i and j of series s (the columns the fast end reads)
function swap(s, i, j,   t) {
  t = P[s, i]; P[s, i] = P[s, j]; P[s, j] = t; t = NET[s, i]; NET[s, i] = NET[s, j]; NET[s, j] = t; t = DZ[s, i]; DZ[s, i] = DZ[s, j]; DZ[s, j] = t
  t = PH[s, i]; PH[s, i] = PH[s, j]; PH[s, j] = t; t = PH1[s, i]; PH1[s, i] = PH1[s, j]; PH1[s, j] = t; t = CYC[s, i]; CYC[s, i] = CYC[s, j]; CYC[s, j] = t
  t = DZLO[s, i]; DZLO[s, i] = DZLO[s, j]; DZLO[s, j] = t; t = DZHI[s, i]; DZHI[s, i] = DZHI[s, j]; DZHI[s, j] = t; t = DZTOP[s, i]; DZTOP[s, i] = DZTOP[s, j]; DZTOP[s, j] = t
  t = DZEND[s, i]; DZEND[s, i] = DZEND[s, j]; DZEND[s, j] = t; t = PER[s, i]; PER[s, i] = PER[s, j]; PER[s, j] = t; t = SPLO[s, i]; SPLO[s, i] = SPLO[s, j]; SPLO[s, j] = t
  t = SPHI[s, i]; SPHI[s, i] = SPHI[s, j]; SPHI[s, j] = t; t = RRET[s, i]; RRET[s, i] = RRET[s, j]; RRET[s, j] = t; t = AU[s, i]; AU[s, i] = AU[s, j]; AU[s, j] = t
}
function isnum(x) {return x != "nan" && x != "" && x == x + 0}
# a number as %.10g, or nan (a value that is not a number stays nan in every awk)
function g10(x) {return isnum(x) ? sprintf("%.10g", x) : "nan"}
# least-squares slope of log y against log x over points lo..hi of series arrays X, Y (global)
function slope(X, Y, lo, hi,   i, n, sx, sy, sxx, sxy, lx, ly) {
  n = 0; sx = sy = sxx = sxy = 0
  for (i = lo; i <= hi; i++) { lx = log(X[i]); ly = log(Y[i]); n++; sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx)
}
# the steady range of a power law y(x) given at n points (x ascending): the longest run of >= 3
# consecutive points whose local exponents (between neighbours) all lie within 0.1 of their mean;
# sets FLO, FHI and returns the fitted exponent (nan if there is none)
function steady(X, Y, n,   i, j, k, m, e, lo, hi, best, ok) {
  best = 0; FLO = FHI = 0
  for (i = 1; i <= n; i++) for (j = i + 2; j <= n; j++) {
    m = 0; for (k = i; k < j; k++) { e[k] = log(Y[k + 1] / Y[k]) / log(X[k + 1] / X[k]); m += e[k] / (j - i) }
    ok = 1; for (k = i; k < j; k++) if (abs(e[k] - m) > 0.1) ok = 0
    if (ok && j - i + 1 > best) { best = j - i + 1; FLO = i; FHI = j }
  }
  return best ? slope(X, Y, FLO, FHI) : "nan"
}
FNR == NR {
  if ($1 ~ /^#/) next
  s = $1; T = $2 + 0
  n[s]++; k = n[s]; P[s, k] = T; B[s, k] = $3; AE[s, k] = $5; AU[s, k] = $6; AD[s, k] = $7; NET[s, k] = $8; RATE[s, k] = $13; DZ[s, k] = $12; WALL[s, k] = $10; AU1[s, k] = $14; AX[s, k] = $15; GS[s, k] = $16; AXI[s, k] = $17; BF[s, k] = $18; NT[s, k] = $19; PH[s, k] = $20; WT[s, k] = $21; CYC[s, k] = $9
  # the static snap point: the end of the biased branch, or alpha_c,f where the bias is below what it resolves
  END_[s, k] = isnum($5) ? $5 : $4
  PH1[s, k] = $22; DZLO[s, k] = $23; DZHI[s, k] = $24; DZTOP[s, k] = $25; DZEND[s, k] = $26; PER[s, k] = $27; SPLO[s, k] = $28; SPHI[s, k] = $29; RRET[s, k] = $30
  next
}
FILENAME ~ /sharp\.tmp$/ { SH[$2 + 0] = $3; next }
FILENAME ~ /star-rest\.tsv$/ { if ($1 == "star") { SR = $2; SRE = $3; SRN = $4 } next }
FILENAME ~ /star-restb\.tsv$/ { if ($1 == "star") { SB = $2; SBE = $3 } next }
FILENAME == pubf { if ($1 !~ /^#/) pv[$1] = $2; next }
END {
  # units of the hydrogel disk: eta R / k_out, k_out = (sqrt 3 / 2) Y h
  R = pv["hydrogel_diameter"] / 2 * 1e-6; h = pv["hydrogel_thickness"] * 1e-6; eta = pv["water_eta"]
  u10 = eta * R / (sqrt(3) / 2 * pv["hydrogel_Y3D_low"] * h); u100 = eta * R / (sqrt(3) / 2 * pv["hydrogel_Y3D_high"] * h)
  Tpaper = 1 / pv["hydrogel_f_sw"]
  # the names and words of the two stiffnesses: Y10kPa, "10 kPa"
  YL = sprintf("%g", sprintf("%.6g", pv["hydrogel_Y3D_low"] / 1e3)); YH = sprintf("%g", sprintf("%.6g", pv["hydrogel_Y3D_high"] / 1e3))
  NL = "Y" YL "kPa"; NH = "Y" YH "kPa"
  printf "alpha_c_f\t%.10g\t1\tthe flat state'"'"'s instability, from the continuation of the same disk and mesh (fig-10)\n", acf
  printf "alpha_c3_f\t%.10g\t1\tthe dome'"'"'s fold, from the same continuation\n", ac3
  printf "net_per_cycle_instability\t%.10g\tR\tthe continuation reading released at alpha_c,f (fig-10)\n", ninst
  printf "net_per_cycle_release_max\t%.10g\tR\tthe continuation reading released at alpha_max (fig-10)\n", nmax
  # ---- the period scan (the scene'"'"'s bias) ----
  ns = n["scan"]
  for (k = 1; k <= ns; k++) { x[k] = P["scan", k] }
  printf "period_slowest\t%.10g\teta R / k_out\tthe slowest period of the scan\n", P["scan", ns]
  printf "alpha_snap_up_slow\t%s\t1\talpha_snap_up at the slowest period of the scan (bias %s R)\n", g10(AU["scan", ns]), B["scan", ns]
  printf "alpha_end_bias\t%s\t1\tthe end of the biased branch at the scan'"'"'s bias (its static snap point)\n", g10(AE["scan", ns])
  printf "net_per_cycle_slow\t%s\tR\tnet per cycle at the slowest period of the scan\n", g10(NET["scan", ns])
  printf "net_per_cycle_fast\t%s\tR\tnet per cycle at the fastest period of the scan (%.3g eta R / k_out)\n", g10(NET["scan", 1]), P["scan", 1]
  big = 0; for (k = 1; k <= ns; k++) if (abs(NET["scan", k]) > abs(big)) { big = NET["scan", k]; Tbig = P["scan", k] }
  printf "net_per_cycle_largest\t%.10g\tR\tthe net per cycle of largest magnitude over the scan\n", big
  printf "period_net_largest\t%.10g\teta R / k_out\tthe period where it is found\n", Tbig
  aup = 0; for (k = 1; k <= ns; k++) if (AU["scan", k] > aup) { aup = AU["scan", k]; Taup = P["scan", k] }
  printf "alpha_snap_up_largest\t%.10g\t1\tthe latest snap up over the scan (alpha_max = %s)\n", aup, amax
  phmax = 0; for (k = 1; k <= ns; k++) if (isnum(PH["scan", k]) && PH["scan", k] > phmax) phmax = PH["scan", k]
  printf "phase_snap_up_latest\t%.6g\tT_sw\tthe latest snap up over the scan (back to back, the scene'"'"'s bias), as a fraction of the period (alpha_max is at 1/2; T* is that of the stroke from rest, period_star_rest)\n", phmax
  # where |net| equals the alpha_max reading'"'"'s |net|
  Tn = "nan"
  for (k = ns; k > 1; k--) if (abs(NET["scan", k]) < abs(nmax) && abs(NET["scan", k - 1]) >= abs(nmax)) {
    w = log(abs(nmax) / abs(NET["scan", k])) / log(abs(NET["scan", k - 1]) / abs(NET["scan", k])); Tn = exp(log(P["scan", k]) + w * (log(P["scan", k - 1]) - log(P["scan", k]))); break }
  printf "period_net_max\t%s\teta R / k_out\tthe longest period at which |net per cycle| reaches that of the alpha_max reading (nan: nowhere in the scan)\n", Tn == "nan" ? "nan" : sprintf("%.6g", Tn)
  printf "time_unit_seconds_%s\t%.6g\ts\tthe time unit eta R / k_out of the hydrogel disk, Y = %s kPa (k_out = (sqrt 3/2) Y h)\n", NL, u10, YL
  printf "time_unit_seconds_%s\t%.6g\ts\tthe same at Y = %s kPa\n", NH, u100, YH
  printf "period_paper_%s\t%.6g\teta R / k_out\tthe paper'"'"'s swelling period 1/f_sw = %g s in the simulation'"'"'s unit, Y = %s kPa\n", NL, Tpaper / u10, Tpaper, YL
  printf "period_paper_%s\t%.6g\teta R / k_out\tthe same at Y = %s kPa\n", NH, Tpaper / u100, YH
  printf "tau_h_paper_units_%s\t%.6g\teta R / k_out\tthe paper'"'"'s tau_h = %g s in the simulation'"'"'s unit, Y = %s kPa\n", NL, pv["hydrogel_tau_h"] / u10, pv["hydrogel_tau_h"], YL
  # the snap at the paper'"'"'s period (log interpolation in the scan)
  for (j = 1; j <= 2; j++) {
    Tp = Tpaper / (j == 1 ? u10 : u100); ap = "nan"; np = "nan"
    for (k = 1; k < ns; k++) if (P["scan", k] <= Tp && P["scan", k + 1] >= Tp) {
      w = log(Tp / P["scan", k]) / log(P["scan", k + 1] / P["scan", k]); ap = AU["scan", k] + w * (AU["scan", k + 1] - AU["scan", k]); np = NET["scan", k] + w * (NET["scan", k + 1] - NET["scan", k]) }
    printf "alpha_snap_up_paper_period_%s\t%s\t1\talpha_snap_up at the paper'"'"'s period (Y = %s), interpolated in log T\n", j == 1 ? NL : NH, ap == "nan" ? "nan" : sprintf("%.8g", ap), j == 1 ? YL " kPa" : YH " kPa"
    printf "net_per_cycle_paper_period_%s\t%s\tR\tnet per cycle there, interpolated\n", j == 1 ? NL : NH, np == "nan" ? "nan" : sprintf("%.6g", np)
    if (j == 1 && ap != "nan") {
      printf "delay_fraction_paper_period_%s\t%.4g\t1\t(alpha_snap_up - alpha_c,f) / (alpha_c,f - 1) at the paper'"'"'s period, Y = %s kPa\n", NL, (ap - acf) / (acf - 1), YL
      printf "net_ratio_paper_period_%s_instability\t%.4g\t1\tthe net per cycle there over the continuation reading released at alpha_c,f\n", NL, np / ninst
      printf "net_ratio_paper_period_%s_max\t%.4g\t1\tthe net per cycle there over the reading released at alpha_max\n", NL, np / nmax
    }
  }
  # ---- delay laws (against the rate r = d alpha/dt) ----
  # the snap up in its two regimes. Bifurcation regime (the low-bias series, delays > 10 times the
  # bias shift alpha_c,f - alpha_end): the delay past alpha_c,f; linear slow passage through a crossing
  # at growth rate mu = s (alpha - alpha_c,f): delta^2 / r = const + k ln r with k = 1/s if the jump
  # comes at a fixed amplitude (a pitchfork), 2/s if at an amplitude ~ delta (a transcritical
  # crossing, from the asymmetry of the attraction): so delta ~ r^1/2 up to that logarithm. Fold regime (the
  # bias of the scan, delays past the biased end below its shift): a saddle-node, delta ~ r^2/3.
  s = "lowbias"; m = 0; delete X; delete Y; delete Q
  for (k = n[s]; k >= 1; k--) { dl = AU[s, k] - acf; if (isnum(AU[s, k]) && dl > 10 * (acf - END_[s, k])) { m++; X[m] = RATE[s, k]; Y[m] = dl } }
  eup = m >= 2 ? slope(X, Y, 1, m) : "nan"
  printf "delay_exponent_up\t%s\t1\tfitted exponent of alpha_snap_up - alpha_c,f against the rate, low-bias series (%s R), where the delay exceeds 10 times the bias shift (%d periods, rates %s): 1/2 up to a logarithmic correction\n", \
    eup == "nan" ? "nan" : sprintf("%.6g", eup), B[s, 1], m, m ? sprintf("%.3g to %.3g", X[1], X[m]) : "none"
  if (m >= 2) {
    sx = sy = sxx = sxy = 0
    for (k = 1; k <= m; k++) { lx = log(X[k]); yy = Y[k] * Y[k] / X[k]; sx += lx; sy += yy; sxx += lx * lx; sxy += lx * yy }
    kk = (m * sxy - sx * sy) / (m * sxx - sx * sx)
    printf "delay_log_slope\t%.6g\teta R / k_out\tthe slope k of delta^2 / r against ln r over the same points (linear theory: 1/s at a pitchfork, 2/s at a transcritical crossing)\n", kk
    printf "growth_slope\t%.6g\t1 / (eta R / k_out)\ts = d mu / d alpha at alpha_c,f from the linearised constrained dynamics (the run'"'"'s growth_slope)\n", GS[s, 1]
    printf "delay_log_slope_times_s\t%.6g\t1\tk s (1: the pitchfork estimate, 2: the transcritical one)\n", kk * GS[s, 1]
  }
  s = "scan"; m = 0; delete X; delete Y
  for (k = n[s]; k >= 1; k--) { dl = AU[s, k] - END_[s, k]; if (isnum(AU[s, k]) && dl > 0 && dl < acf - END_[s, k]) { m++; X[m] = RATE[s, k]; Y[m] = dl } }
  e = m >= 2 ? slope(X, Y, 1, m) : "nan"
  printf "delay_exponent_up_fold\t%s\t1\tfitted exponent of alpha_snap_up - alpha_end_bias against the rate, the scan (bias %s R), where the delay is below the bias shift (%d periods, rates %s): the saddle-node estimate is 2/3\n", \
    e == "nan" ? "nan" : sprintf("%.6g", e), B[s, 1], m, m ? sprintf("%.3g to %.3g", X[1], X[m]) : "none"
  m = 0; delete X; delete Y
  for (k = ns; k >= 1; k--) { dl = ac3 - AD["scan", k]; if (isnum(AD["scan", k]) && dl > 0) { m++; X[m] = RATE["scan", k]; Y[m] = dl } }
  e = m >= 3 ? steady(X, Y, m) : "nan"
  printf "delay_exponent_down\t%s\t1\tfitted exponent of alpha_c3,f - alpha_snap_down against the rate (the scan), over its steady range (rates %s; saddle-node estimate 2/3)\n", e == "nan" ? "nan" : sprintf("%.6g", e), e == "nan" ? "none" : sprintf("%.3g to %.3g", X[FLO], X[FHI])
  # ---- the dependence on the bias at one period ----
  for (k = 1; k <= n["bias"]; k++) printf "alpha_snap_up_bias_%s\t%.10g\t1\talpha_snap_up at period %s with bias %s R\n", B["bias", k], AU["bias", k], P["bias", k], B["bias", k]
  for (k = 1; k <= n["bias"]; k++) printf "alpha_end_bias_%s\t%.10g\t1\tthe biased branch'"'"'s end with bias %s R\n", B["bias", k], AE["bias", k], B["bias", k]
  # (only biases whose force is above ten times Newton'"'"'s tolerance: a smaller one is not resolved by
  # the biased branch'"'"'s continuation)
  m = 0; delete X; delete Y
  for (k = 1; k <= n["bias"]; k++) if (acf - AE["bias", k] > 0 && BF["bias", k] > 10 * NT["bias", k]) { m++; X[m] = B["bias", k]; Y[m] = acf - AE["bias", k] }
  if (m >= 2) printf "end_shift_exponent\t%.6g\t1\tfitted exponent of alpha_c,f - alpha_end_bias against the bias, over the %d biases whose force exceeds 10 times the Newton tolerance (1/2: a transcritical imperfect bifurcation, 2/3: a subcritical pitchfork)\n", slope(X, Y, 1, m), m
  # ---- the slow limit: agreement to 1 % ----
  s = "lowbias"; Ta = "nan"; Tq = "nan"
  for (k = n[s]; k >= 1; k--) { if (abs(AU[s, k] - END_[s, k]) / (END_[s, k] - 1) < 0.01) Ta = P[s, k]; else break }
  for (k = n[s]; k >= 1; k--) { if (abs(NET[s, k] - ninst) / abs(ninst) < 0.01) Tq = P[s, k]; else break }
  # (each only where the scan reaches it; the deviations at the slowest period say how near it comes)
  if (Ta != "nan") printf "period_alpha_1pc\t%s\teta R / k_out\tthe shortest period from which on (low-bias series) alpha_snap_up - 1 agrees to 1 %% with the static snap point - 1 (the biased end, or alpha_c,f where the bias is below what the continuation resolves)\n", Ta
  if (Tq != "nan") printf "period_net_1pc\t%s\teta R / k_out\tthe shortest period from which on (low-bias series) the net per cycle agrees with the instability reading to 1 %%\n", Tq
  printf "alpha_deviation_slow_lowbias\t%.3g\t1\t|alpha_snap_up - static snap point| / (static snap point - 1) at the low-bias series'"'"' slowest period\n", abs(AU[s, n[s]] - END_[s, n[s]]) / (END_[s, n[s]] - 1)
  printf "net_deviation_slow_lowbias\t%.3g\t1\t|net - instability reading| / |instability reading| at the low-bias series'"'"' slowest period\n", abs(NET[s, n[s]] - ninst) / abs(ninst)
  Tc = Ta == "nan" ? P[s, n[s]] : Ta; wc = "nan"
  for (k = 1; k <= n[s]; k++) if (P[s, k] == Tc && isnum(WT[s, k]) && CYC[s, k] > 0) wc = WT[s, k] / CYC[s, k]
  printf "wall_cycle_continuation\t%.6g\ts\tthe continuation protocol'"'"'s wall time per cycle, same disk and mesh: the whole run (set-up, branches, snaps, output) of fig-10-cycles2 over its two integrated cycles\n", wcont
  printf "wall_cycle_dynamic\t%s\ts\tthe dynamic protocol'"'"'s wall time per cycle at period %g (period_alpha_1pc, else the slowest of the low-bias series): the whole run over the cycles it integrated\n", wc, Tc
  if (wc != "nan") printf "cost_ratio_dynamic_continuation\t%.4g\t1\twall_cycle_dynamic / wall_cycle_continuation\n", wc / wcont
  printf "net_per_cycle_slow_lowbias\t%.10g\tR\tnet per cycle at the low-bias series'"'"' slowest period %s\n", NET[s, n[s]], P[s, n[s]]
  printf "alpha_snap_up_slow_lowbias\t%.10g\t1\talpha_snap_up there (its static snap point: %.10g)\n", AU[s, n[s]], END_[s, n[s]]
  # ---- eps = 0: the net from the lag alone ----
  m = 0; delete X; delete Y
  for (k = 1; k <= n["eps0"]; k++) { m++; X[m] = P["eps0", k]; Y[m] = abs(NET["eps0", k]) }
  if (m >= 2) printf "net_eps0_order\t%.6g\t1\tthe order of the eps = 0 net per cycle in 1/T (|net| ~ T^-order, least squares over the eps0 series, periods %g to %g)\n", -slope(X, Y, 1, m), X[1], X[m]
  for (k = 1; k <= n["eps0"]; k++) printf "net_eps0_T%s\t%.10g\tR\tnet per cycle without attraction (eps = 0), period %s\n", P["eps0", k], NET["eps0", k], P["eps0", k]
  # ---- the one-time seed: the slow passage remembers it ----
  for (k = 1; k <= n["seed"]; k++) {
    printf "alpha_snap_up_seed_T%s\t%.10g\t1\tthe first cycle'"'"'s snap up with a one-time seed (%s R at t = 0, no static bias), period %s\n", P["seed", k], AU1["seed", k], B["seed", k], P["seed", k]
    if (k == 1) printf "alpha_exit_seed\t%.10g\t1\tthe linear entry-exit point of that seed (the integral of the critical mode'"'"'s stiffness from alpha = 1 returns to zero)\n", AX["seed", k]
  }
  printf "seed_mirror_alpha\t%.10g\t1\t2 alpha_c,f - 1: the mirror of the seed point about alpha_c,f (the entry-exit point if the stiffness were linear in alpha)\n", 2 * acf - 1
  # ---- which mode wins: the bias spread over the eight lowest modes ----
  nonaxi = 0
  for (k = 1; k <= n["modes"]; k++) {
    printf "modes_shape_axisymmetry_T%s\t%.6g\t1\tthe first cycle'"'"'s shape at alpha_max with the bias spread over the eight lowest modes, period %s (1: the axisymmetric dome)\n", P["modes", k], AXI["modes", k], P["modes", k]
    printf "modes_net_per_cycle_T%s\t%.10g\tR\tits net per cycle\n", P["modes", k], NET["modes", k]
    if (AXI["modes", k] < 0.9) nonaxi++
  }
  if (n["modes"] >= 1) printf "modes_shape_axisymmetry_slowest\t%.6g\t1\tthat axisymmetry at the slowest period of the modes series (%s)\n", AXI["modes", n["modes"]], P["modes", n["modes"]]
  if (n["modes"] >= 1) printf "modes_nonaxisymmetric_periods\t%d\t1\tperiods (of %d) at which the spread bias gives a snapped shape below 0.9 axisymmetric\n", nonaxi, n["modes"]
  # ---- the fast end: the two strokes ----
  # sort each fast series by period (the table is in the order of the runs)
  split("rest periodic sinerest", FS_, " ")
  for (q = 1; q <= 3; q++) { s = FS_[q]; for (i = 1; i <= n[s]; i++) for (j = i + 1; j <= n[s]; j++) if (P[s, j] < P[s, i]) swap(s, i, j) }
  # from rest: a cycle snaps if its largest height exceeds a tenth of the largest over the series
  s = "rest"; href = 0; rmax = 0
  for (k = 1; k <= n[s]; k++) { if (DZ[s, k] > href) href = DZ[s, k]; if (RRET[s, k] + 0 > rmax) rmax = RRET[s, k] + 0 }
  printf "rest_length\t%s\teta R / k_out\tswim.rest of the stroke from rest: the rest at alpha = 1 after each swelling period\n", ENVIRON["RATE_REST"]
  printf "rest_return_error_max\t%.3g\tR\tthe largest distance of the shape after the rest from the rest state, over the stroke-from-rest runs (below 1e-7 R: each cycle starts from rest)\n", rmax
  Tns = "nan"; Tsn = "nan"
  for (k = n[s]; k >= 1; k--) if (!(DZ[s, k] > 0.1 * href)) { Tns = P[s, k]; if (k < n[s]) Tsn = P[s, k + 1]; break }
  printf "period_no_snap_rest\t%s\teta R / k_out\tthe longest period of the scan at which the stroke from rest does not snap (its largest height below a tenth of the dome'"'"'s, %.3g R)\n", Tns, href
  printf "period_fastest_snap_rest\t%s\teta R / k_out\tthe next slower period of the scan, the fastest at which it snaps\n", Tsn
  printf "period_star_rest\t%s\teta R / k_out\tthe period at which the stroke from rest snaps up at alpha_max (half a period in), by bisection in log T (figures/fig-rate/star.sh); faster, it snaps on the way down or not at all\n", SR
  printf "period_star_rest_error\t%s\t1\tits relative error from the bisection (half the final bracket)\n", SRE
  printf "net_per_cycle_star_rest\t%s\tR\tthe net per cycle of the stroke from rest at period_star_rest (interpolated in log T between the bracket'"'"'s ends)\n", SRN
  if (isnum(SB)) printf "period_star_rest_bias10\t%s\teta R / k_out\tperiod_star_rest with ten times the bias (%s R)\n", SB, ENVIRON["RATE_RESTB"]
  if (isnum(SB)) printf "period_star_rest_bias_shift\t%s\t1\tthe relative change of period_star_rest with a tenfold bias: the snap comes when the mode has grown from the bias to the dome, so T* moves with the logarithm of the bias\n", isnum(SB) && isnum(SR) ? sprintf("%.3g", SB / SR - 1) : "nan"
  printf "period_star_rest_seconds_%s\t%s\ts\tperiod_star_rest for the hydrogel disk, Y = %s kPa\n", NL, isnum(SR) ? sprintf("%.4g", SR * u10) : "nan", YL
  printf "period_star_rest_seconds_%s\t%s\ts\tthe same at Y = %s kPa\n", NH, isnum(SR) ? sprintf("%.4g", SR * u100) : "nan", YH
  big = 0; Tb = "nan"; for (k = 1; k <= n[s]; k++) if (abs(NET[s, k]) > abs(big)) { big = NET[s, k]; Tb = P[s, k] }
  NMR = big; TMR = Tb
  printf "net_per_cycle_max_rest\t%.6g\tR\tthe net per cycle of largest magnitude of the stroke from rest over the scan\n", big
  printf "period_net_max_rest\t%s\teta R / k_out\tthe period of the scan where it is found\n", Tb
  pbig = 0; for (k = 1; k <= n[s]; k++) if (NET[s, k] > pbig) { pbig = NET[s, k]; Tpb = P[s, k] }
  if (pbig > 0) printf "net_per_cycle_max_positive_rest\t%.6g\tR\tthe largest net towards +z of the stroke from rest (period %s)\n", pbig, Tpb
  if (isnum(Tb)) printf "period_net_max_rest_seconds_%s\t%.4g\ts\tperiod_net_max_rest for the hydrogel disk, Y = %s kPa\n", NL, Tb * u10, YL
  # the sine profile from rest beside it
  s = "sinerest"; big = 0; Tb = "nan"; for (k = 1; k <= n[s]; k++) if (abs(NET[s, k]) > abs(big)) { big = NET[s, k]; Tb = P[s, k] }
  if (n[s]) printf "net_per_cycle_max_sine_rest\t%.6g\tR\tthe same with the sine profile (its periods %s to %s)\n", big, P[s, 1], P[s, n[s]]
  if (n[s]) printf "period_net_max_sine_rest\t%s\teta R / k_out\tits period\n", Tb
  for (k = 1; k <= n[s]; k++) printf "phase_snap_up_sine_rest_T%s\t%s\tT_sw\tthe snap up from rest with the sine profile, period %s (alpha_max at 1/2)\n", P[s, k], PH1[s, k], P[s, k]
  # periodic: back to back
  s = "periodic"; big = 0; Tb = "nan"; np_ = 0
  for (k = 1; k <= n[s]; k++) if (PER[s, k] == 1) { np_++; if (abs(NET[s, k]) > abs(big)) { big = NET[s, k]; Tb = P[s, k] } }
  printf "net_per_cycle_max_periodic\t%.6g\tR\tthe net per cycle of largest magnitude of the periodic stroke over the fast end of the scan (periods %s to %s)\n", big, P[s, 1], P[s, n[s]]
  printf "period_net_max_periodic\t%s\teta R / k_out\tits period\n", Tb
  NMP = big
  nrep = 0; for (k = 1; k <= n[s]; k++) if (PER[s, k] != 1) { nrep++; printf "net_spread_periodic_T%s\t%s .. %s\tR\tno cycle of %s repeated at period %s: the range of the later half of the cycles'"'"' nets\n", P[s, k], SPLO[s, k], SPHI[s, k], ENVIRON["RATE_PCYCLES"], P[s, k] }
  printf "periods_not_periodic\t%d\t1\tperiods of the fast end at which no cycle repeated within the bound\n", nrep
  # where the dome never flattens: the smallest height of the periodic cycle above a tenth of its largest
  Tnf = "nan"
  for (k = n[s]; k >= 1; k--) if (isnum(DZLO[s, k]) && DZLO[s, k] > 0.1 * DZHI[s, k]) {
    Tnf = P[s, k]
    if (k < n[s] && isnum(DZLO[s, k + 1])) { r0 = DZLO[s, k] / DZHI[s, k]; r1 = DZLO[s, k + 1] / DZHI[s, k + 1]
      if (r1 > 0 && r1 < 0.1) Tnf = exp(log(P[s, k]) + log(r0 / 0.1) / log(r0 / r1) * log(P[s, k + 1] / P[s, k])) }
    break }
  printf "period_never_flat\t%s\teta R / k_out\tthe period below which the periodic stroke never flattens: it does not snap back, its smallest height stays above a tenth of its largest (log interpolation of that ratio between the scan'"'"'s periods); it still snaps up, from a shallow dome to the deep one\n", isnum(Tnf) ? sprintf("%.4g", Tnf) : "nan"
  if (isnum(Tnf)) printf "period_never_flat_seconds_%s\t%.4g\ts\tperiod_never_flat for the hydrogel disk, Y = %s kPa\n", NL, Tnf * u10, YL
  # T* of the periodic stroke: a period at which its snap up crosses the top of the stroke, phase 1/2
  # (log interpolation), counted only where the rise is a snap: not at the kink of the ramp (the
  # fastest rise within 1e-3 of phase 1/2, where alpha(t) turns: the rate peaks there because the
  # drive reverses, and falls at once after it) and sharp (S >= SNAPS = 10, five times a height
  # that follows the drive). Where none does, the latest phase before the kink and its period.
  SNAPS = 10
  for (k = 1; k <= n[s]; k++) { KINK[k] = isnum(PH[s, k]) && abs(PH[s, k] - 0.5) < 1e-3; SNAP[k] = isnum(PH[s, k]) && !KINK[k] && (P[s, k] + 0 in SH) && SH[P[s, k] + 0] >= SNAPS }
  Tsp = "nan"; phl = 0; Tphl = "nan"; phf = 0
  for (k = 1; k < n[s]; k++) if (SNAP[k] && SNAP[k + 1] && PH[s, k] >= 0.5 && PH[s, k + 1] < 0.5) {
    w = (PH[s, k] - 0.5) / (PH[s, k] - PH[s, k + 1]); Tsp = exp(log(P[s, k]) + w * (log(P[s, k + 1]) - log(P[s, k]))) }
  for (k = 1; k <= n[s]; k++) if (isnum(PH[s, k]) && !KINK[k]) {
    if (PH[s, k] > phl) { phl = PH[s, k]; Tphl = P[s, k] }
    if (isnum(DZLO[s, k]) && DZLO[s, k] <= 0.1 * DZHI[s, k] && PH[s, k] > phf) phf = PH[s, k] }
  # the kink: the slowest period whose fastest rise sits at it, and the next slower one (before it)
  Tk = "nan"; Tk2 = "nan"; for (k = 1; k <= n[s]; k++) if (KINK[k]) { Tk = P[s, k]; Tk2 = k < n[s] ? P[s, k + 1] : "nan" }
  # where it stops snapping: S falls below SNAPS (log interpolation in T between the periods of the scan)
  Tns = "nan"; smin = 1e300; smax = 0
  for (k = 1; k <= n[s]; k++) if (P[s, k] + 0 in SH) { v = SH[P[s, k] + 0]; if (v < smin) smin = v; if (v > smax) smax = v }
  for (k = n[s]; k > 1; k--) { a = P[s, k - 1] + 0; b = P[s, k] + 0
    if ((a in SH) && (b in SH) && SH[b] >= SNAPS && SH[a] < SNAPS) { Tns = exp(log(a) + log(SNAPS / SH[a]) / log(SH[b] / SH[a]) * log(b / a)); break } }
  if (isnum(Tsp)) printf "period_star_periodic\t%.4g\teta R / k_out\tthe period at which the periodic stroke snaps up at alpha_max (its snap up crosses phase 1/2; log interpolation)\n", Tsp
  else printf "period_star_periodic\tnan\teta R / k_out\tnone: no snap up of the periodic stroke crosses phase 1/2 over the scan (period_star_periodic_exists)\n"
  printf "period_star_periodic_exists\t%d\t1\t1 if the periodic stroke has a T* (a snap up, not the kink of the ramp, crossing phase 1/2 over the scan), else 0: its fastest rise reaches phase 1/2 only as the kink of the ramp, where alpha(t) turns, and there it is no snap\n", isnum(Tsp)
  if (isnum(Tk)) printf "period_kink_periodic\t%s\teta R / k_out\tthe slowest period of the scan at which the periodic stroke'"'"'s fastest rise sits at the kink of the ramp (phase 1/2 to 1e-3: the rate peaks where the drive reverses and falls at once after it), and all faster ones do; the next slower period (%s) rises fastest before it\n", Tk, Tk2
  printf "rise_sharpness_range_periodic\t%.3g .. %.3g\t1\tthe sharpness S = r_max T / (dz range) of the periodic stroke'"'"'s fastest rise over the scan (a height following the ramp: S = 2; a snap: S >> 2, 124 for the scan run at T = 1e5)\n", smin, smax
  printf "period_no_snap_periodic\t%s\teta R / k_out\tthe period below which the periodic stroke no longer snaps: its fastest rise is not sharp (S below %d, log interpolation between the scan'"'"'s periods); faster, the dome deepens and shallows with the ramp and its lag, never flattening\n", isnum(Tns) ? sprintf("%.4g", Tns) : "nan", SNAPS
  printf "phase_snap_up_latest_periodic\t%.4g\tT_sw\tthe latest fastest rise of the periodic stroke over the scan before the kink at 1/2 (alpha_max)%s\n", phl, isnum(Tsp) ? "" : ": no period of the scan makes it snap up at alpha_max, so it has no T*"
  printf "period_snap_up_latest_periodic\t%s\teta R / k_out\tthe period where it is found\n", Tphl
  printf "phase_snap_up_latest_periodic_flattening\t%.4g\tT_sw\tthe latest snap up of the periodic stroke where it flattens (period_never_flat and slower): it snaps up early, from the residue of the last dome\n", phf
  # the never-flat stroke at RATE_NF_T and its checks
  kn = 0; for (k = 1; k <= n[s]; k++) if (P[s, k] == nft + 0) kn = k
  if (kn) {
    printf "net_per_cycle_never_flat\t%.6g\tR\tthe net per cycle of the periodic stroke at period %s, where the dome never flattens (repeating after %s cycles)\n", NET[s, kn], nft, CYC[s, kn]
    printf "dz_top_never_flat\t%.4g\tR\tthere: the shape height at alpha_max\n", DZTOP[s, kn]
    printf "dz_end_never_flat\t%.4g\tR\tthere: the shape height at alpha = 1 (the cycle'"'"'s start and end)\n", DZEND[s, kn]
    printf "dz_range_never_flat\t%.4g .. %.4g\tR\tthere: the smallest and largest shape height over the cycle\n", DZLO[s, kn], DZHI[s, kn]
    printf "period_never_flat_check\t%s\teta R / k_out\tthe period of the never-flat checks (RATE_NF_T)\n", nft
    if (n["nftol"]) printf "net_per_cycle_never_flat_tol_half\t%.6g\tR\tthe same at half the BDF tolerance (relative change %.3g)\n", NET["nftol", 1], NET["nftol", 1] / NET[s, kn] - 1
    if (n["nfnb"]) {
      printf "never_flat_check_nB\t%s\t1\tthe n_B of the mesh check (RATE_NF_NB; the scene'"'"'s mesh is that of the quality)\n", ENVIRON["RATE_NF_NB"]
      printf "net_per_cycle_never_flat_nB\t%.6g\tR\tthe net per cycle of the never-flat stroke at n_B = %s\n", NET["nfnb", 1], ENVIRON["RATE_NF_NB"]
      printf "net_per_cycle_never_flat_nB_change\t%.3g\t1\tits relative change against the scene'"'"'s mesh\n", NET["nfnb", 1] / NET[s, kn] - 1
      # it stands if the other mesh keeps its sign and changes it by less than half
      ok = NET["nfnb", 1] * NET[s, kn] > 0 && abs(NET["nfnb", 1] / NET[s, kn] - 1) < 0.5
      printf "never_flat_net_verdict\t%s\t-\twhat the mesh check says of the never-flat net (it stands if the other mesh keeps its sign and changes it by less than half)\n", ok ? "keeps its sign and its size to within half: the mesh resolves it" : "does not keep its sign and size: the mesh does not resolve it"
    }
  }
  # the hydrogel'"'"'s own swelling time: poroelastic, h^2 / D
  printf "hydrogel_swelling_time_s\t%.3g\ts\th^2 / D for the hydrogel disk (h = %g um) at the upper end of the diffusivity range, D = %g m^2/s (data/published.tsv): the fastest it swells\n", h * h / pv["hydrogel_D_high"], h * 1e6, pv["hydrogel_D_high"]
  printf "hydrogel_swelling_time_slow_s\t%.3g\ts\tthe same at D = %g m^2/s\n", h * h / pv["hydrogel_D_low"], pv["hydrogel_D_low"]
  tsw = h * h / pv["hydrogel_D_high"]
  printf "hydrogel_swelling_period_units_%s\t%.4g\teta R / k_out\thydrogel_swelling_time_s in the simulation'"'"'s unit, Y = %s kPa: the shortest period a swelling hydrogel disk can have\n", NL, tsw / u10, YL
  printf "period_paper_seconds\t%.4g\ts\tthe paper'"'"'s swelling period 1/f_sw\n", Tpaper
  if (isnum(SR)) {
    printf "period_star_rest_over_paper_%s\t%.3g\t1\tperiod_star_rest_seconds_%s over the paper'"'"'s period 1/f_sw\n", NL, SR * u10 / Tpaper, NL
    printf "hydrogel_swelling_time_over_period_star_rest_%s\t%.3g\t1\thydrogel_swelling_time_s over period_star_rest_seconds_%s: how much faster than the fastest hydrogel the swelling would have to be\n", NL, tsw / (SR * u10), NL
  }
  # the paper'"'"'s distance per cycle (fig 10: |z_CoM| after its cycles)
  npap = pv["fig10_dz_com_all_cycles_abs"] / pv["fig10_cycles"]
  printf "net_per_cycle_paper_fig10\t%.3g\tR\tthe paper'"'"'s distance per cycle in fig 10 (|z_CoM| %g R after %g cycles, data/published.tsv)\n", npap, pv["fig10_dz_com_all_cycles_abs"], pv["fig10_cycles"]
  printf "net_ratio_max_rest_paper\t%.3g\t1\t|net_per_cycle_max_rest| over the paper'"'"'s distance per cycle\n", abs(NMR) / npap
  printf "net_ratio_max_periodic_paper\t%.3g\t1\t|net_per_cycle_max_periodic| over the paper'"'"'s distance per cycle\n", abs(NMP) / npap
  printf "net_ratio_max_rest_release_max\t%.3g\t1\t|net_per_cycle_max_rest| over the continuation reading released at alpha_max\n", abs(NMR) / abs(nmax)
  if (n["sine"] >= 1) {
    printf "alpha_snap_up_sine\t%.10g\t1\talpha_snap_up with the sine profile, period %s\n", AU["sine", 1], P["sine", 1]
    printf "net_per_cycle_sine\t%.10g\tR\tits net per cycle\n", NET["sine", 1]
  }
}' "$table" "$pub" ${RATE_STARS:-$d/fig-rate-star-rest.tsv} "$sharp" > "$res.tmp"
rm -f "$sharp"
mv "$res.tmp" "$res"
