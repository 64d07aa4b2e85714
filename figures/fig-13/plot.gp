# Fig 13 (fig:9bead_swimming): z_CoM of the 9-bead swimmer over one cycle, the three phases marked.
load 'figures/common.gp'
f = data.'/fig-13-beads9.dat'
res = data.'/fig-13-results.tsv'
net = resnum(res, 'dz_com_per_cycle'); netp = resnum(res, 'dz_com_per_cycle_paper')
do for [ti = 1:2] {
  cmd = term_cmd(ti, 14, 9); eval cmd
  fscale = font_scale(ti, 14); psc = point_scale(ti, 14)
  set title sprintf("9-bead swimmer, a = 0.1 R, Δz = 0.5 R (QUALITY=%s)\nnet %.3g R per cycle (published −6.6·10^{-4} R; with the printed a^3/4r^3 term: %.3g R)", quality, net, netp) font ''.fnt(9)
  set xlabel 't / T_{sw}'
  set ylabel 'z_{CoM} / R_{out}'
  set grid lc rgb '#dddddd'
  set key bottom center font ''.fnt(8)
  set object 1 rect from 0, graph 0 to 1.0/3, graph 1 fc rgb '#eef6fb' fs solid noborder behind
  set object 2 rect from 2.0/3, graph 0 to 1, graph 1 fc rgb '#fbeeee' fs solid noborder behind
  set label 1 '1→2' at 1.0/6, graph 0.93 center font ''.fnt(9)
  set label 2 '2→3' at 0.5, graph 0.93 center font ''.fnt(9)
  set label 3 '3→1' at 5.0/6, graph 0.93 center font ''.fnt(9)
  set xrange [0:1]
  plot f u 1:2 w l lw 2 lc rgb c_blue t 'z_{CoM}(t), Rotne-Prager-Yamakawa'
  unset output
}
