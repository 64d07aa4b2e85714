#!/usr/bin/env bash
# fig-rate: T*, the period at which the stroke from rest snaps up at the top of the swelling (alpha_max,
# half a period in), by bisection in log T between the scan's periods. Usage:
#   star.sh OUT PREFIX TOL RUN.h5... -- COMMAND...
# RUN.h5: the scan's runs of that stroke (any order); a run is on the fast side if its first cycle does
# not snap up before the top: phase_snap_up_cycle1 >= 1/2, or no snap (the cycle's largest height
# below a tenth of the largest over the runs). The bracket: the slowest fast-side period and the next
# slower run. Each bisection step runs COMMAND --set swim.T_sw=T -o PREFIX-kK.h5 at the bracket's
# geometric mean, until the bracket's ratio is below 1 + TOL. OUT: a row per run of the bracket and
# the bisection (step, period, phase, alpha_snap_up, net, side), then the result rows
# "star", T* (the bracket's geometric mean), its relative error (half the bracket), the net per cycle
# there (interpolated in log T between the bracket's ends), alpha_snap_up there.
set -euo pipefail
out=$1 prefix=$2 tol=$3
shift 3
runs=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do runs+=("$1"); shift; done
[ $# -gt 0 ] || { echo "figures/fig-rate/star.sh: no -- COMMAND" >&2; exit 1; }
shift
cmd=("$@")
sd=./bin/snapdisk
# period, phase of the first cycle's snap up, its alpha, the net per cycle, the first cycle's largest height
row() { "$sd" results "$1" | awk -F'\t' '{v[$1] = $2} function g(k) {return (k in v) ? v[k] : "nan"}
  END {printf "%s\t%s\t%s\t%s\t%s\n", g("period"), g("phase_snap_up_cycle1"), g("alpha_snap_up_cycle1"), g("dz_com_per_cycle"), g("dz_max")}'; }
tab=$(for f in "${runs[@]}"; do row "$f"; done | sort -g -k1,1)
href=$(awk -F'\t' '$5 > m {m = $5} END {print m}' <<< "$tab")
# side: f (fast: snaps at or after the top, or not at all), s (slow: snaps before the top)
side() { awk -v ph="$1" -v dz="$2" -v h="$href" 'BEGIN {print (ph == "nan" || dz < 0.1 * h || ph + 0 >= 0.5) ? "f" : "s"}'; }
ta="" tb="" la="" lb=""
while IFS=$'\t' read -r T ph au net dz; do
  s=$(side "$ph" "$dz")
  if [ "$s" = f ]; then ta=$T la="$T	$ph	$au	$net"; tb="" lb=""
  elif [ -n "$ta" ] && [ -z "$tb" ]; then tb=$T lb="$T	$ph	$au	$net"; fi
done <<< "$tab"
{
  printf '# step\tperiod\tphase_snap_up\talpha_snap_up\tnet_per_cycle\tside\n'
  if [ -z "$ta" ] || [ -z "$tb" ]; then
    echo "figures/fig-rate/star.sh: no bracket (no run snaps at or after the top followed by a slower one that snaps before it)" >&2
    printf 'star\tnan\tnan\tnan\tnan\n'
  else
  printf '0\t%s\tf\n0\t%s\ts\n' "$la" "$lb"
  k=0
  while awk -v a="$ta" -v b="$tb" -v t="$tol" 'BEGIN {exit !(b / a > 1 + t)}'; do
    k=$((k + 1))
    tm=$(awk -v a="$ta" -v b="$tb" 'BEGIN {printf "%.6g", sqrt(a * b)}')
    f=$prefix-k$k.h5
    "${cmd[@]}" --set swim.T_sw="$tm" -o "$f" >&2
    IFS=$'\t' read -r T ph au net dz <<< "$(row "$f")"
    s=$(side "$ph" "$dz")
    printf '%d\t%s\t%s\t%s\t%s\t%s\n' "$k" "$T" "$ph" "$au" "$net" "$s"
    if [ "$s" = f ]; then ta=$T la="$T	$ph	$au	$net"; else tb=$T lb="$T	$ph	$au	$net"; fi
  done
  # T* and the net there: log interpolation between the bracket's ends
  awk -F'\t' -v la="$la" -v lb="$lb" 'BEGIN {split(la, A, "\t"); split(lb, B, "\t")
    ts = sqrt(A[1] * B[1]); w = log(ts / A[1]) / log(B[1] / A[1])
    printf "star\t%.6g\t%.3g\t%.6g\t%.6g\n", ts, (B[1] / A[1] - 1) / 2, A[4] + w * (B[4] - A[4]), A[3] + w * (B[3] - A[3])}'
  fi
} > "$out.tmp"
mv "$out.tmp" "$out"
