# Fig 8 (paper fig:energies_fixedFrame): the framed (rim-clamped) disk with a
# Lennard-Jones-type attraction in its centre.  Energies (a), height dz and
# -lambda_min (b) against the swelling factor alpha, alpha swept up from 1 past
# the snap and back down (the thresholds against the kick size are the report's table).
# Over the sweep's points (the paper's reading) the continuation's branches
# (sweep.method = "continuation", fig-8-cont.h5): stable solid, unstable dashed;
# panel (c) the energy barriers to the unstable branch from the flat state and
# from the dome.
# Called by the Makefile as
#   gnuplot -e "data='data/<q>'; out='figures/fig-8/<q>/fig-8.tmp'; quality='<q>'" figures/fig-8/plot.gp
# and writes out.'.pdf' and out.'.png'.
load 'figures/common.gp'

res  = data.'/fig-8-results.tsv'
f_up = data.'/fig-8-sweep_e_up.dat'
f_dn = data.'/fig-8-sweep_e_down.dat'
# the continuation: every branch (columns 1 alpha 2 E ... 8 dz 9 lambda_min 12 branch 13 on_grid
# 14 stable; branch_blocks appends 16, the block's stability), the barriers (1 alpha 2 E_u 3 dE_flat
# 4 dE_dome) and its results
f_c  = branch_blocks(data.'/fig-8-cont-continuation.dat', 12, 14)
f_b  = data.'/fig-8-cont-barrier.dat'
resc = data.'/fig-8-cont-results.tsv'
a_pf   = resnum(resc, 'alpha_c_f')        # the bifurcation point (continued flat branch)
a_fold = resnum(resc, 'alpha_c3_f_fold')  # the fold of the branch born there
# columns: 1 alpha 2 E 3 E_s 4 E_H 5 E_K 6 E_B 7 E_pot 8 dz 9 lambda_min
#          10 lambda_nonrigid 11 grad_norm 12 iterations 13 evaluations

ok(x) = (x == x)          # false for NaN
# 7.3e-07 -> 7.3×10^{-7}
sci(x) = (x == 0) ? '0' : (abs(log10(abs(x))) < 3.99 ? sprintf('%g', x) : \
  (abs(x / 10**floor(log10(abs(x))) - 1) < 1e-9 ? sprintf('10^{%d}', floor(log10(abs(x)))) : \
   sprintf('%.2g×10^{%d}', x / 10**floor(log10(abs(x))), floor(log10(abs(x))))))
a_cf  = resnum(res, 'alpha_c_f')     # flat state loses stability
a_c2f = resnum(res, 'alpha_c2_f')    # snap into the dome going up
a_c3f = resnum(res, 'alpha_c3_f')    # flat again going down
dz_flat = resnum(res, 'dz_flat')
dmax    = resnum(res, 'delta_max')
d_alpha = resnum(res, 'd_alpha')

# x range: the whole sweep, with a small margin
stats f_up using 1 nooutput
a_min = STATS_min; a_max = STATS_max
stats f_dn using 1 nooutput
a_min = (STATS_min < a_min) ? STATS_min : a_min
a_max = (STATS_max > a_max) ? STATS_max : a_max
pad = 0.01 * (a_max - a_min)
xlo = a_min - pad
xhi = a_max + pad
set xrange [xlo:xhi]

# scales: energies 10^-3 k_out R^2, E_pot 10^-8 k_out R^2, eigenvalues 10^-3 k_out
eS = 1e3
pS = 1e8
lS = 1e3

# E_pot range (its own strip), -lambda range (right axis of b)
pmin = 0; pmax = 0; lmin = 0; lmax = 0; zmin = 1.0; zmax = 1e-3
do for [f in f_up.' '.f_dn] {
  stats f using ($7*pS) nooutput
  pmin = (STATS_min < pmin) ? STATS_min : pmin
  pmax = (STATS_max > pmax) ? STATS_max : pmax
  stats f using (-$9*lS) nooutput
  lmin = (STATS_min < lmin) ? STATS_min : lmin
  lmax = (STATS_max > lmax) ? STATS_max : lmax
  stats f using ($8 > 0 ? $8 : NaN) nooutput
  zmin = (STATS_min < zmin) ? STATS_min : zmin
  zmax = (STATS_max > zmax) ? STATS_max : zmax
}
pspan = (pmax - pmin > 0) ? pmax - pmin : 1.0
lspan = (lmax - lmin > 0) ? lmax - lmin : 1.0
# zero of -lambda at ~58% height: the flat states' eigenvalues (|lambda| small)
# then sit between the flat heights (below 1e-4 R) and the dome heights (~0.1 R)
y2lo = lmin - 0.04 * lspan
y2hi = y2lo - y2lo / 0.58
y2hi = (y2hi < lmax + 0.1 * lspan) ? lmax + 0.1 * lspan : y2hi
y2t_step = 10**floor(log10(lspan))
y2t_step = (lspan / y2t_step < 4) ? y2t_step / 2 : y2t_step
y2t_lo = y2t_step * ceil(y2lo / y2t_step)
y2t_hi = y2t_step * ceil(lmax / y2t_step)
# log dz axis: whole decades around the data
zlo = 10**floor(log10(zmin) - 0.3)
zhi = 10**ceil(log10(zmax) + 0.05)

# ---------------------------------------------------------------- bands (all panels)
# white: always flat (alpha < alpha_c3,f); yellow: genuine hysteresis
# (alpha_c3,f..alpha_c,f); red: alpha_c,f..alpha_c2,f (pseudo-hysteresis in the
# paper); cyan: always curved (alpha > alpha_c2,f)
c_band_genuine = '#FBEFA0'
lcrit = '#444444'          # dashed vertical lines at the three critical values
set_bands = \
  "if (ok(a_c2f)) { set object 1 rect from a_c2f, graph 0 to graph 1, graph 1 behind fc rgb c_band_curved fs solid 1.0 noborder }; " . \
  "if (ok(a_cf) && ok(a_c2f)) { set object 2 rect from a_cf, graph 0 to a_c2f, graph 1 behind fc rgb c_band_hyst fs solid 1.0 noborder }; " . \
  "if (ok(a_c3f) && ok(a_cf)) { set object 3 rect from a_c3f, graph 0 to a_cf, graph 1 behind fc rgb c_band_genuine fs solid 1.0 noborder }; " . \
  "if (ok(a_c3f)) { set arrow 1 from a_c3f, graph 0 to a_c3f, graph 1 nohead dt 2 lw 1 lc rgb lcrit back }; " . \
  "if (ok(a_cf))  { set arrow 2 from a_cf,  graph 0 to a_cf,  graph 1 nohead dt 2 lw 1 lc rgb lcrit back }; " . \
  "if (ok(a_c2f)) { set arrow 3 from a_c2f, graph 0 to a_c2f, graph 1 nohead dt 2 lw 1 lc rgb lcrit back }"

# labels of the critical lines, above panel (a): one row per line (alpha_c2,f
# lowest, alpha_c3,f highest), each starting at its line and extending to the
# right, where the lines only reach lower rows: no overlap however close they are.
crit_s(name, v) = sprintf('%s = %.4f', name, v)
set_crit_labels = \
  "if (ok(a_c3f)) { set label 11 crit_s('α_{c3,f}', a_c3f) at a_c3f, graph 1 left front font fnt(9) tc rgb lcrit offset -0.3, 2.9 }; " . \
  "if (ok(a_cf))  { set label 12 crit_s('α_{c,f}',  a_cf)  at a_cf,  graph 1 left front font fnt(9) tc rgb lcrit offset -0.3, 1.75 }; " . \
  "if (ok(a_c2f)) { set label 13 crit_s('α_{c2,f}', a_c2f) at a_c2f, graph 1 left front font fnt(9) tc rgb lcrit offset -0.3, 0.6 }; " . \
  "if (ok(a_c3f)) { set arrow 13 from a_c3f, graph 1 to a_c3f, graph 1.21 nohead dt 2 lw 1 lc rgb lcrit }; " . \
  "if (ok(a_cf))  { set arrow 12 from a_cf,  graph 1 to a_cf,  graph 1.12 nohead dt 2 lw 1 lc rgb lcrit }; " . \
  "if (ok(a_c2f)) { set arrow 11 from a_c2f, graph 1 to a_c2f, graph 1.025 nohead dt 2 lw 1 lc rgb lcrit }"

# title: physical parameters read from the scene file (first 'key = value;'),
# sweep parameters from the results file; anything missing is left out
scene = 'figures/fig-8/scene.cfg'
cfgval(key) = system(sprintf("awk '!/^[ \t]*#/ { if (match($0, /(^|[ {;])%s *= *[^;]+;/)) { s = substr($0, RSTART, RLENGTH); sub(/^.*= */, \"\", s); sub(/;$/, \"\", s); print s; exit } }' '%s' 2>/dev/null", key, scene))
addpar(s, p) = (strlen(p) > 0) ? ((strlen(s) > 0) ? s.',  '.p : p) : s
par(fmt, key) = has(cfgval(key)) ? sprintf(fmt, sci(real(cfgval(key)))) : ''
ttl1 = ''
if (ok(dmax)) {
  ttl1 = addpar(ttl1, sprintf('δ_{max} = %s R_{out}', sci(dmax)))
}
if (ok(d_alpha)) {
  ttl1 = addpar(ttl1, sprintf('Δα = %g', d_alpha))
}
ttl1 = addpar(ttl1, par('γ_{FvK} = %s', 'gamma_FvK'))
ttl2 = ''
ttl2 = addpar(ttl2, par('ε = %s k_{out} per area', 'epsilon'))
ttl2 = addpar(ttl2, par('σ = %s R_{out}', 'sigma'))
ttl2 = addpar(ttl2, par('attraction for r < R_c = %s R_{out}', 'R_c'))
ttl = sprintf("Framed disk with central attraction, %s quality", quality) . (strlen(ttl1) > 0 ? "\n".ttl1 : '')
if (strlen(ttl2) > 0) { ttl = ttl . "\n" . ttl2 }

# panel geometry (screen coordinates), shared x extent so the axes line up
L = 0.115; R = 0.875
ps_up = 0.55; ps_down = 0.9
W = 17; H = 28
# sy(d): the screen height d cm below the top of the page
sy(d) = 1 - d / H

do for [ti = 1:2] {
  cmd = term_cmd(ti, W, H); eval cmd
  fscale = font_scale(ti, W)
  psc = point_scale(ti, W); set pointsize psc
  set multiplot
  eval set_bands
  set xrange [xlo:xhi]
  set border 3; set xtics; set ytics
  set label 30 ttl at screen 0.5, screen sy(0.55) center front

  # ------------------------------------------------------------ (a) energies
  set lmargin at screen L; set rmargin at screen R
  set tmargin at screen sy(3.6); set bmargin at screen sy(8.4)
  eval set_crit_labels
  set label 20 '(a)' at screen 0.012, graph 1.0 left front font fnt(11)
  set format x ''
  unset xlabel
  set ylabel 'E  [10^{-3} k_{out} R_{out}^2]'
  set ytics auto
  set mytics 2
  unset y2tics; unset y2label
  set xtics 0.005 nomirror
  set mxtics 5
  set key at graph 0.02, graph 0.97 left top vertical maxrows 5 width -2 font ''.fnt(9)
  set yrange [*:*]
  set offsets 0, 0, graph 0.75, 0
  plot \
    f_up u 1:($2*eS) w p ls 1 pt pt_up ps ps_up*psc   notitle, \
    f_dn u 1:($2*eS) w p ls 1 pt pt_down ps ps_down*psc notitle, \
    f_up u 1:($3*eS) w p ls 2 pt pt_up ps ps_up*psc   notitle, \
    f_dn u 1:($3*eS) w p ls 2 pt pt_down ps ps_down*psc notitle, \
    f_up u 1:($4*eS) w p ls 3 pt pt_up ps ps_up*psc   notitle, \
    f_dn u 1:($4*eS) w p ls 3 pt pt_down ps ps_down*psc notitle, \
    f_up u 1:($5*eS) w p ls 4 pt pt_up ps ps_up*psc   notitle, \
    f_dn u 1:($5*eS) w p ls 4 pt pt_down ps ps_down*psc notitle, \
    f_up u 1:($6*eS) w p ls 5 pt pt_up   ps 0.6*ps_up*psc notitle, \
    f_dn u 1:($6*eS) w p ls 5 pt pt_down ps 0.6*ps_down*psc notitle, \
    f_c u 1:($16 > 0.5 && $12 < 1.5 ? $2*eS : NaN) w l lc rgb c_black lw 1.2 notitle, \
    f_c u 1:($16 < 0.5 && $12 < 1.5 ? $2*eS : NaN) w l lc rgb c_black lw 1.2 dt 2 notitle, \
    f_c u 1:($16 > 0.5 && $12 > 1.5 ? $2*eS : NaN) w l lc rgb c_grey lw 1 notitle, \
    f_c u 1:($16 < 0.5 && $12 > 1.5 ? $2*eS : NaN) w l lc rgb c_grey lw 1 dt 2 notitle, \
    keyentry w p ls 1 pt 5 ps 0.7*psc title 'E (total)', \
    keyentry w p ls 2 pt 5 ps 0.7*psc title 'E_s (stretching)', \
    keyentry w p ls 3 pt 5 ps 0.7*psc title 'E_H (mean curv.)', \
    keyentry w p ls 4 pt 5 ps 0.7*psc title 'E_K (Gaussian curv.)', \
    keyentry w p ls 5 pt 5 ps 0.7*psc title 'E_B = E_H + E_K', \
    keyentry w l lc rgb c_black lw 1.2 title 'E, continuation: stable', \
    keyentry w l lc rgb c_black lw 1.2 dt 2 title 'E, continuation: unstable', \
    keyentry w l lc rgb c_grey lw 1 title 'branch into v_{pot}''s wall (−z)', \
    0 w l lc rgb '#999999' lw 0.5 notitle
  unset label

  # ------------------------------------------------------------ (a) lower strip: E_pot
  set offsets 0, 0, 0, 0
  set tmargin at screen sy(8.75); set bmargin at screen sy(10.9)
  set ylabel 'E_{pot}' tc rgb c_orange
  set ytics auto tc rgb c_orange
  set yrange [pmin - 0.12 * pspan : pmax + 0.25 * pspan]
  set ytics 4
  set mytics 4
  set key at graph 0.98, graph 0.5 right center vertical width -2 font ''.fnt(9)
  plot \
    f_up u 1:($7*pS) w p ls 7 pt pt_up ps ps_up*psc   notitle, \
    f_dn u 1:($7*pS) w p ls 7 pt pt_down ps ps_down*psc notitle, \
    f_c u 1:($16 > 0.5 ? $7*pS : NaN) w l lc rgb c_orange lw 1 notitle, \
    f_c u 1:($16 < 0.5 ? $7*pS : NaN) w l lc rgb c_orange lw 1 dt 2 notitle, \
    keyentry w p ls 7 pt 5 ps 0.7*psc title 'E_{pot} (attraction)  [10^{-8} k_{out} R_{out}^2]', \
    0 w l lc rgb '#999999' lw 0.5 notitle
  set ylabel tc default
  set ytics auto tc default

  # ------------------------------------------------------------ (b) dz and -lambda_min
  set tmargin at screen sy(11.7); set bmargin at screen sy(17.5)
  set label 20 '(b)' at screen 0.012, graph 1.0 left front font fnt(11)
  # (the labels of the two thresholds stand on an opaque box: no curve or line runs through them)
  set style textbox opaque noborder margins 0.5, 0.3
  set ylabel 'height Δz  [R_{out}]'
  set logscale y
  set yrange [zlo:zhi]
  set format y '10^{%L}'
  set ytics 10 nomirror
  set mytics 10
  set y2label '−λ_{min}  [10^{-3} k_{out}]' tc rgb c_blue
  set y2tics y2t_lo, y2t_step, y2t_hi nomirror tc rgb c_blue
  set my2tics 2
  set border 11
  set y2range [y2lo:y2hi]
  # thresholds on the dz axis
  if (ok(dz_flat)) { set arrow 5 from graph 0, first dz_flat to graph 1, first dz_flat nohead dt 3 lw 1 lc rgb c_grey back
                     set label 15 sprintf('flat threshold Δz = %g', dz_flat) at graph 0.985, first dz_flat right front boxed font fnt(8.5) tc rgb c_grey offset 0, 0.75 }
  if (ok(dmax))    { set arrow 6 from graph 0, first dmax to graph 1, first dmax nohead dt 4 lw 1 lc rgb c_grey back
                     set label 16 sprintf('kick size δ_{max} = %g', dmax) at graph 0.985, first dmax right front boxed font fnt(8.5) tc rgb c_grey offset 0, -0.8 }
  # jumps of the hysteresis loop: up at alpha_c2,f (snap), down at alpha_c3,f
  if (ok(a_c2f) && ok(d_alpha)) { set arrow 7 from a_c2f - 0.5 * d_alpha, graph 0.47 to a_c2f - 0.5 * d_alpha, graph 0.80 head filled size screen 0.012,20 lw 1.5 lc rgb c_black front }
  if (ok(a_c3f) && ok(d_alpha)) { set arrow 8 from a_c3f + 0.5 * d_alpha, graph 0.72 to a_c3f + 0.5 * d_alpha, graph 0.30 head filled size screen 0.012,20 lw 1.5 lc rgb c_black front }
  set key at screen 0.03, screen 0.004 left bottom vertical maxrows 4 width -1 font ''.fnt(8.5)
  plot \
    f_up u 1:($8 > 0 ? $8 : NaN) w p ls 1 pt pt_up ps ps_up*psc   notitle, \
    f_dn u 1:($8 > 0 ? $8 : NaN) w p ls 1 pt pt_down ps ps_down*psc notitle, \
    f_up u 1:(-$9*lS) axes x1y2 w p ls 6 pt pt_up ps ps_up*psc   notitle, \
    f_dn u 1:(-$9*lS) axes x1y2 w p ls 6 pt pt_down ps ps_down*psc notitle, \
    f_c u 1:($16 > 0.5 && $12 < 1.5 && $8 > 0 ? $8 : NaN) w l lc rgb c_black lw 1.2 notitle, \
    f_c u 1:($16 < 0.5 && $12 < 1.5 && $8 > 0 ? $8 : NaN) w l lc rgb c_black lw 1.2 dt 2 notitle, \
    f_c u 1:($16 > 0.5 && $12 > 1.5 && $8 > 0 ? $8 : NaN) w l lc rgb c_grey lw 1 notitle, \
    f_c u 1:($16 < 0.5 && $12 > 1.5 && $8 > 0 ? $8 : NaN) w l lc rgb c_grey lw 1 dt 2 notitle, \
    f_c u 1:($16 > 0.5 && $12 < 1.5 ? -$9*lS : NaN) axes x1y2 w l lc rgb c_blue lw 1 notitle, \
    f_c u 1:($16 < 0.5 && $12 < 1.5 ? -$9*lS : NaN) axes x1y2 w l lc rgb c_blue lw 1 dt 2 notitle, \
    keyentry w p ls 1 pt 5 ps 0.7*psc title 'Δz (left axis, log)', \
    keyentry w p ls 6 pt 5 ps 0.7*psc title '−λ_{min} (right axis)', \
    keyentry w p ls 1 pt pt_up ps ps_up*psc   title 'increasing α (×)', \
    keyentry w p ls 1 pt pt_down ps ps_down*psc title 'decreasing α (○)', \
    0 axes x1y2 w l lc rgb c_blue lw 0.5 dt 3 notitle
  unset label; unset arrow 5; unset arrow 6; unset arrow 7; unset arrow 8
  unset y2tics; unset y2label; set border 3
  unset logscale y; set format y '%g'

  # ------------------------------------------------------------ (c) energy barriers
  # from the flat state (E_u - E_flat: 0 at the bifurcation point, largest at the fold) and from
  # the dome (E_u - E_dome: 0 at the fold, largest at the bifurcation point), log scale
  set tmargin at screen sy(18.3); set bmargin at screen sy(23.3)
  set label 20 '(c)' at screen 0.012, graph 1.0 left front font fnt(11)
  set format x '%.3f'
  set xlabel 'swelling factor α' offset 0, 0.2
  set ylabel 'barrier ΔE  [k_{out} R_{out}^2]'
  set logscale y
  set format y '10^{%L}'
  set ytics 100 nomirror
  set mytics 10
  set yrange [*:*]
  set key at graph 0.98, graph 0.97 right top vertical width -2 font ''.fnt(9)
  if (ok(a_fold)) { set arrow 21 from a_fold, graph 0 to a_fold, graph 1 nohead dt 1 lw 1 lc rgb c_red back
                    set label 21 sprintf('fold α_{c3,f} = %.6f', a_fold) at graph 0.98, graph 0.12 right front font fnt(8.5) tc rgb c_red }
  if (ok(a_pf))   { set arrow 22 from a_pf, graph 0 to a_pf, graph 1 nohead dt 1 lw 1 lc rgb c_red back
                    set label 22 sprintf('bifurcation α_{c,f} = %.6f', a_pf) at graph 0.98, graph 0.27 right front font fnt(8.5) tc rgb c_red }
  plot \
    f_b u 1:($3 > 0 ? $3 : NaN) w lp lc rgb c_blue pt 7 ps 0.5*psc lw 1.2 title 'flat → dome: E_u − E_{flat}', \
    f_b u 1:($4 > 0 ? $4 : NaN) w lp lc rgb c_red pt 5 ps 0.5*psc lw 1.2 title 'dome → flat: E_u − E_{dome}'
  unset label; unset arrow 21; unset arrow 22
  unset logscale y; set format y '%g'; set yrange [*:*]
  set format x ''; unset xlabel

  # ------------------------------------------------------------ the bands' key, on an empty plot
  set lmargin at screen 0.04; set rmargin at screen 0.96
  set tmargin at screen 0.08; set bmargin at screen 0.004
  set lmargin at screen 0.5
  unset border; unset xtics; unset ytics; unset mxtics; unset mytics
  unset xlabel; unset ylabel
  unset object; unset arrow
  set key at screen 0.97, screen 0.004 right bottom vertical maxcols 1 width -1 font ''.fnt(8.5)
  set xrange [0:1]; set yrange [0:1]
  plot NaN notitle, \
    keyentry w boxes fs solid 1.0 border lc rgb '#BBBBBB' fc rgb '#FFFFFF' title 'α < α_{c3,f}: always flat', \
    keyentry w boxes fs solid 1.0 noborder fc rgb c_band_genuine title 'α_{c3,f}..α_{c,f}: genuine hysteresis', \
    keyentry w boxes fs solid 1.0 noborder fc rgb c_band_hyst title 'α_{c,f}..α_{c2,f}: pseudo-hysteresis (paper)', \
    keyentry w boxes fs solid 1.0 noborder fc rgb c_band_curved title 'α > α_{c2,f}: always curved'
  unset label; unset arrow
  set border 3; set xtics; set ytics

  unset multiplot
  unset output
}
