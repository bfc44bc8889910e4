# sweep_pareto.gp - the Pareto front of two criteria of a sweep (`modal sweep
# --pareto A,B`): every option as a point, the infeasible ones as grey
# crosses, the feasible dominated ones grey, the front in colour and joined,
# the best option marked.
# Data: the CSV of `modal sweep --pareto ... --format csv` (columns xcol, ycol,
#   pareto and, with constraints, feasible) and frontfile: the front's points,
#   CSV x,y sorted by x.
# Variables: datafile, outfile, titletext (see common.gp) and
#   xcol, ycol        the two criteria (the first two Pareto axes)
#   xunit, yunit      their units
#   xmaxim, ymaxim    1 where the criterion is maximized (default 0)
#   frontfile         the front
#   have_feasible     1: the CSV has a feasible column
#   best_px, best_py, best_name   the best option, marked if given
default_width = 1100; default_height = 800
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
if (!exists("xcol") || !exists("ycol") || !exists("frontfile")) { print "sweep_pareto.gp: set xcol, ycol and frontfile"; exit status 1 }
if (!exists("xunit")) { xunit = "" }
if (!exists("yunit")) { yunit = "" }
if (!exists("xmaxim")) { xmaxim = 0 }
if (!exists("ymaxim")) { ymaxim = 0 }
if (!exists("have_feasible")) { have_feasible = 0 }
goal(m) = m ? "higher is better" : "lower is better"

set title titletext . sprintf("\nPareto front of %s and %s: the options no other feasible option beats in both", xcol, ycol) noenhanced font ",11"
set xlabel sprintf("%s (%s; %s)", xcol, xunit, goal(xmaxim)) noenhanced
set ylabel sprintf("%s (%s; %s)", ycol, yunit, goal(ymaxim)) noenhanced
set key outside right top
set rmargin 30
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
feas(c) = have_feasible ? column("feasible") == c : (c == 1)
if (exists("best_px") && exists("best_py")) {
    set label 90 "" at first best_px, first best_py point pt 3 ps 3.2 lw 2.5 lc rgb "#000000" front
    set label 91 sprintf("best (%s): %s = %.4g, %s = %.4g", best_name, xcol, best_px, ycol, best_py) \
        at graph 0.98, graph 0.04 right font ",9" noenhanced front boxed
}
# a key entry for the best (drawn by label 90): an invisible point
bclause = (exists("best_px") && exists("best_py")) ? ", NaN with points pt 3 ps 3.2 lw 2.5 lc rgb '#000000' title 'best'" : ""
eval "plot datafile using (column(xcol)):(feas(0) ? column(ycol) : NaN) with points pt 2 ps 0.8 lc rgb '#c8c8c8' title 'infeasible', " . \
     "datafile using (column(xcol)):(feas(1) && column('pareto') == 0 ? column(ycol) : NaN) with points pt 7 ps 0.7 lc rgb '#8c8c8c' title 'dominated', " . \
     "frontfile using 1:2 with linespoints lt 2 lw 2.2 pt 7 ps 1.1 title 'Pareto front'" . bclause
