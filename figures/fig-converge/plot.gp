# fig-converge: each quantity of make converge against 1/level (1/n_B, or 1/steps for the 9-bead
# swimmer): the values at the four levels (points), the Richardson fit f_inf + C h^p through the finest
# level and the limit f_inf with its error at h = 0 where the sequence converged; a panel without the
# line is a quantity marked not converged (its title says so; data/QUALITY/converge-results.tsv says why).
load 'figures/common.gp'
f = data.'/converge-plot.dat'
n = int(system(sprintf("grep -c '^# ' %s", f)))
title(i) = system(sprintf("grep '^# ' %s | sed -n %dp | cut -c3- | cut -d: -f1", f, i)) . "\n" . \
           system(sprintf("grep '^# ' %s | sed -n %dp | cut -d: -f2- | cut -c2-", f, i))
cols = 3
rows = int((n + cols - 1) / cols)
do for [ti = 1:2] {
  cmd = term_cmd(ti, 19, 4.2 * rows + 1); eval cmd
  fscale = font_scale(ti, 19); psc = point_scale(ti, 19)
  set multiplot layout rows, cols title sprintf("Convergence with resolution (%s quality): values against 1/level, Richardson limit at 0", quality) font ''.fnt(10)
  set format y '%.6g'; set format x '%.3g'; set xtics 0.01
  set xtics font ''.fnt(7); set ytics font ''.fnt(7)
  set xlabel '1/level' font ''.fnt(7) offset 0,0.8
  set offsets graph 0.02, graph 0.02, graph 0.1, graph 0.1
  unset key
  do for [i = 1:n] {
    set title title(i) font ''.fnt(7) noenhanced
    set xrange [0:*]
    if (strstrt(title(i), 'not converged')) {
      plot f index 3 * (i - 1) u 1:2 w lp pt 7 ps 0.6 * psc lc rgb '#1f4e9c'
    } else {
      plot f index 3 * (i - 1) u 1:2 w lp pt 7 ps 0.6 * psc lc rgb '#1f4e9c', \
           f index 3 * (i - 1) + 1 u 1:2 w l dt 2 lc rgb '#c03030', \
           f index 3 * (i - 1) + 2 u 1:2:3 w yerrorbars pt 5 ps 0.7 * psc lc rgb '#c03030'
    }
  }
  unset multiplot
  set output
}
