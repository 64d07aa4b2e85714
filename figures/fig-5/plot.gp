# Fig 5 (paper fig:energyplot): energies (a) and height dz / -lambda_min (b)
# against the swelling factor alpha, for both sweep directions.
# Called by the Makefile as
#   gnuplot -e "data='data/<q>'; out='figures/fig-5/<q>/fig-5.tmp'; quality='<q>'" figures/fig-5/plot.gp
# and writes out.'.pdf' and out.'.png'.
load 'figures/common.gp'

res = data.'/fig-5-results.tsv'
f_eu = data.'/fig-5-sweep_e_up.dat'
f_ed = data.'/fig-5-sweep_e_down.dat'
f_hd = data.'/fig-5-sweep_h_down.dat'
f_hu = data.'/fig-5-sweep_h_up.dat'
# the continuation (sweep.method = "continuation", fig-5-cont.h5): every branch, stable solid,
# unstable dashed; columns 1 alpha 2 E 3 E_s 4 E_H 5 E_K 6 E_B 7 dz 8 lambda_min (gauge held)
# 11 branch 13 stable, and 15 the block's stability (branch_blocks)
f_c  = branch_blocks(data.'/fig-5-cont-continuation.dat', 11, 13)
resc = data.'/fig-5-cont-results.tsv'

# critical values (NaN when missing from the results file -> band / line skipped)
a_ce  = resnum(res, 'alpha_c_e')
a_c2e = resnum(res, 'alpha_c2_e')
a_ch  = resnum(res, 'alpha_c_h')
a_c2h = resnum(res, 'alpha_c2_h')
ok(x) = (x == x)          # false for NaN

# x range: the whole sweep, with a small margin
stats f_eu using 1 nooutput
a_max = STATS_max
stats f_hd using 1 nooutput
a_min = STATS_min
pad = 0.01 * (a_max - a_min)
xlo = a_min - pad
xhi = a_max + pad
set xrange [xlo:xhi]

# ---------------------------------------------------------------- bands (both panels)
# white: always flat; cyan: always curved (alpha > alpha_c2,e, alpha < alpha_c2,h);
# red: pseudo-hysteresis (alpha_c,e..alpha_c2,e and alpha_c2,h..alpha_c,h)
if (ok(a_c2e)) {
  set object 1 rect from a_c2e, graph 0 to graph 1, graph 1 behind \
      fc rgb c_band_curved fs solid 1.0 noborder
}
if (ok(a_c2h)) {
  set object 2 rect from graph 0, graph 0 to a_c2h, graph 1 behind \
      fc rgb c_band_curved fs solid 1.0 noborder
}
if (ok(a_ce) && ok(a_c2e)) {
  set object 3 rect from a_ce, graph 0 to a_c2e, graph 1 behind \
      fc rgb c_band_hyst fs solid 1.0 noborder
}
if (ok(a_ch) && ok(a_c2h)) {
  set object 4 rect from a_c2h, graph 0 to a_ch, graph 1 behind \
      fc rgb c_band_hyst fs solid 1.0 noborder
}
# vertical dashed lines at the four critical values
lcrit = '#444444'
if (ok(a_ce))  { set arrow 1 from a_ce,  graph 0 to a_ce,  graph 1 nohead dt 2 lw 1 lc rgb lcrit back }
if (ok(a_c2e)) { set arrow 2 from a_c2e, graph 0 to a_c2e, graph 1 nohead dt 2 lw 1 lc rgb lcrit back }
if (ok(a_ch))  { set arrow 3 from a_ch,  graph 0 to a_ch,  graph 1 nohead dt 2 lw 1 lc rgb lcrit back }
if (ok(a_c2h)) { set arrow 4 from a_c2h, graph 0 to a_c2h, graph 1 nohead dt 2 lw 1 lc rgb lcrit back }

# labels of the critical lines (panel a, above the frame): the c and c2 lines of a
# pair can be closer than a label is wide, so each pair gets one two-line label
# centred on the pair.
lcrit_s(name, v) = ok(v) ? sprintf('%s = %.4f', name, v) : ''
join2(s1, s2) = (strlen(s1) > 0 && strlen(s2) > 0) ? s1."\n".s2 : s1.s2
mid2(x1, x2) = ok(x1) ? (ok(x2) ? 0.5 * (x1 + x2) : x1) : x2
lab_e = join2(lcrit_s('α_{c,e}', a_ce), lcrit_s('α_{c2,e}', a_c2e))
lab_h = join2(lcrit_s('α_{c2,h}', a_c2h), lcrit_s('α_{c,h}', a_ch))
x_e = mid2(a_ce, a_c2e)
x_h = mid2(a_c2h, a_ch)
set_crit_labels = \
  "if (strlen(lab_e) > 0) { set label 11 lab_e at x_e, graph 1.015 center front font fnt(9) tc rgb lcrit offset 0, 1.1 }; " . \
  "if (strlen(lab_h) > 0) { set label 12 lab_h at x_h, graph 1.015 center front font fnt(9) tc rgb lcrit offset 0, 1.1 }"

# right axis of (b): -lambda (10^-3 k_out); room above zero for the key
lmin = 0; lmax = 0
do for [f in f_eu.' '.f_ed.' '.f_hd.' '.f_hu] {
  stats f using (-$9*1e3) nooutput
  lmin = (STATS_min < lmin) ? STATS_min : lmin
  lmax = (STATS_max > lmax) ? STATS_max : lmax
  stats f using (-$8*1e3) nooutput
  lmin = (STATS_min < lmin) ? STATS_min : lmin
  lmax = (STATS_max > lmax) ? STATS_max : lmax
}
lspan = (lmax - lmin > 0) ? lmax - lmin : 1.0
y2lo = lmin - 0.03 * lspan
y2hi = lmax + 0.40 * lspan

# title line
ttl = sprintf("Snapping disk, %s quality:  R_{in}/R_{out} = 0.5,  γ_{FvK} = 600,  k_{in}/k_{out} = 0.24,  Δα = %s", \
              quality, resval(res, 'd_alpha'))

# energies are plotted in units of 10^{-3} k_out R^2, eigenvalues in 10^{-3} k_out
eS = 1e3
lS = 1e3

# panel geometry (screen coordinates), shared x extent so the axes line up
L = 0.115; R = 0.875
# crosses drawn inside the (larger) circles, so coinciding up/down points stay distinguishable
ps_up = 0.55; ps_down = 0.9

do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 21); eval cmd
  fscale = font_scale(ti, 17)
  psc = point_scale(ti, 17); set pointsize psc
  # the PDF font is 10 pt; label fonts given as ',9' are scaled for the PNG
  set multiplot title ttl

  # ------------------------------------------------------------ (a) energies
  set lmargin at screen L; set rmargin at screen R
  set tmargin at screen 0.91; set bmargin at screen 0.575
  eval set_crit_labels
  set label 20 '(a)' at screen 0.012, graph 0.97 left front font fnt(12)
  set format x ''
  unset xlabel
  set ylabel 'energy  [10^{-3} k_{out} R_{out}^2]'
  set ytics auto
  set mytics 2
  unset y2tics; unset y2label
  set xtics 0.02 nomirror
  set mxtics 2
  set key at graph 0.5, graph 0.975 center top vertical maxrows 4 width -2 font ''.fnt(8.5)
  set yrange [*:*]
  plot \
    f_eu u 1:($2*eS) w p ls 1 pt pt_up ps ps_up*psc   notitle, \
    f_hu u 1:($2*eS) w p ls 1 pt pt_up ps ps_up*psc   notitle, \
    f_ed u 1:($2*eS) w p ls 1 pt pt_down ps ps_down*psc notitle, \
    f_hd u 1:($2*eS) w p ls 1 pt pt_down ps ps_down*psc notitle, \
    f_eu u 1:($3*eS) w p ls 2 pt pt_up ps ps_up*psc   notitle, \
    f_hu u 1:($3*eS) w p ls 2 pt pt_up ps ps_up*psc   notitle, \
    f_ed u 1:($3*eS) w p ls 2 pt pt_down ps ps_down*psc notitle, \
    f_hd u 1:($3*eS) w p ls 2 pt pt_down ps ps_down*psc notitle, \
    f_eu u 1:($4*eS) w p ls 3 pt pt_up ps ps_up*psc   notitle, \
    f_hu u 1:($4*eS) w p ls 3 pt pt_up ps ps_up*psc   notitle, \
    f_ed u 1:($4*eS) w p ls 3 pt pt_down ps ps_down*psc notitle, \
    f_hd u 1:($4*eS) w p ls 3 pt pt_down ps ps_down*psc notitle, \
    f_eu u 1:($5*eS) w p ls 4 pt pt_up ps ps_up*psc   notitle, \
    f_hu u 1:($5*eS) w p ls 4 pt pt_up ps ps_up*psc   notitle, \
    f_ed u 1:($5*eS) w p ls 4 pt pt_down ps ps_down*psc notitle, \
    f_hd u 1:($5*eS) w p ls 4 pt pt_down ps ps_down*psc notitle, \
    f_eu u 1:($6*eS) w p ls 5 pt pt_up   ps 0.6*ps_up*psc notitle, \
    f_hu u 1:($6*eS) w p ls 5 pt pt_up   ps 0.6*ps_up*psc notitle, \
    f_ed u 1:($6*eS) w p ls 5 pt pt_down ps 0.6*ps_down*psc notitle, \
    f_hd u 1:($6*eS) w p ls 5 pt pt_down ps 0.6*ps_down*psc notitle, \
    f_c u 1:($15 > 0.5 ? $2*eS : NaN) w l lc rgb c_black lw 1.2 notitle, \
    f_c u 1:($15 < 0.5 ? $2*eS : NaN) w l lc rgb c_black lw 1.2 dt 2 notitle, \
    keyentry w p ls 1 pt 5 ps 0.7*psc title 'E (total)', \
    keyentry w p ls 2 pt 5 ps 0.7*psc title 'E_s (stretching)', \
    keyentry w p ls 3 pt 5 ps 0.7*psc title 'E_H (mean curv.)', \
    keyentry w p ls 4 pt 5 ps 0.7*psc title 'E_K (Gaussian curv.)', \
    keyentry w p ls 5 pt 5 ps 0.7*psc title 'E_B = E_H + E_K', \
    keyentry w l lc rgb c_black lw 1.2 title 'E, continuation: stable', \
    keyentry w l lc rgb c_black lw 1.2 dt 2 title 'E, continuation: unstable', \
    0 w l lc rgb '#999999' lw 0.5 notitle
  unset label

  # ------------------------------------------------------------ (b) dz and -lambda_min
  set tmargin at screen 0.53; set bmargin at screen 0.185
  set label 20 '(b)' at screen 0.012, graph 0.97 left front font fnt(12)
  set format x '%.2f'
  set xlabel 'swelling factor α'
  set ylabel 'height Δz  [R_{out}]'
  set yrange [0:*]
  set ytics auto nomirror
  set y2label '−λ_{min}  [10^{-3} k_{out}]' tc rgb c_blue
  set y2tics auto nomirror tc rgb c_blue
  set my2tics 2
  set border 11
  set y2range [y2lo:y2hi]
  set key at screen 0.5, screen 0.004 center bottom vertical maxrows 4 width -7 font ''.fnt(8.5)
  plot \
    f_eu u 1:7 w p ls 1 pt pt_up ps ps_up*psc   notitle, \
    f_hu u 1:7 w p ls 1 pt pt_up ps ps_up*psc   notitle, \
    f_ed u 1:7 w p ls 1 pt pt_down ps ps_down*psc notitle, \
    f_hd u 1:7 w p ls 1 pt pt_down ps ps_down*psc notitle, \
    f_eu u 1:(-$9*lS) axes x1y2 w p ls 6 pt pt_up ps ps_up*psc   notitle, \
    f_hu u 1:(-$9*lS) axes x1y2 w p ls 6 pt pt_up ps ps_up*psc   notitle, \
    f_ed u 1:(-$9*lS) axes x1y2 w p ls 6 pt pt_down ps ps_down*psc notitle, \
    f_hd u 1:(-$9*lS) axes x1y2 w p ls 6 pt pt_down ps ps_down*psc notitle, \
    f_c u 1:($15 > 0.5 ? $7 : NaN) w l lc rgb c_black lw 1.2 notitle, \
    f_c u 1:($15 < 0.5 ? $7 : NaN) w l lc rgb c_black lw 1.2 dt 2 notitle, \
    f_c u 1:($15 > 0.5 ? -$8*lS : NaN) axes x1y2 w l lc rgb c_blue lw 1 notitle, \
    f_c u 1:($15 < 0.5 ? -$8*lS : NaN) axes x1y2 w l lc rgb c_blue lw 1 dt 2 notitle, \
    keyentry w p ls 1 pt 5 ps 0.7*psc title 'Δz (left axis)', \
    keyentry w p ls 6 pt 5 ps 0.7*psc title '−λ_{min}, rigid modes excluded (right axis)', \
    keyentry w l lc rgb c_blue lw 1 title '−λ_{min} continued (gauge held)', \
    keyentry w p ls 1 pt pt_up ps ps_up*psc   title 'increasing α (×)', \
    keyentry w p ls 1 pt pt_down ps ps_down*psc title 'decreasing α (○)', \
    keyentry w boxes fs solid 1.0 noborder fc rgb c_band_curved title 'always curved', \
    keyentry w boxes fs solid 1.0 noborder fc rgb c_band_hyst title 'pseudo-hysteresis', \
    keyentry w boxes fs solid 1.0 border lc rgb '#BBBBBB' fc rgb '#FFFFFF' title 'always flat', \
    0 axes x1y2 w l lc rgb c_blue lw 0.5 dt 3 notitle
  unset label
  unset y2tics; unset y2label; set border 3

  unset multiplot
  unset output
}
