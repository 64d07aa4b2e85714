# The paper's swelling period 1/f_sw for the hydrogel disk at Y_3D = hydrogel_Y3D_low, in the
# simulation's unit eta R / k_out (k_out = (sqrt 3 / 2) Y_3D h, R the disk's radius), from
# data/published.tsv: the formula and the format of period_paper_Y10kPa in figures/fig-rate/results.sh.
#   usage: awk -F'\t' -f figures/fig-rate/period-paper.awk data/published.tsv
!/^#/ { pv[$1] = $2 }
END {
  R = pv["hydrogel_diameter"] / 2 * 1e-6; h = pv["hydrogel_thickness"] * 1e-6; eta = pv["water_eta"]
  u = eta * R / (sqrt(3) / 2 * pv["hydrogel_Y3D_low"] * h)
  printf "%.6g\n", 1 / pv["hydrogel_f_sw"] / u
}
