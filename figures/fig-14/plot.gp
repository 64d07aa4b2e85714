# Fig 14 (fig:streamplots_combined): the fluid velocity in the plane y = 0 at the start of each
# phase; left the framed disk (|u| in k_out/eta), right the 9-bead swimmer (|u| in R/T_sw).
# Colour: log10 |u|; white lines: evenly spaced streamlines of the in-plane velocity (computed by
# the flow task, fig-14-stream_*.dat: x, z, line; a line is broken where the line number changes,
# on the first point of each line, which the export writes twice); black dots: the beads of the
# cross-section; crosses: saddles of the in-plane flow (stagnation points), circles: vortex
# centres. Each panel is titled with the instant it shows (alpha and shape height for the disk).
# A kind of zero that is not found gets a line in the key ("no ... found"), not an empty plot.
load 'figures/common.gp'
res = data.'/fig-14-results.tsv'
who(c) = c == 1 ? 'disk' : 'bead9'
ph(r) = r == 1 ? '12' : (r == 2 ? '23' : '31')
phname(r) = r == 1 ? '1→2' : (r == 2 ? '2→3' : '3→1')
bead_state(r) = r == 1 ? 'state 1 (flat)' : (r == 2 ? 'state 2 (inner beads up)' : 'state 3 (centre up)')
# rows of a zeros file of one type (1 saddle, 2 vortex centre)
count(f, t) = system(sprintf("awk '!/^#/ && NF >= 3 && $3 == %d' '%s' 2>/dev/null | wc -l", t, f)) + 0
nrows(f) = system(sprintf("awk '!/^#/ && NF >= 2 {n++} END {print n + 0}' '%s' 2>/dev/null", f)) + 0
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 25); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  set multiplot layout 3,2 title "Flow in the plane y = 0 at the start of each phase (lab frame)" font ''.fnt(10)
  set size ratio -1
  set palette defined (0 '#0b1d51', 1 '#2c7fb8', 2 '#7fcdbb', 3 '#edf8b1', 4 '#fdae61', 5 '#d7191c')
  set cbtics 0.5 font ''.fnt(9)
  set tics font ''.fnt(9)
  set xtics 1; set ytics 1
  set xlabel '(x − x_{CoM}) / R' font ''.fnt(9) offset 0,0.5
  set ylabel '(z − z_{CoM}) / R' font ''.fnt(9) offset 1.5,0
  set key below vertical maxrows 4 width -2 font ''.fnt(8) samplen 1 spacing 0.9
  do for [r = 1:3] {
    do for [c = 1:2] {
      g = data.'/fig-14-flow_'.who(c).'_'.ph(r).'.dat'
      b = data.'/fig-14-beads_'.who(c).'_'.ph(r).'.dat'
      z = data.'/fig-14-zeros_'.who(c).'_'.ph(r).'.dat'
      sl = data.'/fig-14-stream_'.who(c).'_'.ph(r).'.dat'
      stats g u 1 nooutput
      L = STATS_max
      gam = resnum(res, 'gamma_'.who(c).'_'.ph(r))
      if (c == 1) {
        al = resnum(res, 'disk_alpha_snap_'.(r < 3 ? 'up' : 'down'))
        hh = resnum(res, 'disk_'.ph(r).'_height')
        set title sprintf("disk, start of %s: α = %.4g,\nΔz = %.3g R, γ = %.3g", phname(r), al, hh, gam) font ''.fnt(8.5)
      } else {
        set title (abs(gam) < 1e-12 ? sprintf("9-bead, start of %s:\n%s, γ = 0 (to rounding)", phname(r), bead_state(r)) : sprintf("9-bead, start of %s:\n%s, γ = %.3g", phname(r), bead_state(r), gam)) font ''.fnt(8.5)
      }
      set cblabel (c == 1 ? 'log_{10} |u| [k_{out}/η]' : 'log_{10} |u| [R/T_{sw}]') font ''.fnt(9)
      set xrange [-L:L]; set yrange [-L:L]
      ns = count(z, 1); nv = count(z, 2); nl = nrows(sl)
      # only what exists is drawn; an empty kind is named in the key (keyentry), not plotted
      pl = -1
      P = "plot g u 1:2:(log10($5 + 1e-300)) w image notitle"
      P = P.(nl > 0 ? ", sl u 1:(brk = ($3 != pl), pl = $3, brk ? NaN : $2) w l lw 0.5 lc rgb '#ffffff' notitle, keyentry w l lw 1 lc rgb '#aaaaaa' t 'streamlines (white)'" : ", keyentry w l lc rgb '#aaaaaa' t 'no streamline'")
      P = P.", b u 1:2 w p pt 7 ps 0.3 * psc lc rgb '#000000' t 'beads (cross-section)'"
      P = P.(ns > 0 ? sprintf(", z u 1:($3 == 1 ? $2 : NaN) w p pt 2 ps 1.3 * psc lw 2 lc rgb '#ff00ff' t 'stagnation point (%d)'", ns) \
                    : ", keyentry w p pt 2 ps 1.3 * psc lw 2 lc rgb '#ff00ff' t 'no stagnation point found'")
      P = P.(nv > 0 ? sprintf(", z u 1:($3 == 2 ? $2 : NaN) w p pt 6 ps 1.3 * psc lw 2 lc rgb '#00ff00' t 'vortex centre (%d)'", nv) \
                    : ", keyentry w p pt 6 ps 1.3 * psc lw 2 lc rgb '#00ff00' t 'no vortex centre found'")
      eval P
    }
  }
  unset multiplot
  unset output
}
