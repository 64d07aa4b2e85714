#!/usr/bin/env bash
# make test-thermal: the first-passage check of the Kramers-Langer rates with 100 trajectories per set
# (fig-thermal's sets at the draft mesh, n_B = 24: figures/fig-thermal/ensemble.sh, one ensemble run per
# set), built by make (so -j spreads the sets, each run's threads its trajectories; SD_THERMAL_N
# overrides the 100). Passes when the mean first-passage time over
# 1/k lies within a factor 1.5 at 4 and 6 k_BT, and the free-draining and hydrodynamic first passages
# differ by the prefactors' ratio within three standard errors; at 2 k_BT and for the longer steps it
# reports how far they depart (the harmonic formula is not meant to hold at 2 k_BT).
set -uo pipefail
cd "$(dirname "$0")/../.."
N=${SD_THERMAL_N:-100}
d=data/thermal
sets="h2 h4 h6 f4 s4 t4"
files=$(for s in $sets; do printf '%s/mfpt-%s-n%d.h5 ' $d $s "$N"; done)
t0=$(date +%s)
# shellcheck disable=SC2086
make --no-print-directory -j"${SD_THERMAL_JOBS:-2}" QUALITY=draft THERMAL_N="$N" $files > /tmp/thermal-check.$$.log 2>&1 || {
  tail -n 20 /tmp/thermal-check.$$.log; rm -f /tmp/thermal-check.$$.log; echo "thermal: 0 passed, 1 failed (the trajectories did not build)"; exit 1; }
rm -f /tmp/thermal-check.$$.log
echo "(thermal: $(wc -w <<< "$files") sets of $N trajectories in $(( $(date +%s) - t0 )) s)"
# per set: the trajectories, those that did not escape, the mean first passage, its standard error, the rate
for s in $sets; do
  ./bin/snapdisk results $d/mfpt-$s-n"$N".h5 | awk -F'\t' -v s=$s '{v[$1] = $2}
    END {printf "%s\t%s\t%s\t%s\t%s\t%s\n", s, v["trajectories"], v["not_escaped"], v["first_passage_time_mean"], v["first_passage_time_se"], v["langer_rate"]}'
done | awk -F'\t' '
  { n[$1] = $2; bad[$1] = $3; m[$1] = $4; se[$1] = $5; k[$1] = $6 }
  END {
    split("h2 h4 h6 f4 s4 t4", S, " "); split("2 k_BT 4 k_BT 6 k_BT 4 k_BT,_free-draining 4 k_BT,_mu_u_dt_=_0.02 4 k_BT,_mu_u_dt_=_0.08", L, " ")
    pass = fail = 0
    for (q = 1; q <= 6; q++) {
      s = S[q]; r[s] = m[s] * k[s]; rse[s] = se[s] * k[s]
      printf "MEASURED: thermal: %s (%s): mean first passage %.5g +- %.2g over %d trajectories, 1/k = %.5g: ratio %.3f +- %.3f%s\n", s, q <= 3 ? sprintf("%d k_BT", 2 * q) : (q == 4 ? "4 k_BT, free-draining" : (q == 5 ? "4 k_BT, mu_u dt = 0.02" : "4 k_BT, mu_u dt = 0.08")),
        m[s], se[s], n[s], 1 / k[s], r[s], rse[s], bad[s] ? sprintf(" (%d did not escape)", bad[s]) : ""
      if (bad[s]) { fail++; printf "thermal: FAILED %s: %d trajectories did not escape\n", s, bad[s] }
    }
    for (q = 2; q <= 3; q++) {
      s = S[q]
      if (r[s] > 1 / 1.5 && r[s] < 1.5) pass++; else { fail++; printf "thermal: FAILED %s: the mean first passage is %.3f times 1/k (allowed: within a factor 1.5)\n", s, r[s] }
    }
    want = k["h4"] / k["f4"]; got = m["f4"] / m["h4"]; gse = got * sqrt((se["f4"] / m["f4"]) ^ 2 + (se["h4"] / m["h4"]) ^ 2)
    printf "MEASURED: thermal: free-draining over hydrodynamic first passage at 4 k_BT %.3f +- %.3f; the prefactors predict %.3f (%.1f standard errors)\n", got, gse, want, (got - want) / gse
    if ((got - want) ^ 2 < 9 * gse * gse) pass++; else { fail++; printf "thermal: FAILED the mobility: %.3f against %.3f predicted\n", got, want }
    printf "MEASURED: thermal: at 2 k_BT the harmonic formula departs by %+.0f %% (+- %.0f %%)\n", 100 * (r["h2"] - 1), 100 * rse["h2"]
    b1 = r["s4"] - r["h4"]; b2 = r["t4"] - r["h4"]
    if (b1 > 0 && b2 > 0) printf "MEASURED: thermal: the first passage'"'"'s bias against the step at 4 k_BT: %+.3f at mu_u dt = 0.02, %+.3f at 0.08: order %.2f in dt\n", b1, b2, log(b2 / b1) / log(4)
    printf "thermal: %d passed, %d failed\n", pass, fail
    exit fail > 0
  }'
