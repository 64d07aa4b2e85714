# Fig 14 (fig:streamplots_combined): the fluid velocity in the plane y = 0 at the start of each
# phase; left the framed disk (n_B = 40, |u| in k_out/eta), right the 9-bead swimmer (|u| in
# R/T_sw). Colour: log10 |u|; arrows: direction (unit length); dots: the beads of the cross-section;
# white crosses: saddles of the in-plane flow (stagnation points), white circles: vortex centres.
load 'figures/common.gp'
res = data.'/fig-14-results.tsv'
who(c) = c == 1 ? 'disk' : 'bead9'
ph(r) = r == 1 ? '12' : (r == 2 ? '23' : '31')
phname(r) = r == 1 ? '1→2' : (r == 2 ? '2→3' : '3→1')
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 24); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  set multiplot layout 3,2 title sprintf("Flow in the plane y = 0 at the start of each phase (lab frame, QUALITY=%s)", quality) font ''.fnt(10)
  set size ratio -1
  unset key
  set palette defined (0 '#0b1d51', 1 '#2c7fb8', 2 '#7fcdbb', 3 '#edf8b1', 4 '#fdae61', 5 '#d7191c')
  set cbtics font ''.fnt(7)
  set tics font ''.fnt(7)
  set xlabel '(x − x_{CoM}) / R' font ''.fnt(8) offset 0,0.5
  set ylabel '(z − z_{CoM}) / R' font ''.fnt(8) offset 1.5,0
  do for [r = 1:3] {
    do for [c = 1:2] {
      g = data.'/fig-14-flow_'.who(c).'_'.ph(r).'.dat'
      b = data.'/fig-14-beads_'.who(c).'_'.ph(r).'.dat'
      z = data.'/fig-14-zeros_'.who(c).'_'.ph(r).'.dat'
      stats g u 1 nooutput
      ng = int(sqrt(STATS_records) + 0.5)
      stride = ng > 60 ? int(ng / 20) : 2
      L = STATS_max
      gam = resnum(res, 'gamma_'.who(c).'_'.ph(r))
      set title sprintf("%s, phase %s: γ = %.3g", c == 1 ? 'disk n_B = 40' : '9-bead', phname(r), gam) font ''.fnt(8) offset 0,-0.6
      set cblabel (c == 1 ? 'log_{10} |u| [k_{out}/η]' : 'log_{10} |u| [R/T_{sw}]') font ''.fnt(7)
      set xrange [-L:L]; set yrange [-L:L]
      hasz = system(sprintf("test -s '%s' && echo 1 || echo 0", z)) + 0
      al = 0.6 * 2 * L / (ng / stride)
      if (hasz) {
        plot g u 1:2:(log10($5 + 1e-300)) w image notitle, \
             g u ((int($0) % ng) % stride == 0 && (int($0 / ng)) % stride == 0 ? $1 : NaN):2:(al * $3 / sqrt($3**2 + $4**2 + 1e-300)):(al * $4 / sqrt($3**2 + $4**2 + 1e-300)) \
               w vectors head size al * 0.35, 25 filled lc rgb '#ffffff' lw 0.6 notitle, \
             b u 1:2 w p pt 7 ps 0.35 * psc lc rgb '#000000' notitle, \
             z u 1:($3 == 1 ? $2 : NaN) w p pt 2 ps 1.4 * psc lw 2 lc rgb '#ffffff' notitle, \
             z u 1:($3 == 2 ? $2 : NaN) w p pt 6 ps 1.4 * psc lw 2 lc rgb '#ffffff' notitle
      } else {
        plot g u 1:2:(log10($5 + 1e-300)) w image notitle, \
             g u ((int($0) % ng) % stride == 0 && (int($0 / ng)) % stride == 0 ? $1 : NaN):2:(al * $3 / sqrt($3**2 + $4**2 + 1e-300)):(al * $4 / sqrt($3**2 + $4**2 + 1e-300)) \
               w vectors head size al * 0.35, 25 filled lc rgb '#ffffff' lw 0.6 notitle, \
             b u 1:2 w p pt 7 ps 0.35 * psc lc rgb '#000000' notitle
      }
    }
  }
  unset multiplot
  unset output
}
