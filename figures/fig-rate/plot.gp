# fig-rate (not in the paper): fig 10's disk under the dynamic protocol, against the swelling period T.
# (a) where it snaps: the delay of the snap up past alpha_c,f (and past the biased branch's end) and of
#     the snap down past the fold alpha_c3,f, against T, log-log, with the slopes of the linear
#     slow-passage estimates (delay ~ rate^1/2 at a bifurcation, ~ rate^2/3 at a saddle-node);
# (b) the net per cycle against T, with the continuation readings (released at alpha_c,f, at alpha_max)
#     as horizontal lines and the paper's swelling period for the hydrogel disk as vertical lines;
# (c) z_CoM over the first two cycles at three periods (traces);
# (d) z_CoM over the periodic stroke's cycles at nft, where the dome never flattens.
# The fast end: the stroke from rest (series rest) and the periodic stroke (periodic) in (a) and (b).
# Inputs: data/fig-rate.tsv (a row per run), fig-rate-results.tsv, fig-rate-scan-T<T>-swim.dat.
load 'figures/common.gp'
if (!exists("traces")) traces = '1e3 1e5 1e8'
if (!exists("nft")) nft = '30'
t = data.'/fig-rate.tsv'
r = data.'/fig-rate-results.tsv'
# columns of t: 1 series 2 period 3 bias 4 alpha_c_f 5 alpha_end_bias 6 alpha_snap_up 7 alpha_snap_down 8 net 9 cycles 10 wall 11 bdf 12 dz_max 13 rate
getr(k) = system(sprintf("awk -F'\t' '$1 == \"%s\" {print $2}' %s", k, r))
ac3 = real(getr('alpha_c3_f'))
ninst = real(getr('net_per_cycle_instability'))
nmax = real(getr('net_per_cycle_release_max'))
tp10 = real(getr('period_paper_Y10kPa'))
tp100 = real(getr('period_paper_Y100kPa'))
eup = getr('delay_exponent_up'); edn = getr('delay_exponent_down')
ser(s, c) = (strcol(1) eq s) ? column(c) : NaN
# the guide slopes through the centroids of the low-bias delays and of the delays down
stats t u (strcol(1) eq 'lowbias' && $6 > $4 ? log($2) : NaN):(strcol(1) eq 'lowbias' && $6 > $4 ? log($6 - $4) : NaN) name 'L' nooutput
stats t u (strcol(1) eq 'scan' && ac3 > $7 ? log($2) : NaN):(strcol(1) eq 'scan' && ac3 > $7 ? log(ac3 - $7) : NaN) name 'D' nooutput
half(x) = exp(L_mean_y) * (x / exp(L_mean_x))**(-0.5)
twothirds(x) = exp(D_mean_y) * (x / exp(D_mean_x))**(-2.0 / 3)
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 16); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  set multiplot layout 2,2 title sprintf("Fig 10's disk swollen at a finite rate: the dynamic protocol (%s quality)", quality) font ''.fnt(10) \
      margins 0.125, 0.97, 0.1, 0.9 spacing 0.13, 0.16
  set grid lc rgb '#dddddd'
  set logscale xy
  set format x '10^{%T}'; set format y '10^{%T}'
  set tics font ''.fnt(8)
  set xtics 100
  set xlabel 'period T / (η R / k_{out})' font ''.fnt(8)
  set ylabel 'delay in α' font ''.fnt(8)
  # the keys sit in a band above the data (offsets: the autoscaled range grows upwards)
  set key top right font ''.fnt(7) samplen 2 spacing 0.9 box opaque
  set offsets 0, 0, graph 0.75, 0
  set title '(a) the delay of the snaps' font ''.fnt(8)
  set label 2 sprintf("exponents in the rate:\nup %.3f (bias 10^{-10} R), down %.3f", real(eup), real(edn)) at graph 0.03, graph 0.1 left font ''.fnt(7)
  plot t u 2:(ser('scan', 6) - $4 > 0 ? ser('scan', 6) - $4 : NaN) w lp pt 7 ps 0.8 * psc lc rgb c_blue t 'up − α_{c,f}, b = 10^{-6}', \
       t u 2:(ser('scan', 6) - $5 > 0 ? ser('scan', 6) - $5 : NaN) w lp pt 6 ps 0.8 * psc lc rgb c_sky t 'up − fold of b = 10^{-6}', \
       t u 2:(ser('lowbias', 6) - $4 > 0 ? ser('lowbias', 6) - $4 : NaN) w lp pt 5 ps 0.8 * psc lc rgb c_green t 'up − α_{c,f}, b = 10^{-10}', \
       t u 2:(ac3 - ser('scan', 7) > 0 ? ac3 - ser('scan', 7) : NaN) w lp pt 9 ps 0.8 * psc lc rgb c_red t 'α_{c3,f} − down', \
       t u 2:(ser('rest', 14) - $4 > 0 ? ser('rest', 14) - $4 : NaN) w lp pt 13 ps 0.8 * psc lc rgb c_purple t 'up − α_{c,f}, from rest', \
       t u 2:(ser('periodic', 6) - $4 > 0 ? ser('periodic', 6) - $4 : NaN) w lp pt 11 ps 0.8 * psc lc rgb c_brown t 'up − α_{c,f}, periodic', \
       half(x) w l dt 2 lc rgb c_grey t 'r^{1/2}', twothirds(x) w l dt 3 lc rgb c_grey t 'r^{2/3}'
  unset label 2
  set ylabel '|Δz_{CoM}| / R per cycle' font ''.fnt(8)
  set key top right font ''.fnt(7) spacing 0.9
  set offsets 0, 0, graph 0.9, 0
  set title '(b) net per cycle (filled: towards +z, open: −z)' font ''.fnt(8)
  set arrow 1 from tp10, graph 0 to tp10, graph 1 nohead dt 4 lc rgb c_brown
  set arrow 2 from tp100, graph 0 to tp100, graph 1 nohead dt 4 lc rgb c_brown
  set label 1 "paper's f_{sw},\n10, 100 kPa" at tp100, graph 0.36 left offset 0.3, 0 font ''.fnt(7) tc rgb c_brown
  plot t u 2:(ser('scan', 8) > 0 ? ser('scan', 8) : NaN) w p pt 7 ps psc lc rgb c_blue t 'b = 10^{-6} R', \
       t u 2:(ser('scan', 8) < 0 ? -ser('scan', 8) : NaN) w p pt 6 ps psc lc rgb c_blue notitle, \
       t u 2:(abs(ser('scan', 8))) w l lc rgb c_blue notitle, \
       t u 2:(ser('lowbias', 8) > 0 ? ser('lowbias', 8) : NaN) w p pt 5 ps psc lc rgb c_green t 'b = 10^{-10} R', \
       t u 2:(ser('lowbias', 8) < 0 ? -ser('lowbias', 8) : NaN) w p pt 4 ps psc lc rgb c_green notitle, \
       t u 2:(ser('eps0', 8) > 0 ? ser('eps0', 8) : NaN) w lp pt 9 ps psc lc rgb c_red t 'ε = 0', \
       t u 2:(ser('eps0', 8) < 0 ? -ser('eps0', 8) : NaN) w p pt 8 ps psc lc rgb c_red notitle, \
       t u 2:(ser('rest', 8) > 0 ? ser('rest', 8) : NaN) w p pt 13 ps psc lc rgb c_purple t 'from rest', \
       t u 2:(ser('rest', 8) < 0 ? -ser('rest', 8) : NaN) w p pt 12 ps psc lc rgb c_purple notitle, \
       t u 2:(ser('periodic', 8) > 0 ? ser('periodic', 8) : NaN) w p pt 11 ps psc lc rgb c_brown t 'periodic', \
       t u 2:(ser('periodic', 8) < 0 ? -ser('periodic', 8) : NaN) w p pt 10 ps psc lc rgb c_brown notitle, \
       abs(ninst) w l dt 2 lc rgb c_black t 'released at α_{c,f}', \
       abs(nmax) w l dt 3 lc rgb c_purple t 'released at α_{max}'
  unset arrow 1; unset arrow 2; unset label 1
  unset logscale y
  set format y '%g'
  unset logscale x
  set format x '%g'
  set xtics autofreq
  set xlabel 't / T' font ''.fnt(8)
  set ylabel 'z_{CoM} / R' font ''.fnt(8)
  set key top right font ''.fnt(7)
  set offsets 0, 0, graph 0.3, 0
  set title '(c) z_{CoM} over two cycles' font ''.fnt(8)
  set xrange [0:2]
  plot for [i = 1:words(traces)] data.'/fig-rate-scan-T'.word(traces, i).'-swim.dat' u 1:4 w l lw 1.2 lc rgb word(c_blue.' '.c_green.' '.c_red, i) t 'T = '.word(traces, i)
  unset xrange
  set title sprintf('(d) periodic, T = %s: never flat', nft) font ''.fnt(8)
  set xlabel 't / T' font ''.fnt(8)
  set autoscale x
  plot data.'/fig-rate-periodic-T'.nft.'-swim.dat' u 1:4 w l lw 1.2 lc rgb c_brown t 'z_{CoM}', \
       '' u 1:5 axes x1y1 w l lw 0.8 lc rgb c_grey t 'height dz'
  unset multiplot
  unset output
}
