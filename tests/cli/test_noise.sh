#!/bin/sh
# The noise floor (modal/noise.h), one rule in every output: values at most
# 1e-8 of the largest of their kind are written as 0 with a note.  The
# paper's car is symmetric left to right and driven by one profile, so its
# roll is zero; computed, it is rounding noise of ~1e-13.
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"
PY=python3; [ -x /usr/bin/python3 ] && PY=/usr/bin/python3

# step summary: roll's peaks and the final pitch are 0, their times none
if check_ok noise_step_json step "$P" --summary --format json; then
  $PY -c '
import json, sys
d = json.load(open(sys.argv[1]))
c = {x["name"]: x for x in d["channels"]}
r, p = c["roll"], c["pitch"]
assert r["peak_x"] == 0 and r["peak_v"] == 0 and r["peak_a"] == 0 and r["final_x"] == 0, r
assert r["peak_x_time"] is None and "noise floor" in r["peak_x_time_null_reason"], r
assert p["final_x"] == 0 and p["peak_x"] > 0.08, p
assert c["body_bounce"]["final_x"] == 0.3
n = " ".join(d["notes"])
assert "noise floor" in n and "peak x of roll" in n and "final x of pitch, roll" in n, n
' "$T/out" && ok noise_step_json_zeros || notok noise_step_json_zeros "$(head -c 400 "$T/out")"
fi
if check_ok noise_step_text step "$P" --summary --duration 5; then
  grep -Eq '^roll +0 +- +0 +- +0 +- +0\.000 +0$' "$T/out" && grep -q '^note: written as 0 at the noise floor .*peak x of roll' "$T/out" \
    && ok noise_step_text_zeros || notok noise_step_text_zeros "$(grep -e '^roll' -e '^note' "$T/out")"
fi

# roll alone against a translation: judged through the body's arm
if check_ok noise_step_roll_seat step "$P" --summary --format json --channels roll,seat1 --duration 3; then
  $PY -c 'import json,sys; d=json.load(open(sys.argv[1])); r=d["channels"][0]; assert r["name"]=="roll" and r["peak_x"]==0 and r["peak_a"]==0' "$T/out" \
    && ok noise_step_roll_against_seat || notok noise_step_roll_against_seat "$(head -c 300 "$T/out")"
fi

# frf: roll is 0 (magnitude and phase) at every frequency, with the note; pitch is not
if check_ok noise_frf frf "$P" --points 50 --outputs pitch,roll; then
  csv_data "$T/out" | awk -F, 'NR > 1 && ($4 != 0 || $5 != 0 || $2 <= 0) { exit 1 }' \
    && grep -q '^# note: written as 0 at the noise floor (|value| <= 1e-08 times the largest response (a rotation times the body.s arm) at the same frequency): roll (at 50 of 50 frequencies' "$T/out" \
    && ok noise_frf_roll_zero || notok noise_frf_roll_zero "$(head -3 "$T/out")"
fi
# roll asked alone: judged against the body's motion, computed for the scale
if check_ok noise_frf_roll_alone frf "$P" --points 5 --outputs roll; then
  csv_data "$T/out" | awk -F, 'NR > 1 && $2 != 0 { exit 1 }' && ok noise_frf_roll_alone_zero || notok noise_frf_roll_alone_zero "$(csv_data "$T/out")"
fi
# pitch at 0 Hz is zero too (every wheel rises together), judged against the seat through the arm
if check_ok noise_frf_dc frf "$P" --spacing lin --fmin 0 --fmax 1 --points 2 --outputs pitch,roll,seat1; then
  csv_data "$T/out" | awk -F, 'NR == 2 { exit !($2 == 0 && $4 == 0 && $6 > 0.99) }' \
    && ok noise_frf_pitch_at_dc || notok noise_frf_pitch_at_dc "$(csv_data "$T/out")"
fi
# independent tracks excite roll: nothing is zeroed
if check_ok noise_frf_independent frf "$P" --points 20 --outputs pitch,roll --road-case independent; then
  grep -q '^# note' "$T/out" && notok noise_frf_independent_no_note "$(grep '^# note' "$T/out")" || ok noise_frf_independent_no_note
fi

# comfort: a_w of roll 0, no peak frequency, the note (text, CSV, JSON)
if check_ok noise_comfort comfort "$P" --outputs seat1,pitch,roll; then
  grep -Eq '^roll +0\.0000 +0\.0000 +-( |$)' "$T/out" && grep -q '^note: .*roll: a_w and r.m.s.' "$T/out" \
    && ok noise_comfort_text || notok noise_comfort_text "$(cat "$T/out")"
fi
if check_ok noise_comfort_json comfort "$P" --outputs seat1,pitch,roll --format json; then
  $PY -c '
import json, sys
d = json.load(open(sys.argv[1]))
r = d["results"][0]["locations"][2]
assert r["location"] == "roll" and r["aw_rms"] == 0 and r["f_peak_hz"] is None and d["notes"], d
' "$T/out" && ok noise_comfort_json_zero || notok noise_comfort_json_zero "$(head -c 400 "$T/out")"
fi

# statics: the roll of the symmetric car (5e-17 rad computed) is 0
if check_ok noise_static static "$P" --format json; then
  $PY -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["dofs"]["roll"] == 0 and d["dofs"]["pitch"] > 0.002 and "roll" in d["notes"][0], d["notes"]
' "$T/out" && ok noise_static_roll || notok noise_static_roll "$(head -c 300 "$T/out")"
fi
# an asymmetric car (seat 2 empty) has a static roll: not zeroed
if check_ok noise_static_asym static "$P" --format csv --set seat.2.occupied=false; then
  csv_data "$T/out" | awk -F, '$1 == "roll" { exit !($3 > 1e-6 || $3 < -1e-6) }' && ! grep -q '^# note' "$T/out" \
    && ok noise_static_asymmetric_kept || notok noise_static_asymmetric_kept "$(grep -e '^roll' -e '^# note' "$T/out")"
fi

# modes: the roll share of the bounce mode; mode shapes: roll in the bounce mode
if check_ok noise_modes modes "$P" --format json; then
  $PY -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["modes"][0]["energy"]["roll"] == 0 and "energy shares" in d["notes"][0], d.get("notes")
' "$T/out" && ok noise_modes_energy || notok noise_modes_energy "$(grep -m2 -e roll -e notes "$T/out")"
fi
if check_ok noise_shapes shapes "$P" --modes 1,11 --format json; then
  $PY -c '
import json, sys
d = json.load(open(sys.argv[1]))
i = d["dofs"].index("roll"); j = d["dofs"].index("pitch")
assert d["modes"][0]["shape"][i] == 0 and d["modes"][0]["shape"][j] != 0, d["modes"][0]
assert d["modes"][1]["shape"][i] > 0 and d["modes"][1]["shape"][j] == 0
assert "roll in mode 1" in d["notes"][0]
' "$T/out" && ok noise_shapes_entries || notok noise_shapes_entries "$(head -c 300 "$T/out")"
fi

# an entry written as 0 at the noise floor is 0, never -0 (shapes: the sign
# convention multiplies it by -1), in CSV, text and JSON
check_ok noise_shapes_no_negative_zero shapes "$DATA/params.ini" --format csv
csv_data "$T/out" | grep -Eq '(^|,)-0(,|$)' && notok noise_shapes_no_negative_zero_csv "$(csv_data "$T/out" | grep -E '(^|,)-0(,|$)' | head -2)" || ok noise_shapes_no_negative_zero_csv
check_ok noise_shapes_text shapes "$DATA/params.ini" --modes 15
grep -Eq '(^| )-0( |$)' "$T/out" && notok noise_shapes_no_negative_zero_text "$(grep -E '(^| )-0( |$)' "$T/out" | head -2)" || ok noise_shapes_no_negative_zero_text
check_ok noise_shapes_json shapes "$DATA/params.ini" --modes 15 --format json
grep -Eq -- '-0(\.0)?[,\s]*$' "$T/out" && notok noise_shapes_no_negative_zero_json "$(grep -E -- '-0(\.0)?[, ]*$' "$T/out" | head -2)" || ok noise_shapes_no_negative_zero_json
