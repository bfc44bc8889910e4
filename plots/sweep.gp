# sweep.gp - a parameter sweep (`modal sweep`): ISO 2631-1 a_w at every seat
# and head, and the body bounce, seat and head mode frequencies, against the
# swept parameter, with the best option marked.  With two swept keys: the
# largest seat and head a_w against the first, one curve per value of the
# second.
# Data: the CSV of `modal sweep --format csv` (the varied keys first, then
#   f_bounce_hz,f_seat_hz,f_head_hz,seat1_aw..,head1_aw..,seat_aw_max,head_aw_max,...).
# Variables: datafile, outfile, titletext (see common.gp) and
#   xcol     the (first) swept key, e.g. "seat.stiffness"
#   awcols   the a_w columns to draw, e.g. "seat1_aw seat2_aw head1_aw"
#   fcols    the frequency columns (default "f_bounce_hz f_seat_hz f_head_hz")
#   ycol     the second swept key (two-key sweeps)
#   yvalues  its values in row order (two-key sweeps), e.g. "100 550 1000"
#   best_x, best_v, best_name   the best option: x, value and criterion
#            (e.g. "head_aw_max"), marked if given
#   ymax     top of the a_w axis, m/s^2 (default: autoscaled)
default_width = 1200; default_height = 900
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
if (!exists("xcol")) { print "sweep.gp: set xcol='<swept key>'"; exit status 1 }
if (!exists("awcols")) { awcols = "seat1_aw seat2_aw seat3_aw seat4_aw head1_aw head2_aw head3_aw head4_aw" }
if (!exists("fcols")) { fcols = "f_bounce_hz f_seat_hz f_head_hz" }
two = exists("ycol") && exists("yvalues")

pos(c) = int(c[5:5])
is_head(c) = (c[1:4] eq "head")
fname(c) = (c eq "f_bounce_hz") ? "body bounce" : ((c eq "f_seat_hz") ? "seat" : ((c eq "f_head_hz") ? "head" : c))
edges = "0.315 0.5 0.63 0.8 1.0 1.25 1.6 2.0 2.5"

set multiplot layout 2, 1 title titletext noenhanced font ",12"
set xlabel xcol noenhanced
set key outside right top samplen 4
set rmargin 24
set lmargin 12
set autoscale noextend
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
if (exists("ymax")) { set yrange [0:ymax] } else { ymax = 1e9 }

# ISO 2631-1 Annex C band limits as faint lines, named at the right edge
set ylabel "a_w (m/s^2)"
do for [e in edges] {
    if (e + 0 < ymax) {
        eval sprintf("set arrow from graph 0, first %s to graph 1, first %s nohead lc rgb '#bbbbbb' dt 3 lw 0.8 back", e, e)
    }
}
if (exists("best_x") && exists("best_v")) {
    set label 91 sprintf("best %s: %.4g at %s = %.6g", best_name, best_v, xcol, best_x) \
        at graph 0.98, graph 0.06 right font ",9" noenhanced front boxed
    set arrow 92 from first best_x, graph 0 to first best_x, graph 1 nohead lc rgb "#000000" dt 2 lw 1 front
}
if (!two) {
    set title "a_w per seat (solid) and head (dashed); dotted: ISO 2631-1 Annex C band limits"
    eval "plot " . curve(xcol, word(awcols, 1), "with linespoints lt " . pos(word(awcols, 1)) . \
                  " dt " . (1 + is_head(word(awcols, 1))) . sprintf(" lw %g", 1.4 + 1.6 * (pos(word(awcols, 1)) <= 2)) . " pt 7 ps 0.6 title '" . word(awcols, 1) . "'") . \
          (words(awcols) > 1 ? ", for [k = 2:words(awcols)] datafile using '" . xcol . "':(column(word(awcols, k))) with linespoints lt pos(word(awcols, k)) dt 1 + is_head(word(awcols, k)) lw 1.4 + 1.6 * (pos(word(awcols, k)) <= 2) pt 7 ps 0.6 title word(awcols, k)" : "")
} else {
    set title sprintf("largest a_w of the heads (solid) and seats (dashed), one curve per %s; dotted: ISO 2631-1 Annex C band limits", ycol) noenhanced
    ny = words(yvalues)
    set key title ycol noenhanced
    plot for [j = 1:ny] datafile every ny::(j - 1) using (column(xcol)):(column("head_aw_max")) \
            with linespoints lt j pt 7 ps 0.6 title word(yvalues, j), \
         for [j = 1:ny] datafile every ny::(j - 1) using (column(xcol)):(column("seat_aw_max")) \
            with linespoints lt j dt 2 pt 6 ps 0.6 notitle
    set key notitle
}
unset arrow
unset label
if (exists("best_x")) {
    set arrow 92 from first best_x, graph 0 to first best_x, graph 1 nohead lc rgb "#000000" dt 2 lw 1 front
}
set title "lowest body bounce, seat and head natural frequencies" . (two ? " (a line per " . ycol . ")" : "") noenhanced
set ylabel "undamped natural frequency (Hz)"
set logscale y
set yrange [*:*]
if (!two) {
    plot for [k = 1:words(fcols)] datafile using (column(xcol)):(column(word(fcols, k))) \
            with linespoints lt k + 4 pt 5 ps 0.6 title fname(word(fcols, k))
} else {
    plot for [k = 1:words(fcols)] for [j = 1:ny] datafile every ny::(j - 1) \
            using (column(xcol)):(column(word(fcols, k))) \
            with linespoints lt k + 4 pt 5 ps 0.5 lw 1 title (j == 1 ? fname(word(fcols, k)) : "")
}
unset multiplot
