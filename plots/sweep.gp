# sweep.gp - a parameter sweep (`modal sweep`): ISO 2631-1 a_w at every seat
# and head, and the body bounce, seat and head mode frequencies, against the
# swept parameter, with the best (feasible) option marked and the infeasible
# part shaded; with constraints or a criterion that is not an a_w, a panel of
# the constrained figures relative to their bounds.  With two swept keys: the
# filled map of the criterion over both keys with the constraint boundary
# (mapfile), or without it the largest seat and head a_w against the first
# key, one curve per value of the second.
# Data: the CSV of `modal sweep --format csv` (the varied keys first, then
#   f_bounce_hz,f_seat_hz,f_head_hz,seat1_aw..,head1_aw..,seat_aw_max,head_aw_max,...).
# Variables: datafile, outfile, titletext (see common.gp) and
#   xcol     the (first) swept key, e.g. "seat.stiffness"
#   awcols   the a_w columns to draw, e.g. "seat1_aw seat2_aw head1_aw"
#   awlabels their legend entries, one "quoted" word each (default the column
#            names), e.g. '"seats 1 and 4 (identical)" "seats 2 and 3 (identical)"'
#   xunit, yunit   the units of the swept keys for the axis labels (optional)
#   xlog, ylog     1: a logarithmic axis (a log: range)
#   fcols    the frequency columns (default "f_bounce_hz f_seat_hz f_head_hz")
#   ycol     the second swept key (two-key sweeps)
#   yvalues  its values in row order (two-key sweeps), e.g. "100 550 1000"
#   mapfile  two keys: "x y xlo xhi ylo yhi criterion margin" per option
#            (whitespace, no header; a blank line between the values of the
#            first key), the cell xlo..xhi, ylo..yhi; margin <= 0: feasible
#   have_boundary  1: draw the boundary margin = 0 (constraints were given)
#   best_x, best_v, best_name   the best option: x, value and criterion
#            (e.g. "head_aw_max"), marked if given; best_y with two keys
#   best_edge                   " (on the edge of ...)" when the best is on a swept bound
#   critcol, critgoal   the criterion and "lowest"/"highest"
#   shade    one key: "a b a b ..." x ranges of the infeasible options
#   conscols, consbounds   the constrained columns and their bounds
#   ymax     top of the a_w axis, m/s^2 (default: autoscaled)
default_width = 1200; default_height = 900
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
if (!exists("xcol")) { print "sweep.gp: set xcol='<swept key>'"; exit status 1 }
if (!exists("awcols")) { awcols = "seat1_aw seat2_aw seat3_aw seat4_aw head1_aw head2_aw head3_aw head4_aw" }
if (!exists("awlabels")) { awlabels = awcols }
if (!exists("xunit")) { xunit = "" }
if (!exists("yunit")) { yunit = "" }
if (!exists("xlog")) { xlog = 0 }
if (!exists("ylog")) { ylog = 0 }
axis_name(key, unit) = key . (strlen(unit) ? " (" . unit . ")" : "")
if (!exists("fcols")) { fcols = "f_bounce_hz f_seat_hz f_head_hz" }
if (!exists("critcol")) { critcol = exists("best_name") ? best_name : "head_aw_max" }
if (!exists("critgoal")) { critgoal = "lowest" }
if (!exists("conscols")) { conscols = "" }
two = exists("ycol") && exists("yvalues")
map = two && exists("mapfile")
aw_crit = strstrt(critcol, "_aw") > 0
panel_c = !two && (words(conscols) > 0 || !aw_crit)
if (!exists("shade")) { shade = "" }

pos(c) = int(c[5:5])
is_head(c) = (c[1:4] eq "head")
fname(c) = (c eq "f_bounce_hz") ? "body bounce" : ((c eq "f_seat_hz") ? "seat" : ((c eq "f_head_hz") ? "head" : c))
edges = "0.315 0.5 0.63 0.8 1.0 1.25 1.6 2.0 2.5"
feas_word = (words(shade) > 0 || words(conscols) > 0 || (exists("have_boundary") && have_boundary)) ? " feasible" : ""
best_text = exists("best_v") ? sprintf("best%s (%s %s): %.4g at %s = %.6g", feas_word, critgoal, best_name, best_v, xcol, best_x) . (exists("best_y") ? sprintf(", %s = %.6g", ycol, best_y) : "") . (exists("best_edge") ? best_edge : "") : ""

set multiplot layout (panel_c ? 3 : 2), 1 title titletext noenhanced font ",12"
set xlabel axis_name(xcol, xunit) noenhanced
if (xlog) { set logscale x }
set key outside right top samplen 4
set rmargin 34
set lmargin 12
set autoscale noextend
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05

# the infeasible x ranges, shaded in every panel of a one-key sweep
do for [k = 1:words(shade) / 2] {
    eval sprintf("set object %d rect from first %s, graph 0 to first %s, graph 1 behind fc rgb '#f6d2d2' fs solid 1.0 noborder", 100 + k, word(shade, 2 * k - 1), word(shade, 2 * k))
}
shade_note = words(shade) > 0 ? "; shaded: infeasible options" : ""

if (!map) {
    if (exists("ymax")) { set yrange [0:ymax] } else { ymax = 1e9 }
    # ISO 2631-1 Annex C band limits as faint lines, named at the right edge
    set ylabel "a_w (m/s^2)"
    do for [e in edges] {
        if (e + 0 < ymax) {
            eval sprintf("set arrow from graph 0, first %s to graph 1, first %s nohead lc rgb '#bbbbbb' dt 3 lw 0.8 back", e, e)
        }
    }
    if (exists("best_x") && exists("best_v")) {
        set label 91 best_text at graph 0.98, graph 0.06 right font ",9" noenhanced front boxed
        set arrow 92 from first best_x, graph 0 to first best_x, graph 1 nohead lc rgb "#000000" dt 2 lw 1 front
    }
}
if (exists("best_x") && exists("best_v") && aw_crit && !two) {
    set label 94 "" at first best_x, first best_v point pt 6 ps 2.6 lw 2 lc rgb "#000000" front
}
bestclause = ""
if (!two) {
    set title "a_w per seat (solid) and head (dashed); dotted: ISO 2631-1 Annex C band limits" . shade_note
    eval "plot " . curve(xcol, word(awcols, 1), "with linespoints lt " . pos(word(awcols, 1)) . \
                  " dt " . (1 + is_head(word(awcols, 1))) . sprintf(" lw %g", 1.4 + 1.6 * (pos(word(awcols, 1)) <= 2)) . " pt 7 ps 0.6 title '" . word(awlabels, 1) . "'") . \
          (words(awcols) > 1 ? ", for [k = 2:words(awcols)] datafile using '" . xcol . "':(column(word(awcols, k))) with linespoints lt pos(word(awcols, k)) dt 1 + is_head(word(awcols, k)) lw 1.4 + 1.6 * (pos(word(awcols, k)) <= 2) pt 7 ps 0.6 title word(awlabels, k)" : "") . bestclause
} else {
    if (map) {
        # the filled map of the criterion (each option's cell), the boundary
        # margin = 0 from a contour of the margin, the best option
        set title sprintf("%s over %s and %s (colour); x: infeasible options%s\n%s", critcol, xcol, ycol, (exists("have_boundary") && have_boundary) ? "; black line: the constraint boundary" : "", best_text) noenhanced
        set datafile separator whitespace
        set datafile nocolumnheaders
        if (exists("have_boundary") && have_boundary) {
            set contour base
            set cntrparam levels discrete 0
            set cntrparam linear
            unset surface
            set table $boundary
            splot mapfile using 1:2:8 with lines
            unset table
            unset contour
            set surface
        }
        set palette defined (0 "#2c7bb6", 0.5 "#ffffbf", 1 "#d7191c")
        set cblabel critcol noenhanced
        set ylabel axis_name(ycol, yunit) noenhanced
        if (ylog) { set logscale y }
        set key outside right bottom
        set autoscale fix
        set offsets 0, 0, 0, 0
        if (exists("best_x") && exists("best_y")) {
            set label 95 "" at first best_x, first best_y point pt 3 ps 3.2 lw 2.5 lc rgb "#000000" front
        }
        boundclause = (exists("have_boundary") && have_boundary) ? ", $boundary using 1:2 with lines lw 2.5 lc rgb '#000000' title 'constraint boundary'" : ""
        eval "plot mapfile using 1:2:3:4:5:6:7 with boxxyerror fs solid 1.0 noborder fc palette notitle, mapfile using 1:($8 > 0 ? $2 : 1/0) with points pt 2 ps 1 lw 1.5 lc rgb '#333333' title 'infeasible'" . boundclause
        set datafile separator comma
        set datafile columnheaders
        unset label 95
        unset colorbox
        set autoscale noextend
        set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
        set key outside right top
        set ylabel ""
        unset logscale y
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
}
unset arrow
unset label
if (exists("best_x") && !map) {
    set arrow 92 from first best_x, graph 0 to first best_x, graph 1 nohead lc rgb "#000000" dt 2 lw 1 front
}

if (panel_c) {
    # the constrained figures relative to their bounds (1: the limit), and a
    # criterion that is not an a_w relative to its best value
    set title "constrained figures / their bound (the limit is 1)" . (aw_crit ? "" : sprintf("; %s / its best value", critcol)) . shade_note noenhanced
    set ylabel "relative to the bound"
    set yrange [*:*]
    set arrow 93 from graph 0, first 1 to graph 1, first 1 nohead lc rgb "#000000" lw 1.2 front
    critclause = aw_crit ? "" : sprintf("datafile using (column(xcol)):(column(critcol) / %.10g) with linespoints lc rgb '#000000' lw 2 pt 7 ps 0.6 title '%s / best'", exists("best_v") ? best_v : 1, critcol)
    consclause = words(conscols) > 0 ? "for [k = 1:words(conscols)] datafile using (column(xcol)):(column(word(conscols, k)) / word(consbounds, k)) with linespoints lt k + 4 dt 2 pt 5 ps 0.6 title word(conscols, k) . ' / ' . word(consbounds, k)" : ""
    eval "plot " . consclause . (strlen(consclause) > 0 && strlen(critclause) > 0 ? ", " : "") . critclause
    unset arrow 93
}

set title "lowest body bounce, seat and head natural frequencies" . (two ? " (a line per " . ycol . ")" : "") noenhanced
set ylabel "undamped natural frequency (Hz)"
set logscale y
set yrange [*:*]
if (!two) {
    plot for [k = 1:words(fcols)] datafile using (column(xcol)):(column(word(fcols, k))) \
            with linespoints lt k + 4 pt 5 ps 0.6 title fname(word(fcols, k))
} else {
    ny = words(yvalues)
    plot for [k = 1:words(fcols)] for [j = 1:ny] datafile every ny::(j - 1) \
            using (column(xcol)):(column(word(fcols, k))) \
            with linespoints lt k + 4 pt 5 ps 0.5 lw 1 title (j == 1 ? fname(word(fcols, k)) : "")
}
unset multiplot
