# Fig 10 (fig:swimming_distance): z_CoM of the swimming framed disk over all cycles (a) and the first
# cycle (b), with alpha(t); the other reading of eps drawn thin for comparison.
load 'figures/common.gp'
f  = data.'/fig-10-swim.dat'
fa = data.'/fig-10-eps-area-swim.dat'
res = data.'/fig-10-results.tsv'
resa = data.'/fig-10-eps-area-results.tsv'
# columns: 1 t_over_Tsw 2 alpha 3 z_com 4 dz 5 tau_h_step 6 steps 7 force_sum
dpc = resnum(res, 'dz_com_per_cycle'); dtot = resnum(res, 'dz_com_10_cycles')
dpca = resnum(resa, 'dz_com_per_cycle')
do for [ti = 1:2] {
  cmd = term_cmd(ti, 16, 16); eval cmd
  fscale = font_scale(ti, 16); psc = point_scale(ti, 16)
  set multiplot layout 2,1 title sprintf("Swimming framed disk (QUALITY=%s): net Δz_{CoM} = %.3g R per cycle, %.3g R in all", quality, dpc, dtot) font ''.fnt(9)
  set grid lc rgb '#dddddd'
  set key bottom center font ''.fnt(8)
  set xlabel 't / T_{sw}'
  set ylabel 'z_{CoM} / R_{out}'
  set format y '%.1t·10^{%T}'
  plot f u 1:3 w l lw 1.5 lc rgb c_blue t 'ε spread over A_c (3.98·10^{-7} k_{out}R^{-2})', \
       fa u 1:3 w l lw 0.8 lc rgb c_orange t sprintf('ε = 5·10^{-8} k_{out}R^{-2} per area (net %.3g R/cycle)', dpca)
  set xrange [0:1]
  set y2tics nomirror tc rgb c_grey
  set y2label 'α' tc rgb c_grey
  set ytics nomirror
  set title 'first cycle' font ''.fnt(9)
  plot f u 1:3 w lp pt 7 ps 0.3*psc lw 1.2 lc rgb c_blue t 'z_{CoM}', \
       f u 1:2 axes x1y2 w l lw 0.8 dt 2 lc rgb c_grey t 'α(t)'
  unset multiplot
  unset y2tics; unset y2label; unset xrange; unset title
  unset output
}
