#!/bin/sh
# CLI tests of `modal plot` and of the gnuplot scripts in plots/: every script
# renders from a small fixture CSV; the command draws from fixtures (--data) and
# from the paper's vehicle; PNGs are checked by tests/cli/png_check.py (signature,
# IHDR size, not blank); gnuplot errors are shown with exit 1, a missing
# gnuplot gives exit 2 and the install hint.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
PLOTS=$ROOT/plots
export MODAL_PLOTS="$PLOTS"
unset DISPLAY
# Debian's python3 if there (a pyenv shim costs 0.4 s a call), else any python3:
# png_check.py needs only the standard library.
PY=python3; [ -x /usr/bin/python3 ] && PY=/usr/bin/python3
PNGCHECK="$PY $ROOT/tests/cli/png_check.py"

# png_ok NAME FILE W H [FILE W H ...]: queued, checked in one run by png_report
: >"$T/png.todo"
png_ok() {
  name=$1; shift
  while [ $# -ge 3 ]; do echo "$name $1 $2 $3" >>"$T/png.todo"; shift 3; done
}
png_report() {
  # shellcheck disable=SC2046
  $PNGCHECK $(awk '{ print $2, $3, $4 }' "$T/png.todo") >"$T/png.out" 2>&1
  awk 'NR == FNR { if ($1 == "ok") good[$2] = 1; else bad[$2] = $0; next }
       { if (!($1 in seen)) { order[++n] = $1; seen[$1] = 1 }
         if (!($2 in good)) why[$1] = ($2 in bad) ? bad[$2] : "not checked: " $2 }
       END { for (i = 1; i <= n; i++) { k = order[i]
               if (k in why) print "not ok " k ": " why[k]; else print "ok " k } }' \
      "$T/png.out" "$T/png.todo"
}

# gp NAME SCRIPT PNG W H VARS : run one script by hand, as the README shows
gp() {
  name=$1; script=$2; png=$3; w=$4; h=$5; vars=$6
  if gnuplot -d -e "$vars; outfile='$png'" "$PLOTS/$script" >"$T/gp.err" 2>&1; then
    png_ok "$name" "$png" "$w" "$h"
  else
    notok "$name" "gnuplot failed: $(head -c 300 "$T/gp.err")"
  fi
}

# ---- every script from a fixture, run directly with gnuplot
mkdir -p "$T/gp"
gp script_frf frf.gp "$T/gp/frf.png" 1400 1000 \
  "datafile='$FIX/plot_frf.csv'; titletext='fixture'; mark_f='1.05 4.2'; mark_name='body_bounce seat'; wkfile='$FIX/plot_wk.csv'"
gp script_modes modes.gp "$T/gp/modes.png" 1300 900 \
  "datafile='$FIX/plot_modes.csv'; titletext='fixture'; groups='front_wheel_hop rear_wheel_hop body_bounce pitch roll seat pelvis abdomen diaphragm thorax torso back head'; labelled='1 2'"
gp script_energy energy.gp "$T/gp/energy.png" 1300 800 "datafile='$FIX/plot_energy.csv'"
gp script_step step.gp "$T/gp/step.png" 1800 1150 "datafile='$FIX/plot_step.csv'; titletext='fixture'"
gp script_step_header step.gp "$T/gp/step2.png" 1800 1150 \
  "datafile='$FIX/plot_step.csv'; header='$(head -1 "$FIX/plot_step.csv" | tr , ' ')'; seats='1 2'; heads='2'; tmax=2"
gp script_road road.gp "$T/gp/road.png" 1100 550 "datafile='$FIX/plot_road.csv'; delay=0.218; tmax=1"
gp script_comfort comfort.gp "$T/gp/comfort.png" 1200 800 "datafile='$FIX/plot_comfort.csv'; titletext='fixture'"
gp script_comfort_speed comfort_speed.gp "$T/gp/comfort_speed.png" 1200 750 \
  "datafile='$FIX/plot_comfort_speed.csv'; locations='seat1 seat2 seat3 seat4 head1 head2 head3 head4'; ymax=1"
gp script_sweep sweep.gp "$T/gp/sweep.png" 1200 900 \
  "datafile='$FIX/plot_sweep.csv'; xcol='seat.stiffness'; best_x=10000; best_v=0.5; best_name='head_aw_max'"
gp script_sweep_two_keys sweep.gp "$T/gp/sweep2.png" 1200 900 \
  "datafile='$FIX/plot_sweep2.csv'; xcol='seat.stiffness'; ycol='seat.damping'; yvalues='100 500'"
# the choice: infeasible spans and constraint panel, the map with its boundary, the front
gp script_sweep_shade sweep.gp "$T/gp/sweep_shade.png" 1200 900 \
  "datafile='$FIX/plot_sweep.csv'; xcol='seat.stiffness'; best_x=20000; best_v=0.6; best_name='head_aw_max'; shade='8000 12000'; conscols='head_aw_max'; consbounds='0.7'"
gp script_sweep_map sweep.gp "$T/gp/sweep_map.png" 1200 900 \
  "datafile='$FIX/sweep_choice.csv'; xcol='seat.stiffness'; ycol='seat.damping'; yvalues='300 900'; mapfile='$FIX/plot_sweep_map.dat'; have_boundary=1; best_x=12400; best_y=900; best_v=0.46; best_name='head_aw_max'"
gp script_sweep_pareto sweep_pareto.gp "$T/gp/sweep_pareto.png" 1100 800 \
  "datafile='$FIX/sweep_choice.csv'; frontfile='$FIX/plot_sweep_front.csv'; xcol='head_aw_max'; ycol='seat_travel_rms_max'; have_feasible=1; best_px=0.46; best_py=0.0087; best_name='head_aw_max'"
gp script_frf_merged frf.gp "$T/gp/frf_merged.png" 1400 1000 \
  "datafile='$FIX/plot_frf.csv'; front='1'; rear='2'; front_titles='\"front row: occupants 1 and 4 (identical)\"'; front_seats='\"seats 1 and 4 (identical)\"'; front_heads='\"heads 1 and 4 (identical)\"'; ymin=1e-9; ymax=10"
gp script_comfort_speed_merged comfort_speed.gp "$T/gp/comfort_speed2.png" 1200 750 \
  "datafile='$FIX/plot_comfort_speed.csv'; locations='seat1 seat2 seat3 seat4 head1 head2 head3 head4'; draw='1 2 5 6'; labels='\"seats 1 and 4 (identical)\" seat2 head1 head2'; ymax=1"
# the compare scripts: two "designs" from the fixtures, one with a head missing
gp script_compare_frf compare_frf.gp "$T/gp/compare_frf.png" 1400 1000 \
  "files='$FIX/plot_frf.csv $FIX/plot_frf.csv'; names='a.ini b.ini'; heads='1 2'; dheads='1,2 1'; titletext='fixture'"
gp script_compare_comfort compare_comfort.gp "$T/gp/compare_comfort.png" 1400 800 \
  "files='$FIX/plot_comfort.csv $FIX/plot_comfort.csv'; names='a.ini b.ini'; ymax=1; titletext='fixture'"
gp script_size_override comfort.gp "$T/gp/small.png" 640 400 "datafile='$FIX/plot_comfort.csv'; width=640; height=400"

# the checker itself rejects a blank picture and a wrong size
gnuplot -d -e "set terminal pngcairo size 200,100; set output '$T/gp/blank.png'; unset border; unset tics; unset key; set xrange [0:1]; set yrange [0:1]; plot -1 notitle" 2>/dev/null
if $PNGCHECK "$T/gp/blank.png" 200 100 >/dev/null; then notok png_check_blank "blank picture accepted"; else ok png_check_blank; fi
if $PNGCHECK "$T/gp/road.png" 1100 551 >/dev/null; then notok png_check_size "wrong size accepted"; else ok png_check_size; fi
printf 'not a png' >"$T/gp/fake.png"
if $PNGCHECK "$T/gp/fake.png" 1 1 >/dev/null; then notok png_check_signature "non-PNG accepted"; else ok png_check_signature; fi

# ---- the command on fixtures (--data)
O=$T/data
if check_ok plot_data_comfort plot comfort --data "$FIX/plot_comfort.csv" -o "$O"; then
  png_ok plot_data_comfort_png "$O/comfort.png" 1200 800
  grep -qx "$O/comfort.png" "$T/out" && ok plot_lists_files || notok plot_lists_files "stdout: $(cat "$T/out")"
fi
check_ok plot_data_sweep plot sweep --data "$FIX/plot_sweep.csv" -o "$O" && png_ok plot_data_sweep_png "$O/sweep.png" 1200 900

# ---- the paper's vehicle: every kind in one run (the step run shortened)
A=$T/all
if check_ok plot_paper_all plot all "$DATA/params.ini" --duration 1 --road B --speed 15 --speeds 10:20:3 \
     --vary seat.stiffness=10000:30000:5 -o "$A"; then
  png_ok plot_paper_all_png "$A/frf.png" 1400 1000 "$A/modes.png" 1300 900 "$A/energy.png" 1300 800 \
    "$A/comfort.png" 1200 800 "$A/comfort_speed.png" 1200 750 "$A/step.png" 1800 1150 \
    "$A/road.png" 1100 550 "$A/sweep.png" 1200 900
  csv_head "$A/wk.csv" | grep -qx 'frequency_hz,wk_mag' && [ "$(csv_units "$A/wk.csv")" = "# units: frequency_hz=Hz, wk_mag=1" ] &&
    ok plot_paper_wk_csv || notok plot_paper_wk_csv "$(head -2 "$A/wk.csv")"
  # the options reached the commands: road B at 15 m/s
  m=$("$MODAL" comfort "$DATA/params.ini" --road B --speed 15 --format csv | grep -v '^#' | sed -n 2p)
  [ "$(csv_data "$A/comfort.csv" | sed -n 2p)" = "$m" ] && ok plot_paper_options_passed || notok plot_paper_options_passed "$(csv_data "$A/comfort.csv" | sed -n 2p) vs $m"
  n=$(grep -c . "$T/out")
  [ "$n" -eq 17 ] && ok plot_paper_all_listed || notok plot_paper_all_listed "$n files listed: $(tr '\n' ' ' <"$T/out")"
  # the commands' reports (the sweep's best option, a run's summary) stay out of stderr
  [ -s "$T/err" ] && notok plot_paper_all_quiet "stderr: $(head -c 300 "$T/err")" || ok plot_paper_all_quiet
fi
check_ok plot_paper_run_bump plot step "$DATA/params.ini" --run-road bump:height=0.05,length=2,time=0.5 --duration 1 -o "$A/bump" &&
  png_ok plot_paper_run_bump_png "$A/bump/step.png" 1800 1150 "$A/bump/road.png" 1100 550
check_ok plot_paper_sweep_two_keys plot sweep "$DATA/params.ini" --vary seat.stiffness=10000:30000:3 --vary seat.damping=100:500:2 -o "$A/two" &&
  png_ok plot_paper_sweep_two_keys_png "$A/two/sweep.png" 1200 900
# the parameters from standard input: the commands it runs read a copy, removed after
mkdir -p "$T/tmpdir"
if TMPDIR="$T/tmpdir" "$MODAL" plot comfort - --speeds 10:20:2 -o "$A/stdin" <"$DATA/params.ini" >"$T/out" 2>"$T/err"; then
  png_ok plot_stdin_png "$A/stdin/comfort.png" 1200 800
  "$MODAL" comfort "$DATA/params.ini" --format csv | cmp -s - "$A/stdin/comfort.csv" \
    && ok plot_stdin_same_numbers || notok plot_stdin_same_numbers "$(sed -n 2p "$A/stdin/comfort.csv")"
  [ -z "$(ls "$T/tmpdir")" ] && ok plot_stdin_copy_removed || notok plot_stdin_copy_removed "$(ls "$T/tmpdir")"
else
  notok plot_stdin "$(head -c 300 "$T/err")"
fi
# constraints and a Pareto front: the shaded sweep, the front, the map with its boundary
if check_ok plot_paper_sweep_choice plot sweep "$DATA/params.ini" --vary seat.stiffness=5000:45000:9 \
     --subject-to 'seat_travel_rms_max<=0.012' --pareto head_aw_max,seat_travel_rms_max -o "$A/choice"; then
  png_ok plot_paper_sweep_choice_png "$A/choice/sweep.png" 1200 900 "$A/choice/sweep_pareto.png" 1100 800
  grep -qx "$A/choice/sweep_front.csv" "$T/out" && grep -q ',feasible,pareto$' "$A/choice/sweep.csv" &&
    [ "$(csv_rows "$A/choice/sweep_front.csv")" -eq "$(csv_data "$A/choice/sweep.csv" | awk -F, 'NR > 1 && $NF == 1' | wc -l)" ] \
    && ok plot_paper_sweep_choice_front || notok plot_paper_sweep_choice_front "$(cat "$T/out")"
fi
check_ok plot_paper_sweep_map plot sweep "$DATA/params.ini" --vary seat.stiffness=8000:30000:4 --vary seat.damping=300:900:3 \
     --subject-to 'seat_travel_rms_max<=0.012' -o "$A/map" &&
  png_ok plot_paper_sweep_map_png "$A/map/sweep.png" 1200 900 &&
  { [ "$(grep -c . "$A/map/sweep_map.dat")" -eq 12 ] && ok plot_paper_sweep_map_data || notok plot_paper_sweep_map_data "$(head -3 "$A/map/sweep_map.dat")"; }
check_fails plot_sweep_bad_constraint 2 "expected CRIT<=VALUE or CRIT>=VALUE" \
  plot sweep "$DATA/params.ini" --subject-to 'seat_travel_rms_max<0.01' -o "$T/x"
check_ok plot_empty_seat plot frf "$DATA/params.ini" --set seat.2.occupied=false -o "$A/empty" &&
  png_ok plot_empty_seat_png "$A/empty/frf.png" 1400 1000
# frf in dB with the unwrapped phase: the commands' options reach modal frf
if check_ok plot_frf_db_phase plot frf "$DATA/params.ini" --db --phase -o "$A/db"; then
  png_ok plot_frf_db_phase_png "$A/db/frf.png" 1400 1000
  csv_head "$A/db/frf.csv" | grep -q '^frequency_hz,seat1_mag_db,seat1_phase_deg,' && ok plot_frf_db_columns ||
    notok plot_frf_db_columns "$(csv_head "$A/db/frf.csv" | cut -c1-120)"
fi
# the step run zoomed to where the motion happens, the whole run beside it
if check_ok plot_step_zoom plot step "$DATA/params.ini" --duration 10 -o "$A/zoom"; then
  png_ok plot_step_zoom_png "$A/zoom/step.png" 1800 1150 "$A/zoom/step_full.png" 1800 1150
  grep -qx "$A/zoom/step_full.png" "$T/out" && ok plot_step_full_listed || notok plot_step_full_listed "$(cat "$T/out")"
fi

# ---- design comparison: the paper's car against a softer seat, options passed to both
"$MODAL" defaults --set seat.stiffness=9000 --set seat.damping=400 -o "$T/soft.ini" 2>/dev/null
C=$T/cmp
if check_ok plot_compare plot compare "$DATA/params.ini" "$T/soft.ini" --road B --speed 15 \
     --set seat.3.damping=300 -o "$C"; then
  png_ok plot_compare_png "$C/compare_frf.png" 1400 1000 "$C/compare_comfort.png" 1400 800
  n=$(grep -c . "$T/out")
  [ "$n" -eq 6 ] && ok plot_compare_listed || notok plot_compare_listed "$n files listed: $(tr '\n' ' ' <"$T/out")"
  csv_head "$C/compare_1_frf.csv" | grep -q '^frequency_hz,.*head1_mag' && ok plot_compare_frf_csv ||
    notok plot_compare_frf_csv "$(head -c 200 "$C/compare_1_frf.csv")"
  "$MODAL" comfort "$T/soft.ini" --road B --speed 15 --set seat.3.damping=300 --format csv >"$T/soft_comfort.csv"
  if cmp -s "$T/soft_comfort.csv" "$C/compare_2_comfort.csv"; then ok plot_compare_options_passed
  else notok plot_compare_options_passed "$(sed -n 2p "$C/compare_2_comfort.csv") vs $(sed -n 2p "$T/soft_comfort.csv")"; fi
fi
# a design without a rear-left occupant: its head is left out, not an error
"$MODAL" defaults --set seat.2.occupied=false -o "$T/empty2.ini" 2>/dev/null
check_ok plot_compare_empty_seat plot compare "$DATA/params.ini" "$T/soft.ini" "$T/empty2.ini" -o "$C/empty" &&
  png_ok plot_compare_empty_seat_png "$C/empty/compare_frf.png" 1400 1000 "$C/empty/compare_comfort.png" 1400 800
# `modal compare --plot DIR` draws the same pictures from the same runs
if check_ok compare_plot_option compare "$DATA/params.ini" "$T/soft.ini" --road B --speed 15 \
     --set seat.3.damping=300 --plot "$C/opt"; then
  png_ok compare_plot_option_png "$C/opt/compare_frf.png" 1400 1000 "$C/opt/compare_comfort.png" 1400 800
  grep -q '^best (lowest head_aw_max)' "$T/out" && ! grep -q '\.png$' "$T/out" && ok compare_plot_option_table ||
    notok compare_plot_option_table "$(tail -3 "$T/out")"
  if [ -f "$C/compare_2_comfort.csv" ] && cmp -s "$C/compare_2_comfort.csv" "$C/opt/compare_2_comfort.csv"; then
    ok compare_plot_option_same_csv
  else notok compare_plot_option_same_csv "$(sed -n 2p "$C/opt/compare_2_comfort.csv")"; fi
fi

png_report

# ---- errors
# a broken CSV: gnuplot's complaint is shown, exit 1, no PNG left behind
printf 'location,aw_rms,rms,comfort\nseat1,abc,def,x\n' >"$T/broken.csv"
check_fails plot_gnuplot_error_shown 1 'gnuplot failed on .*comfort\.gp' plot comfort --data "$T/broken.csv" -o "$T/broken"
grep -q 'line [0-9]*:' "$T/err" && ok plot_gnuplot_message_passed || notok plot_gnuplot_message_passed "$(head -c 300 "$T/err")"
check_no_file plot_gnuplot_error_no_png "$T/broken/comfort.png"
if ls "$T/broken" | grep -q tmp; then notok plot_gnuplot_error_no_tmp "$(ls "$T/broken")"; else ok plot_gnuplot_error_no_tmp; fi
# a script that fails (MODAL_PLOTS pointing at broken scripts)
mkdir -p "$T/badplots" && cp "$PLOTS"/*.gp "$T/badplots/" && echo 'plot no_such_function(x)' >"$T/badplots/comfort.gp"
export MODAL_PLOTS="$T/badplots"
check_fails plot_script_error 1 'no_such_function|undefined' plot comfort --data "$FIX/plot_comfort.csv" -o "$T/bad2"
export MODAL_PLOTS="$T/nowhere"
check_fails plot_bad_MODAL_PLOTS 2 'MODAL_PLOTS' plot comfort --data "$FIX/plot_comfort.csv" -o "$T/x"
export MODAL_PLOTS="$PLOTS"
# no gnuplot on PATH (modal finds itself through /proc/self/exe)
env PATH=/nonexistent "$MODAL" plot comfort "$DATA/params.ini" -o "$T/nognu" >"$T/out" 2>"$T/err" </dev/null
RC=$?
if [ "$RC" -eq 2 ] && grep -q 'gnuplot is not installed.*apt-get install gnuplot-nox' "$T/err"; then
  ok plot_no_gnuplot
else
  notok plot_no_gnuplot "status $RC; stderr: $(head -c 300 "$T/err")"
fi
check_no_file plot_no_gnuplot_no_dir "$T/nognu"
check_fails plot_unknown_what 2 "unknown picture 'frfs'" plot frfs "$DATA/params.ini" -o "$T/x"
check_fails plot_no_what 2 'what to plot' plot
check_fails plot_needs_dir 2 '-o DIR is required' plot frf "$DATA/params.ini"
check_fails plot_data_with_all 2 "not 'all'" plot all --data "$FIX/plot_comfort.csv" -o "$T/x"
check_fails plot_bad_speed 2 "--speed '-3'" plot comfort "$DATA/params.ini" --speed -3 -o "$T/x"
check_fails plot_bad_tmax 2 "--tmax 'x'" plot step "$DATA/params.ini" --tmax x -o "$T/x"
check_fails plot_missing_value 2 '--road needs a value' plot comfort "$DATA/params.ini" -o "$T/x" --road
check_fails plot_bad_set 2 'seat.nope' plot frf "$DATA/params.ini" --set seat.nope=1 -o "$T/x"
check_fails plot_bad_run_road 2 'wobble' plot step "$DATA/params.ini" --run-road wobble:height=1 -o "$T/x"
check_fails plot_bad_vary 2 'seat.nope' plot sweep "$DATA/params.ini" --vary seat.nope=1:2:3 -o "$T/x"
check_fails plot_bad_road_class 2 "--road 'Z': expected an ISO 8608 road class" plot comfort "$DATA/params.ini" --road Z -o "$T/badroad"
check_no_file plot_bad_road_no_dir "$T/badroad"
check_fails plot_wrong_csv 2 "no column 'location'" plot comfort --data "$FIX/plot_modes.csv" -o "$T/x"
check_fails plot_missing_csv 2 "cannot read '$T/none.csv'" plot comfort --data "$T/none.csv" -o "$T/x"
touch "$T/afile"
check_fails plot_dir_is_file 2 'not a directory|cannot create' plot comfort --data "$FIX/plot_comfort.csv" -o "$T/afile"
check_fails plot_compare_one_design 2 'plot compare: give two or more parameter files \(got 1\)' plot compare "$DATA/params.ini" -o "$T/cmp1"
check_no_file plot_compare_one_design_no_dir "$T/cmp1"
check_fails plot_compare_missing_design 2 "cannot open parameter file '$T/nope.ini'" plot compare "$DATA/params.ini" "$T/nope.ini" -o "$T/cmp2"
check_no_file plot_compare_missing_design_no_dir "$T/cmp2"
printf '[seat]\nstiffness = -3\n' >"$T/neg.ini"
check_fails plot_compare_bad_design 2 "neg\.ini.*seat\.stiffness" plot compare "$DATA/params.ini" "$T/neg.ini" -o "$T/cmp3"
check_fails plot_compare_needs_dir 2 '-o DIR is required' plot compare "$DATA/params.ini" "$T/soft.ini"
check_fails plot_compare_bad_option 2 'only --set, --road, --speed' plot compare "$DATA/params.ini" "$T/soft.ini" --vary seat.stiffness=1:2:3 -o "$T/cmp4"
check_fails plot_compare_bad_road 2 "--road 'Z'" plot compare "$DATA/params.ini" "$T/soft.ini" --road Z -o "$T/cmp5"
check_fails compare_plot_option_road_gd 2 '--plot .*drop --road-gd' compare "$DATA/params.ini" "$T/soft.ini" --road-gd 1e-4 --plot "$T/cmp6"
check_no_file compare_plot_option_road_gd_no_dir "$T/cmp6"
check_fails compare_plot_option_no_value 2 '--plot needs a value' compare "$DATA/params.ini" "$T/soft.ini" --plot
