#!/bin/sh
# CLI tests of `modal step` and `modal run` (time-domain runs).
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"

# The paper's run: header, 25 001 samples, final values, roll zero.
if check_ok step_default step "$P" --quiet; then
  want="time_s,body_bounce_x,body_bounce_v,body_bounce_a,pitch_x,pitch_v,pitch_a,roll_x,roll_v,roll_a"
  for n in seat1 seat2 seat3 seat4 head1 head2 head3 head4; do want="$want,${n}_x,${n}_v,${n}_a"; done
  if [ "$(csv_head "$T/out")" = "$want" ]; then ok step_header; else notok step_header "$(csv_head "$T/out")"; fi
  if csv_units "$T/out" | grep -q '^# units: time_s=s, body_bounce_x=m, body_bounce_v=m/s, body_bounce_a=m/s^2, pitch_x=rad, pitch_v=rad/s, pitch_a=rad/s^2, .*, head4_a=m/s^2$'; then ok step_units
  else notok step_units "$(head -1 "$T/out")"; fi
  rows=$(csv_rows "$T/out")
  if [ "$rows" -eq 25001 ]; then ok step_rows; else notok step_rows "$rows rows"; fi
  last=$(tail -n 1 "$T/out")
  msg=$(echo "$last" | awk -F, '{
      if ($1 != 25) { print "last time " $1; exit 1 }
      if (($2 - 0.3)^2 > 1e-16 || ($11 - 0.3)^2 > 1e-16 || ($23 - 0.3)^2 > 1e-16) { print "final x not 0.3: " $2 " " $11 " " $23; exit 1 }
      if ($5^2 > 1e-16 || $8^2 > 1e-16) { print "pitch/roll not 0: " $5 " " $8; exit 1 } }')
  if [ $? -eq 0 ]; then ok step_final_values; else notok step_final_values "$msg"; fi
  msg=$(csv_data "$T/out" | awk -F, 'NR > 1 && ($8 > 1e-12 || $8 < -1e-12) { print "row " NR " roll " $8; exit 1 }')
  if [ $? -eq 0 ]; then ok step_roll_zero; else notok step_roll_zero "$msg"; fi
  cp "$T/out" "$T/step_1ms.csv"
fi

# dt and dt/2 agree at common instants (exact integration), here over 2 s.
check_ok step_dt1 step "$P" --duration 2 --quiet && cp "$T/out" "$T/a.csv"
check_ok step_dt2 step "$P" --duration 2 --dt 0.0005 --quiet && awk 'NR <= 2 || NR % 2 == 1' "$T/out" > "$T/b.csv"  # units, header, every other sample
csv_compare step_dt_independent "$T/b.csv" "$T/a.csv" 1e-8 1e-10

# Summary on stderr by default; --summary (text / json) on stdout.
run_modal step "$P" --duration 3 -o "$T/s.csv"
if [ "$RC" -eq 0 ] && grep -q "^head1 " "$T/err" && grep -q "settle" "$T/err"; then ok step_summary_stderr
else notok step_summary_stderr "status $RC: $(head -c 300 "$T/err")"; fi
if check_ok step_summary_json step "$P" --duration 3 --summary --format json; then
  if /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["channels"][0]["name"]=="body_bounce"; assert abs(d["channels"][0]["final_x"]-0.3)<0.01' "$T/out" 2>"$T/py"; then ok step_json_valid
  else notok step_json_valid "$(cat "$T/py")"; fi
fi
check_ok step_comfort step "$P" --duration 5 --comfort --summary && {
  if grep -q "a_w" "$T/out" && grep -q "head1" "$T/out"; then ok step_comfort_table; else notok step_comfort_table "$(head -c 300 "$T/out")"; fi; }

# Channels.
if check_ok step_channels_all step "$P" --duration 0.01 --channels all --quiet; then
  if csv_head "$T/out" | grep -q "wheel1_x,wheel1_v,wheel1_a" && csv_head "$T/out" | grep -q "p4_head_a"; then ok step_all_header
  else notok step_all_header "$(head -c 200 "$T/out")"; fi
fi
check_ok step_channels_list step "$P" --duration 0.01 --channels head2,wheel3 --quiet

# Output channels by name: a point of the body, relative displacements, and a
# force, which is its value alone (N).
if check_ok step_channels_outputs step "$P" --duration 2 --channels floor1,seat_travel2,suspension3,tyre_force4 --quiet; then
  [ "$(csv_head "$T/out")" = "time_s,floor1_x,floor1_v,floor1_a,seat_travel2_x,seat_travel2_v,seat_travel2_a,suspension3_x,suspension3_v,suspension3_a,tyre_force4" ] \
    && ok step_channels_outputs_header || notok step_channels_outputs_header "$(csv_head "$T/out")"
fi
# seat_travel2 = seat2 - floor2 at every sample (x, v and a)
if check_ok step_travel_is_difference step "$P" --duration 2 --channels seat2,floor2,seat_travel2 --quiet; then
  # 10 significant digits in the CSV: 1e-9 of the terms
  awk -F, 'function abs(x) { return x < 0 ? -x : x }
    NR > 1 { for (q = 0; q < 3; q++) { d = $(2 + q) - $(5 + q) - $(8 + q); s = abs($(2 + q)) + abs($(5 + q)) + 1e-300
      if (abs(d) > 1e-9 * s) { print NR ": " $0; exit 1 } } }' "$T/out" >"$T/msg" \
    && ok step_travel_is_difference_rows || notok step_travel_is_difference_rows "$(cat "$T/msg")"
fi
# Tyre lift-off: the paper's 0.3 m step unloads the front tyres within 0.1 s;
# a 1 cm step does not.  The summary says so, the JSON holds it (null: none).
check_ok step_liftoff step "$P" --duration 1 --summary
grep -Eq '^tyre lift-off: wheel [14] \(front (left|right)\) at 0\.0[0-9]* s: the dynamic tyre force .* exceeds the static load' "$T/out" \
  && ok step_liftoff_text || notok step_liftoff_text "$(grep 'lift-off' "$T/out")"
if check_ok step_liftoff_json step "$P" --duration 1 --summary --format json; then
  /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); l=d["tyre_liftoff"]; assert l["wheel"] in (1,4) and 0<l["time"]<0.1 and l["dynamic_force"]>l["static_load"]>5000' "$T/out" 2>"$T/py" \
    && ok step_liftoff_json_field || notok step_liftoff_json_field "$(cat "$T/py")"
fi
check_ok step_no_liftoff step "$P" --height 0.01 --duration 1 --summary
grep -q '^tyre lift-off: none' "$T/out" && ok step_no_liftoff_text || notok step_no_liftoff_text "$(grep 'lift-off' "$T/out")"
if check_ok step_no_liftoff_json step "$P" --height 0.01 --duration 1 --summary --format json; then
  /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["tyre_liftoff"] is None' "$T/out" 2>"$T/py" \
    && ok step_no_liftoff_null || notok step_no_liftoff_null "$(cat "$T/py")"
fi
# --comfort: roll and pitch weighted with We; the motion sickness dose (Wf)
# of the vertical channels; the 6.3.3 advice names what to report
check_ok step_comfort_we step "$P" --duration 5 --comfort --summary
grep -Eq '^pitch +We +[0-9.]+' "$T/out" && grep -Eq '^seat1 +Wk +[0-9.e+-]+ +[0-9.e+-]+ +[0-9.e+-]+ +[0-9.]+ ' "$T/out" \
  && grep -q 'report MTVV and VDV beside a_w (ISO 2631-1 6.2.1, 6.3.3: MTVV/a_w > 1.5' "$T/out" \
  && ! grep -q shocks "$T/out" && ok step_comfort_we_msdv || notok step_comfort_we_msdv "$(grep -E '^(pitch|seat1) ' "$T/out")"
if check_ok step_comfort_json step "$P" --duration 5 --comfort --summary --format json; then
  /usr/bin/python3 -c 'import json,sys; c={x["name"]: x["comfort"] for x in json.load(open(sys.argv[1]))["channels"]}; assert c["pitch"]["weighting"]=="We" and c["pitch"]["unit"]=="rad/s^2" and "msdv_wf" not in c["pitch"] and c["head2"]["msdv_wf"]>0' "$T/out" 2>"$T/py" \
    && ok step_comfort_json_we || notok step_comfort_json_we "$(cat "$T/py")"
fi

# the noise floor of the time-domain comfort: the symmetric car's roll on one
# profile is rounding noise, written as 0 (no ratios, no advice) with a note,
# in text and JSON; the same car made asymmetric keeps a real roll a_w
check_ok run_comfort_noise run "$P" --road iso8608:class=C,seed=2 --duration 3 --comfort --summary
grep -Eq '^roll +We +0 +0 +0 +- +- +- +- +at the noise floor' "$T/out" \
  && grep -q '^note: written as 0 at the noise floor.*comfort a_w, MTVV and VDV of roll' "$T/out" \
  && ok run_comfort_noise_roll || notok run_comfort_noise_roll "$(grep -E '^(roll|note)' "$T/out")"
if check_ok run_comfort_noise_json run "$P" --road iso8608:class=C,seed=2 --duration 3 --comfort --summary --format json; then
  /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); c={x["name"]: x["comfort"] for x in d["channels"]}["roll"]; assert c["aw"] == 0 and c["crest_factor"] is None and "noise floor" in c["crest_factor_null_reason"] and any("comfort a_w" in n for n in d["notes"])' "$T/out" 2>"$T/py" \
    && ok run_comfort_noise_json_roll || notok run_comfort_noise_json_roll "$(cat "$T/py")"
fi
check_ok run_comfort_asymmetric run "$P" --road iso8608:class=C,seed=2 --duration 3 --comfort --summary --set seat.1.stiffness=20000
grep -Eq '^roll +We +[0-9.]*[1-9][0-9.e-]* ' "$T/out" && ! grep -q 'comfort a_w, MTVV and VDV of roll' "$T/out" \
  && ok run_comfort_asymmetric_roll || notok run_comfort_asymmetric_roll "$(grep -E '^roll' "$T/out")"

# Roads of `modal run`.
check_ok run_bump run "$P" --road bump:length=0.5,height=0.05,time=0.1 --duration 2 --quiet
check_ok run_pothole run "$P" --road pothole:length=0.3,height=0.04,side=left --duration 2 --quiet
check_ok run_ramp run "$P" --road ramp:height=0.1,length=2 --duration 2 --quiet
check_ok run_iso8608 run "$P" --road iso8608:class=D,seed=3 --duration 2 --quiet
printf 'distance_m,elevation_m\n0,0\n5,0.01\n10,0.0\n20,0.02\n' > "$T/prof.csv"
check_ok run_profile run "$P" --road "profile:file=$T/prof.csv" --duration 1 --quiet
if grep -q "held at its last elevation" "$T/err"; then ok run_profile_short_warning; else notok run_profile_short_warning "no warning: $(head -c 200 "$T/err")"; fi
check_ok run_step_same_as_step run "$P" --road step --duration 2 --quiet && cp "$T/out" "$T/r.csv"
csv_compare run_step_matches_step "$T/r.csv" "$T/a.csv" 0 0

# Bad input: status 2 and a message naming the problem; no partial file.
check_fails bad_road 2 "unknown road 'bumpy'" run "$P" --road bumpy:length=1
check_fails bad_road_key 2 "unknown key 'depth'" run "$P" --road pothole:depth=1
check_fails bad_road_value 2 "height=abc is not a number" run "$P" --road bump:height=abc
check_fails bad_road_length 2 "length=0 must be > 0" run "$P" --road bump:length=0
check_fails missing_road 2 "--road SPEC is required" run "$P"
check_fails bad_dt 2 "--dt '0': must be > 0" step "$P" --dt 0
check_fails bad_dt_negative 2 "--dt '-1': must be > 0" step "$P" --dt -1
check_fails bad_duration 2 "--duration '0': must be > 0" step "$P" --duration 0
check_fails bad_speed 2 "--speed '-20': must be > 0" step "$P" --speed -20
check_fails bad_dt_text 2 "--dt 'fast': expected a finite number" step "$P" --dt fast
check_fails bad_channel 2 "unknown output 'nose'" step "$P" --channels nose
check_fails bad_channel_suggest 2 "--channels: unknown output 'tyre_forse2' \\(did you mean 'tyre_force2'" step "$P" --channels tyre_forse2
check_fails bad_channel_ratio 2 "'seat_to_head1' is a ratio of two responses" step "$P" --channels seat_to_head1
check_fails bad_channel_empty_head 2 "seat 3 is empty" step "$P" --set seat.3.occupied=false --channels head3
check_fails bad_hold 2 "--hold 'cubic'" step "$P" --hold cubic
check_fails bad_weighting 2 "--weighting 'Wz'" step "$P" --weighting Wz
check_fails profile_missing 2 "cannot open" run "$P" --road profile:file=$T/nope.csv
printf '0,0\n1,0.1\n1,0.2\n' > "$T/bad1.csv"
check_fails profile_not_increasing 2 "bad1.csv:3: distance" run "$P" --road "profile:file=$T/bad1.csv"
printf 'x,y\n0,0\n1,zz\n' > "$T/bad2.csv"
check_fails profile_bad_number 2 "bad2.csv:3: expected" run "$P" --road "profile:file=$T/bad2.csv"
check_fails step_no_partial 2 "unknown road" run "$P" --road nope -o "$T/partial.csv"
check_no_file step_no_partial_file "$T/partial.csv"

# Nonlinear run: reports the distance to the linearized run.
if check_ok step_nonlinear step "$P" --nonlinear --set suspension.stiffness_cubic=2e6 --duration 1 --summary; then
  if grep -q "largest difference to the linearized run" "$T/out" && grep -q "x_nl - x_lin" "$T/out"; then ok step_nonlinear_report
  else notok step_nonlinear_report "$(head -c 300 "$T/out")"; fi
fi
check_fails bad_rtol 2 "--rtol '2': expected 0 < R < 1" step "$P" --nonlinear --rtol 2
