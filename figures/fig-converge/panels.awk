# The panels of fig-converge from data/QUALITY/converge.tsv and converge-results.tsv: for each quantity
# three gnuplot data blocks (two blank lines apart): its values against h = 1/level; the fitted
# f_inf + C h^p through the finest level (nan when not converged); the limit at h = 0 with its error.
# A comment line before each quantity's blocks gives its panel title.
FNR == 1 { file++ }
file == 1 && !/^#/ && NF >= 3 { if (!($1 in N)) K[++nk] = $1; N[$1]++; L[$1, N[$1]] = $2; F[$1, N[$1]] = $3 }
file == 2 { R[$1] = $2 }
END {
  for (j = 1; j <= nk; j++) {
    k = K[j]; n = N[k]; conv = R[k "_converged"] == 1
    printf "# %s: %s\n", k, conv ? sprintf("order %.2f", R[k "_order"]) : "not converged"
    for (i = 1; i <= n; i++) printf "%.8g\t%s\n", 1 / L[k, i], F[k, i]
    printf "\n\n"
    if (conv) {
      fi = R[k "_inf"]; p = R[k "_order"]; hn = 1 / L[k, n]; C = (F[k, n] - fi) / hn ^ p
      for (i = 0; i <= 50; i++) { h = i / 50 * (1 / L[k, 1]); printf "%.8g\t%.10g\n", h, fi + C * h ^ p }
    } else printf "nan\tnan\n"
    printf "\n\n"
    if (conv) printf "0\t%s\t%s\n", R[k "_inf"], R[k "_inf_err"]; else printf "nan\tnan\tnan\n"
    printf "\n\n"
  }
}
