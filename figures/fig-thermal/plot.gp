# fig-thermal (not in the paper): fig 10's disk in a thermal fluid, the hydrogel disk of the report.
# (a) the two barriers (out of the flat state, out of the dome) in k_BT against the position in the
#     band (left axis), and the two Kramers-Langer rates in 1/s (right axis), for Y = 10 and 100 kPa;
# (b) at the mesh of the Brownian sweeps (sweep_n_B): the density of the saddle crossing at the paper's
#     swelling period (ramp) from the rates of that mesh, and the sweeps' snap points (histograms);
# (c) the net per cycle at the thermal snap point against the swelling period, with its spread (the
#     rates at QUALITY's mesh), the Brownian sweeps carried on through their cycles (mean and standard
#     error, the sweeps' mesh), beside
#     the continuation readings (released at alpha_c,f, at alpha_max), the noiseless finite-rate disk
#     (fig-rate) and the paper's fig 10.
# Inputs: data/fig-thermal-{rates,dist,snap,results}.tsv.
load 'figures/common.gp'
ra = data.'/fig-thermal-rates.tsv'
di = data.'/fig-thermal-dist.tsv'
sn = data.'/fig-thermal-snap.tsv'
sw = data.'/fig-thermal-sweeps.tsv'
r = data.'/fig-thermal-results.tsv'
getr(k) = system(sprintf("awk -F'\t' '$1 == \"%s\" {print $2}' %s", k, r))
acf = real(getr('alpha_c_f')); ac3 = real(getr('alpha_c3_f')); B = acf - ac3
ninst = real(getr('net_per_cycle_instability')); nmax = real(getr('net_per_cycle_release_max')); npub = real(getr('net_per_cycle_published'))
nr10 = real(getr('net_per_cycle_rate_only_Y10kPa')); nr100 = real(getr('net_per_cycle_rate_only_Y100kPa'))
m4 = getr('mfpt_over_langer_4kT'); m6 = getr('mfpt_over_langer_6kT'); m2 = getr('mfpt_over_langer_2kT')
pb = getr('barrier_exponent_bifurcation'); pf = getr('barrier_exponent_fold')
tpaper = 0.2
drms = real(getr('diffusion_rms_per_cycle'))   # at the period tpaper; it grows as the period's square root
set print $RONLY
print sprintf("%g\t%g\t%g", tpaper, abs(nr10), abs(nr100))
unset print
# the Brownian sweeps carried on through their cycles: period, |mean net|, its standard error, the sign
set print $SWEEPNET
print sprintf("%g\t%g\t%g\t%g", tpaper, abs(real(getr('net_per_cycle_noise_rate_Y10kPa'))), real(getr('net_per_cycle_noise_rate_Y10kPa_err')), 10)
print sprintf("%g\t%g\t%g\t%g", tpaper, abs(real(getr('net_per_cycle_noise_rate_Y100kPa'))), real(getr('net_per_cycle_noise_rate_Y100kPa_err')), 100)
print sprintf("%g\t%g\t%g\t%g", 10 * tpaper, abs(real(getr('net_per_cycle_noise_rate_Y10kPa_T2s'))), real(getr('net_per_cycle_noise_rate_Y10kPa_T2s_err')), 10)
unset print
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 20); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  # (a), (b) above, (c) below left, the three keys below right
  set multiplot layout 2,2 margins 0.11, 0.89, 0.08, 0.91 spacing 0.2, 0.12 title sprintf("Fig 10's disk in a thermal fluid: where it snaps (hydrogel disk, %g K; %s quality)", real(getr('temperature')), quality) font ''.fnt(10)
  set grid lc rgb '#dddddd'
  # (a)
  set tics font ''.fnt(8)
  unset logscale; set format x '%g'; set xrange [0:1]
  set logscale y
  set format y '10^{%T}'
  set xlabel '(α − α_{c3,f}) / (α_{c,f} − α_{c3,f})' font ''.fnt(8)
  set ylabel 'barrier / k_BT' font ''.fnt(8)
  # (the right axis is the rates in s^{-1}, named in their key entries: a label beside it would stand
  # next to the y label of (b) and read as its second line)
  set xrange [0:1]
  set yrange [1e-4:1e7]
  set logscale y2; set y2range [1e-4:1e7]; set format y2 '10^{%T}'
  set ytics nomirror; set y2tics font ''.fnt(8)
  set border 11
  set key at screen 0.89, screen 0.455 right top vertical maxcols 1 font ''.fnt(7) samplen 2 nobox title '(a)' left
  set title '(a) barriers and Kramers–Langer rates' font ''.fnt(8)
  set label 1 sprintf("barrier exponents:\n%.2f at α_{c,f}, %.2f at the fold\nfirst passage / Langer, n_B = 24:\n%.2f, %.2f, %.2f at 2, 4, 6 k_BT", real(pb), real(pf), real(m2), real(m4), real(m6)) \
      at graph 0.03, graph 0.97 left font ''.fnt(7)
  plot ra u (($1 - ac3) / B):2 w l lw 2 lc rgb c_blue t 'flat → dome, 10 kPa', \
       ra u (($1 - ac3) / B):3 w l lw 2 lc rgb c_red t 'dome → flat, 10 kPa', \
       ra u (($1 - ac3) / B):6 w l dt 2 lc rgb c_blue t '100 kPa', \
       ra u (($1 - ac3) / B):7 w l dt 2 lc rgb c_red t '100 kPa', \
       ra u (($1 - ac3) / B):4 axes x1y2 w l lc rgb c_sky t 'rate flat → dome, 10 kPa (right axis, s^{-1})', \
       ra u (($1 - ac3) / B):5 axes x1y2 w l lc rgb c_orange t 'rate dome → flat, 10 kPa (right axis, s^{-1})'
  unset label 1
  unset logscale y2; unset y2tics; unset y2label; set border 3
  # (b)
  unset logscale y; set format y '%g'
  set yrange [0:*]
  set offsets 0, 0, graph 0.5, 0   # room above the densities for the label
  set ylabel 'density of the snap point × band' font ''.fnt(8)
  set xlabel "(α − α_{c3,f}) / (α_{c,f} − α_{c3,f}) at the sweeps' mesh\n(> 1: past α_{c,f})" font ''.fnt(8)
  set xtics 0.5
  set key at screen 0.89, screen 0.33 right top vertical maxcols 1 font ''.fnt(7) samplen 2 nobox title '(b)' left
  set title sprintf('(b) snap points at 1/f_{sw} = %g s', tpaper) font ''.fnt(8)
  nbs = real(getr('sweep_n_B'))
  set label 3 sprintf("n_B = %d (the sweeps' mesh)\nnot crossed by α_{c,f} (rates):\n%.2f at 10 kPa, %.2f at 100 kPa\nsweeps to −z: %.2f, %.2f\nlog-rank p: %.2g, %.2g", nbs, \
      1 - real(getr('sweep_langer_probability_before_alpha_c_f_Y10kPa')), 1 - real(getr('sweep_langer_probability_before_alpha_c_f_Y100kPa')), \
      real(getr('sweep_fraction_minus_z_Y10kPa')), real(getr('sweep_fraction_minus_z_Y100kPa')), \
      real(getr('sweep_vs_rate_p_value_Y10kPa')), real(getr('sweep_vs_rate_p_value_Y100kPa'))) at graph 0.03, graph 0.95 left font ''.fnt(7)
  # the Brownian sweeps as histograms of their snap points' band positions (to +z), bins of 0.05
  bw = 0.05
  bin(x) = bw * (floor(x / bw) + 0.5)
  swc(s, n) = (strcol(1) eq s && $3 > 0) ? 1.0 / (n * bw) : NaN
  n1 = real(system(sprintf("awk -F'\t' '$1 == \"w1\"' %s | wc -l", sw))); n2 = real(system(sprintf("awk -F'\t' '$1 == \"w2\"' %s | wc -l", sw)))
  set style fill transparent solid 0.25 noborder
  set xrange [0:*]
  plot sw u (bin($4)):(swc('w1', n1)) smooth frequency w boxes lc rgb c_sky t 'Brownian sweeps, up, 10 kPa', \
       sw u (bin($4)):(swc('w2', n2)) smooth frequency w boxes lc rgb c_green t '… 100 kPa', \
       di u 8:9 w l lw 2 lc rgb c_blue t 'saddle crossing, 10 kPa (rates)', \
       di u 8:10 w l dt 2 lw 2 lc rgb c_blue t '… 100 kPa'
  unset label 3
  set offsets 0, 0, 0, 0
  # (c)
  set xrange [*:*]; set yrange [*:*]
  set xtics autofreq
  set logscale xy
  set style fill empty
  set format x '%g'; set format y '10^{%T}'
  set xlabel 'swelling period 1/f_{sw} / s' font ''.fnt(8)
  set ylabel '|Δz_{CoM}| / R per cycle' font ''.fnt(8)
  set key at screen 0.89, screen 0.2 right top vertical maxcols 1 font ''.fnt(7) samplen 2 nobox title '(c)' left
  set title '(c) net per cycle at the thermal snap' font ''.fnt(8)
  set arrow 1 from tpaper, graph 0 to tpaper, graph 1 nohead dt 4 lc rgb c_brown
  plot sn u ($2 == 1e4 ? $1 : NaN):(abs($10)):(abs($11)) w yerrorlines pt 7 ps 0.8 * psc lc rgb c_blue t 'thermal, 10 kPa', \
       sn u ($2 == 1e5 ? $1 : NaN):(abs($10)):(abs($11)) w yerrorlines pt 5 ps 0.8 * psc lc rgb c_green t 'thermal, 100 kPa', \
       $SWEEPNET u ($4 == 10 ? $1 : NaN):2:3 w yerrorbars pt 9 ps 1.4 * psc lc rgb c_blue t sprintf('noise and rate (sweeps, n_B = %d), 10 kPa', nbs), \
       $SWEEPNET u ($4 == 100 ? $1 : NaN):2:3 w yerrorbars pt 11 ps 1.4 * psc lc rgb c_green t '… 100 kPa', \
       $RONLY u 1:2 w p pt 6 ps 1.2 * psc lc rgb c_blue t 'finite rate, no noise, 10 kPa', \
       $RONLY u 1:3 w p pt 4 ps 1.2 * psc lc rgb c_green t '… 100 kPa', \
       abs(ninst) w l dt 2 lc rgb c_black t 'released at α_{c,f}', \
       abs(nmax) w l dt 3 lc rgb c_purple t 'released at α_{max}', \
       npub w l lw 2 lc rgb c_brown t "the paper's fig 10", \
       drms * sqrt(x / tpaper) w l dt 4 lc rgb c_grey t 'rms Brownian displacement per cycle'
  unset arrow 1
  unset multiplot
}
