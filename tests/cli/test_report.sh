#!/bin/sh
# CLI tests of `modal report`: report.md and report.html with every section,
# links and pictures only to files that exist (relative, no network), HTML
# escaping, bad input.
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
  for s in 'Summary' 'Vehicle parameters' 'Modes' 'Body, seat and head modes' 'All modes' \
           'Transmissibility road to seat and head' 'Comfort (ISO 2631-1)' 'Ride (ISO 2631-1)' 'Step run'; do
    grep -qxF -e "## $s" -e "### $s" "$R/report.md" || missing="$missing md:'$s'"
    grep -qF ">$s</h" "$R/report.html" || missing="$missing html:'$s'"
  done
  [ -z "$missing" ] && ok report_sections || notok report_sections "missing$missing"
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
  grep -q '^| head4 |' "$T/esc/report.md" && ok report_other_heads || notok report_other_heads "head4 missing"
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
