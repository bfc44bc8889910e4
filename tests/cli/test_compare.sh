#!/bin/sh
# CLI tests of `modal compare`: two designs side by side, the best marked,
# bad input before any work.
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"
printf '[seat]\nstiffness = 9000\ndamping = 400\n' > "$T/soft.ini"
printf '[seat]\nstiffness = -5\n' > "$T/broken.ini"

check_fails compare_one_file 2 "two or more parameter files" compare "$P"
check_fails compare_missing_file 2 "nothere.ini" compare "$P" "$T/nothere.ini" -o "$T/x.csv"
check_no_file compare_missing_no_file "$T/x.csv"
check_fails compare_invalid_design 2 "broken.ini.*stiffness" compare "$P" "$T/broken.ini"
check_fails compare_bad_option 2 "unknown option '--bogus'" compare "$P" "$T/soft.ini" --bogus
check_fails compare_bad_criterion 2 "--minimize 'x': unknown criterion" \
    compare "$P" "$T/soft.ini" --minimize x
check_fails compare_bad_set 2 "seat.stifness" compare "$P" "$T/soft.ini" --set seat.stifness=1

if check_ok compare_csv compare "$P" "$T/soft.ini" --format csv -o "$T/cmp.csv"; then
    if csv_head "$T/cmp.csv" | grep -q '^design,f_bounce_hz,f_seat_hz,f_head_hz,seat1_aw,.*,head_aw_mean,best$' &&
       [ "$(csv_rows "$T/cmp.csv")" -eq 2 ] && csv_units "$T/cmp.csv" | grep -q '^# units: f_bounce_hz=Hz, .*, head_aw_mean=m/s^2$'; then
        ok compare_csv_shape; else notok compare_csv_shape "$(cat "$T/cmp.csv")"; fi
    # the softer, better-damped seat gives the lower head a_w: it is the best
    best=$(csv_data "$T/cmp.csv" | awk -F, 'NR > 1 && $NF == 1 { print $1 }')
    case $best in *soft.ini) ok compare_best_marked ;; *) notok compare_best_marked "best '$best'" ;; esac
fi

# Each design's figures are those of a one-option sweep of the same file.
if check_ok compare_ref_sweep sweep "$T/soft.ini" --vary seat.mass=90 --format csv -o "$T/sw.csv"; then
    got=$(csv_data "$T/cmp.csv" | awk -F, 'NR == 3 { print $14 }')   # head_aw_max of soft.ini
    want=$(csv_data "$T/sw.csv" | awk -F, 'NR == 2 { print $14 }')   # column 14 after the varied key
    if [ -n "$got" ] && [ "$got" = "$want" ]; then ok compare_matches_sweep; else notok compare_matches_sweep "$got vs $want"; fi
fi

if check_ok compare_text compare "$P" "$T/soft.ini" --road D --speed 25; then
    if grep -q "best (lowest head_aw_max): .*soft.ini" "$T/out" && grep -q "class D" "$T/out" &&
       grep -q "^head_aw_max .*\*" "$T/out"; then
        ok compare_text_table; else notok compare_text_table "$(head -c 500 "$T/out")"; fi
fi
if check_ok compare_json compare "$P" "$T/soft.ini" "$P" --format json --minimize f_head_hz; then
    if if [ -x /usr/bin/python3 ]; then
           /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["designs"])==3 and d["criterion"]=="f_head_hz"' "$T/out" 2>/dev/null
       else
           [ "$(grep -c '"design": ' "$T/out")" -eq 3 ] && grep -q '"criterion": "f_head_hz"' "$T/out"
       fi; then
        ok compare_json_valid; else notok compare_json_valid "$(head -c 300 "$T/out")"; fi
fi

# standard input is named "<stdin>", as every other command names it
"$MODAL" compare - "$P" --format csv < "$P" > "$T/stdin.csv" 2>"$T/stdin.err"
csv_data "$T/stdin.csv" | cut -d, -f1 | grep -qx '<stdin>' && ! csv_data "$T/stdin.csv" | cut -d, -f1 | grep -qx -- '-' \
  && ok compare_stdin_named || notok compare_stdin_named "$(csv_data "$T/stdin.csv" | cut -d, -f1 | tr '\n' ' ')"
