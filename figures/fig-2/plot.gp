# Fig 2 (fig:swell_sketch): the swelling pattern, drawn on fig 4's n_B = 40 mesh. Top: the inner
# disk (r < R_in) and the annulus each at its own rest shape, the inner one x alpha and the annulus
# x 1/alpha, drawn apart and flat; bottom: the relaxed disk that has to accommodate both.
# Red: a region that swells, blue: one that shrinks (the springs likewise).
load 'figures/common.gp'
if (!exists("img")) img = 'figures/fig-2/draft'
do for [ti = 1:2] {
  cmd = term_cmd(ti, 14, 15); eval cmd
  fscale = font_scale(ti, 14)
  set multiplot layout 2,2
  unset border; unset tics; unset key
  set size ratio -1
  set margins 0, 0, 0, 3.6
  set title "(a) α = 1.1, each at its rest shape:\ninner disk × α (red: swells),\nannulus × 1/α (blue: shrinks)" font ''.fnt(8)
  plot img.'/fig-2-pieces-up.png' binary filetype=png with rgbimage
  set title "(b) α = 0.9: the inner disk\nshrinks, the annulus swells:\na gap opens" font ''.fnt(8)
  plot img.'/fig-2-pieces-down.png' binary filetype=png with rgbimage
  set title "(c) relaxed disk at α = 1.1:\nelliptic dome" font ''.fnt(8)
  plot img.'/fig-2-shape-up.png' binary filetype=png with rgbimage
  set title "(d) relaxed disk at α = 0.9:\nhyperbolic saddle" font ''.fnt(8)
  plot img.'/fig-2-shape-down.png' binary filetype=png with rgbimage
  unset multiplot
  unset output
}
