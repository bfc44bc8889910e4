# road.gp - the road input each tyre sees (the analogue of the paper's Figure 12):
# front wheels at the road's own time, rear wheels (d1+d2)/v later.
# Data: road.csv written by `modal plot step` (time_s,road1..road4, m).
# Variables: datafile, outfile, titletext (see common.gp) and, optional,
#   tmax    end of the time axis in s (default: the whole run)
#   delay   rear-wheel delay (d1+d2)/v in s, written on the picture if given
default_width = 1100; default_height = 550
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
if (exists("tmax")) { set xrange [-0.04 * tmax : tmax] }
if (exists("delay")) { if (delay > 0) { \
    set label 1 sprintf("rear wheels follow the front ones by (d_1+d_2)/v = %.3f s", delay) \
        at graph 0.98, graph 0.06 right } }

set title titletext noenhanced font ",12"
set xlabel "time (s)"
set ylabel "road height under the tyre (m)"
set key right center samplen 4
set offsets 0, 0, graph 0.08, graph 0.08
array wname[4] = ["wheel 1 (front left)", "wheel 2 (rear left)", "wheel 3 (rear right)", "wheel 4 (front right)"]
# right-side wheels dashed over the left ones: equal tracks draw one line
eval "plot " . curve("time_s", "road1", "with lines lt 1 lw 2.5 title wname[1]") . ", " \
             . curve("time_s", "road4", "with lines lt 4 dt 2 lw 1.5 title wname[4]") . ", " \
             . curve("time_s", "road2", "with lines lt 2 lw 2.5 title wname[2]") . ", " \
             . curve("time_s", "road3", "with lines lt 3 dt 2 lw 1.5 title wname[3]")
