# Fig 4 (fig:meshes): three off-screen renders (snapdisk render, OSMesa) set side by side with
# their labels. Springs red: rest length scaled up (swollen), blue: scaled down, grey: alpha = 1.
load 'figures/common.gp'
if (!exists("img")) img = 'figures/fig-4/draft'
do for [ti = 1:2] {
  cmd = term_cmd(ti, 18, 6.4); eval cmd
  fscale = font_scale(ti, 18)
  set multiplot layout 1,3 title sprintf("The n_B = 40 mesh; red springs swollen, blue shrunk (%s quality)", quality) font ''.fnt(8)
  unset border; unset tics; unset key
  set size ratio -1
  set margins 0, 0, 0, 3
  do for [k = 1:3] {
    name = k == 1 ? 'flat' : (k == 2 ? 'elliptic' : 'hyperbolic')
    set title (k == 1 ? 'α = 1, flat' : (k == 2 ? 'α = 1.1: elliptic dome' : 'α = 0.9: hyperbolic saddle')) font ''.fnt(8)
    plot img.'/fig-4-'.name.'.png' binary filetype=png with rgbimage
  }
  unset multiplot
  unset output
}
