# One movie frame: the render (left) and the clock (right): the centre of mass over the cycle with
# the present instant marked, t/T_sw, alpha and, within a snap, the hydrodynamic time.
# -e variables: raw (render PNG), out (frame PNG), trace (t, z_com), kind (disk|beads9), t, alpha, zc, th
set terminal pngcairo size 1200,450 font 'DejaVu Sans,13'
set output out
set multiplot
set origin 0, 0; set size 0.6, 1
unset border; unset tics; unset key
set margins 0, 0, 0, 0
set size ratio -1
plot raw binary filetype=png with rgbimage
set size noratio
set origin 0.6, 0.0; set size 0.4, 1
set lmargin 10; set rmargin 2; set tmargin 5; set bmargin 4
set border 3; set xtics out nomirror; set ytics out nomirror
set xlabel 't / T_{sw}'; set ylabel 'z_{CoM} / R'
set format y '%g'
if (kind eq 'disk') {
  set title sprintf("t/T_{sw} = %.3f   α = %s%s", t, alpha, th eq '-' ? '' : sprintf("\nsnap: %s ηR/k_{out} into it", th))
} else {
  set title sprintf("9-bead swimmer   t/T_{sw} = %.3f", t)
}
set xrange [0:1]
plot trace using 1:2 with lines lw 2 lc rgb '#0072B2', \
     '+' using (t):(zc) every ::0::0 with points pt 7 ps 2 lc rgb '#D55E00'
unset multiplot
