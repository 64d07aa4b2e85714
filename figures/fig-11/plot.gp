# Fig 11 (fig:zcom_deltaz): the net distance per cycle against the shape height, framed disks of
# thickness h/R = 0.02..0.14 in two readings of where they snap (released at alpha_c,f; released at
# alpha_max) and the 9-bead swimmer. Fits (gnuplot's Marquardt-Levenberg, errors scaled by the
# residuals): dz_CoM = -c dz^3 on the signed values (c > 0: towards -z, the opening, as published),
# |dz_CoM| = b dz^n in log space. For a disk, dz is
# its height right after the snap. Signed values: filled symbols move towards +z (the dome's tip),
# open ones towards -z. Writes the fitted numbers to `res` (name, value, unit, words).
load 'figures/common.gp'
if (!exists("res")) res = '/tmp/fig-11-results.tsv'
disk = data.'/fig-11-disk.tsv'
dmax = data.'/fig-11-disk-max.tsv'
bead = data.'/fig-11-bead9.tsv'
# pubc: the published prefactor c (fig11_prefactor_c of data/published.tsv, passed by the Makefile)
if (!exists("pubc")) pubc = NaN
# disk columns: 1 h 2 gamma_FvK 3 alpha_max 4 dz_snap 5 net/cycle 6 cycle1 7 cycle2 8 alpha_snap 9 dz_max
set fit quiet errorvariables
set fit logfile '/dev/null'
c = 0.02
fit c * x**3 disk u 4:(-$5) via c
c_err = c_err
lb = -3.0; n = 3.0
fit lb + n * x disk u (log($4)):(log(abs($5))) via lb, n
n_err = n_err
cm = 0.02
fit cm * x**3 dmax u 4:(-$5) via cm
lbm = -3.0; nm = 3.0
fit lbm + nm * x dmax u (log($4)):(log(abs($5))) via lbm, nm
cb = 0.02
# the 9-bead swimmer is cubic only for small heights (it saturates beyond dz ~ 0.3 R): fit dz <= 0.2 R
fit cb * x**3 bead u ($1 <= 0.2001 ? $1 : NaN):(abs($2)) via cb
cb_err = cb_err
lbb = -3.0; nb = 3.0
fit lbb + nb * x bead u ($1 <= 0.2001 ? log($1) : NaN):(log(abs($2))) via lbb, nb
# thickness scaling: alpha_snap - 1 ~ h^p, |dz_CoM| ~ h^q (released at alpha_c,f)
la = 0.5; pa = 2.0
fit la + pa * x disk u (log($1)):(log($8 - 1)) via la, pa
lq = 0.5; q = 3.0
fit lq + q * x disk u (log($1)):(log(abs($5))) via lq, q
# (a disk with no reading, NaN: its snap folded the mesh over, is not counted)
stats disk u ($5 == $5 ? ($5 > 0 ? 1 : 0) : NaN) nooutput
npos = STATS_sum; nd = STATS_records
# alpha_c,f - 1 ~ h^p from the root of the flat state's lowest eigenvalue (column 10)
lc = 0.5; pc = 2.0
fit lc + pc * x disk u (log($1)):(log($10 - 1)) via lc, pc
stats dmax u ($5 == $5 ? ($5 > 0 ? 1 : 0) : NaN) nooutput
nposm = STATS_sum; ndm = STATS_records
stats dmax u 1 nooutput
ntot = STATS_records
set print res
print sprintf("prefactor_c\t%.10g\t1\tleast-squares c in dz_CoM/R = -c (dz/R)^3 (c > 0: towards -z), framed disks released at alpha_c,f, dz right after the snap (published: fig11_prefactor_c of data/published.tsv)", c)
print sprintf("prefactor_c_err\t%.10g\t1\tstandard error of c (residual-scaled)", c_err)
print sprintf("exponent_free\t%.10g\t1\tfree exponent n in |dz_CoM| = b dz^n, disks released at alpha_c,f", n)
print sprintf("exponent_free_err\t%.10g\t1\tits standard error", n_err)
print sprintf("prefactor_c_instability\t%.10g\t1\tc, disks released at alpha_c,f (= prefactor_c)", c)
print sprintf("prefactor_c_instability_err\t%.10g\t1\tits standard error", c_err)
print sprintf("exponent_free_instability\t%.10g\t1\tfree exponent, disks released at alpha_c,f", n)
print sprintf("exponent_free_instability_err\t%.10g\t1\tits standard error", n_err)
print sprintf("prefactor_c_release_max\t%.10g\t1\tc, disks released at alpha_max", cm)
print sprintf("prefactor_c_release_max_err\t%.10g\t1\tits standard error", cm_err)
print sprintf("exponent_free_release_max\t%.10g\t1\tfree exponent, disks released at alpha_max", nm)
print sprintf("exponent_free_release_max_err\t%.10g\t1\tits standard error", nm_err)
print sprintf("disks\t%d\t1\tframed disks released at alpha_c,f with a reading (in its fit)", nd)
print sprintf("disks_release_max\t%d\t1\tframed disks released at alpha_max with a reading (in its fit; of %d, the others' snaps fold the mesh over)", ndm, ntot)
print sprintf("disks_right_sign\t%d\t1\tdisks released at alpha_c,f whose distance per cycle points towards -z (as published)", nd - npos)
print sprintf("exponent_alpha_c_f_h\t%.10g\t1\talpha_c,f - 1 ~ h^p from the root of the flat state's lowest eigenvalue: p (the text: 2; its own formula: 1)", pc)
print sprintf("disks_positive_instability\t%d\t1\tdisks (of %d) released at alpha_c,f that swim towards +z", npos, nd)
print sprintf("disks_positive_release_max\t%d\t1\tdisks (of %d) released at alpha_max that swim towards +z", nposm, ndm)
print sprintf("prefactor_bead9\t%.10g\t1\tleast-squares c for the 9-bead swimmer, dz <= 0.2 R (dz = its prescribed height step)", cb)
print sprintf("prefactor_bead9_err\t%.10g\t1\tits standard error", cb_err)
print sprintf("exponent_bead9\t%.10g\t1\tfree exponent, 9-bead swimmer, dz <= 0.2 R", nb)
print sprintf("exponent_alpha_snap_h\t%.10g\t1\talpha_snap - 1 ~ h^p: p (the text: 2), released at alpha_c,f", pa)
print sprintf("exponent_dz_com_h\t%.10g\t1\t|dz_CoM| ~ h^q: q (the text: 3), released at alpha_c,f", q)
set print
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 13); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  set multiplot layout 1,2 title sprintf("Net distance per cycle against the shape height (%s quality)", quality) font ''.fnt(10) \
      margins 0.11, 0.97, 0.3, 0.84 spacing 0.1, 0
  set logscale xy
  set format y '10^{%T}'
  set grid lc rgb '#dddddd'
  set key at screen 0.05, screen 0.01 left bottom vertical maxcols 1 font ''.fnt(7) samplen 2 spacing 0.9 nobox
  set xlabel 'Δz / R' font ''.fnt(8)
  set ylabel '|Δz_{CoM}| / R per cycle' font ''.fnt(8)
  set title sprintf("released at α_{c,f}: c = %.3g ± %.2g, n = %.2f\nat α_{max}: c = %.3g ± %.2g, n = %.2f;  9-bead (Δz ≤ 0.2 R): c = %.3g", \
                    c, c_err, n, cm, cm_err, nm, cb) font ''.fnt(7)
  plot [0.01:1.5] disk u 4:($5 > 0 ? $5 : NaN) w p pt 7 ps 1.1 * psc lc rgb c_blue t 'disks, at α_{c,f} (filled: +z)', \
       disk u 4:($5 < 0 ? -$5 : NaN) w p pt 6 ps 1.1 * psc lc rgb c_blue t 'disks, at α_{c,f} (open: −z)', \
       dmax u 4:($5 > 0 ? $5 : NaN) w p pt 9 ps 1.1 * psc lc rgb c_red t 'disks, at α_{max} (+z)', \
       dmax u 4:($5 < 0 ? -$5 : NaN) w p pt 8 ps 1.1 * psc lc rgb c_red t 'disks, at α_{max} (−z)', \
       bead u 1:(abs($2)) w p pt 5 ps 1.0 * psc lc rgb '#333333' t '9-bead (Δz = height step)', \
       abs(c) * x**3 w l lw 1.3 lc rgb c_blue notitle, \
       abs(cm) * x**3 w l lw 1.3 lc rgb c_red notitle, \
       cb * x**3 w l lw 1.0 dt 2 lc rgb '#333333' notitle, \
       pubc * x**3 w l lw 1.0 dt 3 lc rgb '#555555' t sprintf('published %g (Δz)^3', pubc)
  set xlabel 'h / R'
  set ylabel ''
  set format y '10^{%T}'
  # a power law of the net in h only where |net| grows with h over every disk; else where it peaks
  hprev = -1; hmono = 1; hapk = -1; hpk = NaN
  stats disk u 1:(ha = abs($5), (ha < hprev ? hmono = 0 : 0), hprev = ha, (ha > hapk ? (hapk = ha, hpk = $1) : 0), ha) nooutput
  qwords = hmono ? sprintf("|Δz_{CoM}| ∝ h^{%.2f}", q) : sprintf("|Δz_{CoM}| largest at h/R = %.2f: no power law", hpk)
  set title sprintf("thickness dependence (released at α_{c,f})\nα_{snap} − 1 ∝ h^{%.2f}, %s", pa, qwords) font ''.fnt(7)
  set key at screen 0.6, screen 0.01 left bottom vertical maxcols 1
  plot disk u 1:($10 - 1) w lp pt 7 ps psc lc rgb c_green t sprintf('α_{c,f} − 1 ∝ h^{%.2f}', pc), \
       disk u 1:(abs($5)) w lp pt 5 ps psc lc rgb c_blue t '|Δz_{CoM}| / R per cycle', \
       dmax u 1:(abs($5)) w lp pt 9 ps psc lc rgb c_red t '... released at α_{max}', \
       disk u 1:4 w lp pt 13 ps psc lc rgb '#333333' t 'Δz / R after the snap'
  unset multiplot
  unset output
}
