#!/usr/bin/env bash
# The hydrogel disk at its own geometry (model choice 19, docs/model-choices.md): fig 10's disk at
# gamma_FvK = 12 (1 - nu^2) (R/h)^2 of data/published.tsv's disk, in the four readings of fig 10's disk.
# Usage: hg-results.sh DATA_DIR > fig-thermal-hg-results.tsv
#   DATA_DIR/fig-thermal-hg-kramers.h5        the Kramers-Langer run: the band and its barriers
#   DATA_DIR/fig-thermal-hg-instability.h5    released at alpha_c,f (continuation)
#   DATA_DIR/fig-thermal-hg-release-max.h5    released at alpha_max
#   DATA_DIR/fig-thermal-hg-rate-YNkPa.h5     the dynamic protocol at the paper's period for Y = N kPa,
#                                             one per published Y (hydrogel.sh young_kPa)
# Writes the results (key, value, unit, words) to stdout. gamma_FvK and the hydrogel units come from
# figures/fig-thermal/hydrogel.sh; every run must have used that gamma_FvK (its root attribute), each
# dynamic run that period; the values are the runs' own results (snapdisk results).
set -euo pipefail
d=${1:?usage: hg-results.sh DATA_DIR}
sd=./bin/snapdisk
hg="bash figures/fig-thermal/hydrogel.sh"
die() { echo "figures/fig-thermal/hg-results.sh: $*" >&2; exit 1; }
# a root attribute of a run (a scene key it used), every digit
attr() { h5dump -m %.17g -a "/$2" "$1" | awk '/\(0\)/ {v = $0; sub(/^ *\(0\): */, "", v); gsub(/"/, "", v); print v; exit}'; }
rdir=$(mktemp -d)
trap 'rm -rf "$rdir"' EXIT
# a result of a run (its results read once)
res() { local c=$rdir/$(basename "$1").res
  [ -s "$c" ] || "$sd" results "$1" > "$c" || die "snapdisk results $1 failed"
  awk -F'\t' -v k="$2" '$1 == k {print $2; f = 1} END {exit !f}' "$c" || die "$1 has no result $2"; }
# the same value to 1e-9 relative
same() { awk -v a="$1" -v b="$2" 'BEGIN {d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); exit !(d <= 1e-9 * m)}'; }

g=$($hg gamma); gh=$($hg gamma_nu_half); gd=$($hg gamma_R_diameter); gdh=$($hg gamma_R_diameter_nu_half); gp=$($hg gamma_paper)
read -r -a Y <<< "$($hg young_kPa)"
kl=$d/fig-thermal-hg-kramers.h5 inst=$d/fig-thermal-hg-instability.h5 max=$d/fig-thermal-hg-release-max.h5
runs=("$kl" "$inst" "$max")
for y in "${Y[@]}"; do runs+=("$d/fig-thermal-hg-rate-Y${y}kPa.h5"); done
for f in "${runs[@]}"; do
  [ -f "$f" ] || die "$f is missing"
  [ "$(res "$f" outcome)" = ok ] || die "$f: outcome $(res "$f" outcome)"
  ga=$(attr "$f" material.gamma_FvK)
  same "$ga" "$g" || die "$f ran at gamma_FvK = $ga, not hydrogel.sh's $g"
done
nb=$(attr "$kl" mesh.n_B)
for f in "${runs[@]}"; do [ "$(attr "$f" mesh.n_B)" = "$nb" ] || die "$f has n_B = $(attr "$f" mesh.n_B), the kramers run $nb"; done
acf=$(res "$kl" alpha_c_f); ac3=$(res "$kl" alpha_c3_f)
for f in "$inst" "$max"; do same "$(res "$f" alpha_c_f)" "$acf" || die "$f: alpha_c_f $(res "$f" alpha_c_f), the kramers run's $acf"; done
[ "$(attr "$inst" swim.release)" = instability ] || die "$inst: swim.release is not instability"
[ "$(attr "$max" swim.release)" = max ] || die "$max: swim.release is not max"

# (a value from a command substitution that failed is empty: the table is checked for one at the end)
tmp=$rdir/table
out() { printf '%s\t%s\t%s\t%s\n' "$@" >> "$tmp"; }
out hydrogel_gamma_FvK "$g" 1 "gamma_FvK = 12 (1 - nu^2) (R/h)^2 of the hydrogel disk (data/published.tsv: R = diameter / 2, h), nu = 1/3 of the spring network: the runs' gamma_FvK"
out hydrogel_gamma_FvK_nu_half "$gh" 1 "the same with nu = 1/2 (an incompressible gel)"
out hydrogel_gamma_FvK_R_diameter "$gd" 1 "nu = 1/3 with R the diameter (the paper's R_out = 30 um)"
out hydrogel_gamma_FvK_R_diameter_nu_half "$gdh" 1 "nu = 1/2 with R the diameter"
out hydrogel_gamma_FvK_paper "$gp" 1 "the paper's estimate gamma_FvK ~ 300 (data/published.tsv)"
out hg_n_B "$nb" 1 "the mesh of the hydrogel disk's runs (QUALITY's)"
out hg_alpha_max "$(printf '%.10g' "$(attr "$max" swim.alpha_max)")" 1 "alpha_max of the cycle (fig 10's)"
out hg_alpha_c_f "$acf" 1 "the hydrogel disk's flat state instability (the kramers run)"
out hg_alpha_c3_f "$ac3" 1 "the fold, where its dome ends"
out hg_band_width "$(res "$kl" band_width)" 1 "alpha_c,f - alpha_c3,f"
bf=$(res "$kl" barrier_flat_max); bd=$(res "$kl" barrier_dome_max)
out hg_barrier_flat_max "$bf" "k_out R^2" "the largest barrier out of the flat state (at the fold)"
out hg_barrier_dome_max "$bd" "k_out R^2" "the largest barrier out of the dome (at alpha_c,f)"
for y in "${Y[@]}"; do
  e=$($hg energy_kT "$y")
  out "hg_barrier_flat_max_kT_Y${y}kPa" "$(awk -v b="$bf" -v e="$e" 'BEGIN {printf "%.4g", b * e}')" "k_B T" "hg_barrier_flat_max in k_B T of the hydrogel disk, Y = $y kPa (k_out R^2 = $e k_B T)"
  out "hg_barrier_dome_max_kT_Y${y}kPa" "$(awk -v b="$bd" -v e="$e" 'BEGIN {printf "%.4g", b * e}')" "k_B T" "hg_barrier_dome_max in k_B T, Y = $y kPa"
done
out hg_net_per_cycle_instability "$(res "$inst" dz_com_per_cycle)" R "net per cycle released at alpha_c,f (continuation, two integrated cycles)"
out hg_dz_snap_instability "$(res "$inst" dz_snap)" R "shape height right after that snap up"
out hg_net_per_cycle_release_max "$(res "$max" dz_com_per_cycle)" R "net per cycle released at alpha_max"
out hg_dz_snap_release_max "$(res "$max" dz_snap)" R "shape height right after that snap up"
out hg_dz_max "$(res "$max" dz_max)" R "the largest shape height of the cycle (the dome at alpha_max)"
for y in "${Y[@]}"; do
  f=$d/fig-thermal-hg-rate-Y${y}kPa.h5 T=$($hg period "$y")
  [ "$(attr "$f" swim.integrator)" = dynamic ] || die "$f: swim.integrator is not dynamic"
  same "$(attr "$f" swim.T_sw)" "$T" || die "$f ran at T_sw = $(attr "$f" swim.T_sw), not the paper's period $T at Y = $y kPa"
  [ "$(res "$f" periodic_reached)" = 1 ] || die "$f reached no periodic cycle"
  au=$(res "$f" alpha_snap_up)
  out "hg_period_paper_Y${y}kPa" "$T" "eta R / k_out" "the paper's period 1/f_sw in the hydrogel disk's time unit, Y = $y kPa (the run's swim.T_sw)"
  out "hg_net_per_cycle_rate_only_Y${y}kPa" "$(res "$f" dz_com_per_cycle)" R "net per cycle of the dynamic protocol at that period (no noise), Y = $y kPa"
  out "hg_alpha_snap_up_rate_only_Y${y}kPa" "$au" 1 "its snap up, Y = $y kPa"
  out "hg_alpha_snap_down_rate_only_Y${y}kPa" "$(res "$f" alpha_snap_down)" 1 "its snap down, Y = $y kPa"
  out "hg_delay_fraction_rate_only_Y${y}kPa" "$(awk -v a="$au" -v c="$acf" 'BEGIN {printf "%.4g", (a - c) / (c - 1)}')" 1 "(alpha_snap_up - alpha_c,f) / (alpha_c,f - 1), Y = $y kPa"
done
awk -F'\t' 'NF != 4 || $2 == "" || $2 ~ /nan/ {print "figures/fig-thermal/hg-results.sh: no value for " $1 > "/dev/stderr"; bad = 1} END {exit bad}' "$tmp"
cat "$tmp"
