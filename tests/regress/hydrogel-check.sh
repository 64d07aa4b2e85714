#!/usr/bin/env bash
# The hydrogel disk's gamma_FvK (model choice 19, docs/model-choices.md): figures/fig-thermal/hydrogel.sh
# against 12 (1 - nu^2) (R/h)^2 computed here by bc from the published diameter and thickness
# (R = diameter / 2; nu = 1/3, the spring network's, and 1/2), on data/published.tsv and on the fixture
# tests/regress/hydrogel-fixtures/published.tsv (R/h = 5: the script reads the file); the comparison
# must refuse the fixture results-wrong.tsv (R taken as the diameter); and the Make rules of the
# hydrogel disk's runs take gamma_FvK from the script. Last line: "hydrogel: N passed, M failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
fx=tests/regress/hydrogel-fixtures
np=0; nf=0
ok() { np=$((np + 1)); echo "hydrogel: ok   $*"; }
bad() { nf=$((nf + 1)); echo "hydrogel: FAIL $*"; }
# the published value of NAME in FILE
pv() { awk -F'\t' -v k="$2" '$1 == k {print $2}' "$1"; }
# 12 (1 - nu^2) (R/h)^2 of FILE's disk, nu = NUM/DEN, by bc
want() { local d h; d=$(pv "$1" hydrogel_diameter); h=$(pv "$1" hydrogel_thickness)
  [ -n "$d" ] && [ -n "$h" ] && echo "scale=12; r = $d / 2; 12 * (1 - ($2)^2) * (r / $h)^2" | bc -l; }
# VALUE equal to WANT to 1e-9 relative
agree() { [ -n "$1" ] && [ -n "$2" ] && awk -v a="$1" -v b="$2" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * (b < 0 ? -b : b))}'; }
hg() { bash figures/fig-thermal/hydrogel.sh "$@" 2>&1; }

pub=data/published.tsv
g=$(hg gamma "$pub"); w=$(want "$pub" 1/3)
agree "$g" "$w" && ok "gamma_FvK of data/published.tsv's disk (nu = 1/3): $g = 12 (1 - nu^2) (R/h)^2 = $w" ||
  bad "hydrogel.sh gamma gives '$g', 12 (1 - nu^2) (R/h)^2 with nu = 1/3 is $w"
g=$(hg gamma_nu_half "$pub"); w=$(want "$pub" 1/2)
agree "$g" "$w" && ok "the same with nu = 1/2: $g = $w" || bad "hydrogel.sh gamma_nu_half gives '$g', with nu = 1/2 it is $w"
g=$(hg gamma "$fx/published.tsv"); gh=$(hg gamma_nu_half "$fx/published.tsv"); w=$(want "$fx/published.tsv" 1/3); wh=$(want "$fx/published.tsv" 1/2)
agree "$g" "$w" && agree "$gh" "$wh" && ok "on the fixture's disk (R/h = 5): $g and $gh = $w and $wh" ||
  bad "on the fixture's disk hydrogel.sh gives '$g' and '$gh', 12 (1 - nu^2) (R/h)^2 is $w and $wh"
r=$(pv "$fx/results-wrong.tsv" hydrogel_gamma_FvK)
agree "$r" "$(want "$pub" 1/3)" && bad "the fixture's hydrogel_gamma_FvK = $r (R taken as the diameter) passed the comparison" ||
  ok "the fixture's hydrogel_gamma_FvK = $r (R taken as the diameter) is refused"
# every command of the hydrogel disk's runs sets gamma_FvK from hydrogel.sh (make -n of each run)
n=0 m=0
for t in kramers instability release-max rate-Y10kPa; do
  c=$(make -n -B QUALITY=draft "data/draft/fig-thermal-hg-$t.h5" 2>/dev/null | grep 'snapdisk run')
  n=$((n + 1))
  grep -q 'g=$(bash figures/fig-thermal/hydrogel.sh gamma)' <<< "$c" && grep -q -- '--set material.gamma_FvK=$g' <<< "$c" && m=$((m + 1))
done
[ "$m" -eq "$n" ] && ok "the $n hydrogel disk runs' commands set material.gamma_FvK from figures/fig-thermal/hydrogel.sh" ||
  bad "$((n - m)) of the $n hydrogel disk runs' commands do not take gamma_FvK from figures/fig-thermal/hydrogel.sh"
echo "hydrogel: $np passed, $nf failed"
[ "$nf" -eq 0 ]
