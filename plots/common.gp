# common.gp - settings shared by every modal picture; loaded first by each script.
# Variables (gnuplot -e "..."): datafile (CSV to read), outfile (PNG to write),
# titletext (title line), optional width, height (pixels).
# `modal plot` passes them; run by hand as, e.g.,
#   gnuplot -e "datafile='frf.csv'; outfile='frf.png'; titletext='my car'" plots/frf.gp
if (!exists("datafile")) { print "modal plots: set datafile='...csv'"; exit status 1 }
if (!exists("outfile")) { print "modal plots: set outfile='...png'"; exit status 1 }
if (!exists("titletext")) { titletext = datafile }
if (!exists("width")) { width = default_width }
if (!exists("height")) { height = default_height }

set terminal pngcairo size width, height enhanced font "DejaVu Sans,10" linewidth 1.3 background rgb "white"
set output outfile
set datafile separator comma
set datafile columnheaders
set datafile missing NaN
set encoding utf8
set grid xtics ytics mxtics mytics lc rgb "#d8d8d8" lw 0.6, lc rgb "#eeeeee" lw 0.4
set key noenhanced opaque box lc rgb "#bbbbbb" samplen 2.5 spacing 1.1

# One colour per occupant / seat position (1..4), the same in every picture.
set linetype 1 lc rgb "#1f77b4" lw 1.6 pt 7 ps 0.7
set linetype 2 lc rgb "#d62728" lw 1.6 pt 5 ps 0.7
set linetype 3 lc rgb "#2ca02c" lw 1.6 pt 9 ps 0.8
set linetype 4 lc rgb "#9467bd" lw 1.6 pt 11 ps 0.8
set linetype 5 lc rgb "#ff7f0e" lw 1.6 pt 13 ps 0.8
set linetype 6 lc rgb "#8c564b" lw 1.6 pt 7 ps 0.7
set linetype 7 lc rgb "#e377c2" lw 1.6 pt 5 ps 0.7
set linetype 8 lc rgb "#7f7f7f" lw 1.6 pt 9 ps 0.8
set linetype 9 lc rgb "#bcbd22" lw 1.6 pt 11 ps 0.8
set linetype 10 lc rgb "#17becf" lw 1.6 pt 13 ps 0.8
set linetype 11 lc rgb "#393b79" lw 1.6 pt 7 ps 0.7
set linetype 12 lc rgb "#637939" lw 1.6 pt 5 ps 0.7
set linetype 13 lc rgb "#843c39" lw 1.6 pt 9 ps 0.8
set linetype cycle 13

# curve(x, y, opts): the plot clause "datafile using X:Y opts" for columns
# named x and y, for `eval "plot " . curve(...)`.  When `modal plot` passes
# `header` (the CSV's column names, space separated) X and Y are column
# numbers found once here: gnuplot's per-row lookup of names (and any
# expression in `using`) costs seconds on a 25 000-row run.  Without it they
# are the quoted names, which gnuplot resolves itself.
if (!exists("header")) { header = "" }
cn_pos(name) = strstrt(" " . header . " ", " " . name . " ")
cu(name) = (cn_pos(name) > 0) ? sprintf("%d", words(header[1:cn_pos(name) - 1]) + 1) : sprintf("'%s'", name)
curve(x, y, opts) = sprintf("datafile using %s:%s %s", cu(x), cu(y), opts)
