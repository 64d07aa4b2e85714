# Fig 7 (fig:frame_sketch): the framed disk of fig 8, drawn from its own shapes. (a) the flat disk;
# (b) the rigid frame with its attractive central region r < R_c (red); (c) the disk in the frame,
# compatible when flat (the attracted vertices pink); (d) the relaxed dome at the end of the
# swelling sweep (alpha = alpha_max), bulging away from the attractive centre.
load 'figures/common.gp'
if (!exists("img")) img = 'figures/fig-7/draft'
nb = int(system("h5dump -a mesh.n_B ".data."/fig-8.h5 | awk '/\\(0\\)/ {print $2}'"))
do for [ti = 1:2] {
  cmd = term_cmd(ti, 15, 11); eval cmd
  fscale = font_scale(ti, 15)
  set multiplot layout 2,2
  unset border; unset tics; unset key
  set size ratio -1
  set margins 0, 0, 0, 2
  set title sprintf("(a) flat disk (fig 8's mesh, n_B = %d)", nb) font ''.fnt(9.5)
  plot img.'/fig-7-disk.png' binary filetype=png with rgbimage
  set title "(b) rigid frame, attractive centre (red)" font ''.fnt(9.5)
  plot img.'/fig-7-frame.png' binary filetype=png with rgbimage
  set title "(c) disk in the frame, flat (α = 1)" font ''.fnt(9.5)
  plot img.'/fig-7-framed.png' binary filetype=png with rgbimage
  set title "(d) uniform swelling: elliptic dome" font ''.fnt(9.5)
  plot img.'/fig-7-dome.png' binary filetype=png with rgbimage
  unset multiplot
  unset output
}
