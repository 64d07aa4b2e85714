# fig-map (make map): the designer's map of fig 10's disk over the attraction depth epsilon and the
# thickness h/R. (a) the band width alpha_c,f - alpha_c3,f against epsilon, a line per thickness (0
# where the kramers run found no band); (b) |net per cycle| of the dynamic protocol at the paper's
# period for Y = 10 kPa (the rate picks the snap point) against epsilon, filled: towards +z, open:
# towards -z, with the published net per cycle; cells with a flag (map.tsv) ringed in grey. A run that
# failed, and a band that has no reading (flag first_mode_nonaxisymmetric), have no point. Fig 10's epsilon (the scene's frame.epsilon) is the dashed vertical line.
# (c) the band's two ends as curves in the (epsilon, alpha) plane (make curves: alpha_c,f and
# alpha_c3,f continued in epsilon at fig 10's thickness, down from fig 10's epsilon and up to the map's largest), with the map's kramers cells at h/R = 0.1 as
# points; they meet at epsilon = 0. (d) the same in the (h/R, alpha - 1) plane, continued in
# gamma_FvK at fig 10's epsilon, h/R = sqrt(12 (1 - nu^2) / gamma_FvK); dashed past the mode crossing
# (curve-results.tsv mode_crossing_h_over_R, the dotted line), where another mode goes unstable first.
load 'figures/common.gp'
t = data.'/map/map.tsv'
res = data.'/map/map-results.tsv'
ce = data.'/map/curve-epsilon.txt'
ceu = data.'/map/curve-epsilon-up.txt'
cg = data.'/map/curve-gamma.txt'
cres = data.'/map/curve-results.tsv'
hmc = resnum(cres, 'mode_crossing_h_over_R')
hofg(g) = sqrt(12.0 * (1 - 1.0 / 9) / g)
# columns: 1 epsilon 2 h_over_R 3 gamma_FvK 4 alpha_max 5 alpha_c_f 6 alpha_c3_f 7 band_width
#          8 net 9 alpha_snap_up 10 delay 11 wall_kramers 12 wall_rate 13 status_kramers 14 status_rate 15 flags
hs = distinct_col(t, 2)
nh = words(hs)
sel(i) = sprintf("< awk -F'\\t' '!/^#/ && NF && $2 + 0 == %s + 0' '%s'", word(hs, i), t)
flagged = sprintf("< awk -F'\\t' '!/^#/ && NF && $15 != \"-\"' '%s'", t)
pubnet = resnum(res, 'net_published_per_cycle')
eps10 = real(system("sed -n 's/^frame = {.*epsilon = \\([^;]*\\);.*/\\1/p' figures/fig-10/scene.cfg"))
hlabel(h) = (abs(h - 1.0 / 3) < 1e-6) ? 'h/R = 1/3' : sprintf('h/R = %g', h)
col(i) = word(c_blue.' '.c_red.' '.c_green.' '.c_purple.' '.c_orange.' '.c_brown.' '.c_sky.' '.c_black, (i - 1) % 8 + 1)
ptf(i) = word('7 5 9 11 13 7 5 9', (i - 1) % 8 + 1) + 0
pto(i) = ptf(i) - 1
nB = resval(res, 'map_n_B')
do for [ti = 1:2] {
  cmd = term_cmd(ti, 17, 16); eval cmd
  fscale = font_scale(ti, 17); psc = point_scale(ti, 17)
  set multiplot layout 2,2 title sprintf("The designer's map: fig 10's disk over attraction depth and thickness (%s quality, n_B = %s)", quality, nB) font ''.fnt(10)
  set grid lc rgb '#dddddd'
  set xlabel 'ε / (10^{-7} k_{out} R^{-2})' font ''.fnt(8)
  set xrange [-0.5:*]
  set arrow 1 from eps10 / 1e-7, graph 0 to eps10 / 1e-7, graph 1 nohead dt 2 lc rgb c_grey lw 1
  set key top left font ''.fnt(7.5) samplen 2 box opaque
  set title '(a) band width α_{c,f} − α_{c3,f}' font ''.fnt(9)
  set ylabel 'band width / 10^{-3}' font ''.fnt(8)
  set format y '%g'
  set yrange [0:*]
  plot for [i = 1:nh] sel(i) u ($1 / 1e-7):($7 / 1e-3) w lp lw 1.4 pt ptf(i) ps 0.9 * psc lc rgb col(i) t hlabel(word(hs, i) + 0)
  set title "(b) |net per cycle|, snap picked by the rate\n(the period of Y = 10 kPa; colours as in (a))" font ''.fnt(9)
  set ylabel '|Δz_{CoM}| / R per cycle' font ''.fnt(8)
  set logscale y
  set format y '10^{%T}'
  set yrange [*:1]
  set key top left font ''.fnt(7.5)
  plot for [i = 1:nh] sel(i) u ($1 / 1e-7):(abs($8)) w l lw 1.4 lc rgb col(i) notitle, \
       for [i = 1:nh] sel(i) u ($1 / 1e-7):($8 > 0 ? $8 : NaN) w p pt ptf(i) ps 0.9 * psc lc rgb col(i) notitle, \
       for [i = 1:nh] sel(i) u ($1 / 1e-7):($8 < 0 ? -$8 : NaN) w p pt pto(i) ps 0.9 * psc lw 1.2 lc rgb col(i) notitle, \
       flagged u ($1 / 1e-7):(abs($8)) w p pt 6 ps 2.0 * psc lw 1.2 lc rgb c_grey t 'flagged cell (map.tsv)', \
       pubnet w l lw 1.2 dt 3 lc rgb c_black t sprintf('published %.0e R', pubnet), \
       NaN w p pt 7 ps 0.9 * psc lc rgb c_grey t 'filled: towards +z', NaN w p pt 6 ps 0.9 * psc lc rgb c_grey t 'open: towards −z'
  unset logscale y
  set title "(c) the band's ends continued in ε (h/R = 0.1)" font ''.fnt(9)
  set ylabel 'α − 1 / 10^{-3}' font ''.fnt(8)
  set format y '%g'
  set yrange [*:*]
  set key bottom right font ''.fnt(7.5)
  plot ce u ($1 / 1e-7):(($2 - 1) / 1e-3) w l lw 1.6 lc rgb c_blue t 'α_{c,f}(ε)', \
       ce u ($1 / 1e-7):(($3 - 1) / 1e-3) w l lw 1.6 lc rgb c_red t 'α_{c3,f}(ε)', \
       ceu u ($1 / 1e-7):(($2 - 1) / 1e-3) w l lw 1.6 lc rgb c_blue notitle, \
       ceu u ($1 / 1e-7):(($3 - 1) / 1e-3) w l lw 1.6 lc rgb c_red notitle, \
       sprintf("< awk -F'\\t' '!/^#/ && NF && $2 + 0 == 0.1 && $7 > 0' '%s'", t) u ($1 / 1e-7):(($5 - 1) / 1e-3) w p pt 6 ps 1.1 * psc lc rgb c_blue t 'map cells (kramers)', \
       sprintf("< awk -F'\\t' '!/^#/ && NF && $2 + 0 == 0.1 && $7 > 0' '%s'", t) u ($1 / 1e-7):(($6 - 1) / 1e-3) w p pt 6 ps 1.1 * psc lc rgb c_red notitle
  unset arrow 1
  set title "(d) the ends in γ_{FvK} (ε = ".sprintf('%g', eps10).")" font ''.fnt(9)
  set xlabel 'h/R = (12 (1 − ν^2) / γ_{FvK})^{1/2}' font ''.fnt(8)
  set ylabel 'α − 1' font ''.fnt(8)
  set logscale xy
  set format y '10^{%T}'
  set xrange [0.01:0.5]
  set key top left font ''.fnt(7.5)
  if (hmc == hmc) { set arrow 2 from hmc, graph 0 to hmc, graph 1 nohead dt 3 lc rgb c_grey lw 1 }
  plot cg u (hofg($1)):($20 > 0 ? $2 - 1 : NaN) w l lw 1.6 lc rgb c_blue t 'α_{c,f}', \
       cg u (hofg($1)):($20 > 0 ? $3 - 1 : NaN) w l lw 1.6 lc rgb c_red t 'α_{c3,f}', \
       cg u (hofg($1)):($20 < 0 ? $2 - 1 : NaN) w l lw 1.2 dt 2 lc rgb c_blue t 'past the mode crossing', \
       cg u (hofg($1)):($20 < 0 ? $3 - 1 : NaN) w l lw 1.2 dt 2 lc rgb c_red notitle, \
       sprintf("< awk -F'\\t' '!/^#/ && NF && $1 + 0 == %.10g && $7 > 0' '%s'", eps10, t) u 2:($5 - 1) w p pt 6 ps 1.1 * psc lc rgb c_blue t 'map cells (kramers)', \
       sprintf("< awk -F'\\t' '!/^#/ && NF && $1 + 0 == %.10g && $7 > 0' '%s'", eps10, t) u 2:($6 - 1) w p pt 6 ps 1.1 * psc lc rgb c_red notitle
  unset logscale xy
  unset arrow 2
  unset multiplot
  unset output
}
