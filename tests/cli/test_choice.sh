#!/bin/sh
# CLI tests of choosing in `modal sweep`: the ride columns (computed when
# named, equal to `modal ride` and `modal static`), --subject-to (feasible
# column at the bound, the best feasible, none feasible with the closest),
# --pareto (checked pair by pair from the CSV), --columns, the edge flag in
# text, CSV/stderr and JSON, shards and their merge with the marks, Ctrl-C
# with --pareto, and the bad input: golden CSV and messages in fixtures/.
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"
PY=/usr/bin/python3
GRID="--vary seat.stiffness=8000:30000:6 --vary seat.damping=300,900"
CHOICE="--subject-to seat_travel_rms_max<=0.012 --subject-to seat_sag_max<=0.2 --pareto head_aw_max,seat_travel_rms_max"

# ---- bad input: status 2, the message as in fixtures/, nothing written ----
check_fails choice_unknown_criterion 2 "unknown criterion 'seat_travl_rms_max' \(did you mean 'seat_travel_rms_max'\?\)" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --subject-to 'seat_travl_rms_max<=0.01' -o "$T/bad.csv"
same_text choice_unknown_criterion_golden "$T/err" "$FIX/sweep_bad_criterion.err"
check_fails choice_malformed_constraint 2 "expected CRIT<=VALUE or CRIT>=VALUE" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --subject-to 'seat_travel_rms_max<0.01' -o "$T/bad.csv"
same_text choice_malformed_constraint_golden "$T/err" "$FIX/sweep_bad_constraint.err"
check_no_file choice_bad_no_file "$T/bad.csv"
check_fails choice_bound_not_number 2 "bound 'abc': expected a finite number" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --subject-to 'head_aw_max<=abc'
check_fails choice_min_and_max 2 "--minimize head_aw_max and --maximize f_seat_hz: give one goal, not both" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --minimize head_aw_max --maximize f_seat_hz
check_fails choice_max_and_min 2 "--minimize [a-z_]* and --maximize [a-z_]*: give one goal" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --maximize f_seat_hz --minimize head_aw_max
check_fails choice_not_a_column 2 "--subject-to head_acc_peak needs --with-step" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --subject-to 'head_acc_peak<=5'
check_fails choice_pareto_one 2 "--pareto 'head_aw_max': expected two or three criteria" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --pareto head_aw_max
check_fails choice_pareto_four 2 "expected at most 3 criteria" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --pareto head_aw_max,seat_aw_max,f_seat_hz,av_max
check_fails choice_pareto_unknown 2 "unknown criterion 'seat_trvel_rms_max' \(did you mean 'seat_travel_rms_max'\?\)" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --pareto head_aw_max,max:seat_trvel_rms_max
check_fails choice_pareto_twice 2 "head_aw_max given twice" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --pareto head_aw_max,max:head_aw_max
check_fails choice_columns_unknown 2 "--columns 'seat1_sag,sag': unknown criterion 'sag'" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --columns seat1_sag,sag
check_fails choice_minimize_unknown 2 "--minimize 'head_aw_mx': unknown criterion \(did you mean 'head_aw_max'\?" \
  sweep "$P" --vary seat.stiffness=8000:40000:3 --minimize head_aw_mx
check_fails choice_merge_min_and_max 2 "--minimize head_aw_max and --maximize f_seat_hz: give one goal" \
  sweep --merge "$T/x.csv" --minimize head_aw_max --maximize f_seat_hz

# ---- the ride columns --------------------------------------------------------------
if check_ok choice_columns_all sweep "$P" --vary seat.stiffness=15000 --columns all --format csv -o "$T/all.csv"; then
  want="seat.stiffness,f_bounce_hz,f_seat_hz,f_head_hz,seat1_aw,seat2_aw,seat3_aw,seat4_aw,head1_aw,head2_aw,head3_aw,head4_aw,seat_aw_max,head_aw_max,seat_aw_mean,head_aw_mean,seat1_av,seat2_av,seat3_av,seat4_av,av_max,seat1_pct,seat2_pct,seat3_pct,seat4_pct,seat_pct_max,seat1_travel_rms,seat2_travel_rms,seat3_travel_rms,seat4_travel_rms,seat_travel_rms_max,wheel1_suspension_rms,wheel2_suspension_rms,wheel3_suspension_rms,wheel4_suspension_rms,suspension_rms_max,wheel1_tyre_load_ratio,wheel2_tyre_load_ratio,wheel3_tyre_load_ratio,wheel4_tyre_load_ratio,tyre_load_ratio_max,seat1_sag,seat2_sag,seat3_sag,seat4_sag,seat_sag_max,suspension_sag_max"
  [ "$(csv_head "$T/all.csv")" = "$want" ] && ok choice_columns_contract || notok choice_columns_contract "$(csv_head "$T/all.csv")"
  # against `modal ride` (the same road and band) and `modal static`
  if check_ok choice_ride_ref ride "$P" --road C --format csv -o "$T/ride.csv" &&
     check_ok choice_static_ref static "$P" --format csv -o "$T/static.csv"; then
    awk -F, -v ride="$T/ride.csv" -v stat="$T/static.csv" '
      BEGIN {
        while ((getline line < ride) > 0) { split(line, f, ","); val[f[2] "/" f[1]] = f[3] }
        while ((getline line < stat) > 0) { split(line, f, ","); if (f[2] == "element") sag[f[1]] = f[3] }
      }
      function near(a, b, what,   d, s) { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b
        if (b == "" || !(d <= 1e-6 * s + 1e-15)) { print what ": " a " vs " b; bad = 1 } }
      /^#/ { next }
      !h++ { for (i = 1; i <= NF; i++) c[$i] = i; next }
      { near($c["seat2_travel_rms"], val["seat2/seat_travel_rms"], "seat2 travel")
        near($c["wheel3_tyre_load_ratio"], val["wheel3/tyre_load_ratio"], "wheel3 tyre")
        near($c["seat1_pct"], val["seat1/seat_pct"], "seat1 pct")
        near($c["seat4_av"], val["seat4/av_total"], "seat4 av")
        near($c["wheel1_suspension_rms"], val["wheel1/suspension_rms"], "wheel1 suspension")
        near($c["seat3_sag"], sag["seat3"], "seat3 sag")
        near($c["suspension_sag_max"], sag["suspension1"], "suspension sag") }
      END { exit bad }' "$T/all.csv" >"$T/why" 2>&1 \
      && ok choice_ride_columns_match_ride_and_static || notok choice_ride_columns_match_ride_and_static "$(cat "$T/why") $(head -3 "$T/ride.csv" | tr '\n' ' ')"
  fi
fi
# a default sweep has today's columns only (nothing computed that is not asked)
check_ok choice_default_columns sweep "$P" --vary seat.stiffness=15000 --format csv -o "$T/plain.csv" &&
  { [ "$(csv_head "$T/plain.csv" | tr , '\n' | wc -l)" -eq 16 ] && ok choice_default_sixteen_columns || notok choice_default_sixteen_columns "$(csv_head "$T/plain.csv")"; }
if [ "$(cut -d, -f1-16 "$T/all.csv" | tail -1)" = "$(tail -1 "$T/plain.csv")" ]; then
  ok choice_ride_columns_leave_the_others; else notok choice_ride_columns_leave_the_others "differ"; fi

# ---- constraints and Pareto: the golden CSV, checked against its own numbers ----
# shellcheck disable=SC2086
if check_ok choice_csv sweep "$P" $GRID $CHOICE --format csv -o "$T/choice.csv"; then
  csv_compare choice_csv_golden "$T/choice.csv" "$FIX/sweep_choice.csv" 1e-7 1e-12
  same_text choice_csv_best_golden "$T/err" "$FIX/sweep_choice.err"
  # feasible = every constraint met by the value as written; the bound itself met
  csv_data "$T/choice.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
           { f = ($c["seat_travel_rms_max"] <= 0.012 && $c["seat_sag_max"] <= 0.2) ? 1 : 0
             if (f != $c["feasible"]) { print "row " NR; bad = 1 } }
           END { exit bad }' && ok choice_feasible_column || notok choice_feasible_column "wrong row"
  # pareto: feasible and no feasible row at least as good in both, better in one
  csv_data "$T/choice.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
           { n++; a[n] = $c["head_aw_max"]; b[n] = $c["seat_travel_rms_max"]; f[n] = $c["feasible"]; p[n] = $c["pareto"] }
           END { for (q = 1; q <= n; q++) { dom = 0
                   for (r = 1; r <= n; r++) if (f[r] && a[r] <= a[q] && b[r] <= b[q] && (a[r] < a[q] || b[r] < b[q])) dom = 1
                   want = (f[q] && !dom) ? 1 : 0
                   if (want != p[q]) { print "row " q; bad = 1 } }
                 exit bad }' && ok choice_pareto_column || notok choice_pareto_column "wrong row"
  # the best on stderr is the feasible row of lowest head_aw_max
  best=$(csv_data "$T/choice.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                  $c["feasible"] == 1 && (b == "" || $c["head_aw_max"] < b) { b = $c["head_aw_max"]; o = NR - 1 }
                  END { print o }')
  grep -q "best feasible (lowest head_aw_max; 9 of 12 options meet .*): option $best: " "$T/err" \
    && ok choice_best_is_best_feasible || notok choice_best_is_best_feasible "option $best; $(cat "$T/err")"
  grep -q "(seat.damping at the highest value swept: the optimum may lie outside the range)" "$T/err" \
    && ok choice_edge_on_stderr || notok choice_edge_on_stderr "$(cat "$T/err")"
fi
# the bound itself is feasible: a constraint at a row's value as written
if check_ok choice_exact_bound sweep "$P" --vary seat.stiffness=16800 --vary seat.damping=300 \
     --subject-to 'seat_travel_rms_max<=0.01003038076' --format csv -o "$T/bound.csv"; then
  [ "$(tail -1 "$T/bound.csv" | awk -F, '{ print $NF }')" = 1 ] && ok choice_exact_bound_feasible || notok choice_exact_bound_feasible "$(tail -1 "$T/bound.csv")"
fi
check_ok choice_just_below_bound sweep "$P" --vary seat.stiffness=16800 --vary seat.damping=300 \
     --subject-to 'seat_travel_rms_max<=0.01003038075' --format csv -o "$T/below.csv" &&
  { [ "$(tail -1 "$T/below.csv" | awk -F, '{ print $NF }')" = 0 ] && ok choice_just_below_infeasible || notok choice_just_below_infeasible "$(tail -1 "$T/below.csv")"; }

# text and JSON carry the same marks and the edge flag
# shellcheck disable=SC2086
if check_ok choice_text sweep "$P" $GRID $CHOICE; then
  grep -Eq '^ +12400 +900 .* yes +yes$' "$T/out" && grep -Eq '^ +8000 +300 .* no +no$' "$T/out" \
    && ok choice_text_marks || notok choice_text_marks "$(head -c 900 "$T/out")"
  grep -q "^best feasible (lowest head_aw_max; .*option 4: .*(seat.damping at the highest value swept" "$T/out" \
    && ok choice_text_best_edge || notok choice_text_best_edge "$(tail -2 "$T/out")"
fi
# shellcheck disable=SC2086
if check_ok choice_json sweep "$P" $GRID $CHOICE --format json && [ -x $PY ]; then
  $PY -c 'import json,sys
d = json.load(open(sys.argv[1]))
rows = d["rows"]
assert len(rows) == 12 and d["feasible_options"] == 9
assert d["best"]["option"] == 4 and d["best"]["feasible"] and d["best"]["pareto"]
assert d["best_edge"] == {"seat.damping": "highest"}, d["best_edge"]
assert d["constraints"] == ["seat_travel_rms_max<=0.012", "seat_sag_max<=0.2"]
assert d["pareto"] == "head_aw_max,seat_travel_rms_max"
assert [r["pareto"] for r in rows].count(True) == 5' "$T/out" 2>"$T/py" \
    && ok choice_json_marks || notok choice_json_marks "$(tail -2 "$T/py")"
fi

# no feasible option: said, with the closest option and constraint; no best
check_ok choice_none_feasible sweep "$P" --vary seat.stiffness=log:500:30000:8 \
  --subject-to 'seat_sag_max<=0.05' --subject-to 'seat_travel_rms_max<=0.01' --format csv -o "$T/none.csv" &&
  same_text choice_none_feasible_golden "$T/err" "$FIX/sweep_none_feasible.err"
if check_ok choice_none_feasible_json sweep "$P" --vary seat.stiffness=log:500:30000:8 \
     --subject-to 'seat_sag_max<=0.05' --format json && [ -x $PY ]; then
  $PY -c 'import json,sys
d = json.load(open(sys.argv[1]))
assert d["best"] is None and d["feasible_options"] == 0
assert d["closest"]["option"] == 8 and d["closest"]["misses"] == "seat_sag_max<=0.05"' "$T/out" 2>"$T/py" \
    && ok choice_none_feasible_json_closest || notok choice_none_feasible_json_closest "$(tail -2 "$T/py")"
fi
# the issue's soft seat: unconstrained, 500 N/m wins, on the edge, with a 3.4 m sag
check_ok choice_soft_seat sweep "$P" --vary seat.stiffness=log:500:30000:8 --columns seat_sag_max --format csv -o "$T/soft.csv" &&
  grep -q "option 1: seat.stiffness=500, head_aw_max = .*(seat.stiffness at the lowest value swept" "$T/err" &&
  csv_data "$T/soft.csv" | awk -F, 'NR == 2 { exit !($NF > 3 && $NF < 4) }' && ok choice_soft_seat_flagged || notok choice_soft_seat_flagged "$(cat "$T/err")"

# ---- shards: the marks over all rows in the merge ------------------------------------
# shellcheck disable=SC2086
"$MODAL" sweep "$P" $GRID $CHOICE --format csv -o "$T/full.csv" 2>"$T/full.err"
files=""
for i in 1 2 3; do
  # shellcheck disable=SC2086
  "$MODAL" sweep "$P" $GRID $CHOICE --format csv --shard "$i/3" -o "$T/part$i.csv" 2>/dev/null
  files="$T/part$i.csv $files"
done
if sed -n 1p "$T/part2.csv" | grep -Eq '^# modal sweep shard 2/3: options 5-8 of 12; sweep [0-9a-f]{16}; minimize head_aw_max; subject to seat_travel_rms_max<=0.012, seat_sag_max<=0.2; pareto head_aw_max,seat_travel_rms_max; modal ' &&
   [ "$(csv_data "$T/part2.csv" | sed -n 2p | awk -F, '{ print $NF }')" = "" ]; then
  ok choice_shard_head_and_empty_mark
else notok choice_shard_head_and_empty_mark "$(head -4 "$T/part2.csv")"; fi
# shellcheck disable=SC2086
if check_ok choice_merge sweep --merge $files -o "$T/merged.csv"; then
  same_text choice_merge_bytes "$T/merged.csv" "$T/full.csv"
  same_text choice_merge_best "$T/err" "$T/full.err"
fi
# another constraint is another sweep; a tampered feasible mark is refused
# shellcheck disable=SC2086
"$MODAL" sweep "$P" $GRID --subject-to 'seat_travel_rms_max<=0.011' --pareto head_aw_max,seat_travel_rms_max \
  --format csv --shard 1/3 -o "$T/other1.csv" 2>/dev/null
check_fails choice_merge_other_constraint 2 "from another sweep" sweep --merge "$T/other1.csv" "$T/part2.csv" "$T/part3.csv"
# (line 1 the shard's identity, 2 the units, 3 the header, 4 its first row)
awk -F, -v OFS=, 'NR == 4 { $(NF - 1) = 1 - $(NF - 1) } { print }' "$T/part2.csv" >"$T/tampered.csv"
check_fails choice_merge_tampered_feasible 2 "line 4: feasible '[01]', but its values" \
  sweep --merge "$T/part1.csv" "$T/tampered.csv" "$T/part3.csv" -o "$T/never.csv"
check_no_file choice_merge_tampered_no_file "$T/never.csv"
sed '4s/,$/,1/' "$T/part2.csv" >"$T/marked.csv"
check_fails choice_merge_marked_shard 2 "a pareto mark '1' in a shard" \
  sweep --merge "$T/part1.csv" "$T/marked.csv" "$T/part3.csv"

# ---- Ctrl-C with --pareto: the finished rows, marked among themselves ----------------
# The rows are written when the marks are known: interrupt two seconds after
# the output's temporary file appears (still checking the options or not:
# either way a valid CSV, every row marked).
"$MODAL" sweep "$P" --vary seat.stiffness=30000:8000:20000 --subject-to 'seat_travel_rms_max<=0.012' \
  --pareto head_aw_max,seat_travel_rms_max --format csv -o "$T/int.csv" 2>"$T/int.err" &
pid=$!
for _ in $(seq 1 600); do ls "$T"/int.csv.tmp.* >/dev/null 2>&1 && break; sleep 0.1; done
sleep 2
kill -INT "$pid"
for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -KILL "$pid" 2>/dev/null
wait "$pid"
RC=$?
if [ "$RC" -eq 130 ] && [ -f "$T/int.csv" ] && csv_head "$T/int.csv" | grep -q ',feasible,pareto$'; then
  rows=$(csv_rows "$T/int.csv")
  bad=$(csv_data "$T/int.csv" | awk -F, 'NR > 1 && !($NF == 0 || $NF == 1)' | wc -l)
  front=$(csv_data "$T/int.csv" | awk -F, 'NR > 1 && $NF == 1' | wc -l)
  feasible=$(csv_data "$T/int.csv" | awk -F, 'NR > 1 && $(NF - 1) == 1' | wc -l)
  if [ "$rows" -lt 20000 ] && [ "$bad" -eq 0 ] && { [ "$front" -gt 0 ] || [ "$feasible" -eq 0 ]; }; then
    ok choice_sigint_pareto_marked
  else notok choice_sigint_pareto_marked "$rows rows, $bad unmarked, $front on the front"; fi
else
  notok choice_sigint_pareto_marked "status $RC; $(head -c 200 "$T/int.err")"
fi
ls "$T"/int.csv.tmp.* >/dev/null 2>&1 && notok choice_sigint_no_tmp "temporary file left" || ok choice_sigint_no_tmp

# a criterion of an empty seat has no value in any option: bad input, named
check_fails choice_empty_seat_minimize 2 "--minimize head3_aw: seat 3 is empty" sweep "$P" --set seat.3.occupied=false --vary seat.stiffness=8000:30000:3 --minimize head3_aw -o "$T/es.csv"
check_no_file choice_empty_seat_no_file "$T/es.csv"
check_fails choice_empty_seat_constraint 2 "--subject-to seat3_travel_rms: seat 3 is empty" sweep "$P" --set seat.3.occupied=false --vary seat.stiffness=8000:30000:3 --subject-to 'seat3_travel_rms<=0.01'
check_fails choice_empty_seat_pareto 2 "--pareto head3_aw: seat 3 is empty" sweep "$P" --set seat.3.occupied=false --vary seat.stiffness=8000:30000:3 --pareto head3_aw,seat1_av
check_fails optimize_empty_seat 2 "--minimize head3_aw: seat 3 is empty" optimize "$P" --set seat.3.occupied=false --vary seat.stiffness=8000:30000 --minimize head3_aw
check_ok choice_occupied_seat_criterion sweep "$P" --set seat.3.occupied=false --vary seat.stiffness=8000:30000:3 --minimize head2_aw --format csv

# "did you mean" only for a near miss (or a name cut short), never an unrelated name
check_fails choice_no_unrelated_hint 2 "--minimize 'bogus': unknown criterion \(no name is close\)" sweep "$P" --vary seat.stiffness=8000:30000:3 --minimize bogus
check_fails choice_prefix_hint 2 "unknown criterion 'seat_travel' \(did you mean 'seat_travel_rms" sweep "$P" --vary seat.stiffness=8000:30000:3 --subject-to 'seat_travel<=0.01'
check_fails set_no_unrelated_hint 2 "unknown parameter 'bogus.key' \(no name is close\)" modes "$P" --set bogus.key=1
