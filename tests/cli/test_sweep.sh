#!/bin/sh
# CLI tests of `modal sweep`: bad input stops before any work (status 2 and a
# message, no output file), output formats, and shards whose union is the
# full sweep.
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"

# json_ok FILE PYEXPR GREP ROWS: FILE parses as JSON and PYEXPR holds for it
# (d); without python3, FILE has the GREP line and ROWS "option" objects.
json_ok() {
    if [ -x /usr/bin/python3 ]; then
        /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$1" 2>/dev/null
    else
        grep -q "$3" "$1" && [ "$(grep -c '{"option": ' "$1")" -ge "$4" ]
    fi
}

# ---- bad input: status 2, a message naming the problem, nothing written ----
check_fails sweep_no_vary 2 "give at least one --vary" sweep "$P"
check_fails sweep_unknown_key 2 "unknown parameter 'seat.stifness'.*did you mean 'seat.stiffness'" \
    sweep "$P" --vary seat.stifness=8000:30000:3 -o "$T/bad.csv"
check_no_file sweep_unknown_key_no_file "$T/bad.csv"
check_fails sweep_negative_stiffness 2 "option 1 \(seat.stiffness=-1000\).*seat.stiffness" \
    sweep "$P" --vary seat.stiffness=-1000:5000:3 -o "$T/bad.csv"
check_no_file sweep_negative_no_file "$T/bad.csv"
check_fails sweep_negative_in_grid 2 "option 2 \(seat.stiffness=1000, suspension.damping=-1\)" \
    sweep "$P" --vary seat.stiffness=1000,2000 --vary suspension.damping=5,-1
check_fails sweep_range_two_fields 2 "range '1000:2000'.*start:stop:count" \
    sweep "$P" --vary seat.stiffness=1000:2000
check_fails sweep_range_bad_count 2 "range '1000:2000:x'.*count" \
    sweep "$P" --vary seat.stiffness=1000:2000:x
check_fails sweep_range_count_one 2 "range '1000:2000:1'" \
    sweep "$P" --vary seat.stiffness=1000:2000:1
check_fails sweep_range_bad_number 2 "range '1e3,abc'.*'abc' is not a finite number" \
    sweep "$P" --vary seat.stiffness=1e3,abc
check_fails sweep_log_nonpositive 2 "log range needs start > 0" \
    sweep "$P" --vary seat.stiffness=log:0:100:3
check_fails sweep_vary_no_equals 2 "expected KEY=RANGE" sweep "$P" --vary seat.stiffness
check_fails sweep_vary_twice_same 2 "seat.stiffness given twice" \
    sweep "$P" --vary seat.stiffness=1,2 --vary seat.stiffness=3,4
check_fails sweep_three_vary 2 "at most 2 --vary" \
    sweep "$P" --vary seat.stiffness=1,2 --vary seat.damping=3,4 --vary seat.mass=5,6
for s in 0/4 5/4 1-4 x/2 2 1/0; do
    check_fails "sweep_bad_shard_$s" 2 "--shard '$s': expected I/N" \
        sweep "$P" --vary seat.stiffness=1000:2000:3 --shard "$s" -o "$T/bad.csv"
done
check_no_file sweep_bad_shard_no_file "$T/bad.csv"
check_fails sweep_bad_criterion 2 "--minimize 'comfort': unknown criterion" \
    sweep "$P" --vary seat.stiffness=1000:2000:3 --minimize comfort
check_fails sweep_step_criterion 2 "head_acc_peak needs --with-step" \
    sweep "$P" --vary seat.stiffness=1000:2000:3 --minimize head_acc_peak
check_fails sweep_bad_road 2 "--road 'Q': unknown ISO 8608 road class" \
    sweep "$P" --vary seat.stiffness=1000:2000:3 --road Q
check_fails sweep_bad_speed 2 "--speed '0'" sweep "$P" --vary seat.stiffness=1000:2000:3 --speed 0
check_fails sweep_road_and_gd 2 "--road and --road-gd" \
    sweep "$P" --vary seat.stiffness=1000:2000:3 --road D --road-gd 1e-4

# ---- output -------------------------------------------------------------------
if check_ok sweep_csv sweep "$P" --vary seat.stiffness=8000:30000:5 --format csv -o "$T/full.csv"; then
    csv_head "$T/full.csv" > "$T/head"
    echo "seat.stiffness,f_bounce_hz,f_seat_hz,f_head_hz,seat1_aw,seat2_aw,seat3_aw,seat4_aw,head1_aw,head2_aw,head3_aw,head4_aw,seat_aw_max,head_aw_max,seat_aw_mean,head_aw_mean" > "$T/want"
    if cmp -s "$T/head" "$T/want"; then ok sweep_csv_header; else notok sweep_csv_header "$(cat "$T/head")"; fi
    n=$(csv_rows "$T/full.csv")
    if [ "$n" -eq 5 ]; then ok sweep_csv_rows; else notok sweep_csv_rows "$n rows, want 5"; fi
    first=$(csv_data "$T/full.csv" | sed -n 2p | cut -d, -f1); last=$(csv_data "$T/full.csv" | sed -n 6p | cut -d, -f1)
    if [ "$first" = 8000 ] && [ "$last" = 30000 ]; then ok sweep_csv_ends; else notok sweep_csv_ends "$first .. $last"; fi
    if grep -q "best (lowest head_aw_max): option 1: seat.stiffness=8000" "$T/err"; then
        ok sweep_csv_best_on_stderr; else notok sweep_csv_best_on_stderr "$(cat "$T/err")"; fi
    if [ "$(head -1 "$T/full.csv")" = "# units: seat.stiffness=N/m, f_bounce_hz=Hz, f_seat_hz=Hz, f_head_hz=Hz, seat1_aw=m/s^2, seat2_aw=m/s^2, seat3_aw=m/s^2, seat4_aw=m/s^2, head1_aw=m/s^2, head2_aw=m/s^2, head3_aw=m/s^2, head4_aw=m/s^2, seat_aw_max=m/s^2, head_aw_max=m/s^2, seat_aw_mean=m/s^2, head_aw_mean=m/s^2" ]; then
        ok sweep_csv_units; else notok sweep_csv_units "$(head -1 "$T/full.csv")"; fi
fi

# One option equal to the paper's seat: a_w as `modal comfort` gives it.
if check_ok sweep_one_option sweep "$P" --vary seat.stiffness=15000 --format csv -o "$T/one.csv" &&
   check_ok sweep_comfort_ref comfort "$P" --road C --format csv -o "$T/comfort.csv"; then
    want=$(grep '^head2,' "$T/comfort.csv" | cut -d, -f2)
    got=$(csv_data "$T/one.csv" | sed -n 2p | cut -d, -f10)
    if awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * b) }'; then
        ok sweep_matches_comfort; else notok sweep_matches_comfort "head2 a_w $got vs comfort $want"; fi
fi

# Shards: their rows, concatenated in order, are the full sweep's rows, and
# `--merge` of the shard files (given in any order) is the full sweep's CSV
# byte for byte, with the same best on stderr.  5 options in 1, 2, 3 and 7
# shards (shards 1/7 and 4/7 are empty), and a 5 x 3 grid.
"$MODAL" sweep "$P" --vary seat.stiffness=8000:30000:5 --format csv -o "$T/full.csv" 2>"$T/full.err"
"$MODAL" sweep "$P" --vary seat.stiffness=8000:30000:5 --vary seat.damping=100:2000:3 \
    --format csv -o "$T/grid.csv" 2>"$T/grid.err"
for grid in full grid; do
    if [ "$grid" = full ]; then vary="--vary seat.stiffness=8000:30000:5"
    else vary="--vary seat.stiffness=8000:30000:5 --vary seat.damping=100:2000:3"; fi
    for n in 1 2 3 7; do
        files=""; : > "$T/union.csv"; head -2 "$T/$grid.csv" > "$T/union.csv" # units, header
        for i in $(seq 1 "$n"); do
            # shellcheck disable=SC2086
            if check_ok "sweep_${grid}_shard_$i/$n" sweep "$P" $vary --format csv \
                --shard "$i/$n" -o "$T/shard$i.csv"; then
                grep -v '^#' "$T/shard$i.csv" | tail -n +2 >> "$T/union.csv"
                files="$T/shard$i.csv $files" # reversed: the order does not matter
            fi
        done
        if cmp -s "$T/union.csv" "$T/$grid.csv"; then ok "sweep_${grid}_shards_${n}_union_bytes"
        else notok "sweep_${grid}_shards_${n}_union_bytes" "differ"; fi
        # shellcheck disable=SC2086
        if check_ok "sweep_${grid}_merge_$n" sweep --merge $files -o "$T/merged.csv"; then
            if cmp -s "$T/merged.csv" "$T/$grid.csv"; then ok "sweep_${grid}_merge_${n}_bytes"
            else notok "sweep_${grid}_merge_${n}_bytes" "$(diff "$T/merged.csv" "$T/$grid.csv" | head -5)"; fi
            if cmp -s "$T/err" "$T/$grid.err"; then ok "sweep_${grid}_merge_${n}_best"
            else notok "sweep_${grid}_merge_${n}_best" "$(cat "$T/err") vs $(cat "$T/$grid.err")"; fi
        fi
    done
done
# an empty shard: its two comment lines around the units line and header, nothing else
"$MODAL" sweep "$P" --vary seat.stiffness=8000:30000:5 --format csv --shard 4/7 -o "$T/empty.csv" 2>/dev/null
if [ "$(wc -l < "$T/empty.csv")" -eq 4 ] &&
   sed -n 1p "$T/empty.csv" | grep -Eq '^# modal sweep shard 4/7: options none of 5; sweep [0-9a-f]{16}; minimize head_aw_max; modal [0-9]+[.][0-9]+[.][0-9]+$' &&
   [ "$(sed -n 2,3p "$T/empty.csv")" = "$(head -2 "$T/full.csv")" ] &&
   [ "$(sed -n 4p "$T/empty.csv")" = "# end of modal sweep shard 4/7: 0 rows; best: none" ]; then
    ok sweep_empty_shard_file
else notok sweep_empty_shard_file "$(cat "$T/empty.csv")"; fi

# A row is the single command's figures: the sweep computes a_w without the
# damped eigensolution where it can (lib/fastride.c), `modal comfort` with
# it; they agree to 1e-9 (a symmetric car, an asymmetric one, no tyre damping).
for set in seat.stiffness=12000 seat.2.stiffness=21000 wheel.tyre_damping=0; do
    key=${set%%=*}; val=${set#*=}
    if "$MODAL" sweep "$P" --vary "$key=$val,$val" --format csv -o "$T/one.csv" 2>/dev/null &&
       "$MODAL" comfort "$P" --set "$set" --format csv > "$T/c.csv" 2>/dev/null; then
        echo "seat1,seat2,seat3,seat4,head1,head2,head3,head4" > "$T/want.csv"
        awk -F, '$1 ~ /^(seat|head)[1-4]$/ { v[$1] = $2 }
            END { print v["seat1"] "," v["seat2"] "," v["seat3"] "," v["seat4"] "," v["head1"] "," v["head2"] "," v["head3"] "," v["head4"] }' \
            "$T/c.csv" >> "$T/want.csv"
        echo "seat1,seat2,seat3,seat4,head1,head2,head3,head4" > "$T/got.csv"
        csv_data "$T/one.csv" | awk -F, 'NR == 2 { print $5 "," $6 "," $7 "," $8 "," $9 "," $10 "," $11 "," $12 }' >> "$T/got.csv"
        csv_compare "sweep_row_is_comfort_$key" "$T/got.csv" "$T/want.csv" 1e-9 0
    else
        notok "sweep_row_is_comfort_$key" "a command failed"
    fi
done

# Threads: one worker gives the same bytes as two.
if check_ok sweep_one_thread sweep "$P" --vary seat.stiffness=8000:30000:5 --format csv --threads 1 -o "$T/t1.csv"; then
    if cmp -s "$T/t1.csv" "$T/full.csv"; then ok sweep_threads_identical; else notok sweep_threads_identical "differ"; fi
fi

# A grid, text and JSON.
if check_ok sweep_grid_text sweep "$P" --vary seat.stiffness=10000,20000 --vary seat.damping=100,300 --speed 15; then
    if grep -q "best (lowest head_aw_max): option [1-4]: seat.stiffness=[0-9]* seat.damping=[0-9]*" "$T/out" &&
       [ "$(grep -c '^ *[12]0000 ' "$T/out")" -eq 4 ]; then
        ok sweep_grid_text_rows; else notok sweep_grid_text_rows "$(head -c 600 "$T/out")"; fi
fi
if check_ok sweep_json sweep "$P" --vary seat.damping=100,300 --format json --with-step --step-duration 2; then
    if json_ok "$T/out" 'len(d["rows"]) == 2 and d["complete"] and d["best"]["head_acc_peak"] > 0' \
        '"complete": true' 2; then
        ok sweep_json_valid; else notok sweep_json_valid "$(head -c 300 "$T/out")"; fi
fi
# no progress bar when stderr is not a terminal
if check_ok sweep_no_progress sweep "$P" --vary seat.damping=100,300 -o "$T/np.txt"; then
    if grep -q "sweep \[" "$T/err"; then notok sweep_no_progress_quiet "progress on a pipe"; else ok sweep_no_progress_quiet; fi
fi

# on a terminal (script gives the sweep one): percent, rate, time left, then done
if script -qec "$MODAL sweep $P --vary seat.stiffness=8000:30000:400 --threads 1 -o $T/tty.csv" /dev/null >"$T/tty.out" 2>&1 &&
   tr '\r' '\n' <"$T/tty.out" | grep -Eq '^sweep \[#+ *\] +[0-9]+% [0-9]+/400  [0-9.e+]+/s  [0-9]+ s left' &&
   tr '\r' '\n' <"$T/tty.out" | grep -Eq '^sweep \[#{30}\] 100% 400/400  [0-9.e+]+/s  done in [0-9.]+ s'; then
    ok sweep_progress_on_terminal
else
    notok sweep_progress_on_terminal "$(tr '\r' '\n' <"$T/tty.out" | tail -3)"
fi

# Ctrl-C: the output holds the finished rows, a valid CSV, exit status 130.
interrupt_sweep "$T/int.csv" sweep "$P" --vary seat.stiffness=8000:30000:20000 --format csv
rc=$RC
if [ "$rc" -eq 130 ] && [ -f "$T/int.csv" ] && grep -q "sweep interrupted" "$T/int.err"; then
    rows=$(csv_rows "$T/int.csv")
    bad=$(csv_data "$T/int.csv" | awk -F, 'NR > 1 && NF != 16' | wc -l)
    if [ "$rows" -gt 0 ] && [ "$rows" -lt 20000 ] && [ "$bad" -eq 0 ] &&
       csv_head "$T/int.csv" | grep -q '^seat.stiffness,f_bounce_hz'; then
        ok sweep_sigint_valid_csv
    else
        notok sweep_sigint_valid_csv "$rows rows, $bad malformed"
    fi
else
    notok sweep_sigint_valid_csv "status $rc; $(head -c 200 "$T/int.err")"
fi
ls "$T"/int.csv.tmp.* >/dev/null 2>&1 && notok sweep_sigint_no_tmp "temporary file left" || ok sweep_sigint_no_tmp

# Ctrl-C while the options are still being checked: a valid file without
# rows, said so, exit status 130.  A background job starts with SIGINT
# ignored until the sweep sets its handler, so the interrupt is repeated
# (every 0.2 s) until the sweep stops.  The check must outlast that: a
# geometry key builds every option's model in the check (~30 us each: ~6 s
# for 200000); a stiffness is checked at the corners only (200000 options
# in ~0.1 s, which let the repeated interrupt land in the rows).
"$MODAL" sweep "$P" --vary seat.longitudinal_offset=0.5:1.5:200000 --format csv -o "$T/chk.csv" 2>"$T/chk.err" &
pid=$!
for _ in $(seq 1 100); do
    kill -INT "$pid" 2>/dev/null || break
    sleep 0.2
    kill -0 "$pid" 2>/dev/null || break
done
kill -KILL "$pid" 2>/dev/null
wait "$pid"
rc=$?
if [ "$rc" -eq 130 ] && grep -q "sweep interrupted while checking the options: 0 of 200000" "$T/chk.err" &&
   [ "$(csv_rows "$T/chk.csv")" -eq 0 ] && csv_head "$T/chk.csv" | grep -q '^seat.longitudinal_offset,f_bounce_hz'; then
    ok sweep_sigint_during_check
else
    notok sweep_sigint_during_check "status $rc; $(head -c 200 "$T/chk.err")"
fi
ls "$T"/chk.csv.tmp.* >/dev/null 2>&1 && notok sweep_sigint_check_no_tmp "temporary file left" || ok sweep_sigint_check_no_tmp

# an option that passes the value checks but has no static equilibrium is refused
# before any work starts, naming the option, and leaves no file
check_fails sweep_unstable_option 2 "--vary option 2 \(seat.stiffness_cubic=-1000000000\): static equilibrium under gravity is unstable" \
  sweep "$P" --vary seat.stiffness_cubic=0,-1e9,0 --format csv -o "$T/unstable.csv"
check_no_file sweep_unstable_no_file "$T/unstable.csv"
check_fails sweep_overflow_option 2 "--vary option 1 .*overflow the model matrices" sweep "$P" --vary seat.stiffness=1e308,1
check_fails sweep_free_body_option 2 "--vary option 1 \(wheel.tyre_stiffness=0\): the stiffness set leaves a free body" \
  sweep "$P" --vary wheel.tyre_stiffness=0,300000
