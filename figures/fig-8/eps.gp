# Fig 8 against the attraction depth: the framed disk of fig 8 (R_c = 0.2 R) by continuation, one run
# per eps (sweep.method = "continuation", --set frame.epsilon): (a) the bifurcation point alpha_c,f
# and the fold alpha_c3,f of the dome branch, i.e. the genuine hysteresis band [alpha_c3,f, alpha_c,f];
# (b) the largest energy barriers in that band, from the flat state (at the fold) and from the dome
# (at the bifurcation point). Input: data/<q>/fig-8-cont-eps-table.tsv (columns: 1 epsilon,
# 2 alpha_c_f, 3 alpha_c3_f_fold, 4 barrier_flat_max, 5 barrier_dome_max), from the runs' results.
# Called as  gnuplot -e "data='data/<q>'; out='figures/fig-8/<q>/fig-8-eps.tmp'; quality='<q>'" figures/fig-8/eps.gp
load 'figures/common.gp'
tab = data.'/fig-8-cont-eps-table.tsv'
stats tab u 1 nooutput
e_lo = STATS_min / 1.3; e_hi = STATS_max * 1.3
stats tab u ($3-1):($2-1) nooutput
a_lo = 0; a_hi = STATS_max_y * 1.6
stats tab u ($4 > 0 ? $4 : NaN):($5 > 0 ? $5 : NaN) nooutput
b_lo = (STATS_min_x < STATS_min_y ? STATS_min_x : STATS_min_y) / 3; b_hi = (STATS_max_x > STATS_max_y ? STATS_max_x : STATS_max_y) * 3
# (b)'s key between the two curves: the barriers from the flat state lie below those from the dome
b_key = sqrt(STATS_max_x * STATS_min_y)
do for [ti = 1:2] {
  cmd = term_cmd(ti, 14, 16); eval cmd
  fscale = font_scale(ti, 14); psc = point_scale(ti, 14)
  set multiplot
  set lmargin at screen 0.18; set rmargin at screen 0.95
  set logscale x
  set grid lc rgb '#dddddd'
  set xrange [e_lo:e_hi]
  set key inside top left font ''.fnt(8) spacing 1.2
  # (a) the band (linear in alpha - 1)
  unset logscale y
  set yrange [a_lo:a_hi]
  set tmargin at screen 0.90; set bmargin at screen 0.56
  set format x ''
  unset xlabel
  set ylabel 'α − 1'
  set format y '%g'
  set title sprintf("Framed disk of fig 8 by continuation,\nagainst ε  (%s quality)", quality) font ''.fnt(9)
  set label 1 '(a)' at screen 0.02, graph 1.08 left font fnt(11)
  plot tab u 1:($2-1) w lp pt 7 ps 1.0*psc lw 1.2 lc rgb c_blue t 'bifurcation point α_{c,f} (flat state unstable above)', \
       tab u 1:($3-1) w lp pt 5 ps 1.0*psc lw 1.2 lc rgb c_red t 'fold α_{c3,f} (the dome ends below)'
  unset title; unset label 1
  # (b) the barriers
  set tmargin at screen 0.50; set bmargin at screen 0.12
  set format x '10^{%L}'
  set xlabel 'attraction depth ε, an energy per area  [k_{out} R_{out}^2 / R_{out}^2]'
  set ylabel 'barrier ΔE  [k_{out} R_{out}^2]'
  set label 1 '(b)' at screen 0.02, graph 1.08 left font fnt(11)
  set yrange [b_lo:b_hi]
  set logscale y
  set format y '10^{%L}'
  set key at graph 0.98, first b_key right center
  plot tab u 1:4 w lp pt 7 ps 1.0*psc lw 1.2 lc rgb c_blue t 'flat → dome (E_u − E_{flat} at the fold)', \
       tab u 1:5 w lp pt 5 ps 1.0*psc lw 1.2 lc rgb c_red t 'dome → flat (E_u − E_{dome} at α_{c,f})'
  unset label 1
  unset multiplot
  unset output
}
