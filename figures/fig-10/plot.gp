# Fig 10 (fig:swimming_distance): z_CoM of the swimming framed disk, the readings of where it snaps
# side by side: (a) all cycles, (b) the first cycle with alpha(t), (c) the stroboscopic
# view: z_CoM at the end of every cycle, scaled by each reading's own net per cycle (a straight line
# of slope one is a steady drift), with the nets in the key.
load 'figures/common.gp'
res = data.'/fig-10-results.tsv'
# columns: 1 t_over_Tsw 2 alpha 3 z_com 4 dz 5 tau_h_step 6 steps 7 force_sum (8 lambda_min 9 branch)
f0 = data.'/fig-10-swim.dat'
fm = data.'/fig-10-release-max-swim.dat'
fc = data.'/fig-10-release-c2f-swim.dat'
fp = data.'/fig-10-paper-swim.dat'
fa = data.'/fig-10-eps-area-swim.dat'
n0 = resnum(res, 'dz_com_per_cycle_instability'); nm = resnum(res, 'dz_com_per_cycle_release_max')
nc = resnum(res, 'dz_com_per_cycle_release_c2f'); np = resnum(res, 'dz_com_per_cycle_paper')
na = resnum(res, 'dz_com_per_cycle_eps_area'); ac2 = resnum(res, 'alpha_release_c2f')
acf = resnum(res, 'alpha_c_f'); ac3 = resnum(res, 'alpha_c3_f')
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 21); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  set multiplot layout 3,1 title sprintf("Swimming framed disk (%s quality): where it snaps decides the net motion\nα_{c,f} = %.5f, fold α_{c3,f} = %.5f", quality, acf, ac3) font ''.fnt(9)
  set grid lc rgb '#dddddd'
  set key outside right top vertical font ''.fnt(8) samplen 1.5 spacing 1.0
  set xlabel 't / T_{sw}' font ''.fnt(8)
  set ylabel 'z_{CoM} / R_{out}' font ''.fnt(8)
  set format y '%.2g'
  set ytics 0.005 nomirror
  set title '(a) all cycles' font ''.fnt(8)
  plot f0 u 1:3 w l lw 1.4 lc rgb c_blue t 'released at α_{c,f}', \
       fc u 1:3 w l lw 1.0 lc rgb c_green t sprintf('at α = %.4f', ac2), \
       fm u 1:3 w l lw 1.0 lc rgb c_red t 'at α_{max}', \
       fp u 1:3 w l lw 0.8 lc rgb c_orange t 'paper protocol', \
       fa u 1:3 w l lw 0.6 dt 2 lc rgb c_grey t 'ε per area'
  set xrange [0:1]
  set y2tics nomirror tc rgb c_grey font ''.fnt(8)
  set y2label 'α' tc rgb c_grey font ''.fnt(8)
  set ytics nomirror
  set title '(b) the first cycle (points: branch points and snaps)' font ''.fnt(8)
  plot f0 u 1:3 w lp pt 7 ps 0.25*psc lw 1.2 lc rgb c_blue t 'at α_{c,f}', \
       fc u 1:3 w l lw 1.0 lc rgb c_green t sprintf('at α = %.4f', ac2), \
       fm u 1:3 w l lw 1.0 lc rgb c_red t 'at α_{max}', \
       fp u 1:3 w l lw 0.8 lc rgb c_orange t 'paper', \
       f0 u 1:2 axes x1y2 w l lw 0.8 dt 2 lc rgb c_grey t 'α(t)'
  unset y2tics; unset y2label; unset xrange
  set ytics nomirror autofreq
  set title '(c) stroboscopic: z_{CoM} at the end of cycle n over the net per cycle' font ''.fnt(8)
  set xlabel 'cycle n' font ''.fnt(8)
  set ylabel "z_{CoM}(n T_{sw})\n/ |net per cycle|" font ''.fnt(8)
  set format y '%g'
  set xrange [-0.2:*]
  plot f0 u 1:(abs($1 - floor($1 + 0.5)) < 1e-9 ? $3 / abs(n0) : NaN) w lp pt 7 ps 0.6*psc lc rgb c_blue t sprintf('α_{c,f}: %.3g R/cycle', n0), \
       fc u 1:(abs($1 - floor($1 + 0.5)) < 1e-9 ? $3 / abs(nc) : NaN) w lp pt 5 ps 0.6*psc lc rgb c_green t sprintf('α = %.4f: %.3g R/cycle', ac2, nc), \
       fm u 1:(abs($1 - floor($1 + 0.5)) < 1e-9 ? $3 / abs(nm) : NaN) w lp pt 9 ps 0.6*psc lc rgb c_red t sprintf('α_{max}: %.3g R/cycle', nm), \
       fp u 1:(abs($1 - floor($1 + 0.5)) < 1e-9 ? $3 / abs(np) : NaN) w lp pt 11 ps 0.6*psc lc rgb c_orange t sprintf('paper: %.3g R/cycle', np), \
       fa u 1:(abs($1 - floor($1 + 0.5)) < 1e-9 ? $3 / abs(na) : NaN) w lp pt 13 ps 0.5*psc lc rgb c_grey t sprintf('ε per area: %.3g R/cycle', na)
  unset multiplot
  unset title; unset xrange
  unset output
}
