#!/usr/bin/env bash
# Fig 1: find the states to draw on the hysteresis loop of one swelling cycle, from the run itself.
#   usage: figures/fig-1/states.sh DATA     (reads DATA/fig-1-swim.dat and DATA/fig-1-snaps.dat)
# Writes DATA/fig-1-states.tsv.tmp (the rows of shapes_cycle1 / snaps_cycle1 to render) and
# DATA/fig-1-loop.tsv.tmp (the snaps' alpha, the loop's width and area); the Makefile renames them.
#   A  flat at alpha = 1 (row 0)          B  the last flat state on swelling (the row before the snap)
#   T  the transition state: the snap frame that has covered half the snap's height change
#   C  the dome at alpha_max (row `steps`)
# The snaps are the alpha steps with the largest rise (swelling) and fall (deswelling) of the height.
set -euo pipefail
d=$1
awk -F'\t' -v out="$d/fig-1-states.tsv.tmp" -v res="$d/fig-1-loop.tsv.tmp" '
  FNR == 1 { file++ }
  /^#/ { next }
  file == 1 { n1++; t[n1] = $1; a[n1] = $2; dz[n1] = $4; next }        # swim: t alpha z_com dz ...
  file == 2 { n2++; fs[n2] = $2; fdz[n2] = $4; fa[n2] = $3; next }     # snaps: t step alpha dz z_com
  END {
    if (n1 < 5) { print "fig-1 states: too few rows in the swim series" > "/dev/stderr"; exit 1 }
    per = 0; for (k = 2; k <= n1; k++) if (t[k] <= 1 + 1e-9) per = k - 1   # rows 1..per+1 are cycle 1
    half = per / 2
    up = -1; rise = -1; down = -1; fall = 1
    for (k = 2; k <= half + 1; k++) if (dz[k] - dz[k - 1] > rise) { rise = dz[k] - dz[k - 1]; up = k }
    for (k = half + 2; k <= per + 1; k++) if (dz[k] - dz[k - 1] < fall) { fall = dz[k] - dz[k - 1]; down = k }
    # row numbers in the HDF5 groups count from 0
    sup = up - 1; sdown = down - 1
    goal = dz[up - 1] + 0.5 * (dz[up] - dz[up - 1]); tf = -1
    for (q = 1; q <= n2; q++) if (fs[q] == sup && fdz[q] >= goal) { tf = q - 1; break }
    if (tf < 0) { print "fig-1 states: no saved snap frame halfway up the snap (swim.snap_frame_dt too coarse?)" > "/dev/stderr"; exit 1 }
    area = 0
    for (k = 2; k <= per + 1; k++) area += 0.5 * (dz[k] + dz[k - 1]) * (a[k] - a[k - 1])
    printf "# state\tgroup\trow\talpha\tdz[R]\n" > out
    printf "A\tshapes_cycle1\t0\t%.8g\t%.8g\n", a[1], dz[1] > out
    printf "B\tshapes_cycle1\t%d\t%.8g\t%.8g\n", sup - 1, a[up - 1], dz[up - 1] > out
    printf "T\tsnaps_cycle1\t%d\t%.8g\t%.8g\n", tf, fa[tf + 1], fdz[tf + 1] > out
    printf "C\tshapes_cycle1\t%d\t%.8g\t%.8g\n", half, a[half + 1], dz[half + 1] > out
    printf "alpha_snap_up\t%.8g\t1\tswelling: alpha of the step with the largest rise of the shape height (%.4g R)\n", a[up], rise > res
    printf "alpha_snap_down\t%.8g\t1\tdeswelling: alpha of the step with the largest fall of the shape height (%.4g R)\n", a[down], -fall > res
    printf "hysteresis_width\t%.8g\t1\talpha_snap_up - alpha_snap_down: the loop is genuine when > 0\n", a[up] - a[down] > res
    printf "loop_area\t%.8g\tR\tthe area enclosed by the cycle in the (alpha, dz) plane, -(closed integral of dz d alpha)\n", -area > res
    printf "dz_transition\t%.8g\tR\tthe height of the transition state drawn (half the snap up)\n", fdz[tf + 1] > res
  }' "$d/fig-1-swim.dat" "$d/fig-1-snaps.dat"
