#!/usr/bin/env bash
# fig-map's results against the map they come from, at draft size (data/draft/fig-map-results.tsv
# and data/draft/map/map.tsv, made first if missing: ~2 min):
#   1. keys: every key of the designer's list (docs/map.md) is there, a number (cusp_gamma_FvK may be nan when its
#      description gives the reason in words);
#   2. best: best_net_per_cycle, best_epsilon, best_h_over_R are the row of map.tsv with the largest
#      |net per cycle| among the rows without a flag, and no such row has a larger |net|;
#   3. reaches_published is 1 exactly when |best_net_per_cycle| >= the published net per cycle
#      (data/published.tsv: fig10_dz_com_all_cycles_abs / fig10_cycles);
#   4. independent runs: the map's cell of fig 10's disk (its own dynamic run, gamma_FvK 1066.67)
#      swims what fig-thermal's rate-only run of fig 10's scene (gamma_FvK 1066) swims, within 3 %
#      (paper_disk_map_over_thermal_rate_only).
# Each check runs first on a fixture it must fail (a smaller best, a flipped reaches_published, a
# missing key, a ratio of 1.2). The last line is the summary "map: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
d=data/draft
res=$d/fig-map-results.tsv; map=$d/map/map.tsv; pub=data/published.tsv
if [ ! -f "$res" ] || [ ! -f "$map" ]; then
  make -s QUALITY=draft "$res" > /dev/null || { echo "map-check: cannot build $res"; echo "map: 0 passed, 1 failed"; exit 1; }
fi
np=0 nf=0
pass() { np=$((np + 1)); echo "ok: $*"; }
fail() { nf=$((nf + 1)); echo "FAIL: $*"; }
num='function isnum(x) {return x ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/} '
keys="cusp_epsilon cusp_gamma_FvK band_exponent_epsilon band_width_at_paper best_net_per_cycle best_epsilon best_h_over_R best_R_c best_alpha_snap net_at_paper_disk reaches_published map_points cost_two_param_over_one_param"
# one check on a results file: prints why it fails, or nothing
judge() {  # CHECK RESULTS MAP
  local c=$1 f=$2 m=$3
  case $c in
    keys) awk -F'\t' -v keys="$keys" "$num"'
            { V[$1] = $2; D[$1] = $4 }
            END { n = split(keys, K, " ")
                  for (i = 1; i <= n; i++) { k = K[i]
                    if (!(k in V)) { print "no key " k; exit }
                    if (!isnum(V[k]) && !(k == "cusp_gamma_FvK" && V[k] == "nan" && length(D[k]) > 20)) { print k " = " V[k] " is no number"; exit } } }' "$f" ;;
    best) awk -F'\t' -v resf="$f" "$num"'
            FILENAME == resf { V[$1] = $2; next }
            /^#/ || !NF { next }
            $15 == "-" && isnum($8) { a = $8 < 0 ? -$8 : $8; if (!s || a > b) { b = a; n = $8; e = $1; h = $2; s = 1 } }
            END { if (!s) { print "no unflagged row with a net"; exit }
                  if (V["best_net_per_cycle"] + 0 != n + 0) { printf "best_net_per_cycle %s, the largest unflagged |net| of map.tsv is %s\n", V["best_net_per_cycle"], n; exit }
                  if (V["best_epsilon"] + 0 != e + 0 || V["best_h_over_R"] + 0 != h + 0) { printf "best cell (%s, %s), map.tsv says (%s, %s)\n", V["best_epsilon"], V["best_h_over_R"], e, h; exit } }' "$f" "$m" ;;
    reach) awk -F'\t' -v pubf="$pub" '
            FILENAME == pubf { P[$1] = $2; next }
            { V[$1] = $2 }
            END { p = P["fig10_dz_com_all_cycles_abs"] / P["fig10_cycles"]; b = V["best_net_per_cycle"]; b = b < 0 ? -b : b
                  want = (b >= p) ? 1 : 0
                  if (V["reaches_published"] != want "") printf "reaches_published %s, |best| %g against the published %g gives %d\n", V["reaches_published"], b, p, want }' "$pub" "$f" ;;
    indep) awk -F'\t' "$num"'$1 == "paper_disk_map_over_thermal_rate_only" { r = $2 }
            END { if (!isnum(r)) print "no paper_disk_map_over_thermal_rate_only"; else if (r < 0.97 || r > 1.03) printf "the map cell of fig 10 disk over fig-thermal rate-only net: %s, not within 3 %%\n", r }' "$f" ;;
  esac
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the fixtures, one per check
awk -F'\t' -v OFS='\t' '$1 == "best_net_per_cycle" { $2 = $2 / 2 } 1' "$res" > "$tmp/best.tsv"
awk -F'\t' -v OFS='\t' '$1 == "reaches_published" { $2 = 1 - $2 } 1' "$res" > "$tmp/reach.tsv"
awk -F'\t' '$1 != "best_R_c"' "$res" > "$tmp/keys.tsv"
awk -F'\t' -v OFS='\t' '$1 == "paper_disk_map_over_thermal_rate_only" { $2 = 1.2 } 1' "$res" > "$tmp/indep.tsv"
for c in keys best reach indep; do
  why=$(judge "$c" "$tmp/$c.tsv" "$map")
  if [ -n "$why" ]; then pass "$c: the fixture fails ($why)"; else fail "$c: the fixture $c.tsv passes"; fi
  why=$(judge "$c" "$res" "$map")
  if [ -z "$why" ]; then
    case $c in
      keys) pass "keys: every designer key of $res is there" ;;
      best) pass "best: best_net_per_cycle $(awk -F'\t' '$1 == "best_net_per_cycle" {print $2}' "$res") R is the largest unflagged |net| of $map" ;;
      reach) pass "reach: reaches_published $(awk -F'\t' '$1 == "reaches_published" {print $2}' "$res") agrees with |best| against data/published.tsv" ;;
      indep) pass "indep: the map cell of fig 10's disk over fig-thermal's rate-only net: $(awk -F'\t' '$1 == "paper_disk_map_over_thermal_rate_only" {print $2}' "$res")" ;;
    esac
  else fail "$c: $why"; fi
done
echo "map: $np passed, $nf failed"
exit $(( nf > 0 ))
