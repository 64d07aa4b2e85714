# Fig 1 (fig:hysteresis_sketch): one time-reversible swelling cycle alpha: 1 -> 1.1 -> 1 of fig 10's
# swimming framed disk gives a shape cycle that is not time-reversible: the height Δz against alpha,
# swelling (solid) and deswelling (dashed), the snaps integrated by Stokesian dynamics (dots: the
# saved frames), and the rendered shapes A (flat), B (compressed flat, the last state before the
# snap), T (the transition state halfway up the snap) and C (the dome), all from the same run.
# B and T are visited only on swelling.
load 'figures/common.gp'
if (!exists("img")) img = 'figures/fig-1/draft'
sw = data.'/fig-1-swim.dat'
sn = data.'/fig-1-snaps.dat'
st = data.'/fig-1-states.tsv'
res = data.'/fig-1-results.tsv'
aup = resnum(res, 'alpha_snap_up'); adown = resnum(res, 'alpha_snap_down')
stateval(s, col) = real(system(sprintf("awk -F'\t' '$1 == \"%s\" {print $%d}' %s", s, col, st)))
do for [ti = 1:2] {
  cmd = term_cmd(ti, 18, 10); eval cmd
  fscale = font_scale(ti, 18); psc = point_scale(ti, 18)
  set multiplot
  # the loop (the shapes of the previous output left borders and tics unset)
  set border 3; set xtics out nomirror; set ytics out nomirror; set size noratio
  set origin 0.0, 0.0; set size 0.56, 1.0
  set lmargin 10; set rmargin 1; set tmargin 3; set bmargin 3.5
  set xlabel 'swelling factor α'
  set ylabel 'shape height Δz / R'
  set key top left font ''.fnt(8.5)
  set title sprintf("one swelling cycle of the framed disk (%s quality):\nsnap up at α = %.4f, down at α = %.4f", quality, aup, adown) font ''.fnt(8.5)
  set xrange [0.995:1.105]
  set yrange [-0.02:0.52]; set ytics 0.1
  plot sw using 2:($1 <= 0.5 ? $4 : 1/0) with linespoints ls 1 pt pt_up ps 0.5*psc title 'swelling', \
       sw using 2:($1 >= 0.5 && $1 <= 1 ? $4 : 1/0) with linespoints ls 2 dt 2 pt pt_down ps 0.5*psc title 'deswelling', \
       sn using 3:4 with points pt 7 ps 0.15*psc lc rgb c_sky title 'within a snap (Stokesian)', \
       st using 4:5 with points pt 6 ps 1.6*psc lc rgb c_blue notitle, \
       st using 4:5:1 with labels offset 1.2, 0.9 font ''.fnt(10) tc rgb c_blue notitle
  # the four shapes
  unset border; unset tics; unset key; unset xlabel; unset ylabel
  set xrange [*:*]; set yrange [*:*]
  set margins 0, 0, 0, 3.2
  set size ratio -1
  do for [k = 1:4] {
    s = word("A B T C", k)
    set origin 0.56 + 0.22 * ((k - 1) % 2), 0.5 - 0.48 * int((k - 1) / 2); set size 0.22, 0.48
    set title sprintf("%s: %s\nα = %.4f", s, word("flat compressed transition dome", k), stateval(s, 4)) font ''.fnt(8.5)
    plot img.'/fig-1-'.s.'.png' binary filetype=png with rgbimage
  }
  set size noratio
  unset multiplot
  unset output
}
