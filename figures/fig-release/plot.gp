# fig-release (not in the paper): fig 10's disk released at points from alpha_c,f to
# alpha_max; the net distance per cycle against the shape height right after the snap, log-log, with
# the least-squares fit net = -c (dz/R)^3 (signed values; c > 0: towards -z, the opening, as published) and a free exponent (log |net| against log dz).
# Writes prefactor_c, prefactor_c_err, exponent_free(_err), points to `res`.
load 'figures/common.gp'
if (!exists("res")) res = '/tmp/fig-release-results.tsv'
t = data.'/fig-release.tsv'
# columns: 1 fraction 2 alpha_release 3 dz_snap 4 dz_com_per_cycle 5 alpha_c_f 6 alpha_c3_f 7 dz_max
set fit quiet errorvariables
set fit logfile '/dev/null'
c = 0.02
fit c * x**3 t u 3:(-$4) via c
lb = -3.0; n = 3.0
fit lb + n * x t u (log($3)):(log(abs($4))) via lb, n
stats t u 4 nooutput
npts = STATS_records
stats t u ($4 > 0 ? 1 : 0) nooutput
npos = STATS_sum
set print res
print sprintf("prefactor_c\t%.10g\t1\tleast-squares c in dz_CoM/R = -c (dz/R)^3 (c > 0: towards -z), dz the height right after the snap (published: fig11_prefactor_c of data/published.tsv)", c)
print sprintf("prefactor_c_err\t%.10g\t1\tstandard error of c (residual-scaled)", c_err)
print sprintf("exponent_free\t%.10g\t1\tfree exponent n in |dz_CoM| = b dz^n (log-log least squares)", n)
print sprintf("exponent_free_err\t%.10g\t1\tits standard error", n_err)
print sprintf("points\t%d\t1\trelease points", npts)
print sprintf("points_positive\t%d\t1\trelease points whose net motion is towards +z (the dome's tip)", npos)
set print
do for [ti = 1:2] {
  cmd = term_cmd(ti, 16, 12); eval cmd
  fscale = font_scale(ti, 16); psc = point_scale(ti, 16)
  set multiplot layout 1,2 title sprintf("Release scan of fig 10's disk (%s quality)", quality) font ''.fnt(10)
  set logscale xy
  set grid lc rgb '#dddddd'
  set format y '10^{%T}'
  set key top left font ''.fnt(7.5) samplen 2 width -3 box opaque
  set xlabel 'Δz / R right after the snap' font ''.fnt(8)
  set ylabel '|Δz_{CoM}| / R per cycle' font ''.fnt(8)
  set title sprintf("(a) c = %.3g ± %.2g (signed fit),\nfree n = %.2f ± %.2f", c, c_err, n, n_err) font ''.fnt(8)
  set yrange [*:1]
  plot t u 3:($4 > 0 ? $4 : NaN) w p pt 7 ps 1.1 * psc lc rgb c_blue t 'towards +z (the tip)', \
       t u 3:($4 < 0 ? -$4 : NaN) w p pt 6 ps 1.1 * psc lc rgb c_red t 'towards −z (the opening)', \
       abs(c) * x**3 w l lw 1.4 lc rgb c_blue t 'c (Δz)^3', \
       exp(lb) * x**n w l lw 1.0 dt 2 lc rgb c_grey t 'b (Δz)^n', \
       0.022 * x**3 w l lw 1.0 dt 3 lc rgb '#555555' t '0.022 (Δz)^3 (published, fig 11)'
  unset logscale
  set logscale y
  set yrange [*:*]
  set xtics 0.02; set format x '%.2f'
  set xlabel 'release α' font ''.fnt(8)
  set ylabel ''
  set title "(b) net per cycle and snap height\nagainst the release point" font ''.fnt(8)
  set key bottom right
  plot t u 2:(abs($4)) w lp pt 7 ps psc lc rgb c_blue t '|Δz_{CoM}| / R per cycle', \
       t u 2:3 w lp pt 5 ps psc lc rgb c_green t 'Δz / R after the snap'
  unset multiplot
  set xtics autofreq; set format x '%g'
  unset output
}
