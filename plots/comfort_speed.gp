# comfort_speed.gp - ISO 2631-1 weighted r.m.s. acceleration a_w at every seat
# and head against vehicle speed, with the Annex C comfort bands (overlapping,
# as the standard gives them) drawn as a staircase beside the axis.
# Data: the CSV of `modal comfort --speeds A:B:N --format csv`
#   (speed,location,aw_rms,rms,comfort: the locations repeat in the same order
#   at every speed, so location k is every nloc-th row from row k).
# Variables: datafile, outfile, titletext (see common.gp) and
#   locations  the locations in their row order, e.g. "seat1 seat2 ... head4"
#   ymax       top of the a_w axis, m/s^2 (default 2.5)
default_width = 1200; default_height = 750
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
if (!exists("locations")) { locations = "seat1 seat2 seat3 seat4 head1 head2 head3 head4" }
if (!exists("ymax")) { ymax = 2.5 }
nloc = words(locations)

array band_lo[6] = [0, 0.315, 0.5, 0.8, 1.25, 2.0]
array band_hi[6] = [0.315, 0.63, 1.0, 1.6, 2.5, 1e9]
array band_name[6] = ["not uncomfortable", "a little uncomfortable", "fairly uncomfortable", \
                      "uncomfortable", "very uncomfortable", "extremely uncomfortable"]
array band_col[6] = ["#d9f0d3", "#f0f5c0", "#fde8a8", "#fdc98a", "#f9a27c", "#ef7b7b"]

# line colour by seat position 1..4 (common.gp), solid for seats, dashed for
# heads; positions 1 and 2 drawn wider so that a symmetric twin (4 on 1, 3 on
# 2) drawn over them leaves them visible
pos(loc) = int(loc[strlen(loc):strlen(loc)])
is_head(loc) = (strlen(loc) >= 4 && loc[1:4] eq "head")

set title titletext noenhanced font ",12"
set xlabel "vehicle speed (m/s)"
set ylabel "a_w, frequency-weighted r.m.s. acceleration (m/s^2)"
set yrange [0:ymax]
set rmargin at screen 0.74
set key top left opaque samplen 4
set mxtics 2
set mytics 2

# the comfort bands: one staggered bar per band right of the axis
do for [k = 1:6] {
    lo = band_lo[k]
    hi = (band_hi[k] < ymax) ? band_hi[k] : ymax
    if (lo < ymax) {
        x0 = 0.752 + 0.012 * (k - 1)
        eval sprintf("set object %d rect from screen %g, first %g to screen %g, first %g fc rgb '%s' fs solid 1.0 border lc rgb '#999999' noclip", \
                     k, x0, lo, x0 + 0.01, hi, band_col[k])
        eval sprintf("set label %d '%s' at screen %g, first %g left font ',8'", \
                     k, band_name[k], 0.83, (lo + hi) / 2)
        eval sprintf("set arrow %d from screen 0.825, first %g to screen %g, first %g nohead lc rgb '#aaaaaa' lw 0.6", \
                     10 + k, (lo + hi) / 2, x0 + 0.01, (lo + hi) / 2)
    }
}
set label 20 "ISO 2631-1 Annex C" at screen 0.752, graph 1.03 left font ",8" tc rgb "#555555"
edges = "0.315 0.5 0.63 0.8 1.0 1.25 1.6 2.0 2.5"
do for [e in edges] {
    if (e + 0 < ymax) {
        eval sprintf("set arrow from graph 0, first %s to graph 1, first %s nohead lc rgb '#bbbbbb' dt 3 lw 0.8 back", e, e)
    }
}

plot for [k = 1:nloc] datafile every nloc::(k - 1) \
        using (column("speed")):(column("aw_rms")) \
        with linespoints lt pos(word(locations, k)) dt 1 + is_head(word(locations, k)) \
        lw 1.4 + 1.6 * (pos(word(locations, k)) <= 2) \
        pt (is_head(word(locations, k)) ? 6 : 7) title word(locations, k)
