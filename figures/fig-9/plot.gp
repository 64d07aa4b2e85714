# Fig 9 (fig:sphere_mesh): the Stokesian beads (radius a = 2 pi R/(10 n_B)) on the n_B = 40 mesh,
# rendered off-screen (snapdisk render --beads 0.1), with the area fraction they cover.
load 'figures/common.gp'
if (!exists("img")) img = 'figures/fig-9/draft'
res = data.'/fig-9-results.tsv'
frac = resnum(res, 'bead_area_fraction')
do for [ti = 1:2] {
  cmd = term_cmd(ti, 12, 9.5); eval cmd
  fscale = font_scale(ti, 12)
  unset border; unset tics; unset key
  set size ratio -1
  set margins 0, 0, 0, 2
  set title sprintf("beads of radius a = 2πR/(10 n_B) on the n_B = 40 mesh\ncover %.1f %% of the disk (published: under 5 %%)", 100 * frac) font ''.fnt(8.5)
  plot img.'/fig-9-beads.png' binary filetype=png with rgbimage
  unset output
}
