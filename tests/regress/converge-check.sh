#!/usr/bin/env bash
# The extrapolation of make converge (figures/fig-converge/extrapolate.awk) on sequences with known
# limits: f = 1 + 2 h^2 (limit 1, order 2, exact), f = 3 - 5 h + 7 h^2 (limit 3: the error estimate, the
# difference of two extrapolations, must be of the true error's size; it is an estimate, not a bound), a non-monotone sequence, a fit whose runs change with the level, a
# sequence whose orders disagree (each not converged). Last line: "converge: N passed, M failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
t=$(mktemp)
trap 'rm -f "$t"' EXIT
seq4() { awk -v k="$1" -v e="$2" 'BEGIN { n = split("40 60 80 100", L, " "); for (i = 1; i <= n; i++) { h = 1 / L[i]; printf "%s\t%d\t%.15g\t1\n", k, L[i], eval_(e, h) } }
  function eval_(e, h) { if (e == "quad") return 1 + 2 * h * h; if (e == "mixed") return 3 - 5 * h + 7 * h * h; if (e == "wild") return 1 + h * (L[i] == 80 ? -1 : 1); if (e == "kink") return 1 + (L[i] <= 60 ? 50 * h ^ 3 : 0.01 * h ^ 0.3 + 50 * h ^ 3 - 0.01 * (1 / 60) ^ 0.3) }'; }
{ seq4 quad quad; seq4 mixed mixed; seq4 wild wild; seq4 kink kink
  printf 'fit\t40\t1.2\t7\nfit\t60\t1.1\t7\nfit\t80\t1.05\t6\nfit\t100\t1.03\t7\n'; } > "$t"
res=$(awk -F'\t' -f figures/fig-converge/extrapolate.awk "$t")
v() { awk -F'\t' -v k="$1" '$1 == k {print $2}' <<< "$res"; }
np=0; nf=0
check() { if awk "BEGIN { exit !($2) }"; then np=$((np + 1)); echo "converge: ok   $1"; else nf=$((nf + 1)); echo "converge: FAIL $1 ($2)"; fi; }
check "quadratic: limit 1" "$(v quad_inf) - 1 < 1e-12 && 1 - $(v quad_inf) < 1e-12"
check "quadratic: order 2" "$(v quad_order) > 1.999 && $(v quad_order) < 2.001"
check "quadratic: converged" "$(v quad_converged) == 1"
e=$(awk -v f="$(v mixed_inf)" 'BEGIN { print (f > 3 ? f - 3 : 3 - f) }')
check "mixed orders: the error estimate has the true error's size (a factor 3)" "$(v mixed_inf_err) > $e / 3 && $(v mixed_inf_err) < 3 * $e"
check "not monotone: not converged, no limit" "$(v wild_converged) == 0 && \"$(v wild_inf)\" == \"nan\""
check "runs changing with the level: not converged" "$(v fit_converged) == 0"
check "orders of the two triples apart: not converged" "$(v kink_converged) == 0"
check "least squares, exact quadratic: limit 1, order 2, no scatter" "$(v quad_lsq_inf) - 1 < 1e-9 && 1 - $(v quad_lsq_inf) < 1e-9 && $(v quad_lsq_order) == 2 && $(v quad_lsq_sigma) < 1e-12"
check "least squares, not monotone: a limit whose error covers the true one (1)" "\"$(v wild_lsq_inf)\" != \"nan\" && ($(v wild_lsq_inf) - 1) ^ 2 <= $(v wild_lsq_inf_err) ^ 2"
check "least squares, runs changing with the level: no limit" "\"$(v fit_lsq_inf)\" == \"nan\""
# fixture: an error estimate that does not cover the truth must fail the coverage test above
check "least squares, the coverage test fails a wrong limit (fixture: limit 1.5)" "!(($(v wild_lsq_inf) - 1.5) ^ 2 <= $(v wild_lsq_inf_err) ^ 2)"
check "the values at each level are written" "$(v wild_80) == $(awk -F'\t' '$1 == "wild" && $2 == 80 {print $3}' "$t")"
echo "converge: $np passed, $nf failed"
[ "$nf" -eq 0 ]
