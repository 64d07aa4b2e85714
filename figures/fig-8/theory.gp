# Fig 8, linear theory: alpha_c,f - 1 of the framed disk with the attraction over the whole disk,
# against eps, for a pinned and a clamped rim, with the paper's formula as printed and with the
# plane-stress pre-stress. Inputs: data/<q>/fig-8-theory-{pinned,clamped}.dat (snapdisk export).
load 'figures/common.gp'
fp = data.'/fig-8-theory-pinned.dat'
fc = data.'/fig-8-theory-clamped.dat'
# column numbers of the export: 5 alpha_c, 8 epsilon, 9 theory as printed, 10 plane stress
do for [ti = 1:2] {
  cmd = term_cmd(ti, 14, 10); eval cmd
  fscale = font_scale(ti, 14); psc = point_scale(ti, 14)
  set logscale xy
  set format x '10^{%L}'
  set xlabel 'attraction depth ε, an energy per area  [k_{out} R_{out}^2 / R_{out}^2]'
  set ylabel 'α_{c,f} − 1'
  set title sprintf("Whole-disk attraction, γ_{FvK} = 10^4, σ = 0.01 R  (%s quality)", quality) font ''.fnt(9)
  set key bottom right font ''.fnt(8) spacing 1.2
  set grid lc rgb '#dddddd'
  plot fp u 8:($9-1) w l lw 1.5 lc rgb c_grey dt 2 t "2√(κ_B v''(0))/Y_{2D}, as printed", \
       fp u 8:($10-1) w l lw 1.5 lc rgb c_black t "same, pre-stress Y_{2D}(α−1)/(1−ν)", \
       fp u 8:($5-1) w p pt 7 ps 1.2*psc lc rgb c_blue t 'simulation, pinned rim (our model)', \
       fc u 8:($5-1) w p pt 6 ps 1.2*psc lc rgb c_red t 'simulation, clamped rim'
  unset output
}
