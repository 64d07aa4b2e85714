# Fig 13 (fig:9bead_swimming): z_CoM of the 9-bead swimmer over one cycle, the three phases marked.
load 'figures/common.gp'
f = data.'/fig-13-beads9.dat'
res = data.'/fig-13-results.tsv'
net = resnum(res, 'dz_com_per_cycle'); netp = resnum(res, 'dz_com_per_cycle_paper')
# the stroboscopic view: z_CoM at the start and end of the cycle (the net drift, invisible at the
# scale of the excursion)
stats f u 1:2 nooutput
z0 = STATS_min_y; t_end = STATS_max_x
z_end = real(system(sprintf("awk '!/^#/ && NF >= 2 {z = $2} END {print z}' '%s'", f)))
z_start = real(system(sprintf("awk '!/^#/ && NF >= 2 {print $2; exit}' '%s'", f)))
do for [ti = 1:2] {
  cmd = term_cmd(ti, 16, 10); eval cmd
  fscale = font_scale(ti, 16); psc = point_scale(ti, 16)
  set multiplot title sprintf("9-bead swimmer, a = 0.1 R, Δz = 0.5 R: net %.3g R per cycle\n(published −6.6·10^{-4} R; with the printed a^3/4r^3 term: %.3g R)", net, netp) font ''.fnt(9)
  set origin 0, 0; set size 0.64, 0.86
  unset title; set yrange [-0.012:*]; set ytics 0.01; set xtics autofreq; set format y '%g'
  set xlabel 't / T_{sw}' font ''.fnt(9)
  set ylabel 'z_{CoM} / R_{out}' font ''.fnt(9)
  set tics font ''.fnt(9)
  set grid lc rgb '#dddddd'
  set key bottom center font ''.fnt(9) samplen 2
  set object 1 rect from 0, graph 0 to 1.0/3, graph 1 fc rgb '#eef6fb' fs solid noborder behind
  set object 2 rect from 2.0/3, graph 0 to 1, graph 1 fc rgb '#fbeeee' fs solid noborder behind
  set label 1 '1→2' at 1.0/6, graph 0.93 center font ''.fnt(9)
  set label 2 '2→3' at 0.5, graph 0.93 center font ''.fnt(9)
  set label 3 '3→1' at 5.0/6, graph 0.93 center font ''.fnt(9)
  set xrange [0:1]
  plot f u 1:2 w l lw 2 lc rgb c_blue t 'z_{CoM}(t), RPY mobility'
  unset object 1; unset object 2; unset label 1; unset label 2; unset label 3
  # stroboscopic panel
  set origin 0.64, 0; set size 0.36, 0.86
  set title "stroboscopic:\nend of each cycle" font ''.fnt(9)
  set xlabel 'cycle' font ''.fnt(9)
  set ylabel 'z_{CoM} / (10^{-4} R_{out})' font ''.fnt(9) offset 1,0
  set ytics autofreq
  set xrange [-0.3:1.3]; set xtics 0, 1, 1
  set yrange [1e4 * ((z_end < z_start ? z_end : z_start) - 0.3 * abs(z_end - z_start)) : 1e4 * ((z_end > z_start ? z_end : z_start) + 0.3 * abs(z_end - z_start))]
  set format y '%g'
  unset key
  plot '+' u (0):(1e4 * z_start) every ::0::0 w p pt 7 ps 1.2 * psc lc rgb c_blue, \
       '+' u (1):(1e4 * z_end) every ::0::0 w p pt 7 ps 1.2 * psc lc rgb c_blue, \
       '+' u (0):(1e4 * z_start):(1):(1e4 * (z_end - z_start)) every ::0::0 w vectors head filled lc rgb c_blue
  unset multiplot
  unset output
}
