# Fig 11 (fig:zcom_deltaz): the net distance per cycle against the snapped shape height, framed
# disks of thickness h/R = 0.02..0.14 and the 9-bead swimmer, and the fits.
# The disks' distance per cycle is the mean of cycles 2 and 3 (columns 6, 7 of fig-11-disk.tsv);
# its uncertainty is the cycle-to-cycle spread, sigma_i = |cycle 2 - cycle 3| / 2 (the standard
# error of a mean of two). The prefactor c of dz_CoM = -c dz^3 (the paper: |dz_CoM|/R = 0.022
# (dz/R)^3, towards -z) is the least-squares value over the signed distances,
#   c = -sum dz_i^3 y_i / sum dz_i^6,  its error  sqrt(sum dz_i^6 sigma_i^2) / sum dz_i^6,
# so a point of the wrong sign pulls c down instead of being hidden by |.|. The free exponent
# is fitted in log space over the points of the right sign only (their number is written).
# dz is the largest shape height of the first cycle: the dome at alpha_max.
# Writes the fitted numbers to `res` (name, value, unit, words) for fig-11-results.tsv.
load 'figures/common.gp'
if (!exists("res")) res = '/tmp/fig-11-results.tsv'
disk = data.'/fig-11-disk.tsv'
bead = data.'/fig-11-bead9.tsv'
set fit quiet errorvariables
set fit logfile '/dev/null'
sig(a, b) = abs(a - b) / 2
# c and its error from the spread (columns: 4 dz, 5 mean, 6 cycle 2, 7 cycle 3)
stats disk u ($4**6):($4**3 * $5) nooutput
s6 = STATS_sum_x; s3y = STATS_sum_y; ndisk = STATS_records
c = -s3y / s6
stats disk u ($4**6 * sig($6, $7)**2) nooutput
c_err = sqrt(STATS_sum) / s6
# the spread alone against the signal: how many disks have a mean smaller than their spread
stats disk u ($5 < 0 ? 1 : 0):(abs($5) < sig($6, $7) ? 1 : 0) nooutput
nright = STATS_sum_x; nnoise = STATS_sum_y
# free exponent: log-log least squares over the disks that swim towards -z
lb = -3.0; n = 3.0
fit lb + n * x disk u ($5 < 0 ? log($4) : NaN):(log(-$5)) via lb, n
n_err = n_err
cb = 0.02
# the 9-bead swimmer is cubic only for small heights (it saturates beyond dz ~ 0.3 R): fit dz <= 0.2 R
fit cb * x**3 bead u ($1 <= 0.2001 ? $1 : NaN):(abs($2)) via cb
cb_err = cb_err
lbb = -3.0; nb = 3.0
fit lbb + nb * x bead u ($1 <= 0.2001 ? log($1) : NaN):(log(abs($2))) via lbb, nb
# thickness scaling: alpha_snap - 1 ~ h^p, |dz_CoM| ~ h^q (right-sign disks)
la = 0.5; pa = 2.0
fit la + pa * x disk u (log($1)):(log($8 - 1)) via la, pa
lq = 0.5; q = 3.0
fit lq + q * x disk u ($5 < 0 ? log($1) : NaN):(log(-$5)) via lq, q
# alpha_c,f - 1 ~ h^p from the root of the flat state's eigenvalue (column 9), when the runs record it
nacf = system(sprintf("awk '!/^#/ && $9 ~ /^[0-9.eE+-]+$/ && $9 != \"-\" {n++} END {print n + 0}' '%s'", disk)) + 0
if (nacf >= 3) { lc = 0.5; pc = 2.0; fit lc + pc * x disk u (log($1)):(log($9 - 1)) via lc, pc }
set print res
print sprintf("prefactor_c\t%.10g\t1\tleast-squares c in dz_CoM/R = -c (dz/R)^3 over the signed distances of the framed disks (published 0.022)", c)
print sprintf("prefactor_c_err\t%.10g\t1\tits uncertainty from the cycle-to-cycle spread |cycle 2 - cycle 3| / 2 of each disk", c_err)
print sprintf("exponent_free\t%.10g\t1\tfree exponent n in |dz_CoM| = b dz^n, the disks that swim towards -z (log-log least squares)", n)
print sprintf("exponent_free_err\t%.10g\t1\tits standard error", n_err)
print sprintf("disks\t%d\t1\tframed disks in the fit", ndisk)
print sprintf("disks_right_sign\t%d\t1\tdisks whose mean distance per cycle points towards -z (as published)", nright)
print sprintf("disks_within_spread\t%d\t1\tdisks whose mean distance per cycle is smaller than its cycle-to-cycle spread", nnoise)
print sprintf("prefactor_bead9\t%.10g\t1\tleast-squares c for the 9-bead swimmer, dz <= 0.2 R (dz = its prescribed height step)", cb)
print sprintf("prefactor_bead9_err\t%.10g\t1\tits standard error", cb_err)
print sprintf("exponent_bead9\t%.10g\t1\tfree exponent, 9-bead swimmer, dz <= 0.2 R", nb)
print sprintf("exponent_alpha_snap_h\t%.10g\t1\talpha_snap - 1 ~ h^p: p (the text: 2)", pa)
if (nacf >= 3) { print sprintf("exponent_alpha_c_f_h\t%.10g\t1\talpha_c,f - 1 ~ h^p from the root of the flat state's lowest eigenvalue: p (the text: 2)", pc) }
print sprintf("exponent_dz_com_h\t%.10g\t1\t|dz_CoM| ~ h^q: q, right-sign disks (the text: 3)", q)
set print
# lower end of a log-axis error bar: never below a tenth of the value
lo(y, s) = (abs(y) - s > 0.1 * abs(y)) ? abs(y) - s : 0.1 * abs(y)
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 8.5); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  set multiplot layout 1,3 title 'Net distance per cycle against the shape height' font ''.fnt(10)
  set grid lc rgb '#dddddd'
  set tics font ''.fnt(8)
  # (a) log-log: filled = towards -z (as published), open = the other way; bars: cycle-to-cycle spread
  set logscale xy
  set format y '10^{%T}'
  set key top left font ''.fnt(7.5) samplen 1.5 spacing 0.9 opaque box
  set xlabel 'Δz / R (dome at α_{max})' font ''.fnt(8.5)
  set ylabel '|Δz_{CoM}| / R per cycle' font ''.fnt(8.5) offset 1,0
  set title "(a) magnitudes\n " font ''.fnt(8.5)
  set yrange [1e-10:1e3]
  plot [0.02:1.5] disk u 4:($5 < 0 ? abs($5) : NaN):(lo($5, sig($6, $7))):(abs($5) + sig($6, $7)) \
         w yerrorbars pt 7 ps 0.8 * psc lc rgb c_blue t 'disks, towards −z', \
       disk u 4:($5 >= 0 ? abs($5) : NaN):(lo($5, sig($6, $7))):(abs($5) + sig($6, $7)) \
         w yerrorbars pt 6 ps 0.8 * psc lc rgb c_blue t 'disks, towards +z', \
       bead u 1:(abs($2)) w p pt 5 ps 0.7 * psc lc rgb c_red t '9-bead (Δz = step)', \
       c > 0 ? c * x**3 : NaN w l lw 1.2 lc rgb c_blue t 'c Δz^3, disks', \
       cb * x**3 w l lw 1.2 dt 2 lc rgb c_red t 'c Δz^3, 9-bead', \
       0.022 * x**3 w l lw 1.2 dt 3 lc rgb '#555555' t 'published'
  # (b) the disks' signed prefactor per point, -dz_CoM / dz^3, with the spread and the fit
  unset logscale y
  set logscale x
  set format y '%g'
  set ylabel '−Δz_{CoM} / Δz^3' font ''.fnt(8.5) offset 1,0
  set title sprintf("(b) disks, signed\nc = %.2g ± %.1g", c, c_err) font ''.fnt(8.5)
  set yrange [(c - 6 * c_err < 0 ? c - 6 * c_err : -c_err):c + 6 * c_err]
  unset key
  set object 1 rect from graph 0, first c - c_err to graph 1, first c + c_err fc rgb '#cfe3f3' fs solid 0.6 noborder behind
  plot [0.05:0.7] disk u 4:(-$5 / $4**3):(sig($6, $7) / $4**3) w yerrorbars pt 7 ps 0.8 * psc lc rgb c_blue notitle, \
       c w l lw 1.2 lc rgb c_blue notitle, \
       0 w l lw 0.8 lc rgb c_black notitle
  unset object 1
  # (c) thickness
  set logscale xy
  set format y '10^{%T}'
  set xlabel 'h / R' font ''.fnt(8.5)
  set ylabel ''
  set yrange [*:*]
  set key bottom right font ''.fnt(7.5) opaque box
  set title sprintf("(c) thickness: α_{snap} − 1 ∝ h^{%.2f}\n|Δz_{CoM}| ∝ h^{%.2f}", pa, q) font ''.fnt(8.5)
  set key bottom right font ''.fnt(7.5)
  plot disk u 1:($8 - 1) w lp pt 7 ps 0.7 * psc lc rgb c_green t 'α_{snap} − 1', \
       disk u 1:(abs($5)) w lp pt 5 ps 0.7 * psc lc rgb c_blue t '|Δz_{CoM}|/R', \
       disk u 1:4 w lp pt 9 ps 0.7 * psc lc rgb c_red t 'Δz / R'
  unset multiplot
  unset output
}
