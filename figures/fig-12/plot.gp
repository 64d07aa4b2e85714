# Fig 12 (fig:9-bead-illustration): the cycle 1-2-3-1 of the 9-bead model. First row: the framed
# swimming disk's corresponding states from fig 1's run (flat; the transition state halfway up the
# snap; the dome); second row: the 9-bead swimmer in 3D (centre red, inner ring blue at R/2, frame
# green at R); third row: side view. Rendered from fig 13's output (beads9/states).
load 'figures/common.gp'
if (!exists("img")) img = 'figures/fig-12/draft'
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 13.5); eval cmd
  fscale = font_scale(ti, 17)
  set multiplot layout 3,3
  unset border; unset tics; unset key
  set size ratio -1
  set margins 0, 0, 0, 1.6
  do for [k in "disk b9 side"] {
    do for [s = 1:3] {
      if (k eq 'disk') { set title (s == 1 ? 'state 1: flat' : (s == 2 ? 'state 2: transition' : 'state 3: dome')) font ''.fnt(9.5) } else { unset title }
      png = k eq 'disk' ? 'figures/fig-1/'.quality.'/fig-1-'.word('A T C', s).'.png' : img.'/fig-12-'.k.'-'.s.'.png'
      plot png binary filetype=png with rgbimage
    }
  }
  unset multiplot
  unset output
}
