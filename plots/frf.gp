# frf.gp - transmissibility road -> seat and road -> head, one panel per occupant,
# log-log, with the body bounce and seat resonances marked and, optionally, the
# ISO 2631-1 Wk weighting on the right axis.
# Data: the CSV of `modal frf` (frequency_hz, <name>_mag, <name>_phase_deg ...).
# Variables: datafile, outfile, titletext (see common.gp) and, all optional,
#   occupants  panels to draw, e.g. "1 2 3 4" (default) or "1 3"
#   heads      occupants that have a head column (default: occupants)
#   mark_f     resonance frequencies to mark (Hz), space separated, e.g.
#              "0.97 1.22" (`modal plot` gives the underdamped body bounce and
#              seat modes, the first of each repeated cluster)
#   mark_name  their names, one word each, e.g. "body_bounce seat"
#   ymin       bottom of the transmissibility axis (default 1e-3)
#   wkfile     CSV with frequency_hz,wk_mag: |Wk| on the right axis
default_width = 1400; default_height = 1000
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = (i > 1) ? plotdir[1:i-1] : (i == 1 ? "/" : ".") }
load plotdir . "/common.gp"
if (!exists("occupants")) { occupants = "1 2 3 4" }
if (!exists("heads")) { heads = occupants }
if (!exists("mark_f")) { mark_f = "" }
if (!exists("mark_name")) { mark_name = "" }
if (!exists("ymin")) { ymin = 1e-3 }
has_wk = exists("wkfile") ? (strlen(wkfile) > 0) : 0

n = words(occupants)
rows = (n > 2) ? 2 : 1
cols = (n > 1) ? 2 : 1
has_head(a) = (strstrt(" " . heads . " ", " " . a . " ") > 0)

set logscale x 10
set logscale y 10
set format y "10^{%L}"
set xlabel "frequency (Hz)"
set ylabel "transmissibility |a_{out}/a_{road}| (-)"
set key top right
set yrange [ymin:*]
if (has_wk) {
    set logscale y2 10
    set y2range [0.02:2]
    set y2tics nomirror
    set ytics nomirror
    set y2label "ISO 2631-1 |W_k| (-)" tc rgb "#777777"
}

# The resonances: dashed verticals labelled at the foot of each panel.
mark(f, name, colour) = sprintf("set arrow from %g, graph 0 to %g, graph 1 nohead dt 2 lw 1.2 lc rgb '%s' front; set label '%s %.2f Hz' at %g, graph 0.03 rotate by 90 left offset 1.4,0 tc rgb '%s' front font ',9' noenhanced", f, f, colour, name, f, f, colour)
mark_colour(name) = (name eq "seat") ? "#1f77b4" : ((name eq "head") ? "#d62728" : "#444444")

set multiplot layout rows, cols title titletext noenhanced font ",12"
do for [i = 1:n] {
    a = word(occupants, i)
    unset arrow
    unset label
    do for [k = 1:words(mark_f)] {
        eval mark(real(word(mark_f, k)), word(mark_name, k), mark_colour(word(mark_name, k)))
    }
    if (has_head(a)) {
        set title sprintf("occupant %s: road -> seat %s and head %s", a, a, a) noenhanced
    } else {
        set title sprintf("seat %s (no occupant): road -> seat %s", a, a) noenhanced
    }
    if (has_head(a)) {
        if (has_wk) {
            plot datafile using (column("frequency_hz")):(column("seat" . a . "_mag")) with lines lt 1 title "seat ".a, \
                 datafile using (column("frequency_hz")):(column("head" . a . "_mag")) with lines lt 2 title "head ".a, \
                 wkfile using (column("frequency_hz")):(column("wk_mag")) axes x1y2 with lines dt 3 lw 1.2 lc rgb "#777777" title "|Wk| (right axis)"
        } else {
            plot datafile using (column("frequency_hz")):(column("seat" . a . "_mag")) with lines lt 1 title "seat ".a, \
                 datafile using (column("frequency_hz")):(column("head" . a . "_mag")) with lines lt 2 title "head ".a
        }
    } else {
        if (has_wk) {
            plot datafile using (column("frequency_hz")):(column("seat" . a . "_mag")) with lines lt 1 title "seat ".a, \
                 wkfile using (column("frequency_hz")):(column("wk_mag")) axes x1y2 with lines dt 3 lw 1.2 lc rgb "#777777" title "|Wk| (right axis)"
        } else {
            plot datafile using (column("frequency_hz")):(column("seat" . a . "_mag")) with lines lt 1 title "seat ".a
        }
    }
}
unset multiplot
