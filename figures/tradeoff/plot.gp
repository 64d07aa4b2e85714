# make tradeoff: error against cost, log-log, one panel per observable, from data/tradeoff.tsv
# (tests/bench/tradeoff-analyse.awk) and the swimming disk's data/tradeoff-swim.tsv. Each knob is one
# series; the key gives its observed order p (error ~ h^p). Times: a shared 2-core machine.
load 'figures/common.gp'
if (!exists("tsv")) tsv = 'data/tradeoff.tsv'
if (!exists("swim")) swim = 'data/tradeoff-swim.tsv'
obsv = "alpha_c_e_g600 alpha_c_f alpha_c2_f bead9_dz_per_cycle"
titl = "'α_{c,e}, γ_{FvK} = 600 (critical)' 'α_{c,f} (fig 8, draft meshes)' 'α_{c2,f} (fig 8, draft meshes)' '9-bead Δz per cycle (fig 13)'"
# the knobs varied for each observable
kn1 = "n_B grad_tol"; kn2 = "n_B d_alpha grad_tol delta_max"; kn3 = kn2; kn4 = "steps"
knobs(q) = q == 1 ? kn1 : q == 2 ? kn2 : q == 3 ? kn3 : kn4
order(o, k) = system(sprintf("awk -F'\t' '$1 == \"%s\" && $2 == \"%s\" && $10 != \"\" {print $10; exit}' %s", o, k, tsv))
do for [ti = 1:2] {
  cmd = term_cmd(ti, 24, 16); eval cmd
  set multiplot layout 2, 3
  set logscale xy
  set format y '10^{%T}'
  set xlabel 'wall time per run [s]'
  set ylabel '|value − converged|'
  set key bottom left font ',8' noenhanced
  set grid
  do for [q = 1:4] {
    o = word(obsv, q)
    eval sprintf("set title \"%s\"", word(titl, q))
    ks = knobs(q)
    plot for [k = 1:words(ks)] tsv using ((strcol(1) eq o && strcol(2) eq word(ks, k) && $7 > 0) ? $8 : NaN):7 \
      with linespoints pt 7 ps 0.6 title sprintf('%s (p = %s)', word(ks, k), order(o, word(ks, k)))
  }
  set title 'framed disk Δz per cycle (make tradeoff-swim)'
  unset logscale y
  set format y '%.1t·10^{%T}'
  set ylabel 'Δz_{CoM} per cycle [R]'
  set key off
  plot swim using ($4 > 0 ? $4 : NaN):2 with points pt 7 ps 0.7, '' using ($4 > 0 ? $4 : NaN):2:1 with labels noenhanced font ',6' offset 0, 0.6
  unset multiplot
}
