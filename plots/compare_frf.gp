# compare_frf.gp - design comparison: transmissibility road -> head, one panel
# per occupant (head 1 front left, 2 rear left, 3 rear right, 4 front right),
# log-log, one curve per design.
# Data: one CSV of `modal frf` per design (frequency_hz, head<k>_mag, ...).
# Variables: outfile, titletext (see common.gp) and
#   files   the CSV files, space separated ("double quotes" around a name with
#           spaces), e.g. "compare_1_frf.csv compare_2_frf.csv"
#   names   legend entries, one per file, same form (default: files)
#   heads   panels to draw, e.g. "1 2 3 4" (default) or "1 2"
#   dheads  optional, one word per file: the heads that file has, comma
#           separated ("1,2,3,4", "1,3,4"; "-" none); default: every head
#   ymin    bottom of the transmissibility axis (default 1e-4)
#   `modal plot compare a.ini b.ini -o DIR` passes them.
default_width = 1400; default_height = 1000
if (!exists("files")) { print "compare_frf.gp: set files='a.csv b.csv'"; exit status 1 }
if (!exists("datafile")) { datafile = word(files, 1) }
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
if (!exists("names")) { names = files }
if (!exists("heads")) { heads = "1 2 3 4" }
if (!exists("dheads")) { dheads = "" }
if (!exists("ymin")) { ymin = 1e-4 }

n = words(files)
np = words(heads)
rows = (np > 2) ? 2 : 1
cols = (np > 1) ? 2 : 1
array place[4] = ["front left", "rear left", "rear right", "front right"]
# design j has head a (a string "1".."4")
has(j, a) = (dheads eq "") ? 1 : (strstrt("," . word(dheads, j) . ",", "," . a . ",") > 0)

set logscale x 10
set logscale y 10
set format y "10^{%L}"
set xlabel "frequency (Hz)"
set ylabel "transmissibility |a_{head}/a_{road}| (-)"
set yrange [ymin:*]
set key top right

set multiplot layout rows, cols title titletext noenhanced font ",12"
do for [i = 1:np] {
    a = word(heads, i)
    set title sprintf("head %s (%s): road -> head %s", a, place[int(a)], a) noenhanced
    # a design without this occupant draws no curve: named at the foot
    empty = ""
    do for [j = 1:n] { if (!has(j, a)) { empty = empty . (strlen(empty) ? ", " : "") . word(names, j) } }
    unset label 1
    if (strlen(empty) > 0) {
        set label 1 sprintf("seat %s empty in %s", a, empty) at graph 0.02, graph 0.05 left font ",9" noenhanced
    }
    plot for [j = 1:n] word(files, j) \
        using (column("frequency_hz")):(has(j, a) ? column("head" . a . "_mag") : NaN) \
        with lines lt j title (has(j, a) ? word(names, j) : "")
}
unset multiplot
