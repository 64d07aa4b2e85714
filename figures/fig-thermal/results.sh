#!/usr/bin/env bash
# fig-thermal: thermal snapping of fig 10's disk.
# Usage: results.sh DATA_DIR THERMAL_DIR N RATES DIST SNAP MFPT RELEASE SWEEPS RESULTS F...
#   DATA_DIR/fig-thermal-kramers.h5   the Kramers-Langer rates across the band (QUALITY's mesh)
#   THERMAL_DIR/kl-small.h5, kl-small-at.h5   the same at the draft mesh, and at the alpha of its largest prefactor
#   THERMAL_DIR/mfpt-SET-nN.h5        the first-passage trajectories there, each set one ensemble run of N (ensemble.sh)
#   DATA_DIR/fig-thermal-kramers-sweep.h5   the rates at the sweeps' mesh
#   $SWEEP_FILES                      the swelling sweeps under noise w1 w2 w3 at that mesh (ensemble.sh), and g1
#                                     (w1 for the hydrogel disk at its own geometry), e1 (w1 with eps 5e-8 per unit area), in that order
#   DATA_DIR/fig-thermal-rel-fF.h5    releases over the saddle at alpha_c,f - F (alpha_c,f - alpha_c3,f)
#   DATA_DIR/fig-10-cycles2.h5        the release at alpha_c,f itself (the F = 0 end, two cycles as those)
# Writes RATES (per alpha: barriers in k_B T and rates in 1/s of the hydrogel disk), DIST (the snap
# points' densities at the paper's period), SNAP (per period and Y: the snap points' mean and spread
# up and down, and the net per cycle at them), MFPT (per trajectory set), RELEASE (net per cycle
# against the release point), SWEEPS (each sweep's snap point) and RESULTS (the keys). The hydrogel disk: data/published.tsv (diameter,
# thickness, Y = 10 and 100 kPa, water's viscosity and temperature, the swelling frequency); energy unit
# k_out R^2 and time unit eta R / k_out with k_out = (sqrt 3 / 2) Y h.
set -euo pipefail
d=$1 td=$2 N=$3 rates=$4 dist=$5 snap=$6 mfpt=$7 rel=$8 sweeps=$9 res=${10}
shift 10
sd=./bin/snapdisk
pub=data/published.tsv
kl=$d/fig-thermal-kramers.h5 klat=$td/kl-small-at.h5 inst=$d/fig-10-cycles2.h5
for f in "$kl" "$klat" "$inst" "$d/fig-10-results.tsv" "$d/fig-rate-results.tsv"; do
  [ -f "$f" ] || { echo "figures/fig-thermal/results.sh: $f is missing" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sd" export "$kl" kramers > "$tmp/kramers.dat"
ksw=$d/fig-thermal-kramers-sweep.h5
read -r -a swf <<< "${SWEEP_FILES:?results.sh: SWEEP_FILES (the sweeps w1 w2 w3) is not set}"
[ ${#swf[@]} = 5 ] || { echo "figures/fig-thermal/results.sh: SWEEP_FILES names ${#swf[@]} files, not 5 (w1 w2 w3 g1 e1)" >&2; exit 1; }
for f in "$ksw" "${swf[@]}"; do [ -f "$f" ] || { echo "figures/fig-thermal/results.sh: $f is missing" >&2; exit 1; }; done
"$sd" export "$ksw" kramers > "$tmp/small.dat"
"$sd" results "$kl" > "$tmp/kl.res"
"$sd" results "$klat" > "$tmp/klat.res"
"$sd" results "$ksw" > "$tmp/kls.res"
amax=$(h5dump -m %.17g -a /swim.alpha_max "$kl" | awk '/\(0\)/ {print $2; exit}')
aat=$(h5dump -m %.17g -a /fluid.alpha "$klat" | awk '/\(0\)/ {print $2; exit}')
# root attributes of a run (the scene keys it used), every digit, on one line in the order asked
attrs() { local f=$1 k a=(); shift; for k in "$@"; do a+=(-a "/$k"); done
  h5dump -m %.17g "${a[@]}" "$f" | awk -F'"' -v f="$f" -v n=$# '/^ *\(0\): / {v = $0; sub(/^ *\(0\): /, "", v); gsub(/"/, "", v); o = o (m++ ? "\t" : "") v}
    END {if (m != n) {print "figures/fig-thermal/results.sh: " f " lacks an attribute" > "/dev/stderr"; exit 1}; print o}'; }
# a dataset of a run, one value per line with every digit
column() { local o=$tmp/column.$BASHPID; h5dump -m %.17g -y -w 0 -d "$2" -o "$o" "$1" > /dev/null && tr ',' '\n' < "$o" | awk 'NF {print $1}'; rm -f "$o"; }
# the first passages: per set, the ensemble's mean and its standard error, its trajectories, rate and
# barrier, and the run's mobility and step (fluid.mobility, fluid.dt; a trajectory that did not escape is an error)
for s in h2 h4 h6 f4 s4 t4; do
  f=$td/mfpt-$s-n$N.h5
  "$sd" results "$f" | awk -F'\t' -v s=$s -v f="$f" -v N="$N" -v at="$(attrs "$f" fluid.mobility fluid.dt fluid.trajectories)" '{v[$1] = $2}
    END {split(at, A, "\t"); if (A[3] != N) {print "figures/fig-thermal/results.sh: " f " holds " A[3] " trajectories, not " N > "/dev/stderr"; exit 1}
      if (v["not_escaped"] != 0 || v["escaped"] != N) {print "figures/fig-thermal/results.sh: " v["not_escaped"] " trajectories of " f " did not escape" > "/dev/stderr"; exit 1}
      printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", s, v["first_passage_time_mean"], v["first_passage_time_se"], v["escaped"], v["langer_rate"], v["barrier_over_kT"], A[1], A[2]}'
done > "$tmp/fpt.tsv"
# the sweeps under noise: per trajectory the set, alpha at the escape (the saddle crossing; past
# alpha_c,f the height), the side (z_mean_escape), the run's k_BT and ramp rate (fluid.kT, fluid.alpha_rate),
# the carried net per cycle, alpha at the height event (every digit) and whether it escaped within the
# sweep (one that did not is carried on from the sweep's end, and censored at alpha_c,f like the others)
for q in 0 1 2 3 4; do
  s=$(case $q in 3) echo g1 ;; 4) echo e1 ;; *) echo w$((q + 1)) ;; esac) f=${swf[$q]}
  at=$(attrs "$f" fluid.kT fluid.alpha_rate fluid.trajectories fluid.carry fluid.escape)
  paste <(column "$f" /trajectories/escaped) <(column "$f" /trajectories/alpha_escape) <(column "$f" /trajectories/z_mean_escape) \
        <(column "$f" /trajectories/net_per_cycle) <(column "$f" /trajectories/alpha_height) |
    awk -F'\t' -v s=$s -v f="$f" -v at="$at" 'BEGIN {split(at, A, "\t")
        if (A[4] != "true" && A[4] != 1 || A[5] != "saddle") {print "figures/fig-thermal/results.sh: " f " is not a carried sweep counted at the saddle (fluid.carry " A[4] ", fluid.escape " A[5] ")" > "/dev/stderr"; exit 1}}
      {n++; printf "%s\t%.17g\t%.17g\t%s\t%s\t%.17g\t%.17g\t%d\n", s, $2, $3, A[1], A[2], $4, $5, $1}
      END {if (n != A[3]) {print "figures/fig-thermal/results.sh: " f " holds " n " sweeps, not " A[3] > "/dev/stderr"; exit 1}}'
done > "$tmp/sweep.tsv"
# the first passages at fixed alpha in the upper band at the sweeps' mesh: the sweep set whose k_BT
# they share (w1: 10 kPa, w2: 100 kPa), alpha, the measured rate over the harmonic one and its standard error
read -r -a fpf <<< "${FPT_FILES:?results.sh: FPT_FILES (the first passages r1a..r2d) is not set}"
for f in "${fpf[@]}"; do
  [ -f "$f" ] || { echo "figures/fig-thermal/results.sh: $f is missing" >&2; exit 1; }
  case $f in *fpt-r1*) w=w1 ;; *fpt-r2*) w=w2 ;; *) echo "figures/fig-thermal/results.sh: $f is no first-passage set r1* or r2*" >&2; exit 1 ;; esac
  "$sd" results "$f" | awk -F'\t' -v w=$w -v f="$f" -v at="$(attrs "$f" fluid.alpha mesh.n_B)" '{v[$1] = $2}
    END {split(at, A, "\t"); if (v["not_escaped"] != 0) {print "figures/fig-thermal/results.sh: " v["not_escaped"] " trajectories of " f " did not escape" > "/dev/stderr"; exit 1}
      r = 1 / v["mfpt_over_langer"]; printf "%s\t%s\t%.6g\t%.4g\t%s\t%s\t%s\n", w, A[1], r, r * v["mfpt_over_langer_se"] / v["mfpt_over_langer"], v["barrier_over_kT"], A[2], v["escaped"]}'
done | sort -k1,1 -k2,2g > "$tmp/fpt2.tsv"
nsw=$(attrs "$ksw" mesh.n_B)
awk -F'\t' -v n="$nsw" '$6 != n {print "figures/fig-thermal/results.sh: a first-passage set at n_B = " $6 ", the sweeps at " n > "/dev/stderr"; exit 1}' "$tmp/fpt2.tsv"
read -r ghg gnb < <(attrs "${swf[3]}" material.gamma_FvK mesh.n_B)
[ "$gnb" = "$nsw" ] || { echo "figures/fig-thermal/results.sh: ${swf[3]} has n_B = $gnb, the other sweeps $nsw" >&2; exit 1; }
nbs=$(attrs "$klat" mesh.n_B)
# the releases over the saddle: fraction, alpha, net per cycle, climb
{
  "$sd" results "$inst" | awk -F'\t' '{v[$1] = $2} END {printf "0\t%s\t%s\t0\n", v["alpha_c_f"], v["dz_com_per_cycle"]}'
  # (each release's fraction F from its own release point swim.release_alpha = alpha_c,f - F band)
  for F in "$@"; do
    f=$d/fig-thermal-rel-f$F.h5
    "$sd" results "$f" | awk -F'\t' -v ra="$(attrs "$f" swim.release_alpha)" -v acf="$(awk -F'\t' '$1 == "alpha_c_f" {print $2}' "$tmp/kl.res")" \
      -v B="$(awk -F'\t' '$1 == "band_width" {print $2}' "$tmp/kl.res")" '{v[$1] = $2} END {printf "%.6g\t%s\t%s\t%s\n", (acf - ra) / B, v["alpha_release"], v["dz_com_per_cycle"], v["climb_dz"]}'
  done
} > "$tmp/rel.tsv"
awk -F'\t' -v amax="$amax" -v aat="$aat" -v N="$N" -v nbs="$nbs" -v nsw="$nsw" -v ghg="$ghg" -v rates="$rates" -v dist="$dist" -v snapf="$snap" -v mfptf="$mfpt" -v relf="$rel" -v sweepf="$sweeps" '
function isnum(x) {return x != "nan" && x != "" && x == x + 0}
function g(x, fmt) {return isnum(x) ? sprintf(fmt, x) : "nan"}
FILENAME ~ /(kramers|small)\.dat$/ {
  if ($0 ~ /^# alpha/) { n = split(substr($0, 3), h, /[ \t]+/); for (i = 1; i <= n; i++) { c = h[i]; sub(/\[.*/, "", c); col[c] = i }; next }
  if ($0 ~ /^#/) next
  if (FILENAME ~ /small/) { ns++; SA[ns] = $col["alpha"]; SBF[ns] = $col["barrier_flat"]; SPF[ns] = log($col["prefactor_flat_hydro"]); next }
  nk++; KA[nk] = $col["alpha"]; BF[nk] = $col["barrier_flat"]; BD[nk] = $col["barrier_dome"]
  PF[nk] = log($col["prefactor_flat_hydro"]); PD[nk] = log($col["prefactor_dome_hydro"]); next
}
FILENAME ~ /kl\.res$/ { KL[$1] = $2; next }
FILENAME ~ /klat\.res$/ { KLA[$1] = $2; next }
FILENAME ~ /kls\.res$/ { KLS[$1] = $2; next }
FILENAME ~ /sweep\.tsv$/ { NS_++; SWS[NS_] = $1; SWA[NS_] = $2; SWZ[NS_] = $3; SKT[$1] = $4; SAR[$1] = $5; SWN[NS_] = $6; SWH[NS_] = $7
  NA[$1]++; if ($8 != 1) NU[$1]++; else if ($3 < 0) NM[$1]++; next }
FILENAME ~ /fpt2\.tsv$/ { w = $1; NC[w]++; CA[w, NC[w]] = $2; CR[w, NC[w]] = $3; CS[w, NC[w]] = $4; CB[w, NC[w]] = $5; CN[w, NC[w]] = $7; next }
FILENAME ~ /fpt\.tsv$/ { s = $1; MF[s] = $2; MS[s] = $3; NS[s] = $4; RATE[s] = $5; NKT[s] = $6; MOB[s] = $7; DT[s] = $8; next }
FILENAME ~ /rel\.tsv$/ { nr++; RF[nr] = $1; RA[nr] = $2; RN[nr] = $3; RC[nr] = $4; next }
FILENAME ~ /fig-10-results\.tsv$/ { F10[$1] = $2; next }
FILENAME ~ /fig-rate-results\.tsv$/ { FR[$1] = $2; next }
{ if ($1 !~ /^#/) pv[$1] = $2 }
# linear interpolation of series Y over the kramers rows at alpha a (the end rows beyond the ends)
function kin(Y, a) { return lin(KA, Y, nk, a) }
function lin(X, Y, n, a,   i) {
  if (a <= X[1]) return Y[1]
  if (a >= X[n]) return Y[n]
  for (i = 1; i < n && X[i + 1] < a; i++) ;
  return Y[i] + (Y[i + 1] - Y[i]) * (a - X[i]) / (X[i + 1] - X[i])
}
# the small mesh: the probability of having crossed the saddle by each alpha of a grid on (sa3, scf)
# along the ramp (rate ad, energy unit / k_BT eu, time unit u) into CDFS; returns it at alpha_c,f
function small_cdf(ad, eu, u,   M, i, a0, a1, am, H, k) {
  M = 4000; H = 0
  for (i = 0; i < M; i++) {
    a0 = sa3 + (scf - sa3) * i / M; a1 = sa3 + (scf - sa3) * (i + 1) / M; am = 0.5 * (a0 + a1)
    k = exp(lin(SA, SPF, ns, am) - lin(SA, SBF, ns, am) * eu) / u
    H += k / ad * (a1 - a0); CDFS[i] = 1 - exp(-H)
  }
  return 1 - exp(-H)
}
# at the mesh of the sweeps: the cumulative hazard of crossing the saddle along the ramp (rate ad, energy unit
# / k_BT eu) at alpha a, integrated from the fold (below it there is no saddle) up to a <= alpha_c,f,
# by the harmonic rates; split at a3 (where the barrier falls to 3 k_BT) into HLO (below a3) and HHI
# (with cw a sweep set: the harmonic rate times the measured over harmonic ratio of its first passages
# at fixed alpha, linear in alpha between them and held beyond them)
function corr(w, a,   i, n) {
  n = NC[w]; if (!n) return 1
  if (a <= CA[w, 1]) return CR[w, 1]
  if (a >= CA[w, n]) return CR[w, n]
  for (i = 1; i < n && CA[w, i + 1] < a; i++) ;
  return CR[w, i] + (CR[w, i + 1] - CR[w, i]) * (a - CA[w, i]) / (CA[w, i + 1] - CA[w, i])
}
function cumh(ad, eu, a, a3, cw,   M, i, a0, a1, am, H, k) {
  M = 2000; H = 0; HHI = 0
  if (a > scf) a = scf
  for (i = 0; i < M && sa3 + (a - sa3) * i / M < a; i++) {
    a0 = sa3 + (a - sa3) * i / M; a1 = sa3 + (a - sa3) * (i + 1) / M; am = 0.5 * (a0 + a1)
    k = exp(lin(SA, SPF, ns, am) - lin(SA, SBF, ns, am) * eu) * (cw != "" ? corr(cw, am) : 1)
    H += k / ad * (a1 - a0); if (am < a3) HHI += k / ad * (a1 - a0)
  }
  HLO = H - HHI
  return H
}
# a sweep set s: its trajectories SN, their mean net per cycle SNM, its spread SNSD (normalised by
# their number less one) and standard error SNSE, and their mean snap point SAM
function setstat(s,   i, n, n1, n2, a1) {
  n = n1 = n2 = a1 = 0
  for (i = 1; i <= NS_; i++) if (SWS[i] == s) { n++; n1 += SWN[i]; n2 += SWN[i] ^ 2; a1 += SWA[i] }
  SN[s] = n; SNM[s] = n1 / n; SAM[s] = a1 / n
  SNSD[s] = n > 1 ? sqrt((n2 - n * SNM[s] ^ 2) / (n - 1) > 0 ? (n2 - n * SNM[s] ^ 2) / (n - 1) : 0) : "nan"
  SNSE[s] = n > 1 ? SNSD[s] / sqrt(n) : "nan"
}
# the two-sided p-value of a standard normal deviate z (erfc by Abramowitz and Stegun 7.1.26, |error| < 1.5e-7)
function pnorm2(z,   x, t) { x = (z < 0 ? -z : z) / sqrt(2); t = 1 / (1 + 0.3275911 * x)
  return t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429)))) * exp(-x * x) }
# the net per cycle released at alpha a, by linear interpolation in the release fraction
function netat(a,   f, i) {
  f = (acf - a) / B
  if (f <= RF[1]) return RN[1]
  if (f >= RF[nr]) return RN[nr]
  for (i = 1; i < nr && RF[i + 1] < f; i++) ;
  return RN[i] + (RN[i + 1] - RN[i]) * (f - RF[i]) / (RF[i + 1] - RF[i])
}
# the snap points along a ramp at rate ad [1/s] for energy unit / k_BT = eu and time unit u [s]:
# up from the fold to alpha_c,f over the flat state barrier, down from alpha_c,f to the fold over
# the dome barrier; sets MU, SU, XU (the probability of reaching alpha_c,f: no thermal snap up), MD,
# SD, XD, NETM, NETS (the net per cycle, mean and spread over the up snap point) and, with dens, the densities
function ramp(ad, eu, u, dens,   M, i, a0, a1, am, H, S, Sn, p, m1, m2, n1, n2, k) {
  M = 4000; H = 0; S = 1; m1 = m2 = n1 = n2 = 0; P3 = 0
  for (i = 0; i < M; i++) {
    a0 = ac3 + B * i / M; a1 = ac3 + B * (i + 1) / M; am = 0.5 * (a0 + a1)
    k = exp(kin(PF, am) - kin(BF, am) * eu) / u
    H += k / ad * (a1 - a0); Sn = exp(-H); p = S - Sn; S = Sn
    m1 += p * am; m2 += p * am * am; n1 += p * netat(am); n2 += p * netat(am) ^ 2
    if (kin(BF, am) * eu > 3) P3 += p
    if (dens) DU[i] = p / (a1 - a0)
  }
  XU = S; m1 += S * acf; m2 += S * acf * acf; n1 += S * RN[1]; n2 += S * RN[1] ^ 2
  MU = m1; SU = sqrt(m2 - m1 * m1 > 0 ? m2 - m1 * m1 : 0); NETM = n1; NETS = sqrt(n2 - n1 * n1 > 0 ? n2 - n1 * n1 : 0)
  H = 0; S = 1; m1 = m2 = 0
  for (i = M - 1; i >= 0; i--) {
    a0 = ac3 + B * i / M; a1 = ac3 + B * (i + 1) / M; am = 0.5 * (a0 + a1)
    k = exp(kin(PD, am) - kin(BD, am) * eu) / u
    H += k / ad * (a1 - a0); Sn = exp(-H); p = S - Sn; S = Sn
    m1 += p * am; m2 += p * am * am
    if (dens) DD[i] = p / (a1 - a0)
  }
  XD = S; m1 += S * ac3; m2 += S * ac3 * ac3
  MD = m1; SD = sqrt(m2 - m1 * m1 > 0 ? m2 - m1 * m1 : 0)
}
END {
  acf = KL["alpha_c_f"] + 0; ac3 = KL["alpha_c3_f"] + 0; B = acf - ac3
  R = pv["hydrogel_diameter"] / 2 * 1e-6; hh = pv["hydrogel_thickness"] * 1e-6; eta = pv["water_eta"]; kT = 1.380649e-23 * pv["water_T"]
  Y[1] = pv["hydrogel_Y3D_low"]; Y[2] = pv["hydrogel_Y3D_high"]; YN[1] = yname(Y[1]); YN[2] = yname(Y[2])
  Tpaper = 1 / pv["hydrogel_f_sw"]
  for (j = 1; j <= 2; j++) { ko = sqrt(3) / 2 * Y[j] * hh; EU[j] = ko * R * R / kT; U[j] = eta * R / ko }
  # the rates
  printf "# alpha\tbarrier_flat_kT_Y10kPa\tbarrier_dome_kT_Y10kPa\trate_flat_Y10kPa[1/s]\trate_dome_Y10kPa[1/s]\tbarrier_flat_kT_Y100kPa\tbarrier_dome_kT_Y100kPa\trate_flat_Y100kPa[1/s]\trate_dome_Y100kPa[1/s]\tband_fraction_from_alpha_c_f\n" > rates
  for (i = 1; i <= nk; i++) {
    printf "%.10g", KA[i] > rates
    for (j = 1; j <= 2; j++) printf "\t%.6g\t%.6g\t%.6g\t%.6g", BF[i] * EU[j], BD[i] * EU[j], exp(PF[i] - BF[i] * EU[j]) / U[j], exp(PD[i] - BD[i] * EU[j]) / U[j] > rates
    printf "\t%.6g\n", (acf - KA[i]) / B > rates
  }
  # the snap points against the period
  np = split("0.02 0.05 0.1 0.2 0.5 1 2", PER, " ")
  printf "# period[s]\tY[Pa]\talpha_snap_up_mean\talpha_snap_up_sd\tno_thermal_snap_up\talpha_snap_down_mean\talpha_snap_down_sd\tno_thermal_snap_down\tloop\tnet_per_cycle_thermal[R]\tnet_per_cycle_thermal_sd[R]\n" > snapf
  for (j = 1; j <= 2; j++) for (q = 1; q <= np; q++) {
    ramp(2 * (amax - 1) / PER[q], EU[j], U[j], 0)
    printf "%s\t%g\t%.8f\t%.3g\t%.3g\t%.8f\t%.3g\t%.3g\t%.6g\t%.6g\t%.3g\n", PER[q], Y[j], MU, SU, XU, MD, SD, XD, MU - MD, NETM, NETS > snapf
  }
  # at the paper period: the densities, and the keys
  printf "# alpha\tband_fraction_from_alpha_c_f\tdensity_up_Y10kPa\tdensity_down_Y10kPa\tdensity_up_Y100kPa\tdensity_down_Y100kPa\talpha_sweep_mesh\tband_position_sweep_mesh (alpha - alpha_c3,f) / band there\tdensity_up_times_band_sweep_mesh_Y10kPa\tdensity_up_times_band_sweep_mesh_Y100kPa (the crossing of the saddle by the rates at the mesh of the sweeps, sweep_n_B)\n" > dist
  for (j = 1; j <= 2; j++) {
    ramp(2 * (amax - 1) / Tpaper, EU[j], U[j], 1)
    for (i = 0; i < 4000; i++) { DEN[j, "u", i] = DU[i]; DEN[j, "d", i] = DD[i] }
    K["alpha_snap_up_mean_" YN[j]] = MU; K["alpha_snap_up_sd_" YN[j]] = SU; K["no_thermal_snap_up_" YN[j]] = XU
    K["alpha_snap_down_mean_" YN[j]] = MD; K["alpha_snap_down_sd_" YN[j]] = SD; K["no_thermal_snap_down_" YN[j]] = XD
    K["crossing_above_3kT_" YN[j]] = P3
    # where the barrier out of the flat state is 3 k_BT (the harmonic formula holds on its fold side)
    a3 = "nan"; for (i = 0; i < 4000; i++) { am = ac3 + B * (i + 0.5) / 4000; if (kin(BF, am) * EU[j] < 3) { a3 = am; break } }
    K["band_fraction_barrier_3kT_" YN[j]] = a3 == "nan" ? "nan" : (acf - a3) / B
    K["net_per_cycle_thermal_" YN[j]] = NETM; K["net_per_cycle_thermal_sd_" YN[j]] = NETS; K["loop_thermal_" YN[j]] = MU - MD
  }
  # and at the mesh of the sweeps, for the sweeps w1 and w2 (their own k_BT and ramp rate): the
  # density of the saddle crossing up to alpha_c,f, on 1000 alphas across the band of that mesh
  scf = KLS["alpha_c_f"] + 0; sa3 = KLS["alpha_c3_f"] + 0
  for (j = 1; j <= 2; j++) {
    s = "w" j; Hs = 0; Ss = 1
    for (i = 0; i < 1000; i++) {
      a0 = sa3 + (scf - sa3) * i / 1000; a1 = sa3 + (scf - sa3) * (i + 1) / 1000; am = 0.5 * (a0 + a1)
      k = exp(lin(SA, SPF, ns, am) - lin(SA, SBF, ns, am) / SKT[s])
      Hs += k / SAR[s] * (a1 - a0); Sn = exp(-Hs); SDEN[j, i] = (Ss - Sn) / (a1 - a0); Ss = Sn
    }
  }
  for (i = 0; i < 4000; i += 4) {
    am = ac3 + B * (i + 0.5) / 4000; as = sa3 + (scf - sa3) * (i / 4 + 0.5) / 1000
    printf "%.10g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.10g\t%.6g\t%.6g\t%.6g\n", am, (acf - am) / B, DEN[1, "u", i], DEN[1, "d", i], DEN[2, "u", i], DEN[2, "d", i],
      as, (as - sa3) / (scf - sa3), SDEN[1, i / 4] * (scf - sa3), SDEN[2, i / 4] * (scf - sa3) > dist
  }
  # the first passages
  printf "# set\tmobility\tbarrier_over_kT\tmu_u_dt\ttrajectories\tmfpt[eta R/k_out]\tmfpt_se\tlanger_time[eta R/k_out]\tmfpt_over_langer\tmfpt_over_langer_se\n" > mfptf
  # the step of each set in the growth time of the saddle, mu_u dt: fluid.dt of its runs times mu_u
  # under their mobility (the free-draining one scaled by the ratio of the prefactors, as ensemble.sh sets it)
  split("h2 h4 h6 f4 s4 t4", SETS, " ")
  for (q = 1; q <= 6; q++) {
    s = SETS[q]; n = NS[s]; m = MF[s]; se = MS[s]
    CDT[s] = sprintf("%.4g", DT[s] * KLA["mu_u_hydro_at_alpha"] * (MOB[s] == "free_draining" ? KLA["prefactor_flat_free_draining_at_alpha"] / KLA["prefactor_flat_hydro_at_alpha"] : 1))
    printf "%s\t%s\t%.4g\t%s\t%d\t%.6g\t%.3g\t%.6g\t%.4f\t%.4f\n", s, MOB[s], NKT[s], CDT[s], n, m, se, 1 / RATE[s], m * RATE[s], se * RATE[s] > mfptf
  }
  # the names of the sets'"'"' keys: the barrier in k_BT, the mobility where not hydrodynamic, the step
  # where it is not the reference set h4'"'"'s (0.02 -> dt002)
  for (q = 1; q <= 6; q++) { s = SETS[q]; KN[s] = "mfpt_over_langer_" ktname(NKT[s]) (MOB[s] != "hydrodynamic" ? "_" MOB[s] : "") (CDT[s] != CDT["h4"] ? "_dt" dtname(CDT[s]) : "") }
  # the sweeps under noise at the draft mesh against the harmonic rates of the same mesh
  scf = KLS["alpha_c_f"] + 0; sa3 = KLS["alpha_c3_f"] + 0
  # each sweep'"'"'s k_BT and ramp rate are its run'"'"'s (fluid.kT in k_out R^2, fluid.alpha_rate per eta R / k_out);
  # its name says the hydrogel disk'"'"'s Y and period 1/f_sw they stand for (k_out = k_BT / (fluid.kT R^2),
  # period 2 (alpha_max - 1) (eta R / k_out) / fluid.alpha_rate)
  split("w1 w2 w3", WS, " ")
  for (q = 1; q <= 3; q++) {
    s = WS[q]; ko = kT / (SKT[s] * R * R)
    # (the period 1/f_sw of the paper carries no period in the name)
    Tq = sprintf("%.4g", 2 * (amax - 1) * eta * R / ko / SAR[s])
    WN[q] = yname(ko / (sqrt(3) / 2 * hh)) (Tq + 0 == sprintf("%.4g", Tpaper) + 0 ? "" : "_T" dtname(Tq) "s")
  }
  for (q = 1; q <= 3; q++) {
    s = WS[q]; eu = 1 / SKT[s]
    # where the barrier at the mesh of the sweeps falls to 3 k_BT
    A3[s] = scf; for (i = 0; i < 4000; i++) { am = sa3 + (scf - sa3) * (i + 0.5) / 4000; if (lin(SA, SBF, ns, am) * eu < 3) { A3[s] = am; break } }
    n = 0; m2 = 0; before = 0; O = E = OHI = EHI = EM = 0; l1 = 0; nl = 0
    setstat(s)
    for (i = 1; i <= NS_; i++) {
      if (SWS[i] != s) continue
      a = SWA[i]; n++; m2 += a * a
      # one-sample log-rank: each trajectory at risk from the fold to its escape or, past alpha_c,f
      # where the harmonic rates end, censored there; the expected events its cumulative hazard
      E += cumh(SAR[s], eu, a, A3[s], ""); EHI += HHI
      if (NC[s]) EM += cumh(SAR[s], eu, a, A3[s], s)
      if (a < scf) { before++; O++; if (a < A3[s]) OHI++; if (SWH[i] > 0) { l1 += SWH[i] - a; nl++ } }
    }
    WSD[s] = sqrt(m2 / n - SAM[s] ^ 2 > 0 ? m2 / n - SAM[s] ^ 2 : 0); WB[s] = before / n; WMZ[s] = NM[s] / NA[s]; WNU[s] = NU[s] + 0
    WP[s] = 1 - exp(-cumh(SAR[s], eu, scf, A3[s], ""))
    if (NC[s]) { WPM[s] = 1 - exp(-cumh(SAR[s], eu, scf, A3[s], s)); LEM[s] = EM; LPM[s] = EM > 0 ? pnorm2((O - EM) / sqrt(EM)) : "nan" }
    LO[s] = O; LE[s] = E; LZ[s] = E > 0 ? (O - E) / sqrt(E) : "nan"; LP[s] = E > 0 ? pnorm2(LZ[s]) : "nan"
    LOH[s] = OHI; LEH[s] = EHI; LOL[s] = O - OHI; LEL[s] = E - EHI
    LAG[s] = nl ? l1 / nl : "nan"
  }
  printf "# set\talpha_escape\tz_mean_escape[R]\tband_position (alpha - alpha_c3,f) / (alpha_c,f - alpha_c3,f), the sweeps'"'"' mesh (n_B = %d)\tnet_per_cycle[R]\talpha_height\n", nsw > sweepf
  for (i = 1; i <= NS_; i++) printf "%s\t%.10g\t%.6g\t%.6g\t%.6g\t%.10g\n", SWS[i], SWA[i], SWZ[i], (SWA[i] - sa3) / (scf - sa3), SWN[i], SWH[i] > sweepf
  printf "# release_fraction_below_alpha_c_f\talpha_release\tdz_com_per_cycle[R]\tclimb_dz[R]\n" > relf
  for (i = 1; i <= nr; i++) printf "%s\t%s\t%s\t%s\n", RF[i], RA[i], RN[i], RC[i] > relf
  # results
  out("temperature", pv["water_T"], "%g", "K", "the water'"'"'s temperature (data/published.tsv)")
  out("alpha_c_f", acf, "%.10g", "1", "the flat state'"'"'s instability (the kramers run)")
  out("alpha_c3_f", ac3, "%.10g", "1", "the fold: where the dome ends")
  out("barrier_exponent_bifurcation", KL["barrier_exponent_bifurcation"], "%.4f", "1", "barrier out of the flat state ~ (alpha_c,f - alpha)^p near alpha_c,f: 3 at a transcritical point, 2 at a subcritical pitchfork")
  out("saddle_height_exponent_bifurcation", KL["saddle_height_exponent_bifurcation"], "%.4f", "1", "the saddle'"'"'s height ~ (alpha_c,f - alpha)^q: 1 transcritical, 1/2 pitchfork")
  out("barrier_exponent_fold", KL["barrier_exponent_fold"], "%.4f", "1", "barrier out of the dome ~ (alpha - alpha_c3,f)^p near the fold: 3/2")
  out("rate_prefactor_hydro", KL["rate_prefactor_hydro"], "%.6g", "1 / (eta R / k_out)", "the largest Kramers-Langer prefactor out of the flat state, hydrodynamic mobility")
  out("rate_prefactor_free_draining", KL["rate_prefactor_free_draining"], "%.6g", "1 / (eta R / k_out)", "the free-draining prefactor at the same alpha")
  out("prefactor_ratio_hydro_over_free", KL["prefactor_ratio_hydro_over_free"], "%.4f", "1", "their ratio")
  out("alpha_prefactor_max", KL["alpha_prefactor_max"], "%.10g", "1", "where the prefactor is largest")
  for (j = 1; j <= 2; j++) {
    out("barrier_flat_max_kT_" YN[j], KL["barrier_flat_max"] * EU[j], "%.4g", "k_B T", "the largest barrier out of the flat state (at the fold), hydrogel disk")
    out("barrier_dome_max_kT_" YN[j], KL["barrier_dome_max"] * EU[j], "%.4g", "k_B T", "the largest barrier out of the dome (at alpha_c,f)")
    out("rate_prefactor_hydro_per_s_" YN[j], KL["rate_prefactor_hydro"] / U[j], "%.4g", "1/s", "the largest prefactor in the hydrogel disk'"'"'s time")
  }
  out("mfpt_mesh_n_B", nbs, "%d", "1", "the first-passage check'"'"'s mesh (fig 10 draft)")
  out("mfpt_alpha", aat, "%.10g", "1", "its alpha, where the prefactor of that mesh is largest")
  out("mfpt_barrier", KLA["barrier_flat_at_alpha"], "%.6g", "k_out R^2", "the barrier there (k_BT = it / 2, 4, 6)")
  out("mfpt_trajectories", N, "%d", "1", "trajectories per set")
  Q = "'"'"'"
  for (q = 1; q <= 6; q++) {
    s = SETS[q]; k = KN[s]
    if (s == "h2") w = "mean first-passage time over the Kramers-Langer time 1/k at a barrier of " NKT[s] + 0 " k_BT (" MOB[s] ", mu_u dt = " CDT[s] ")"
    else w = "the same at " NKT[s] + 0 " k_BT" (MOB[s] != MOB["h2"] ? " with the " words(MOB[s]) " mobility" : "") (CDT[s] != CDT["h2"] ? " with mu_u dt = " CDT[s] : "")
    out(k, MF[s] * RATE[s], "%.4f", "1", w)
    out(k "_se", MS[s] * RATE[s], "%.3f", "1", "its standard error")
    if (s == "f4") {
      out("mfpt_ratio_free_over_hydro_" ktname(NKT["f4"]), MF["f4"] / MF["h4"], "%.4f", "1", "the mean first-passage times free-draining over hydrodynamic at " NKT["f4"] + 0 " k_BT")
      out("mfpt_ratio_free_over_hydro_" ktname(NKT["f4"]) "_se", MF["f4"] / MF["h4"] * sqrt((MS["f4"] / MF["f4"]) ^ 2 + (MS["h4"] / MF["h4"]) ^ 2), "%.3f", "1", "its standard error")
      out("langer_ratio_free_over_hydro", RATE["h4"] / RATE["f4"], "%.4f", "1", "what the prefactors predict for it (hydrodynamic over free-draining prefactor, the draft mesh)")
    }
  }
  b1 = (MF["s4"] - MF["h4"]) * RATE["h4"]; b2 = (MF["t4"] - MF["h4"]) * RATE["h4"]
  out("mfpt_step_order", b1 > 0 && b2 > 0 ? log(b2 / b1) / log(CDT["t4"] / CDT["s4"]) : "nan", "%.3f", "1", "the first passage" Q "s bias against the step, p in (MFPT(dt) - MFPT(dt_0)) ~ dt^p from mu_u dt = " CDT["s4"] " and " CDT["t4"] " (" CDT["h4"] " the reference; 1/2 is the order of a barrier crossing watched at discrete times)")
  for (j = 1; j <= 2; j++) {
    yn = YN[j]
    out("alpha_snap_up_mean_" yn, K["alpha_snap_up_mean_" yn], "%.8f", "1", "the thermal snap up at the paper'"'"'s period 1/f_sw (ramp), mean over the survival along the sweep (hydrogel disk)")
    out("alpha_snap_up_sd_" yn, K["alpha_snap_up_sd_" yn], "%.3g", "1", "its standard deviation")
    out("snap_up_band_fraction_" yn, (acf - K["alpha_snap_up_mean_" yn]) / B, "%.4f", "1", "(alpha_c,f - mean) / (alpha_c,f - alpha_c3,f): how far into the band noise advances it")
    out("band_fraction_barrier_3kT_" yn, K["band_fraction_barrier_3kT_" yn], "%.3f", "1", "(alpha_c,f - alpha) / band where the barrier out of the flat state falls to 3 k_BT: closer to alpha_c,f the harmonic rates are estimates")
    out("crossing_above_3kT_" yn, K["crossing_above_3kT_" yn], "%.3g", "1", "the probability of a thermal snap up where the barrier is above 3 k_BT (where the harmonic formula holds)")
    out("no_thermal_snap_up_" yn, K["no_thermal_snap_up_" yn], "%.3g", "1", "the probability that the flat state survives to alpha_c,f")
    out("alpha_snap_down_mean_" yn, K["alpha_snap_down_mean_" yn], "%.8f", "1", "the thermal snap down (dome -> flat), mean")
    out("alpha_snap_down_sd_" yn, K["alpha_snap_down_sd_" yn], "%.3g", "1", "its standard deviation")
    out("snap_down_band_fraction_" yn, (K["alpha_snap_down_mean_" yn] - ac3) / B, "%.3g", "1", "(mean - alpha_c3,f) / band: how far before the fold")
    out("loop_thermal_" yn, K["loop_thermal_" yn], "%.4g", "1", "the hysteresis loop that remains: mean snap up - mean snap down (noiseless: alpha_c,f - alpha_c3,f)")
    out("net_per_cycle_thermal_" yn, K["net_per_cycle_thermal_" yn], "%.4g", "R", "the net per cycle at the thermal snap up (the release over the saddle, averaged over the snap point; the snap down at the fold)")
    out("net_per_cycle_thermal_sd_" yn, K["net_per_cycle_thermal_sd_" yn], "%.3g", "R", "its spread over the snap point")
    out("net_per_cycle_rate_only_" yn, FR["net_per_cycle_paper_period_" yn], "%.4g", "R", "beside it: the noiseless disk at the same period (fig-rate, the dynamic protocol)")
    out("alpha_snap_up_rate_only_" yn, FR["alpha_snap_up_paper_period_" yn], "%.8f", "1", "its snap up (past alpha_c,f)")
  }
  # the hydrogel disk at its own geometry: the sweep g1 (w1'"'"'s k_BT and ramp, its gamma_FvK)
  setstat("g1")
  out("hydrogel_gamma_FvK", ghg, "%.6g", "1", "the hydrogel disk" Q "s gamma_FvK at its own geometry, 12 (1 - nu^2) (R/h)^2 with nu = 1/3 (figures/fig-thermal/hydrogel.sh), as its sweep ran")
  out("net_per_cycle_noise_rate_hydrogel_geometry", SNM["g1"], "%.4g", "R", "the net per cycle of that disk, noise and rate together at 10 kPa and 1/f_sw (Brownian sweeps at n_B = " nsw ", " SN["g1"] " trajectories carried on through their cycles)")
  out("net_per_cycle_noise_rate_hydrogel_geometry_err", SNSE["g1"], "%.3g", "R", "its standard error")
  out("alpha_snap_up_noise_rate_hydrogel_geometry", SAM["g1"], "%.8f", "1", "its snap up, mean over the trajectories")
  # the other reading of eps: the sweep e1 (w1 with frame.epsilon = 5e-8 per unit area)
  setstat("e1")
  out("net_per_cycle_noise_rate_eps_area", SNM["e1"], "%.4g", "R", "the net per cycle, noise and rate together at 10 kPa and 1/f_sw, with the other reading of eps (5e-8 k_out per unit area; " SN["e1"] " sweeps at n_B = " nsw ")")
  out("net_per_cycle_noise_rate_eps_area_err", SNSE["e1"], "%.3g", "R", "its standard error")
  out("alpha_snap_up_noise_rate_eps_area", SAM["e1"], "%.8f", "1", "its snap up, mean over the trajectories")
  out("sweep_n_B", nsw, "%d", "1", "the mesh of the swelling sweeps under noise and of the rates they are compared with")
  out("sweep_alpha_c_f", scf, "%.10g", "1", "alpha_c,f of that mesh")
  out("sweep_alpha_c3_f", sa3, "%.10g", "1", "alpha_c3,f of that mesh")
  for (q = 1; q <= 3; q++) {
    s = WS[q]; wn = WN[q]
    pre = "Brownian sweeps of fig 10" Q "s disk at n_B = " nsw " with the hydrogel disk" Q "s k_BT and ramp rate (" SN[s] " trajectories, each carried on through its cycle): "
    out("sweep_trajectories_" wn, SN[s], "%d", "1", pre "their number")
    out("net_per_cycle_noise_rate_" wn, SNM[s], "%.4g", "R", pre "the net per cycle, mean over the trajectories (noise and rate together)")
    out("net_per_cycle_noise_rate_" wn "_err", SNSE[s], "%.3g", "R", "its standard error")
    out("net_per_cycle_noise_rate_sd_" wn, SNSD[s], "%.3g", "R", "the trajectories" Q " spread")
    out("alpha_snap_up_noise_rate_" wn, SAM[s], "%.8f", "1", "the snap up, mean over them (the saddle crossing at the current alpha, halfway on to the dome; past alpha_c,f the height passing half the dome" Q "s)")
    out("alpha_snap_up_noise_rate_sd_" wn, WSD[s], "%.3g", "1", "its spread")
    out("sweep_fraction_minus_z_" wn, WMZ[s], "%.3f", "1", "the fraction that left the flat state to -z (mean z < 0 at the escape), away from the dome the seeded protocols follow")
    out("sweep_not_snapped_" wn, WNU[s], "%d", "1", "trajectories not escaped by the sweep" Q "s end (ten bands), carried on from there")
    out("sweep_fraction_before_alpha_c_f_" wn, WB[s], "%.3f", "1", "the fraction that crossed the saddle before alpha_c,f")
    out("sweep_langer_probability_before_alpha_c_f_" wn, WP[s], "%.3f", "1", "the harmonic rates" Q " probability of crossing the saddle before alpha_c,f (the same mesh, k_BT and sweep)")
    out("sweep_logrank_observed_" wn, LO[s], "%d", "1", "one-sample log-rank test of the sweeps against the harmonic rates below alpha_c,f: the crossings observed (a trajectory that reached alpha_c,f unsnapped is censored there)")
    out("sweep_logrank_expected_" wn, LE[s], "%.4g", "1", "the crossings the rates expect: the trajectories" Q " cumulative hazards up to their crossing or alpha_c,f")
    out("sweep_vs_rate_p_value_" wn, LP[s], "%.3g", "1", "its two-sided p-value, (O - E) / sqrt(E) against a standard normal")
    if (NC[s]) {
      out("sweep_langer_corrected_probability_before_alpha_c_f_" wn, WPM[s], "%.3f", "1", "the same with the rate measured by first passages at fixed alpha in the upper band (the harmonic rate times their measured over harmonic ratio, linear in alpha between them)")
      out("sweep_logrank_expected_measured_rate_" wn, LEM[s], "%.4g", "1", "the crossings that measured rate expects")
      out("sweep_vs_measured_rate_p_value_" wn, LPM[s], "%.3g", "1", "the log-rank test" Q "s two-sided p-value against the measured rate")
      for (i = 1; i <= NC[s]; i++) {
        fn = "_F" dtname(sprintf("%.2g", (scf - CA[s, i]) / (scf - sa3)))
        out("rate_measured_over_harmonic_" wn fn, CR[s, i], "%.3g", "1",
            "first passages at fixed alpha = " CA[s, i] ", alpha_c,f less the band fraction the name gives (" CN[s, i] " trajectories, the sweeps" Q " mesh and k_BT): the measured rate 1 / MFPT over the harmonic one")
        out("rate_measured_over_harmonic_" wn fn "_se", CS[s, i], "%.2g", "1", "its standard error")
        out("rate_measured_barrier_kT_" wn fn, CB[s, i], "%.2g", "k_B T", "the barrier out of the flat state there")
      }
    }
    out("sweep_logrank_observed_above_3kT_" wn, LOH[s], "%d", "1", "the crossings observed where the barrier is above 3 k_BT (the harmonic formula" Q "s range)")
    out("sweep_logrank_expected_above_3kT_" wn, LEH[s], "%.4g", "1", "those the rates expect there")
    out("sweep_logrank_observed_below_3kT_" wn, LOL[s], "%d", "1", "the crossings observed where the barrier is below 3 k_BT")
    out("sweep_logrank_expected_below_3kT_" wn, LEL[s], "%.4g", "1", "those the rates expect there")
    out("sweep_height_lag_band_fraction_" wn, LAG[s] == "nan" ? "nan" : LAG[s] / (scf - sa3), "%.2g", "1", "that lag over the band width of the sweeps" Q " mesh")
    out("sweep_height_lag_" wn, LAG[s], "%.3g", "1", "alpha at the height event (half the dome" Q "s height at alpha_c,f) minus alpha at the saddle crossing, mean over the crossings before alpha_c,f: the lag of the height count")
  }
  Dz = kT * KL["mobility_rigid_z"] / (eta * R)
  out("diffusion_coefficient_z", Dz, "%.4g", "m^2/s", "the hydrogel disk'"'"'s diffusion coefficient along z: k_BT times the rigid bead disk'"'"'s mobility (QUALITY'"'"'s mesh)")
  out("diffusion_rms_per_cycle", sqrt(2 * Dz * Tpaper) / R, "%.4g", "R", "its Brownian displacement along z in one period 1/f_sw, rms: sqrt(2 D / f_sw) (the same at both Y)")
  for (j = 1; j <= 2; j++) {
    v = K["net_per_cycle_thermal_" YN[j]]; if (v < 0) v = -v
    out("cycles_to_outswim_diffusion_" YN[j], 2 * Dz * Tpaper / (v * R) ^ 2, "%.4g", "1", "cycles n after which the thermal disk'"'"'s net n |dz| exceeds its rms diffusion sqrt(2 D n / f_sw)")
  }
  out("cycles_to_outswim_diffusion_published", 2 * Dz * Tpaper / (pv["fig10_dz_com_all_cycles_abs"] / pv["fig10_cycles"] * R) ^ 2, "%.4g", "1", "the same for the paper'"'"'s net per cycle")
  out("net_per_cycle_instability", RN[1], "%.4g", "R", "the release at alpha_c,f (fig 10, two cycles)")
  out("net_per_cycle_release_max", F10["dz_com_per_cycle_release_max"], "%.4g", "R", "the release at alpha_max (fig 10)")
  out("net_per_cycle_published", pv["fig10_dz_com_all_cycles_abs"] / pv["fig10_cycles"], "%.4g", "R", "the paper'"'"'s fig 10: the distance after its fig10_cycles cycles (data/published.tsv), per cycle")
  for (j = 1; j <= 2; j++) {
    v = K["net_per_cycle_thermal_" YN[j]]; if (v < 0) v = -v
    out("net_ratio_thermal_over_published_" YN[j], v / (pv["fig10_dz_com_all_cycles_abs"] / pv["fig10_cycles"]), "%.3g", "1", "the thermal disk'"'"'s |net per cycle| over the published one")
  }
}
# the names that carry a value: Y in kPa (Y10kPa), a barrier in k_BT (4kT), a number without its point (0.02 -> 002)
function yname(y) { return sprintf("Y%gkPa", sprintf("%.6g", y / 1e3)) }
function ktname(n) { return sprintf("%gkT", sprintf("%.6g", n)) }
function words(x) { gsub(/_/, "-", x); return x }
function dtname(x,   t) { t = sprintf("%g", x); gsub(/\./, "", t); return t }
function out(k, v, fmt, u, desc) { printf "%s\t%s\t%s\t%s\n", k, g(v, fmt), u, desc }
' "$tmp/kramers.dat" "$tmp/small.dat" "$tmp/kl.res" "$tmp/klat.res" "$tmp/kls.res" "$tmp/fpt.tsv" "$tmp/fpt2.tsv" "$tmp/sweep.tsv" "$tmp/rel.tsv" "$d/fig-10-results.tsv" "$d/fig-rate-results.tsv" "$pub" > "$res.tmp"
mv "$res.tmp" "$res"
