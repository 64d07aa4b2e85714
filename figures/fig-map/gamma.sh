#!/usr/bin/env bash
# The thickness of a map cell: h/R from its token, and gamma_FvK = 12 (1 - nu^2) (R/h)^2 with
# nu = 1/3 (the spring network's Poisson ratio, model choice 19, docs/model-choices.md).
# Usage: gamma.sh h TOKEN | gamma.sh gamma TOKEN   (TOKEN: a decimal, or P_Q for the fraction P/Q)
# Prints the number (%.10g).
set -euo pipefail
q=${1:?usage: gamma.sh h|gamma TOKEN}; t=${2:?usage: gamma.sh h|gamma TOKEN}
awk -v q="$q" -v t="$t" 'BEGIN {
  n = split(t, p, "_")
  if (n == 1 && t ~ /^[0-9]*\.?[0-9]+$/) h = t + 0
  else if (n == 2 && p[1] ~ /^[0-9]+$/ && p[2] ~ /^[0-9]+$/ && p[2] + 0 > 0) h = p[1] / p[2]
  else { printf "gamma.sh: thickness token %s is neither a decimal nor P_Q\n", t > "/dev/stderr"; exit 1 }
  if (h <= 0) { printf "gamma.sh: h/R = %s is not positive\n", t > "/dev/stderr"; exit 1 }
  if (q == "h") printf "%.10g\n", h
  else if (q == "gamma") printf "%.10g\n", 12 * (1 - 1 / 9.0) / (h * h)
  else { printf "gamma.sh: unknown quantity %s\n", q > "/dev/stderr"; exit 1 }
}'
