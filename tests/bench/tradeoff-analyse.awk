# The error-against-cost table from the runs of tests/bench/tradeoff.sh (stdin or file argument).
# For each (observable, knob) series, ordered from coarse to fine resolution h:
#   the converged value: Richardson extrapolation v* = v3 + (v3 - v2) h3^p / (h2^p - h3^p) from the three
#   finest runs, the order p solved from (v1 - v2)/(v2 - v3) = (h1^p - h2^p)/(h2^p - h3^p) by bisection in
#   [0.25, 8], when the two differences have the same sign and a root exists ("richardson"); otherwise
#   the finest run ("finest") and p from a least-squares fit of log|v - v_finest| against log h;
#   error = |v - v*| of every run.
# Output rows: observable knob knob_value resolution value estimate error wall_s evaluations order method
BEGIN { FS = OFS = "\t" }
/^#/ || NF < 6 { next }
{
    key = $1 SUBSEP $2
    if (!(key in n)) { order_keys[++nk] = key }
    i = ++n[key]
    obs[key] = $1; knob[key] = $2
    kv[key, i] = $3; h[key, i] = $4 + 0; v[key, i] = $5 + 0; w[key, i] = $6; e[key, i] = $7
}
function ratio(p, h1, h2, h3) { return (h1 ^ p - h2 ^ p) / (h2 ^ p - h3 ^ p) }
END {
    print "# observable", "knob", "knob_value", "resolution", "value", "estimate", "error", "wall_s", "evaluations", "order", "method"
    for (q = 1; q <= nk; q++) {
        key = order_keys[q]; m = n[key]
        # sort by resolution, coarse (large h) first
        for (a = 1; a <= m; a++) idx[a] = a
        for (a = 1; a <= m; a++) for (b = a + 1; b <= m; b++)
            if (h[key, idx[b]] > h[key, idx[a]]) { t = idx[a]; idx[a] = idx[b]; idx[b] = t }
        f = idx[m]; method = "finest"; est = v[key, f]; p = ""
        if (m >= 3) {
            i1 = idx[m - 2]; i2 = idx[m - 1]; i3 = idx[m]
            d12 = v[key, i1] - v[key, i2]; d23 = v[key, i2] - v[key, i3]
            h1 = h[key, i1]; h2 = h[key, i2]; h3 = h[key, i3]
            if (d12 * d23 > 0) {
                r = d12 / d23; lo = 0.25; hi = 8
                if ((ratio(lo, h1, h2, h3) - r) * (ratio(hi, h1, h2, h3) - r) < 0) {
                    for (it = 0; it < 100; it++) {
                        mid = 0.5 * (lo + hi)
                        if ((ratio(lo, h1, h2, h3) - r) * (ratio(mid, h1, h2, h3) - r) <= 0) hi = mid; else lo = mid
                    }
                    p = 0.5 * (lo + hi)
                    est = v[key, i3] + (v[key, i3] - v[key, i2]) * h3 ^ p / (h2 ^ p - h3 ^ p)
                    method = "richardson"
                }
            }
        }
        if (p == "") { # fit log|v - v_finest| = p log h + c over the other runs
            sx = sy = sxx = sxy = 0; k = 0
            for (a = 1; a < m; a++) {
                d = v[key, idx[a]] - est; if (d < 0) d = -d
                if (d > 0 && h[key, idx[a]] > 0) { lx = log(h[key, idx[a]]); ly = log(d); sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly; k++ }
            }
            if (k >= 2 && k * sxx - sx * sx != 0) p = (k * sxy - sx * sy) / (k * sxx - sx * sx)
        }
        for (a = 1; a <= m; a++) {
            j = idx[a]; d = v[key, j] - est; if (d < 0) d = -d
            print obs[key], knob[key], kv[key, j], h[key, j], sprintf("%.10g", v[key, j]), sprintf("%.10g", est), sprintf("%.3g", d),
                  w[key, j], e[key, j], (p == "" ? "" : sprintf("%.2f", p)), method
        }
    }
}
