# energy.gp - kinetic energy shares of the body, seat and head modes: one
# stacked bar per mode, one segment per DOF group (colours from groups.gp).
# Data: energy.csv written by `modal plot modes`: mode,label,e_<group>... (the
# rows of `modal modes --energy` whose dominant group is body_bounce, pitch,
# roll, seat or head; the values are copied, not recomputed).
# Variables: datafile, outfile, titletext (see common.gp) and, optional,
#   groups   the groups with an e_<group> column (default: all of groups.gp)
default_width = 1300; default_height = 800
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
load plotdir . "/groups.gp"
if (!exists("groups")) { groups = allgroups }

set title titletext noenhanced font ",12"
set style data histograms
set style histogram rowstacked
set style fill solid 0.9 border lc rgb "#ffffff"
set boxwidth 0.75
set yrange [0:1.0001]
set ytics 0.1
set xtics rotate by -35 left scale 0 font ",9" noenhanced
set key outside right top title "DOF group" noenhanced reverse Left
set grid noxtics ytics
set rmargin 22
set bmargin 9
# the y format prints 100 x the share: the shares are fractions
set format y "%g"
set ylabel "share of the mode's kinetic energy (-)"
plot for [i = 1:words(groups)] datafile using (column("e_" . word(groups, i))):xtic(strcol("label")) \
        lc rgb gc(word(groups, i)) title word(groups, i)
