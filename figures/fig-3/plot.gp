# Fig 3 (fig:associated_area): the neighbourhood of one interior vertex of fig 4's mesh (rendered
# off-screen from the real mesh): its star, whose area A_i (cyan) enters H_i = (3/2)|grad_i A_i|/A_i
# and K_i = (2 pi - sum_j theta_j)/(A_i/3), and one of the angles theta_j between the springs to r_j
# and r_{j+1}. The label positions are where the renderer projected those points.
load 'figures/common.gp'
if (!exists("img")) img = 'figures/fig-3/draft'
lab = data.'/fig-3-labels.tsv'
W = 800.0; H = 800.0
do for [ti = 1:2] {
  cmd = term_cmd(ti, 9, 9.8); eval cmd
  fscale = font_scale(ti, 9)
  unset border; unset tics; unset key
  set size ratio -1
  set margins 0, 0, 0, 2.2
  set xrange [0:W]; set yrange [0:H]
  set title "The star of vertex i: area A_i (cyan) and angle θ_j" font ''.fnt(9)
  # the label table: name, px, py (pixels from the top-left corner); gnuplot's image y grows upwards
  name(s) = s eq 'r_i' ? '{/:Italic r}_i' : s eq 'r_j' ? '{/:Italic r}_j' : s eq 'r_j1' ? '{/:Italic r}_{j+1}' : \
            s eq 'theta_j' ? 'θ_j' : s eq 'A_i' ? '{/:Italic A}_i' : ''
  colour(s) = (s eq 'theta_j' || s eq 'A_i') ? 0xA0004A : 0x000000
  plot img.'/fig-3-ring.png' binary filetype=png with rgbimage, \
       lab using 2:(H - $3):(name(strcol(1))):(colour(strcol(1))) every ::1 with labels font ''.fnt(12) tc rgb variable
  unset output
}
