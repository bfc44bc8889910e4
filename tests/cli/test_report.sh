#!/bin/sh
# CLI tests of `modal report`: report.md and report.html with every section
# in the order summary, pictures, details, appendix; the verdict against the
# targets (and a baseline) recomputed here from the commands' own CSV; links
# and pictures only to files that exist (relative, no network); units and
# print style of the HTML; nothing below the noise floor; the decimated time
# series; a random-road run's comfort metrics; HTML escaping, bad input.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
export MODAL_PLOTS="$ROOT/plots"
unset DISPLAY

R=$T/rep
if check_ok report_paper report "$DATA/params.ini" --duration 2 --speeds 10:30:3 -o "$R"; then
  for f in report.md report.html; do
    [ -s "$R/$f" ] && ok "report_has_$f" || notok "report_has_$f" "missing or empty"
  done
  grep -qx "$R/report.html" "$T/out" && ok report_lists_files || notok report_lists_files "$(cat "$T/out")"
  # every section, in both files
  missing=""
  for s in 'Summary' 'Verdict' 'Targets' 'Pictures' 'Details' 'Appendix' 'Notes' \
           'Vehicle parameters' 'Modes and energy' 'Body, seat and head modes' 'All modes' \
           'Transmissibility road to seat and head' 'Comfort (ISO 2631-1)' 'Ride (ISO 2631-1)' \
           'Step run: time response' 'Step run'; do
    grep -qxF -e "## $s" -e "### $s" "$R/report.md" || missing="$missing md:'$s'"
    grep -qF ">$s</h" "$R/report.html" || missing="$missing html:'$s'"
  done
  [ -z "$missing" ] && ok report_sections || notok report_sections "missing$missing"
  # the order: summary and verdict, pictures, details, then the appendix with
  # the parameters and every mode
  order=$(grep -n -e '^## ' -e '^### Verdict$' -e '^### Vehicle parameters$' -e '^### All modes$' "$R/report.md" |
          sed 's/^[0-9]*:#* //' | tr '\n' '|')
  [ "$order" = "Summary|Verdict|Pictures|Details|Appendix|Vehicle parameters|All modes|" ] &&
    ok report_section_order || notok report_section_order "$order"
  # the verdict, recomputed from comfort.csv and ride.csv against the default
  # targets: every row's value and pass/fail, the count and the worst case
  csv_data "$R/comfort.csv" | awk -F, 'NR > 1 { print "c", $1, $2, $4 }' >"$T/fig"
  csv_data "$R/ride.csv" | awk -F, 'NR > 1 { print "r", $2, $3, $1 }' >>"$T/fig"
  awk -v md="$R/report.md" '
    function row(fig, at, tgt, val, unit, extra,   r) {
      r = sprintf("| %s | %s | \342\211\244 %s | %s | %s |%s", fig, at, tgt, sprintf("%.3g", val) unit,
                  val <= tgt + 0 ? "pass" : "fail", extra)
      want[++n] = r; nfig++; nfail += val > tgt + 0
      if (val / tgt > worst) { worst = val / tgt; wfig = fig; wat = at }
    }
    $1 == "c" { split($2, p, /[0-9]/); i = substr($2, length($2))
                if (p[1] == "seat") sa[i] = $3; else ha[i] = $3; lab[i] = lab[i] $4 }
    $1 == "r" && $4 == "av_total" { av[substr($2, 5)] = $3 }
    $1 == "r" && $4 == "seat_pct" { sp[substr($2, 5)] = $3 }
    $1 == "r" && $4 == "seat_travel_rms" { st[substr($2, 5)] = $3 }
    $1 == "r" && $4 == "tyre_load_ratio" { ty[substr($2, 6)] = $3 }
    END {
      worst = -1
      for (i = 1; i <= 4; i++) if (i in sa) row("seat a\\_w", "seat " i, "0.5 m/s^2", sa[i], " m/s^2", "")
      for (i = 1; i <= 4; i++) if (i in ha) row("head a\\_w", "seat " i, "0.63 m/s^2", ha[i], " m/s^2", "")
      for (i = 1; i <= 4; i++) if (i in av) row("total value a\\_v", "seat " i, "0.8 m/s^2", av[i], " m/s^2", "")
      for (i = 1; i <= 4; i++) if (i in sp) row("SEAT %", "seat " i, "100 %", sp[i], " %", "")
      for (i = 1; i <= 4; i++) if (i in st) row("seat travel r.m.s.", "seat " i, "0.02 m", st[i], " m", "")
      for (i = 1; i <= 4; i++) if (i in ty) row("tyre-load ratio", "wheel " i, "0.333", ty[i], "", "")
      while ((getline line < md) > 0) have[line] = 1
      for (k = 1; k <= n; k++) {
        found = 0
        for (l in have) if (index(l, want[k]) == 1) found = 1
        if (!found) print "missing row: " want[k]
      }
      print "count", nfail, nfig; print "worst", wfig, wat
    }' "$T/fig" >"$T/verdict"
  if grep -q '^missing' "$T/verdict"; then notok report_verdict_rows "$(grep -m3 '^missing' "$T/verdict")"
  else ok report_verdict_rows; fi
  set -- $(grep '^count' "$T/verdict")
  grep -q "^Verdict: $2 of $3 figures miss their targets" "$R/report.md" && [ "$2" -gt 0 ] &&
    ok report_verdict_count || notok report_verdict_count "want $2 of $3: $(grep -m1 '^Verdict' "$R/report.md")"
  w=$(sed -n 's/^worst //p' "$T/verdict" | sed 's/ seat / at seat /; s/ wheel / at wheel /')
  grep '^Verdict' "$R/report.md" | grep -qF "worst case is the $w:" &&
    ok report_verdict_worst || notok report_verdict_worst "want '$w': $(grep -m1 '^Verdict' "$R/report.md")"
  # the HTML: units with raised exponents, a_w subscripted, the verdict
  # coloured, a print style (A4, a page per section)
  if grep -Eq '[a-z]\^[0-9]' "$R/report.html"; then
    notok report_html_units "$(grep -Eo '.{20}[a-z]\^[0-9].{10}' "$R/report.html" | head -2)"
  elif grep -q 'm/s<sup>2</sup>' "$R/report.html" && grep -q 'm/s<sup>1.75</sup>' "$R/report.html" &&
       grep -q 'rad/s<sup>2</sup>' "$R/report.html" && grep -q 'a<sub>w</sub>' "$R/report.html"; then
    ok report_html_units
  else notok report_html_units "no m/s<sup>2</sup>, m/s<sup>1.75</sup>, rad/s<sup>2</sup> or a<sub>w</sub>"; fi
  grep -q '<td class="l pass">pass</td>' "$R/report.html" && grep -q '<td class="l fail">fail</td>' "$R/report.html" &&
    ok report_html_verdict_classes || notok report_html_verdict_classes "no pass/fail cells"
  grep -q '@page{size:A4' "$R/report.html" && grep -q '@media print{' "$R/report.html" &&
    grep -q 'h2{break-before:page' "$R/report.html" &&
    ok report_print_style || notok report_print_style "no A4 print style with page breaks"
  # nothing below the noise floor of its channel: the paper's car rolls by
  # rounding noise only; `modal ride` writes it as 0 with a note, the report
  # shows the 0 and carries the note into its Notes
  if grep -Eq '[0-9]e-(0?9|[1-9][0-9])' "$R/report.md"; then
    notok report_noise_floor "$(grep -Eo '[^ ]*[0-9]e-(0?9|[1-9][0-9])' "$R/report.md" | head -3)"
  elif csv_data "$R/ride.csv" | grep -q '^aw_rx,seat1,0,' && grep -q '^# note: written as 0 at the noise floor.*roll' "$R/ride.csv" &&
       grep -Eq '^\| aw\\_rx at seat \| rad/s\^2 \| 0 \| 0 \| 0 \| 0 \|$' "$R/report.md" &&
       grep -q '^Ride table: written as 0 at the noise floor' "$R/report.md" &&
       grep -q '^Step run table: written as 0 at the noise floor.*peak x of roll' "$R/report.md"; then
    ok report_noise_floor
  else notok report_noise_floor "aw_rx of ride.csv not shown as 0 with its note: $(grep 'aw\\_rx' "$R/report.md")"; fi
  # the content: parameters, modes, ISO labels for every seat and head, step peaks
  grep -q '| seat.stiffness | 15000 | N/m |' "$R/report.md" && ok report_parameter_table || notok report_parameter_table "no seat.stiffness row"
  n=$(grep -c '^| [0-9][0-9]* | ' "$R/report.md")
  [ "$n" -ge 39 ] && ok report_modes_table || notok report_modes_table "$n mode rows"
  # the Annex C label at the seats; the heads' a_w without one
  bad=""
  for loc in seat1 seat2 seat3 seat4; do
    grep -Eq "^\| $loc \| [0-9.]+ \| [0-9.]+ \| (not|a little|fairly|uncomfortable|very|extremely)" "$R/report.md" || bad="$bad $loc"
  done
  for loc in head1 head2 head3 head4; do
    grep -Eq "^\| $loc \| [0-9.]+ \| [0-9.]+ \|  \|$" "$R/report.md" || bad="$bad $loc"
  done
  [ -z "$bad" ] && ok report_comfort_rows || notok report_comfort_rows "rows of$bad"
  # the ride figures: one row per quantity and location, a column per seat or wheel
  for q in 'aw\\_z at seat' 'seat\\_pct at seat' 'msdv at seat' 'tyre\\_load\\_ratio at wheel'; do
    grep -Eq "^\| $q \| [^|]+( \| [-+0-9.e]+){4} \|$" "$R/report.md" || bad="$bad $q"
  done
  [ -z "$bad" ] && ok report_ride_rows || notok report_ride_rows "no row for$bad"
  [ -s "$R/ride.csv" ] && [ "$(csv_head "$R/ride.csv")" = "quantity,location,value,unit" ] \
    && ok report_ride_csv || notok report_ride_csv "$(csv_head "$R/ride.csv" 2>&1)"
  grep -q 'class C road at 20 m/s' "$R/report.md" && ok report_road_and_speed || notok report_road_and_speed "road/speed not named"
  grep -Eq '^\| head2 \|( [-+0-9.e]+ \|){8}$' "$R/report.md" &&
    ok report_step_table || notok report_step_table "no head2 step row"
  # links and pictures: relative, and every one exists beside the report
  bad=""
  for l in $(grep -o '\(src\|href\)="[^"#][^"]*"' "$R/report.html" | sed 's/^[a-z]*="//; s/"$//') \
           $(grep -o '](\([^)]*\))' "$R/report.md" | sed 's/^](//; s/)$//'); do
    case $l in
      /*|*://*) bad="$bad $l(absolute)";;
      *) [ -f "$R/$l" ] || bad="$bad $l(missing)";;
    esac
  done
  [ -z "$bad" ] && ok report_links_exist || notok report_links_exist "$bad"
  for png in frf modes energy comfort comfort_speed step road; do
    grep -q "src=\"$png.png\"" "$R/report.html" || bad="$bad $png"
  done
  [ -z "$bad" ] && ok report_pictures || notok report_pictures "not shown:$bad"
  # self-contained: no external style, script or font
  if grep -Eiq '<script|<link|@import|url\(|https?:' "$R/report.html"; then
    notok report_no_network "$(grep -Eio '<script|<link|@import|url\(|https?:[^ ]*' "$R/report.html" | head -3)"
  else ok report_no_network; fi
  # well-formed enough: every opened table, figure and section tag is closed
  for tag in table tr figure html body; do
    o=$(grep -o "<$tag[ >]" "$R/report.html" | wc -l); c=$(grep -o "</$tag>" "$R/report.html" | wc -l)
    [ "$o" -eq "$c" ] || notok report_html_balanced "<$tag> $o opened, $c closed"
  done
  ok report_html_balanced
fi

# HTML escaping of user text (a parameter file name with <, & and '), --set
# overrides and an empty seat, in one run
mkdir -p "$T/we<ird&'dir"
cp "$DATA/params.ini" "$T/we<ird&'dir/p.ini"
if check_ok report_escaping_and_set report "$T/we<ird&'dir/p.ini" --set seat.3.occupied=false \
     --set seat.1.stiffness=20000 --duration 1 --speeds 10:20:2 -o "$T/esc"; then
  if grep -q "we<ird" "$T/esc/report.html"; then notok report_html_escaped "raw < in the HTML"
  elif grep -q "we&lt;ird&amp;&#39;dir" "$T/esc/report.html"; then ok report_html_escaped
  else notok report_html_escaped "escaped name not found"; fi
  grep -q 'we\\<ird&' "$T/esc/report.md" && ok report_md_escaped || notok report_md_escaped "$(grep -m1 'report:' "$T/esc/report.md")"
  grep -q '| seat.stiffness | 1: 20000, 2: 15000, 3: 15000, 4: 15000 |' "$T/esc/report.md" &&
    ok report_per_seat_values || notok report_per_seat_values "$(grep 'seat.stiffness' "$T/esc/report.md")"
  grep -q '^| head3 |' "$T/esc/report.md" && notok report_empty_seat "head3 listed" || ok report_empty_seat
  # the verdict is for occupants: 5 figures at each of the 3 occupied seats
  n=$(grep -c '^| [^|]* | seat [1-4] | ≤ ' "$T/esc/report.md")
  if grep -q '^| [^|]* | seat 3 | ≤ ' "$T/esc/report.md" || [ "$n" -ne 15 ]; then
    notok report_verdict_occupied_only "$n seat rows: $(grep '| seat 3 | ≤ ' "$T/esc/report.md" | head -2)"
  else ok report_verdict_occupied_only; fi
  grep -q '^| head4 |' "$T/esc/report.md" && ok report_other_heads || notok report_other_heads "head4 missing"
  # a car no longer symmetric rolls for real: its roll a_w is no noise
  grep -Eq '^\| aw\\_rx at seat \| rad/s\^2 \| 0\.[0-9]*[1-9]' "$T/esc/report.md" &&
    ok report_real_roll_kept || notok report_real_roll_kept "$(grep 'aw\\_rx' "$T/esc/report.md")"
fi

check_fails report_needs_dir 2 '-o DIR is required' report "$DATA/params.ini"
check_fails report_bad_road 2 "--road 'Q'" report "$DATA/params.ini" --road Q -o "$T/badroad"
check_no_file report_bad_road_no_report "$T/badroad/report.html"
check_fails report_no_data_option 2 'report: --data' report "$DATA/params.ini" --data x.csv -o "$T/x"
check_fails report_missing_file 2 'nope.ini' report "$T/nope.ini" -o "$T/x"
env PATH=/nonexistent "$MODAL" report "$DATA/params.ini" -o "$T/nognu" >"$T/out" 2>"$T/err" </dev/null
RC=$?
if [ "$RC" -eq 2 ] && grep -q 'apt-get install gnuplot-nox' "$T/err"; then ok report_no_gnuplot
else notok report_no_gnuplot "status $RC; $(head -c 200 "$T/err")"; fi

# a report with a sweep: the sweep's best option is in the report, not on stderr
if check_ok report_sweep_quiet report "$DATA/params.ini" --duration 1 --vary seat.stiffness=10000:20000:3 -o "$T/repsw"; then
  [ -s "$T/err" ] && notok report_sweep_no_stderr "stderr: $(head -c 300 "$T/err")" || ok report_sweep_no_stderr
fi

# --target: a given target changes the table, the verdict and says "given";
# a bad one is refused before any work, naming --target and the valid names
if check_ok report_target report "$DATA/params.ini" --target seat_aw=0.45 --target tyre_load_ratio=0.2 \
     --duration 1 --speeds 10:20:2 -o "$T/tgt"; then
  grep -q '^| seat a\\_w | seat 1 | ≤ 0.45 m/s^2 | 0.444 m/s^2 | pass |' "$T/tgt/report.md" &&
    grep -q '^| tyre-load ratio | wheel 1 | ≤ 0.2 | 0.213 | fail |' "$T/tgt/report.md" &&
    grep -q '^| seat\\_aw | seat a\\_w | 0.45 m/s^2 | given |' "$T/tgt/report.md" &&
    grep -q '^| head\\_aw | head a\\_w | 0.63 m/s^2 | default |' "$T/tgt/report.md" &&
    grep -q '^Verdict: 12 of 24 figures miss their targets' "$T/tgt/report.md" &&
    ok report_target_applied || notok report_target_applied "$(grep -m1 '^Verdict' "$T/tgt/report.md")"
fi
names='seat_aw, head_aw, av_total, seat_pct, seat_travel, tyre_load_ratio'
check_fails report_target_unknown 2 "--target 'seat_a=1': unknown target 'seat_a' \\(expected one of $names\\)" \
  report "$DATA/params.ini" --target seat_a=1 -o "$T/badt"
check_fails report_target_not_number 2 "--target 'seat_aw=0.5x': '0.5x' is not a positive number .*targets: $names" \
  report "$DATA/params.ini" --target seat_aw=0.5x -o "$T/badt"
check_fails report_target_negative 2 "--target 'head_aw=-1': '-1' is not a positive number" \
  report "$DATA/params.ini" --target head_aw=-1 -o "$T/badt"
check_fails report_target_no_equals 2 "--target 'seat_aw': expected NAME=VALUE, NAME one of $names" \
  report "$DATA/params.ini" --target seat_aw -o "$T/badt"
check_fails report_target_no_value 2 "--target needs a value" report "$DATA/params.ini" -o "$T/badt" --target
check_fails report_target_hint 2 "did you mean '--target'" report "$DATA/params.ini" --traget seat_aw=1 -o "$T/badt"
check_no_file report_bad_target_no_report "$T/badt/report.html"

# --baseline: a softer seat as the baseline; the change in % recomputed from
# the two designs' own `modal comfort` and `modal ride`
sed 's/^stiffness = 15000 /stiffness = 8000 /' "$DATA/params.ini" >"$T/soft.ini"
if ! grep -q '^stiffness = 8000 ' "$T/soft.ini"; then notok report_baseline "seat stiffness not found in params.ini"
elif check_ok report_baseline report "$DATA/params.ini" --baseline "$T/soft.ini" --duration 1 --speeds 10:20:2 -o "$T/base"; then
  "$MODAL" comfort "$DATA/params.ini" --road C --format csv -o "$T/c_this.csv" &&
  "$MODAL" comfort "$T/soft.ini" --road C --format csv -o "$T/c_base.csv" &&
  "$MODAL" ride "$DATA/params.ini" --road C --format csv -o "$T/r_this.csv" &&
  "$MODAL" ride "$T/soft.ini" --road C --format csv -o "$T/r_base.csv" || notok report_baseline_inputs "a command failed"
  bad=""
  for i in 1 2 3 4; do
    this=$(csv_data "$T/c_this.csv" | awk -F, -v l="seat$i" '$1 == l { print $2 }')
    base=$(csv_data "$T/c_base.csv" | awk -F, -v l="seat$i" '$1 == l { print $2 }')
    want=$(awk -v a="$this" -v b="$base" 'BEGIN { printf "| seat a\\_w | seat %d | \342\211\244 0.5 m/s^2 | %.3g m/s^2 | %.3g m/s^2 | %+.1f %% | %s | %s |\n", '"$i"', b, a, 100 * (a - b) / b, b <= 0.5 ? "pass" : "fail", a <= 0.5 ? "pass" : "fail" }')
    grep -qxF -- "$want" "$T/base/report.md" || bad="$bad [$want]"
    this=$(csv_data "$T/r_this.csv" | awk -F, -v l="seat$i" '$1 == "seat_travel_rms" && $2 == l { print $3 }')
    base=$(csv_data "$T/r_base.csv" | awk -F, -v l="seat$i" '$1 == "seat_travel_rms" && $2 == l { print $3 }')
    want=$(awk -v a="$this" -v b="$base" 'BEGIN { printf "| %.3g m | %.3g m | %+.1f %% |", b, a, 100 * (a - b) / b }')
    grep "^| seat travel r.m.s. | seat $i |" "$T/base/report.md" | grep -qF -- "$want" || bad="$bad [travel $i: $want]"
  done
  [ -z "$bad" ] && ok report_baseline_change || notok report_baseline_change "missing$bad"
  grep -q "^Against the baseline $T/soft.ini (which misses [0-9]* of its 24 targets): [0-9]* figures better, [0-9]* worse" "$T/base/report.md" &&
    ok report_baseline_sentence || notok report_baseline_sentence "$(grep -m1 '^Against' "$T/base/report.md")"
  grep -q '^| figure | at | target | baseline | this design | change | baseline result | result |$' "$T/base/report.md" &&
    [ -s "$T/base/baseline_comfort.csv" ] && [ -s "$T/base/baseline_ride.csv" ] &&
    ok report_baseline_table || notok report_baseline_table "no side-by-side header or baseline CSV"
fi
check_fails report_baseline_missing 2 "--baseline: .*nope.ini" report "$DATA/params.ini" --baseline "$T/nope.ini" -o "$T/badb"
printf '[seat]\nstiffness = -5\n' >"$T/neg.ini"
check_fails report_baseline_invalid 2 "--baseline: .*stiffness" report "$DATA/params.ini" --baseline "$T/neg.ini" -o "$T/badb"
check_fails report_baseline_stdin 2 "--baseline '-'" report "$DATA/params.ini" --baseline - -o "$T/badb"
check_no_file report_bad_baseline_no_report "$T/badb/report.html"

# the default run (25 s): the folder holds the time series at picture
# resolution, the peaks kept (min/max per bucket), well under 2 MB
if check_ok report_default_run report "$DATA/params.ini" -o "$T/full"; then
  kb=$(du -sk "$T/full" | cut -f1)
  [ "$kb" -lt 2048 ] && ok report_folder_size || notok report_folder_size "$kb kB"
  rows=$(csv_rows "$T/full/step.csv")
  [ "$rows" -le 1300 ] && [ "$rows" -ge 600 ] && grep -q '^# note: decimated for the pictures from 25001 samples' "$T/full/step.csv" &&
    ok report_step_decimated || notok report_step_decimated "$rows rows"
  "$MODAL" step "$DATA/params.ini" --duration 1 --quiet -o "$T/step1.csv"
  [ "$(csv_head "$T/full/step.csv")" = "$(csv_head "$T/step1.csv")" ] &&
    ok report_step_columns || notok report_step_columns "$(csv_head "$T/full/step.csv" | head -c 200)"
  # every peak |a| of the run survives decimation (5 digits)
  bad=$(python3 - "$T/full/step.csv" "$T/full/step_summary.json" <<'PY'
import csv, json, sys
rows = [r for r in csv.reader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
head, data = rows[0], rows[1:]
for ch in json.load(open(sys.argv[2]))['channels']:
    for q in 'xva':
        peak = ch['peak_' + q]
        got = max(abs(float(r[head.index(ch['name'] + '_' + q)])) for r in data)
        if abs(got - peak) > 1e-4 * max(peak, 1e-300) and not (peak == 0 and got < 1e-8):
            print(ch['name'], q, got, peak)
PY
)
  [ -z "$bad" ] && ok report_step_peaks_kept || notok report_step_peaks_kept "$bad"
  grep -q '<img src="step_full.png"' "$T/full/report.html" && ok report_step_full_shown ||
    notok report_step_full_shown "the zoomed run without the whole one"
  # the same folder again with a random road (no zoom, so no step_full.png
  # drawn): the report must not show the stale picture of the step run
  if check_ok report_rewrite_run_road report "$DATA/params.ini" --run-road iso8608:class=C --duration 2 \
       --speeds 10:20:2 -o "$T/full"; then
    grep -q 'step_full.png' "$T/full/report.html" && notok report_no_stale_picture "step_full.png shown" ||
      ok report_no_stale_picture
  fi
fi

# a random road: the time-domain section is titled for the road and judged by
# a_w, MTVV, VDV, crest factor and MSDV (from `modal run --comfort`), not by
# settling times
if check_ok report_run_road report "$DATA/params.ini" --run-road iso8608:class=C --duration 3 --speeds 10:20:2 -o "$T/rr"; then
  sec=$(sed -n '/^### Run over iso8608:class=C$/,/^### /p' "$T/rr/report.md")
  if [ -z "$sec" ]; then notok report_run_road_title "no section '### Run over iso8608:class=C'"
  elif grep -q '^### Step run' "$T/rr/report.md" || echo "$sec" | grep -q 'settling'; then
    notok report_run_road_title "a step section or settling times in a random-road report"
  else ok report_run_road_title; fi
  echo "$sec" | grep -q '^| channel | a\\_w | MTVV | VDV | crest factor | MTVV/a\\_w | MSDV | unit of a\\_w |$' &&
    ok report_run_road_metrics || notok report_run_road_metrics "$(echo "$sec" | grep '^| channel')"
  want=$("$MODAL" run "$DATA/params.ini" --road iso8608:class=C --duration 3 --comfort --summary --format json |
         python3 -c 'import json,sys
c = {x["name"]: x["comfort"] for x in json.load(sys.stdin)["channels"]}["seat2"]
print("| seat2 | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g | m/s^2 |" % tuple(c[k] for k in ("aw", "mtvv", "vdv", "crest_factor", "mtvv_ratio", "msdv_wf")))')
  echo "$sec" | grep -qxF -- "$want" && ok report_run_road_values || notok report_run_road_values "want $want"
  # the roll of the symmetric car is rounding noise: 0, its ratios undefined
  grep -Eq '[0-9]e-(0?9|[1-9][0-9])' "$T/rr/report.md" "$T/rr/report.html" &&
    notok report_run_road_no_noise "$(grep -Eoh '[^ ]*[0-9]e-(0?9|[1-9][0-9])' "$T/rr/report.md" | head -3)" ||
    ok report_run_road_no_noise
  echo "$sec" | grep -qx '| roll | 0 | 0 | 0 | — | — | — | rad/s^2 |' &&
    ok report_run_road_noise || notok report_run_road_noise "$(echo "$sec" | grep '^| roll')"
  # its notes are about the comfort the table shows, not about peaks it does not show
  grep -q '^Run over iso8608:class=C table: written as 0 .*comfort a\\_w, MTVV and VDV of roll' "$T/rr/report.md" &&
    ! grep -q '^Run over iso8608:class=C table: .*peak' "$T/rr/report.md" &&
    ok report_run_road_notes || notok report_run_road_notes "$(grep '^Run over' "$T/rr/report.md")"
fi

# --vary and --run-road are checked before anything is written
check_fails report_bad_vary_first 2 "--vary 'seat.stiffnes=1:2:3': unknown parameter 'seat.stiffnes'" report "$DATA/params.ini" -o "$T/early1" --vary seat.stiffnes=1:2:3
[ -e "$T/early1" ] && notok report_bad_vary_nothing_written "$(ls "$T/early1" | head -3)" || ok report_bad_vary_nothing_written
check_fails report_bad_run_road_first 2 "--run-road: road spec 'bogus': unknown road" report "$DATA/params.ini" -o "$T/early2" --run-road bogus
[ -e "$T/early2" ] && notok report_bad_run_road_nothing_written "$(ls "$T/early2" | head -3)" || ok report_bad_run_road_nothing_written
