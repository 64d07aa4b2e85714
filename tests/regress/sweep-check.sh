#!/usr/bin/env bash
# The Brownian sweeps of fig-thermal against the Kramers-Langer rates they are compared with, from the
# draft build's results (data/draft/fig-thermal-results.tsv, made first if it is missing):
#   1. one mesh: the sweeps' runs and the kramers run of the rates have the mesh sweep_n_B;
#   2. one event: the sweeps count the snap at the saddle crossing (fluid.escape = "saddle"), as the
#      rates do, and the height event lags it by less than a hundredth of the band (sweep_height_lag);
#   3. agreement: the one-sample log-rank test of the sweeps against the rates (censored at alpha_c,f)
#      does not reject them at the 1 % level, at 10 and 100 kPa (sweep_vs_rate_p_value);
#   4. each sweep set has its net per cycle with a standard error (carried on through the cycle).
# Each check runs first on the fixtures below (a rejected test, a long lag, a missing error), which
# it must fail. The last line is the summary "tests: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
d=data/draft
res=$d/fig-thermal-results.tsv
if [ ! -f "$res" ]; then make -s QUALITY=draft "$res" > /dev/null || { echo "sweep-check: cannot build $res"; echo "tests: 0 passed, 1 failed"; exit 1; }; fi
np=0 nf=0
pass() { np=$((np + 1)); echo "ok: $*"; }
fail() { nf=$((nf + 1)); echo "FAIL: $*"; }
val() { awk -F'\t' -v k="$1" '$1 == k {print $2; f = 1} END {if (!f) print "missing"}' "$2"; }
attr() { h5dump -a "/$1" "$2" 2>/dev/null | awk '/\(0\)/ {v = $2; gsub(/"/, "", v); print v; exit}'; }

num='function isnum(x) {return x ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/} '
# the checks 2 to 4 on a results file; prints the failing check's name, or nothing
judge() {
  local f=$1 Y B lag p n e
  B=$(awk -v a="$(val sweep_alpha_c_f "$f")" -v b="$(val sweep_alpha_c3_f "$f")" 'BEGIN {print a - b}')
  for Y in Y10kPa Y100kPa; do
    lag=$(val "sweep_height_lag_$Y" "$f"); p=$(val "sweep_vs_rate_p_value_$Y" "$f")
    n=$(val "net_per_cycle_noise_rate_$Y" "$f"); e=$(val "net_per_cycle_noise_rate_${Y}_err" "$f")
    # (no crossing before alpha_c,f leaves no lag: nan is allowed there)
    awk -v l="$lag" -v B="$B" "$num"'BEGIN {exit !(l == "nan" || (isnum(l) && l < 0.01 * B))}' || { echo "lag_$Y"; return; }
    awk -v p="$p" "$num"'BEGIN {exit !(isnum(p) && p >= 0.01)}' || { echo "logrank_$Y"; return; }
    awk -v n="$n" -v e="$e" "$num"'BEGIN {exit !(isnum(n) && isnum(e) && e > 0)}' || { echo "net_$Y"; return; }
  done
}

# the fixtures: the results file with one value changed each
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fix() { awk -F'\t' -v OFS='\t' -v k="$1" -v v="$2" '$1 == k {$2 = v} {print}' "$res" > "$tmp/$3.tsv"; }
fix sweep_vs_rate_p_value_Y10kPa 0.001 rejected
fix sweep_height_lag_Y100kPa 1 lag
fix net_per_cycle_noise_rate_Y10kPa_err nan noerr
for c in rejected:logrank_Y10kPa lag:lag_Y100kPa noerr:net_Y10kPa; do
  got=$(judge "$tmp/${c%%:*}.tsv")
  [ "$got" = "${c##*:}" ] && pass "the fixture '${c%%:*}' fails the check ${c##*:}" || fail "the fixture '${c%%:*}' gave '${got:-no failure}', not ${c##*:}"
done

# 1. one mesh
nb=$(val sweep_n_B "$res")
ok=1
for f in "$d/fig-thermal-kramers-sweep.h5" "$d"/fig-thermal-sweep-w[123]-n*.h5; do
  [ -f "$f" ] || { ok=0; echo "  $f is missing"; continue; }
  m=$(attr mesh.n_B "$f"); [ "$m" = "$nb" ] || { ok=0; echo "  $f has n_B = $m, the results say $nb"; }
  case $f in *sweep-w*) e=$(attr fluid.escape "$f"); [ "$e" = saddle ] || { ok=0; echo "  $f counts the snap by '$e', not at the saddle"; } ;; esac
done
[ $ok = 1 ] && pass "the sweeps and the rates share the mesh n_B = $nb, and the sweeps count the snap at the saddle" || fail "one mesh, one event"

# 2 to 4 on the build's own results
got=$(judge "$res")
if [ -z "$got" ]; then
  pass "sweeps against rates at n_B = $nb: log-rank p = $(val sweep_vs_rate_p_value_Y10kPa "$res") (10 kPa), $(val sweep_vs_rate_p_value_Y100kPa "$res") (100 kPa);" \
       "height lag $(val sweep_height_lag_Y10kPa "$res"), $(val sweep_height_lag_Y100kPa "$res"); net per cycle $(val net_per_cycle_noise_rate_Y10kPa "$res") +- $(val net_per_cycle_noise_rate_Y10kPa_err "$res") R (10 kPa)"
else
  fail "the build's results fail the check $got"
fi
echo "tests: $np passed, $nf failed"
[ "$nf" = 0 ]
