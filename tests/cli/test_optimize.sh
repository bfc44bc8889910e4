#!/bin/sh
# CLI tests of `modal optimize`: the issue's seat study on the paper's car
# against the golden CSV and against the best feasible point of a fine
# 2-key sweep (at least as good, the constraint respected), the text report
# (the key on a bound, the active constraint, NLopt's stop), JSON, --history
# (every evaluation as sweep rows), --tolerance and --max-evals, maximizing,
# the signals (the best feasible point so far, 128 + the signal), and the bad
# input with golden messages (bounds reversed, no feasible point, unknown
# criterion).
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"
PY=/usr/bin/python3
STUDY="--vary seat.stiffness=8000:40000 --vary seat.damping=100:1500 --minimize head_aw_max"
LIMIT="seat_travel_rms_max<=0.010"

# ---- bad input: status 2, a message naming the problem, nothing written ----
check_fails optimize_bounds_reversed 2 "bounds reversed: expected START < STOP" \
  optimize "$P" --vary seat.stiffness=40000:8000 -o "$T/bad.txt"
same_text optimize_bounds_reversed_golden "$T/err" "$FIX/optimize_bounds_reversed.err"
check_no_file optimize_bounds_reversed_no_file "$T/bad.txt"
check_fails optimize_bounds_equal 2 "bounds equal" optimize "$P" --vary seat.stiffness=8000:8000
check_fails optimize_bounds_form 2 "expected KEY=START:STOP" optimize "$P" --vary seat.stiffness=8000:9000:3
check_fails optimize_bounds_number 2 "--vary STOP 'x': expected a finite number" optimize "$P" --vary seat.stiffness=8000:x
check_fails optimize_unknown_key 2 "unknown parameter 'seat.stifness'.*did you mean 'seat.stiffness'" \
  optimize "$P" --vary seat.stifness=8000:9000
check_fails optimize_key_twice 2 "seat.stiffness: given twice" \
  optimize "$P" --vary seat.stiffness=8000:9000 --vary seat.stiffness=1:2
check_fails optimize_no_vary 2 "give at least one --vary KEY=START:STOP" optimize "$P"
check_fails optimize_bad_bound_value 2 "--vary bounds: option 1 \(seat.stiffness=-1000\)" \
  optimize "$P" --vary seat.stiffness=-1000:9000
check_fails optimize_unknown_criterion 2 "unknown criterion \(did you mean 'head_aw_max'" \
  optimize "$P" --vary seat.stiffness=8000:40000 --minimize head_aw_mx
same_text optimize_unknown_criterion_golden "$T/err" "$FIX/optimize_bad_criterion.err"
check_fails optimize_malformed_constraint 2 "expected CRIT<=VALUE or CRIT>=VALUE" \
  optimize "$P" --vary seat.stiffness=8000:40000 --subject-to 'seat_travel_rms_max=0.01'
check_fails optimize_min_and_max 2 "--minimize [a-z_]* and --maximize [a-z_]*: give one goal" \
  optimize "$P" --vary seat.stiffness=8000:40000 --minimize head_aw_max --maximize f_seat_hz
check_fails optimize_step_criterion 2 "head_acc_peak needs --with-step" \
  optimize "$P" --vary seat.stiffness=8000:40000 --minimize head_acc_peak
check_fails optimize_tolerance 2 "--tolerance '2': expected a relative tolerance below 0.5" \
  optimize "$P" --vary seat.stiffness=8000:40000 --tolerance 2
check_fails optimize_max_evals_grid 2 "max evaluations 9: expected more than the 9 points of the start grid" \
  optimize "$P" $STUDY --max-evals 9
check_fails optimize_no_threads 2 "unknown option '--threads'" \
  optimize "$P" --vary seat.stiffness=8000:40000 --threads 2
check_fails optimize_none_feasible 2 "no point within the bounds meets every constraint" \
  optimize "$P" --vary seat.stiffness=8000:40000 --subject-to 'seat_travel_rms_max<=0.001' -o "$T/none.txt"
same_text optimize_none_feasible_golden "$T/err" "$FIX/optimize_none_feasible.err"
check_no_file optimize_none_feasible_no_file "$T/none.txt"

# ---- the issue's study ---------------------------------------------------------------
# shellcheck disable=SC2086
if check_ok optimize_csv optimize "$P" $STUDY --subject-to "$LIMIT" --format csv -o "$T/opt.csv" \
     --history "$T/hist.csv"; then
  csv_compare optimize_csv_golden "$T/opt.csv" "$FIX/optimize_paper.csv" 1e-3 1e-9
  # the sweep's column names, one row; the constraint respected
  want=$(printf 'seat.stiffness,seat.damping,'; "$MODAL" sweep "$P" --vary seat.stiffness=8000 \
           --vary seat.damping=100 --subject-to "$LIMIT" --format csv 2>/dev/null | grep -v '^#' | head -1 | cut -d, -f3-)
  [ "$(csv_head "$T/opt.csv")" = "$want" ] && [ "$(csv_rows "$T/opt.csv")" -eq 1 ] \
    && ok optimize_csv_sweep_columns || notok optimize_csv_sweep_columns "$(csv_head "$T/opt.csv") vs $want"
  csv_data "$T/opt.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
           { exit !($c["seat_travel_rms_max"] <= 0.010 && $c["feasible"] == 1) }' \
    && ok optimize_respects_constraint || notok optimize_respects_constraint "$(tail -1 "$T/opt.csv")"
  # at least as good as the best feasible point of a fine sweep over the same bounds
  # shellcheck disable=SC2086
  "$MODAL" sweep "$P" --vary seat.stiffness=8000:40000:33 --vary seat.damping=100:1500:29 \
    --subject-to "$LIMIT" --format csv -o "$T/fine.csv" 2>/dev/null
  fine=$(csv_data "$T/fine.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                  $c["feasible"] == 1 && (b == "" || $c["head_aw_max"] < b) { b = $c["head_aw_max"] }
                  END { print b }')
  got=$(csv_data "$T/opt.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { print $c["head_aw_max"] }')
  awk -v g="$got" -v f="$fine" 'BEGIN { exit !(f != "" && g <= f) }' \
    && ok optimize_beats_fine_sweep || notok optimize_beats_fine_sweep "optimize $got, fine sweep $fine"
  # the history: every evaluation, as sweep rows with the same columns
  if [ "$(csv_head "$T/hist.csv")" = "$(csv_head "$T/opt.csv")" ] &&
     [ "$(csv_rows "$T/hist.csv")" -gt 9 ] &&
     [ "$(csv_data "$T/hist.csv" | awk -F, 'NR > 1 && NF != 19' | wc -l)" -eq 0 ]; then
    ok optimize_history_rows
  else notok optimize_history_rows "$(head -2 "$T/hist.csv")"; fi
fi
# shellcheck disable=SC2086
if check_ok optimize_text optimize "$P" $STUDY --subject-to "$LIMIT" --history "$T/hist2.csv"; then
  evals=$(csv_rows "$T/hist2.csv")
  grep -Eq '^  seat.stiffness +8000 N/m +in \[8000, 40000\]  at the lower bound: the optimum may lie beyond it$' "$T/out" \
    && ok optimize_text_on_bound || notok optimize_text_on_bound "$(grep stiffness "$T/out")"
  grep -Eq '^  seat_travel_rms_max<=0.01 +0.01  active \(at its bound\)$' "$T/out" \
    && ok optimize_text_active || notok optimize_text_active "$(grep rms_max "$T/out")"
  grep -Eq "^stop: converged: .*\(NLopt [A-Z_]+\); $evals evaluations in all$" "$T/out" \
    && ok optimize_text_stop_and_evaluations || notok optimize_text_stop_and_evaluations "$(grep '^stop' "$T/out") ($evals)"
  grep -Eq '^  head_aw_max +0.37[0-9]* m/s\^2 +\(minimized\)$' "$T/out" \
    && ok optimize_text_criteria || notok optimize_text_criteria "$(grep head_aw_max "$T/out")"
fi
# shellcheck disable=SC2086
if check_ok optimize_json optimize "$P" $STUDY --subject-to "$LIMIT" --format json && [ -x $PY ]; then
  $PY -c 'import json,sys
d = json.load(open(sys.argv[1]))
assert d["command"] == "optimize" and d["modal_version"] and d["feasible"] and d["complete"]
k = {x["key"]: x for x in d["keys"]}
assert k["seat.stiffness"]["on_bound"] == "lower" and k["seat.damping"]["on_bound"] is None
assert d["constraints"][0]["active"] and d["constraints"][0]["value"] <= 0.010
assert d["units"]["head_aw_max"] == "m/s^2" and d["criteria"]["head_aw_max"] > 0
assert d["search"]["grid_levels"] == 3 and d["search"]["grid_evaluations"] == 9
assert d["search"]["evaluations"] > 9 and d["search"]["nlopt_result"]' "$T/out" 2>"$T/py" \
    && ok optimize_json_valid || notok optimize_json_valid "$(tail -2 "$T/py")"
fi
# maximizing: the stiffest seat has the highest seat mode
if check_ok optimize_maximize optimize "$P" --vary seat.stiffness=8000:40000 --maximize f_seat_hz --format csv; then
  csv_data "$T/out" | awk -F, 'NR == 2 { exit !($1 == 40000) }' && ok optimize_maximize_upper_bound || notok optimize_maximize_upper_bound "$(cat "$T/out")"
fi
# the budget and the tolerance
# shellcheck disable=SC2086
if check_ok optimize_budget optimize "$P" $STUDY --subject-to "$LIMIT" --max-evals 14 --tolerance 1e-9; then
  grep -Eq '^stop: the evaluation budget is used up .*; 14 evaluations in all$' "$T/out" \
    && ok optimize_budget_stop || notok optimize_budget_stop "$(grep '^stop' "$T/out")"
fi

# ---- signals: the best feasible point so far, 128 + the signal -----------------------
# Slow evaluations (100 001 frequencies), a signal once the history holds rows.
for sig in INT TERM HUP; do
  case $sig in INT) want=130 ;; TERM) want=143 ;; HUP) want=129 ;; esac
  rm -f "$T/sig.txt" "$T/sig.csv"
  # shellcheck disable=SC2086
  "$MODAL" optimize "$P" $STUDY --subject-to "$LIMIT" --points 100001 --history "$T/sig.csv" \
    -o "$T/sig.txt" 2>"$T/sig.err" &
  pid=$!
  for _ in $(seq 1 600); do
    tmp=$(ls "$T"/sig.csv.tmp.* 2>/dev/null | head -1)
    [ -n "$tmp" ] && [ "$(wc -l < "$tmp")" -gt 3 ] && break
    sleep 0.1
  done
  kill -"$sig" "$pid"
  for _ in $(seq 1 300); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid"
  rc=$?
  if [ "$rc" -eq "$want" ] && grep -q "optimize interrupted after [0-9]* evaluations: the best feasible point so far" "$T/sig.err" &&
     grep -q "^best feasible point so far:" "$T/sig.txt" && grep -q "^stop: interrupted" "$T/sig.txt" &&
     [ "$(csv_rows "$T/sig.csv")" -ge 3 ]; then
    ok "optimize_sig$sig"
  else
    notok "optimize_sig$sig" "status $rc (want $want); $(head -c 200 "$T/sig.err")"
  fi
  ls "$T"/sig.*.tmp.* >/dev/null 2>&1 && notok "optimize_sig${sig}_no_tmp" "temporary file left" || ok "optimize_sig${sig}_no_tmp"
done

# --history is an output: never an input, never the -o file
cp "$P" "$T/in.ini"
check_fails optimize_history_onto_input 2 "--history '$T/in.ini' is the parameter file" optimize "$T/in.ini" --vary seat.stiffness=8000:30000 --history "$T/in.ini"
cmp -s "$T/in.ini" "$P" && ok optimize_history_input_kept || notok optimize_history_input_kept "the parameter file changed"
check_fails optimize_history_is_output 2 "--history '$T/hh.csv' and -o '$T/hh.csv' are the same file" optimize "$P" --vary seat.stiffness=8000:30000 --max-evals 12 --history "$T/hh.csv" -o "$T/hh.csv"
check_no_file optimize_history_is_output_no_file "$T/hh.csv"
# an optimum on a bound is flagged in CSV too (on stderr: the row has no room)
check_ok optimize_csv_bound optimize "$P" --vary seat.stiffness=8000:40000 --vary seat.damping=100:1500 --subject-to 'seat_travel_rms_max<=0.010' --format csv
grep -q 'seat.stiffness = 8000 is at the lower bound: the optimum may lie beyond it' "$T/err" \
  && ok optimize_csv_bound_flag || notok optimize_csv_bound_flag "$(cat "$T/err")"
