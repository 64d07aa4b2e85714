# Fig 11 (fig:zcom_deltaz): |dz_CoM| per cycle against the snapped shape height, framed disks of
# thickness h/R = 0.02..0.14 and the 9-bead swimmer; least-squares fits |dz_CoM| = c dz^3 and
# |dz_CoM| = b dz^n (gnuplot's Marquardt-Levenberg fit, errors scaled by the residuals).
# Writes the fitted numbers to `res` (name, value, unit, words) for fig-11-results.tsv.
load 'figures/common.gp'
if (!exists("res")) res = '/tmp/fig-11-results.tsv'
disk = data.'/fig-11-disk.tsv'
bead = data.'/fig-11-bead9.tsv'
set fit quiet errorvariables
set fit logfile '/dev/null'
# c: linear least squares in dz^3 (fit of |dz_CoM| = c dz^3)
c = 0.02
fit c * x**3 disk u 4:(abs($5)) via c
c_err = c_err
# free exponent: fit in log space, log|dz_CoM| = log b + n log dz
lb = -3.0; n = 3.0
fit lb + n * x disk u (log($4)):(log(abs($5))) via lb, n
n_err = n_err
cb = 0.02
# the 9-bead swimmer is cubic only for small heights (it saturates beyond dz ~ 0.3 R): fit dz <= 0.2 R
fit cb * x**3 bead u ($1 <= 0.2001 ? $1 : NaN):(abs($2)) via cb
cb_err = cb_err
lbb = -3.0; nb = 3.0
fit lbb + nb * x bead u ($1 <= 0.2001 ? log($1) : NaN):(log(abs($2))) via lbb, nb
# thickness scaling: alpha_snap - 1 ~ h^p, |dz_CoM| ~ h^q
la = 0.5; pa = 2.0
fit la + pa * x disk u (log($1)):(log($8 - 1)) via la, pa
lq = 0.5; q = 3.0
fit lq + q * x disk u (log($1)):(log(abs($5))) via lq, q
set print res
print sprintf("prefactor_c\t%.10g\t1\tleast-squares c in |dz_CoM|/R = c (dz/R)^3 over the framed disks (published 0.022)", c)
print sprintf("prefactor_c_err\t%.10g\t1\tstandard error of c (residual-scaled)", c_err)
print sprintf("exponent_free\t%.10g\t1\tfree exponent n in |dz_CoM| = b dz^n, disks (log-log least squares)", n)
print sprintf("exponent_free_err\t%.10g\t1\tits standard error", n_err)
print sprintf("prefactor_bead9\t%.10g\t1\tleast-squares c for the 9-bead swimmer, dz <= 0.2 R (dz = its prescribed height step)", cb)
print sprintf("prefactor_bead9_err\t%.10g\t1\tits standard error", cb_err)
print sprintf("exponent_bead9\t%.10g\t1\tfree exponent, 9-bead swimmer, dz <= 0.2 R", nb)
print sprintf("exponent_alpha_snap_h\t%.10g\t1\talpha_snap - 1 ~ h^p: p (the text: 2)", pa)
print sprintf("exponent_dz_com_h\t%.10g\t1\t|dz_CoM| ~ h^q: q (the text: 3)", q)
set print
do for [ti = 1:2] {
  cmd = term_cmd(ti, 16, 11); eval cmd
  fscale = font_scale(ti, 16); psc = point_scale(ti, 16)
  set multiplot layout 1,2 title sprintf("Net distance per cycle against the shape height (QUALITY=%s)", quality) font ''.fnt(10)
  set logscale xy
  set format y '10^{%T}'
  set grid lc rgb '#dddddd'
  set key top left font ''.fnt(6) samplen 2 spacing 0.9 box opaque
  set xlabel 'Δz / R'
  set ylabel '|Δz_{CoM}| / R per cycle'
  set title sprintf("disks: c = %.3g ± %.2g, n = %.2f ± %.2f\n9-bead (Δz ≤ 0.2 R): c = %.3g, n = %.2f", c, c_err, n, n_err, cb, nb) font ''.fnt(7)
  set yrange [1e-10:1e-1]
  plot [0.02:1.5] disk u 4:(abs($5)) w p pt 7 ps 1.2 * psc lc rgb c_blue t 'framed disks, h/R = 0.02..0.14', \
       bead u 1:(abs($2)) w p pt 5 ps 1.1 * psc lc rgb c_red t '9-bead swimmer (Δz = height step)', \
       c * x**3 w l lw 1.5 lc rgb c_blue t 'c (Δz)^3, disks', \
       cb * x**3 w l lw 1.5 dt 2 lc rgb c_red t 'c (Δz)^3, 9-bead', \
       0.022 * x**3 w l lw 1.5 dt 3 lc rgb '#555555' t 'published 0.022 (Δz)^3'
  set xlabel 'h / R'
  set ylabel ''
  set format y '10^{%T}'
  set title sprintf("thickness dependence\nα_{snap} − 1 ∝ h^{%.2f}, |Δz_{CoM}| ∝ h^{%.2f}", pa, q) font ''.fnt(7)
  set yrange [*:*]
  set key bottom right
  plot disk u 1:($8 - 1) w lp pt 7 ps psc lc rgb c_green t 'α_{snap} − 1', \
       disk u 1:(abs($5)) w lp pt 5 ps psc lc rgb c_blue t '|Δz_{CoM}| / R per cycle', \
       disk u 1:4 w lp pt 9 ps psc lc rgb c_red t 'Δz / R (shape height)'
  unset multiplot
  unset output
}
