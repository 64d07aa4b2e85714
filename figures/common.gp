# figures/common.gp -- shared settings for the snapdisk gnuplot scripts.
# Loaded from the repo root by figures/fig-N/plot.gp:  load 'figures/common.gp'
# Expects (with defaults for interactive use) the -e variables
#   data    = 'data/<quality>'       input directory
#   out     = 'figures/fig-N/...tmp' output stem; '.pdf' and '.png' are appended
#   quality = 'draft' | 'paper'

if (!exists("data"))    data    = 'data/draft'
if (!exists("quality")) quality = 'draft'
if (!exists("out"))     out     = '/tmp/snapdisk-plot'

# ---------------------------------------------------------------- terminals
# Both outputs are drawn by the same plot code:
#   do for [ti = 1:2] { cmd = term_cmd(ti, w_cm, h_cm); eval cmd; ... }
# Font sizes are the sizes printed in the report: the PDF is w_cm x h_cm, and the report includes it
# scaled to the width print_frac gives (below); every font, the terminal's 10 pt and each fnt(N),
# is enlarged by the inverse of that scale, so that a font of N pt prints at N pt.
# (pdfcairo draws a font of N at N * fontscale * 4/3 pt: fontscale 0.75 draws it at N pt.)
# The PNG is 1600 px wide, same aspect, with fonts and line widths scaled so that it reads like the PDF.
font_name = 'DejaVu Sans'
pdf_font_pt = 10
png_width_px = 1600

# The width at which the report prints each figure, as paper/sections include it: the fraction of
# the text width (17 cm) of \ourfig[F\linewidth] (0.9 when bare), and the height it may take at most,
# as a fraction of the text height (25.7 cm): \ourfig 0.85, \ourfigtall 0.955. A figure not named
# prints at its own width. tests/paper-check.sh measures the fonts as the report prints them.
text_w_cm = 17.0; text_h_cm = 25.7
print_frac = 'fig-1 0.9 0.85  fig-2 0.62 0.85  fig-3 0.5 0.85  fig-4 0.95 0.85  fig-5 0.9 0.85 ' . \
             'fig-6 0.9 0.85  fig-7 0.95 0.85  fig-8 0.9 0.955  fig-8-theory 0.7 1  fig-8-eps 0.7 1 ' . \
             'fig-9 0.6 0.85  fig-10 0.9 0.85  fig-11 1 0.85  fig-12 1 0.85  fig-13 0.75 0.85 ' . \
             'fig-14 0.9 0.85  fig-release 0.9 0.85  fig-rate 1 0.85  fig-thermal 1 0.85 ' . \
             'fig-converge 0.9 0.85  tradeoff 0.85 1'
fig_name = system(sprintf("basename '%s' .tmp", out))
fig_idx = 0
do for [k = 1:words(print_frac):3] { if (word(print_frac, k) eq fig_name) { fig_idx = k } }
# print_scale(w_cm, h_cm): printed size over drawn size (1 for a figure print_frac does not name)
print_scale(w_cm, h_cm) = (fig_idx == 0) ? 1.0 : \
  min2(real(word(print_frac, fig_idx + 1)) * text_w_cm / w_cm, real(word(print_frac, fig_idx + 2)) * text_h_cm / h_cm)
min2(a, b) = (a < b) ? a : b
print_fonts = 1.0
# term_cmd(i, w_cm, h_cm): the 'set terminal ...; set output ...' line for
# output i (1 = pdf, 2 = png).  Use as:  cmd = term_cmd(ti, 17, 20); eval cmd
png_scale(w_cm) = png_width_px / (w_cm / 2.54 * 72.0)
term_cmd(i, w_cm, h_cm) = (print_fonts = 1.0 / print_scale(w_cm, h_cm), (i == 1) ? \
  sprintf("set terminal pdfcairo enhanced color size %gcm,%gcm font '%s,%g' fontscale 0.75 linewidth 1.5 rounded; set output '%s.pdf'", \
          w_cm, h_cm, font_name, pdf_font_pt * print_fonts, out) : \
  sprintf("set terminal pngcairo enhanced color size %d,%d font '%s,%g' linewidth %g rounded; set output '%s.png'", \
          png_width_px, int(png_width_px * h_cm / w_cm + 0.5), font_name, \
          pdf_font_pt * print_fonts * png_scale(w_cm) * 0.75, 1.5 * png_scale(w_cm) * 0.75, out))
# (cairo's PNG renders 1 pt = 1/96 inch -> factor 0.75 against 72 pt/inch)
# font scale of output i for a figure w_cm wide (after its term_cmd): explicit label/key fonts must
# be scaled likewise, e.g.  fscale = font_scale(ti, 17);  ... font fnt(9)
font_scale(i, w_cm) = print_fonts * ((i == 1) ? 1.0 : png_scale(w_cm) * 0.75)
# likewise for point sizes (cairo draws points at a fixed size in device units):
#   psc = point_scale(ti, 17); set pointsize psc; ... ps 1.5*psc
point_scale(i, w_cm) = (i == 1) ? 1.0 : png_scale(w_cm) * 0.75
fscale = 1.0
psc = 1.0
fnt(pt) = sprintf(',%g', pt * fscale)
# (after 'set key ... font' gnuplot wants a string expression that does not start
#  with a function call: write  font ''.fnt(9))

# ---------------------------------------------------------------- colours
# Okabe-Ito colour-blind safe palette
c_black  = '#000000'
c_orange = '#E69F00'
c_sky    = '#56B4E9'
c_green  = '#009E73'
c_yellow = '#F0E442'
c_blue   = '#0072B2'
c_red    = '#D55E00'
c_purple = '#CC79A7'
c_grey   = '#777777'
c_brown  = '#8C564B'
# background bands (fig:energyplot): white = flat, cyan = curved, red = pseudo-hysteresis
c_band_curved = '#C9F1F4'
c_band_hyst   = '#F6C3C3'

# line styles 1..8 (data series)
set style line 1 lc rgb c_black  lw 0.8 pt 7
set style line 2 lc rgb c_red    lw 0.8 pt 5
set style line 3 lc rgb c_green  lw 0.8 pt 9
set style line 4 lc rgb c_purple lw 0.8 pt 11
set style line 5 lc rgb c_brown  lw 0.8 pt 13
set style line 6 lc rgb c_blue   lw 0.8 pt 7
set style line 7 lc rgb c_orange lw 0.8 pt 7
set style line 8 lc rgb c_sky    lw 0.8 pt 7
# markers for sweep direction (paper: crosses = increasing alpha, circles = decreasing)
pt_up   = 2     # cross
pt_down = 6     # open circle

# ---------------------------------------------------------------- defaults
set encoding utf8
set tics out nomirror scale 0.6
set border 3 lw 1.0
set grid noxtics noytics
set key opaque box lc rgb '#BBBBBB' samplen 1.5 spacing 1.1
set datafile separator tab
set datafile commentschars '#'
set datafile missing 'nan'

# ---------------------------------------------------------------- helpers
# resval(file, name): the value column of the line 'name<TAB>value<TAB>...'
# of a results .tsv file, as a string; "" when the name (or file) is missing.
resval(file, name) = system(sprintf("awk -F'\\t' '$1 == \"%s\" { print $2; exit }' '%s' 2>/dev/null", name, file))
# has(s): true if resval() found something
has(s) = strlen(s) > 0
# numeric value, NaN if missing
resnum(file, name) = (has(resval(file, name)) ? real(resval(file, name)) : NaN)
# column(c) of a data file, distinct values, as a space separated word list
distinct_col(file, c) = system(sprintf("awk -F'\\t' '!/^#/ && NF { if (!($%d in s)) { s[$%d] = 1; printf \"%%s \", $%d } }' '%s' 2>/dev/null", c, c, c, file))
# maximum of column c of a data file ("" if none)
max_col(file, c) = system(sprintf("awk -F'\\t' '!/^#/ && NF { if (n == 0 || $%d + 0 > m) m = $%d + 0; n++ } END { if (n) print m }' '%s' 2>/dev/null", c, c, file))
file_exists(f) = int(system(sprintf("test -r '%s' && echo 1 || echo 0", f)))

# Continuation output (group `continuation` of sweep.method = "continuation") as gnuplot blocks:
# a blank line wherever the branch (column brcol) changes, and wherever the stability (column stcol)
# changes, the last point before the change repeated after it so the solid (stable) and dashed
# (unstable) pieces join. A last column is appended: the stability of the block the row belongs to.
branch_blocks(file, brcol, stcol) = sprintf("< awk -F'\\t' -v B=%d -v S=%d '!/^#/ && NF { b = $B; s = $S; if (n && b != pb) print \"\"; else if (n && s != ps) { print \"\"; print prev \"\\t\" s } print $0 \"\\t\" s; pb = b; ps = s; prev = $0; n = 1 }' '%s'", brcol, stcol, file)
