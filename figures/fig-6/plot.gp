# Fig 6 (paper fig:alphaFvK): alpha_c,e - 1 against gamma_FvK, log-log, for several
# k_in/k_out (R_in/R_out = 0.5), with the plate-theory line j_{1,1}^2/gamma_FvK (the published 14.68).
# Called by the Makefile as
#   gnuplot -e "data='data/<q>'; out='figures/fig-6/<q>/fig-6.tmp'; quality='<q>'" figures/fig-6/plot.gp
# and writes out.'.pdf' and out.'.png'.
# Input columns of fig-6-critical.dat:
#   1 n_B  2 k_ratio  3 kappa_from_in  4 gamma_FvK  5 alpha_c  6 (alpha_c-1)*gamma  7 evaluations
load 'figures/common.gp'

f = data.'/fig-6-critical.dat'

# only the finest mesh present is plotted
nB = real(max_col(f, 1))
klist = distinct_col(f, 2)
nk = words(klist)
kval(i) = real(word(klist, i))
# rows of one series (finest n_B, one k_ratio, one kappa convention), sorted by gamma_FvK,
# so that the connecting lines are unbroken whatever the row order of the file
series(k, kin) = sprintf("< awk -F'\t' '!/^#/ && NF && ($1 - %g)^2 < 0.25 && ($2 - %s)^2 < 1e-18 && $3 + 0 == %d' '%s' | sort -t'\t' -g -k4", \
                         nB, k, kin, f)

# one colour and one symbol shape per k_in/k_out; filled = kappa_B from k_out, open = from k_in
kcol(i) = word(c_blue.' '.c_red.' '.c_green.' '.c_purple.' '.c_orange.' '.c_sky.' '.c_brown, (i - 1) % 7 + 1)
pt_fill(i) = word('7 5 9 11 13 15', (i - 1) % 6 + 1) + 0
pt_open(i) = pt_fill(i) - 1
ps_fill = 1.1; ps_open = 1.9     # open markers larger, so they stay visible around coinciding filled ones

# the plate-theory constant as published (the report uses the same value): (3.8317)^2 = 14.68
j11sq = real(system("awk -F'\t' '$1 == \"alpha_c_e_theory_prefactor\" {print $2}' data/published.tsv"))
theory(g) = j11sq / g
stats f using 4 nooutput
g_lo = STATS_min; g_hi = STATS_max
stats f using ($5 - 1 > 0 ? $5 - 1 : NaN) nooutput
y_lo = STATS_min; y_hi = STATS_max
y_lo = (theory(g_hi * 1.4) < y_lo) ? theory(g_hi * 1.4) : y_lo
y_hi = (theory(g_lo / 1.4) > y_hi) ? theory(g_lo / 1.4) : y_hi

ttl = sprintf("Critical swelling factor α_{c,e},  %s quality:  R_{in}/R_{out} = 0.5,  n_B = %d%s", \
              quality, nB, (words(distinct_col(f, 1)) > 1) ? ' (finest mesh)' : '')

L = 0.13; R = 0.965

do for [ti = 1:2] {
  cmd = term_cmd(ti, 15, 17.5); eval cmd
  fscale = font_scale(ti, 15)
  psc = point_scale(ti, 15); set pointsize psc
  set multiplot title ttl

  # ------------------------------------------------------------ (a) alpha_c,e - 1
  set lmargin at screen L; set rmargin at screen R
  set tmargin at screen 0.915; set bmargin at screen 0.40
  set logscale xy
  set xrange [g_lo / 1.4 : g_hi * 1.4]
  set yrange [y_lo / 1.6 : y_hi * 6]
  set xtics ('' 100, '' 200, '' 500, '' 1000, '' 2000, '' 5000, '' 10000, '' 20000, '' 50000)
  set format x ''
  unset xlabel
  set format y '10^{%L}'
  set ylabel 'α_{c,e} − 1'
  set mxtics 10; set mytics 10
  set xtics nomirror; set ytics nomirror
  set border 3
  set grid xtics ytics mxtics mytics lc rgb '#E4E4E4' lw 0.5, lc rgb '#F2F2F2' lw 0.5
  set label 20 '(a)' at screen 0.012, graph 0.97 left front font fnt(12)
  set key at graph 0.98, graph 0.98 right top vertical width -2 font ''.fnt(9) spacing 1.15
  plot \
    theory(x) w l lc rgb c_black lw 2 title sprintf('plate theory %.4g/γ_{FvK}', j11sq), \
    for [i=1:nk] series(word(klist, i), 0) u 4:($5 - 1) w lp lc rgb kcol(i) lw 0.8 pt pt_fill(i) ps ps_fill*psc \
      title sprintf('k_{in}/k_{out} = %s,  κ_B from k_{out}', word(klist, i)), \
    for [i=1:nk] series(word(klist, i), 1) u 4:($5 - 1) w lp lc rgb kcol(i) lw 0.8 dt 2 pt pt_open(i) ps ps_open*psc \
      title sprintf('k_{in}/k_{out} = %s,  κ_B from k_{in}', word(klist, i))
  unset label

  # ------------------------------------------------------------ (b) (alpha_c,e - 1) gamma
  set tmargin at screen 0.37; set bmargin at screen 0.08
  set format x '%g'
  set xtics ('100' 100, '200' 200, '500' 500, '1000' 1000, '2000' 2000, '5000' 5000, '10^4' 10000, '2·10^4' 20000, '5·10^4' 50000)
  set xlabel 'Föppl–von Kármán number γ_{FvK}'
  unset logscale y
  set format y '%g'
  set yrange [0:*]
  set ytics auto
  set mytics 2
  set ylabel '(α_{c,e} − 1) γ_{FvK}'
  set label 20 '(b)' at screen 0.012, graph 0.97 left front font fnt(12)
  set yrange [0:35]
  set key at graph 0.98, graph 0.98 right top font ''.fnt(9)
  plot \
    j11sq w l lc rgb c_black lw 2 title sprintf('plate theory j_{1,1}^2 = %.4g', j11sq), \
    for [i=1:nk] series(word(klist, i), 0) u 4:6 w lp lc rgb kcol(i) lw 0.8 pt pt_fill(i) ps ps_fill*psc notitle, \
    for [i=1:nk] series(word(klist, i), 1) u 4:6 w lp lc rgb kcol(i) lw 0.8 dt 2 pt pt_open(i) ps ps_open*psc notitle
  unset label
  unset logscale; unset grid

  unset multiplot
  unset output
}
