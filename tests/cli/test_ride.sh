#!/bin/sh
# Command-line tests of `modal ride`: the paper's vehicle against golden text,
# CSV and JSON (numeric tolerance), the CSV contract, the figures against each
# other and against `modal comfort`, the exposure, empty seats, the filters,
# and every bad input.
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"

# value of quantity Q at location L in a ride CSV:  rget FILE Q L
rget() { awk -F, -v q="$2" -v l="$3" '$1 == q && $2 == l { print $3; exit }' "$1"; }
# |a - b| <= rtol |b|
near() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b; exit !(d <= r * s) }'; }
# words of a text report as CSV fields, for csv_compare
words() { sed -e 's/^ *//' -e 's/  */,/g' "$1"; }
# a JSON document flattened to "path,value" lines (modal_version left out)
flat() {
  /usr/bin/python3 -c '
import json, sys
def walk(p, v):
    if isinstance(v, dict):
        for k in v:
            if k != "modal_version":
                walk(p + "." + k, v[k])
    elif isinstance(v, list):
        for i, x in enumerate(v):
            walk(p + "[%d]" % i, x)
    else:
        print("%s,%s" % (p, "null" if v is None else v))
walk("", json.load(open(sys.argv[1])))' "$1"
}

# ---- golden files: text, CSV, JSON (10 digits; 1e-6 relative; the roll of
# the symmetric car is rounding noise, written as an exact 0 with a note) ----
check_ok ride_text ride "$P"
sed 's|^modal ride: [^,]*,|modal ride: PARAMS,|' "$T/out" >"$T/ride.txt"
words "$T/ride.txt" >"$T/got.csv"; words "$FIX/ride_paper.txt" >"$T/want.csv"
csv_compare ride_text_golden "$T/got.csv" "$T/want.csv" 1e-6 0
check_ok ride_csv ride "$P" --format csv
cp "$T/out" "$T/ride.csv"
csv_compare ride_csv_golden "$T/ride.csv" "$FIX/ride_paper.csv" 1e-6 0
check_ok ride_json ride "$P" --format json
cp "$T/out" "$T/ride.json"
flat "$T/ride.json" | sed 's|^.source,.*|.source,PARAMS|' >"$T/got.csv"
flat "$FIX/ride_paper.json" >"$T/want.csv"
csv_compare ride_json_golden "$T/got.csv" "$T/want.csv" 1e-6 0
/usr/bin/python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["modal_version"] == sys.argv[2].split()[1]
assert d["units"]["aw_z"] == "m/s^2" and d["units"]["msdv"] == "m/s^1.5" and d["units"]["tyre_load_rms"] == "N"
assert len(d["seats"]) == 4 and len(d["wheels"]) == 4 and d["seats"][1]["comfort"]' "$T/ride.json" "$("$MODAL" --version)" 2>"$T/py" \
  && ok ride_json_version_units || notok ride_json_version_units "$(cat "$T/py")"

# ---- the CSV contract ----
[ "$(csv_head "$T/ride.csv")" = "quantity,location,value,unit" ] && ok ride_csv_header || notok ride_csv_header "$(csv_head "$T/ride.csv")"
[ "$(csv_rows "$T/ride.csv")" -eq 60 ] && ok ride_csv_rows || notok ride_csv_rows "$(csv_rows "$T/ride.csv") rows"
q=$(csv_data "$T/ride.csv" | tail -n +2 | cut -d, -f1 | sort -u | tr '\n' ' ')
[ "$q" = "a8 av_total aw_rx aw_ry aw_z hgcz msdv seat_pct seat_travel_rms suspension_rms tyre_load_ratio tyre_load_rms vdv_est " ] \
  && ok ride_csv_quantities || notok ride_csv_quantities "$q"
csv_data "$T/ride.csv" | awk -F, 'NR > 1 { u[$1] = u[$1] == "" ? $4 : u[$1]; if (u[$1] != $4) exit 1 }
  END { exit !(u["aw_z"] == "m/s^2" && u["aw_rx"] == "rad/s^2" && u["seat_pct"] == "%" && u["vdv_est"] == "m/s^1.75" &&
               u["msdv"] == "m/s^1.5" && u["seat_travel_rms"] == "m" && u["tyre_load_rms"] == "N" && u["tyre_load_ratio"] == "1") }' \
  && ok ride_csv_units || notok ride_csv_units "inconsistent or wrong units"

# ---- the figures against each other and against modal comfort ----
check_ok ride_comfort_ref comfort "$P" --format csv
cp "$T/out" "$T/comfort.csv"
cget() { awk -F, -v l="$2" '$1 == l { print $2; exit }' "$1"; }
near "$(rget "$T/ride.csv" aw_z seat2)" "$(cget "$T/comfort.csv" seat2)" 1e-9 &&
near "$(rget "$T/ride.csv" aw_z head3)" "$(cget "$T/comfort.csv" head3)" 1e-9 \
  && ok ride_aw_is_comfort || notok ride_aw_is_comfort "$(rget "$T/ride.csv" aw_z seat2) vs $(cget "$T/comfort.csv" seat2)"
for a in 1 2; do
  s=$(rget "$T/ride.csv" aw_z seat$a); f=$(rget "$T/ride.csv" aw_z floor$a)
  rx=$(rget "$T/ride.csv" aw_rx seat$a); ry=$(rget "$T/ride.csv" aw_ry seat$a)
  near "$(rget "$T/ride.csv" seat_pct seat$a)" "$(awk -v s="$s" -v f="$f" 'BEGIN { printf "%.12g", 100 * s / f }')" 1e-9 || { notok ride_seat_pct "seat$a"; break; }
  near "$(rget "$T/ride.csv" av_total seat$a)" \
       "$(awk -v s="$s" -v f="$f" -v x="$rx" -v y="$ry" 'BEGIN { printf "%.12g", sqrt(s*s + 0.63*0.63*x*x + 0.4*0.4*y*y + 0.4*0.4*f*f) }')" 1e-9 \
    || { notok ride_av_total "seat$a"; break; }
  near "$(rget "$T/ride.csv" a8 seat$a)" "$s" 1e-9 || { notok ride_a8_8h "seat$a"; break; }
done && ok ride_derived_figures
# A(8) of 2 h is half the 8 h one; the estimated VDV goes with T^(1/4)
check_ok ride_exposure_2h ride "$P" --format csv --exposure 2h
near "$(rget "$T/out" a8 seat1)" "$(awk -v a="$(rget "$T/ride.csv" a8 seat1)" 'BEGIN { printf "%.12g", a / 2 }')" 1e-9 &&
near "$(rget "$T/out" vdv_est seat1)" "$(awk -v a="$(rget "$T/ride.csv" vdv_est seat1)" 'BEGIN { printf "%.12g", a / sqrt(2) }')" 1e-9 &&
near "$(rget "$T/out" aw_z seat1)" "$(rget "$T/ride.csv" aw_z seat1)" 1e-12 \
  && ok ride_exposure_scaling || notok ride_exposure_scaling "$(rget "$T/out" a8 seat1)"
check_ok ride_exposure_min ride "$P" --format csv --exposure 120min
cp "$T/out" "$T/min.csv"
check_ok ride_exposure_s ride "$P" --format csv --exposure 7200s
cmp -s "$T/out" "$T/min.csv" && ok ride_exposure_units_agree || notok ride_exposure_units_agree "120min differs from 7200s"
# health and comfort words in the report
for w in 'occupant 1 (seat 1, front left)' 'SEAT % (ISO 10326-1)' 'in the caution zone (0.43-0.86 m/s^2)' \
         'MSDV' 'seat frame mass below the cushion' 'wheels' 'a little uncomfortable'; do
  grep -qF "$w" "$T/ride.txt" || { notok ride_text_content "no '$w'"; break; }
done && ok ride_text_content

# ---- an empty seat has no rows; the wheels keep theirs ----
check_ok ride_empty_seat ride "$P" --set seat.2.occupied=false --format csv
awk -F, '$2 ~ /^(seat|head|floor)2$/ { exit 1 }' "$T/out" && [ "$(grep -c ',wheel' "$T/out")" -eq 12 ] \
  && [ "$(csv_rows "$T/out")" -eq 48 ] && ok ride_empty_seat_rows || notok ride_empty_seat_rows "$(grep -c ',seat2\|,head2' "$T/out") rows of seat 2"
check_ok ride_empty_seat_json ride "$P" --set seat.2.occupied=false --format json
/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert [s["seat"] for s in d["seats"]]==[1,3,4]' "$T/out" \
  && ok ride_empty_seat_json_seats || notok ride_empty_seat_json_seats "seats"
check_ok ride_empty_seat_text ride "$P" --set seat.2.occupied=false
grep -q 'occupant 2' "$T/out" && notok ride_empty_seat_text_none "occupant 2 printed" || ok ride_empty_seat_text_none

# ---- the filters: what is computed and written ----
check_ok ride_filter ride "$P" --format csv --quantities seat_pct,tyre_load_ratio --locations seat1,wheel3
[ "$(csv_data "$T/out" | tail -n +2 | cut -d, -f1,2 | tr '\n' ' ')" = "seat_pct,seat1 tyre_load_ratio,wheel3 " ] \
  && ok ride_filter_rows || notok ride_filter_rows "$(cat "$T/out")"
near "$(rget "$T/out" seat_pct seat1)" "$(rget "$T/ride.csv" seat_pct seat1)" 1e-5 \
  && ok ride_filter_same_value || notok ride_filter_same_value "$(rget "$T/out" seat_pct seat1)"
check_ok ride_filter_file ride "$P" --format csv --quantities aw_z --locations head4 -o "$T/f.csv"
[ "$(cat "$T/f.csv")" = "# units: value=the unit column of its row
quantity,location,value,unit
aw_z,head4,$(rget "$T/ride.csv" aw_z head4),m/s^2" ] && ok ride_filter_file_content || notok ride_filter_file_content "$(cat "$T/f.csv")"

# the text report shows the locations asked for, no others
check_ok ride_filter_text ride "$P" --locations head1,wheel2
grep -q 'head a_w,z (Wk)' "$T/out" && ! grep -q 'seat a_w,z\|occupant 2\|floor a_w\|SEAT %' "$T/out" \
  && grep -q '^  2 rear left' "$T/out" && ! grep -q '^  [134] ' "$T/out" \
  && ok ride_filter_text_rows || notok ride_filter_text_rows "$(cat "$T/out")"

# ---- the noise floor: the roll of the symmetric car on one profile is an
# exact 0 with a note in every format; a car made asymmetric keeps its roll ----
[ "$(rget "$T/ride.csv" aw_rx seat1)" = 0 ] && grep -q '^# note: written as 0 at the noise floor.*roll a_w (We) at 4 seats' "$T/ride.csv" \
  && grep -q '^note: written as 0 at the noise floor' "$T/ride.txt" \
  && /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["seats"][0]["aw_rx"] == 0 and any("roll a_w" in n for n in d["notes"])' "$T/ride.json" \
  && ok ride_noise_roll_zero || notok ride_noise_roll_zero "$(rget "$T/ride.csv" aw_rx seat1)"
check_ok ride_noise_asymmetric ride "$P" --format csv --set seat.1.stiffness=20000
awk -v v="$(rget "$T/out" aw_rx seat1)" 'BEGIN { exit !(v > 1e-4) }' && ! grep -q '^# note' "$T/out" \
  && ok ride_noise_asymmetric_roll || notok ride_noise_asymmetric_roll "aw_rx $(rget "$T/out" aw_rx seat1)"

# ---- bad input: status 2, a message naming the argument, no output file ----
check_fails ride_exposure_zero 2 "--exposure '0': expected a duration > 0" ride "$P" --exposure 0 -o "$T/bad.csv"
check_fails ride_exposure_zero_h 2 "--exposure '0h': the exposure must be > 0" ride "$P" --exposure 0h
check_fails ride_exposure_unit 2 "--exposure '5x': expected a duration > 0 with a unit h, min or s" ride "$P" --exposure 5x
check_fails ride_exposure_negative 2 "--exposure '-2h'" ride "$P" --exposure -2h
check_fails ride_exposure_no_unit 2 "--exposure '8': expected a duration" ride "$P" --exposure 8
check_fails ride_exposure_missing 2 "--exposure needs a value" ride "$P" --exposure
check_fails ride_bad_quantity 2 "--quantities: quantity 'seat_travel': unknown \\(did you mean 'seat_travel_rms'" ride "$P" --quantities seat_travel
check_fails ride_bad_quantity_empty 2 "--quantities 'aw_z,': empty" ride "$P" --quantities aw_z,
check_fails ride_bad_location 2 "--locations 'seat5': unknown location" ride "$P" --locations seat5
check_fails ride_bad_location_name 2 "--locations 'tyre1': unknown location" ride "$P" --locations tyre1
check_fails ride_empty_seat_location 2 "--locations 'head2': seat 2 is empty" ride "$P" --set seat.2.occupied=false --locations head2
check_fails ride_bad_speed 2 "--speed '0'" ride "$P" --speed 0
check_fails ride_bad_points 2 "--points 1024" ride "$P" --points 1024
check_fails ride_bad_road 2 "--road 'Z'" ride "$P" --road Z
check_fails ride_speeds_not_taken 2 "unknown option '--speeds'" ride "$P" --speeds 5:10:2
check_no_file ride_bad_no_file "$T/bad.csv"
