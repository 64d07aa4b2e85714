#!/usr/bin/env bash
# The hydrogel disk of data/published.tsv (diameter, thickness h, Young's moduli, water's viscosity
# and temperature, the swelling frequency) in the simulation's units: R = diameter / 2, k_out =
# (sqrt 3 / 2) Y h, time unit eta R / k_out, energy unit k_out R^2.
# Usage: hydrogel.sh QUANTITY [PUBLISHED]   (PUBLISHED defaults to data/published.tsv)
#   gamma                  gamma_FvK = 12 (1 - nu^2) (R/h)^2 with nu = 1/3, the Poisson ratio of the
#                          triangulated spring network (model choice 19, docs/model-choices.md)
#   gamma_nu_half          the same with nu = 1/2 (an incompressible gel)
#   gamma_R_diameter       nu = 1/3 with R the diameter (the paper's R_out = 30 um)
#   gamma_R_diameter_nu_half   nu = 1/2 with R the diameter
#   gamma_paper            the paper's own estimate (hydrogel_gamma_FvK of PUBLISHED)
#   young_kPa              the published Young's moduli Y in kPa, low then high, on one line
#   period Y               the paper's swelling period 1/f_sw in eta R / k_out at Y [kPa], one of young_kPa
#   time_unit Y            eta R / k_out [s] at Y [kPa]
#   energy_kT Y            k_out R^2 / k_BT at Y [kPa] (k_BT at the water's temperature)
# Prints the number alone (every digit that matters, %.10g), or exits 1 with a message.
set -euo pipefail
q=${1:?usage: hydrogel.sh QUANTITY [Y] [PUBLISHED]}
shift
y=
case $q in period|time_unit|energy_kT) y=${1:?hydrogel.sh $q: which Y [kPa]?}; shift ;; esac
pub=${1:-data/published.tsv}
[ -r "$pub" ] || { echo "hydrogel.sh: cannot read $pub" >&2; exit 1; }
awk -F'\t' -v q="$q" -v y="$y" -v pub="$pub" '
  !/^#/ && NF >= 2 { p[$1] = $2 }
  function need(k) { if (!(k in p) || p[k] == "") { printf "hydrogel.sh: %s has no %s\n", pub, k > "/dev/stderr"; bad = 1; exit 1 } return p[k] + 0 }
  function gam(nu, r, h) { return 12 * (1 - nu * nu) * (r / h) ^ 2 }
  END {
    if (bad) exit 1
    d = need("hydrogel_diameter"); h = need("hydrogel_thickness"); R = d / 2
    if (q == "gamma") v = gam(1 / 3, R, h)
    else if (q == "gamma_nu_half") v = gam(1 / 2, R, h)
    else if (q == "gamma_R_diameter") v = gam(1 / 3, d, h)
    else if (q == "gamma_R_diameter_nu_half") v = gam(1 / 2, d, h)
    else if (q == "gamma_paper") v = need("hydrogel_gamma_FvK")
    else if (q == "young_kPa") { printf "%g %g\n", need("hydrogel_Y3D_low") / 1e3, need("hydrogel_Y3D_high") / 1e3; exit 0 }
    else if (q == "period" || q == "time_unit" || q == "energy_kT") {
      lo = need("hydrogel_Y3D_low") / 1e3; hi = need("hydrogel_Y3D_high") / 1e3
      if (y + 0 != lo && y + 0 != hi) { printf "hydrogel.sh: Y = %s kPa is not a published modulus (%g, %g kPa)\n", y, lo, hi > "/dev/stderr"; exit 1 }
      Rm = R * 1e-6; hm = h * 1e-6; ko = sqrt(3) / 2 * y * 1e3 * hm
      u = need("water_eta") * Rm / ko
      if (q == "period") v = 1 / need("hydrogel_f_sw") / u
      else if (q == "time_unit") v = u
      else v = ko * Rm * Rm / (1.380649e-23 * need("water_T"))
    }
    else { printf "hydrogel.sh: unknown quantity %s\n", q > "/dev/stderr"; exit 1 }
    printf "%.10g\n", v
  }' "$pub"
