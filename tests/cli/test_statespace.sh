#!/bin/sh
# CLI tests of `modal matrices --state-space`: the files and names, and the
# model reproduces `modal step` in SciPy (lsim with the rear tyres' delay),
# wn_hz against the eigenvalues of A (tests/cli/ss_check.py; python3-scipy,
# installed by tools/deps.sh bench).
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
PY=/usr/bin/python3

if check_ok ss_export matrices "$P" --state-space -o "$T/ss"; then
  missing=""
  for f in A.mtx B.mtx C.mtx D.mtx E.mtx states.csv inputs.csv outputs.csv; do
    [ -s "$T/ss/$f" ] || missing="$missing $f"
  done
  [ -z "$missing" ] && ok ss_files || notok ss_files "missing:$missing"
  head -3 "$T/ss/A.mtx" | grep -q '^78 78 ' && head -3 "$T/ss/B.mtx" | grep -q '^78 4 ' &&
    head -3 "$T/ss/C.mtx" | grep -q '^33 78 ' && head -3 "$T/ss/D.mtx" | grep -q '^33 4 ' \
    && ok ss_sizes || notok ss_sizes "$(sed -n 3p "$T/ss/A.mtx") $(sed -n 3p "$T/ss/C.mtx")"
  sed -n '2p;40p' "$T/ss/states.csv" | tr '\n' ' ' | grep -q '^1,wheel1_q,wheel1,q,m 39,p4_head_q' &&
    sed -n 41p "$T/ss/states.csv" | grep -qx '40,wheel1_w,wheel1,w,m/s' \
    && ok ss_states_named || notok ss_states_named "$(sed -n '2p;41p' "$T/ss/states.csv")"
  sed -n 2p "$T/ss/outputs.csv" | grep -qx '1,seat1_x,seat1,displacement,m,0' &&
    grep -qx '33,roll_a,roll,acceleration,rad/s^2,0' "$T/ss/outputs.csv" \
    && ok ss_outputs_named || notok ss_outputs_named "$(sed -n '2p;$p' "$T/ss/outputs.csv")"
  grep -qx '2,road2,wheel2,rear,m' "$T/ss/inputs.csv" && ok ss_inputs_named || notok ss_inputs_named "$(cat "$T/ss/inputs.csv")"
fi

# SciPy: lsim of (A, B, C, D) with the paper's front and rear steps is modal step
if sh "$ROOT/tools/deps.sh" bench && $PY -c 'import scipy' 2>/dev/null; then
  "$MODAL" step "$P" -o "$T/step.csv" --quiet
  "$MODAL" modes "$P" --format json -o "$T/modes.json"
  d1=$(awk -F'[ =;]+' '/^d1 =/ { print $2 }' "$P"); d2=$(awk -F'[ =;]+' '/^d2 =/ { print $2 }' "$P")
  v=$(awk -F'[ =;]+' '/^speed =/ { print $2 }' "$P")
  $PY -c "import json; print(json.dumps({'height': 0.3, 'tau': ($d1 + $d2) / $v}))" >"$T/p.json"
  if $PY "$ROOT/tests/cli/ss_check.py" "$T/ss" "$T/step.csv" "$T/p.json" "$T/modes.json" >"$T/ss.out" 2>&1; then
    ok ss_lsim_reproduces_step
  else
    notok ss_lsim_reproduces_step "$(tail -5 "$T/ss.out")"
  fi
else
  notok ss_lsim_reproduces_step "python3-scipy is not installed and tools/deps.sh bench could not install it"
fi

# a wheel among the outputs: its acceleration row has the u' term in E
if check_ok ss_wheel matrices "$P" --state-space --outputs wheel2,head1 -o "$T/ssw"; then
  grep -qx '3,wheel2_a,wheel2,acceleration,m/s^2,1' "$T/ssw/outputs.csv" &&
    grep -qx '6,head1_a,p1_head,acceleration,m/s^2,0' "$T/ssw/outputs.csv" \
    && ok ss_wheel_rate_term || notok ss_wheel_rate_term "$(cat "$T/ssw/outputs.csv")"
  [ "$(sed -n 3p "$T/ssw/E.mtx")" = "6 4 1" ] &&
    awk 'NR == 4 { d = $3 - 150 / 72; exit !($1 == 3 && $2 == 2 && d < 1e-14 && d > -1e-14) }' "$T/ssw/E.mtx" \
    && ok ss_E_is_ct_over_m || notok ss_E_is_ct_over_m "$(cat "$T/ssw/E.mtx")"
fi
# CSV and one matrix on stdout
if check_ok ss_csv matrices "$P" --state-space --format csv --matrix D --outputs body_bounce,pitch; then
  head -1 "$T/out" | grep -qx '# units: D=the row.s unit (outputs.csv) over m' &&
    sed -n 2p "$T/out" | grep -qx 'output,road1,road2,road3,road4' && [ "$(wc -l < "$T/out")" -eq 8 ] &&
    grep -q '^body_bounce_a,' "$T/out" && ok ss_csv_named || notok ss_csv_named "$(cat "$T/out")"
fi
check_fails ss_bad_matrix 2 "--matrix 'K': expected A, B, C, D or E with --state-space" matrices "$P" --state-space --matrix K
check_fails ss_bad_output 2 "--outputs: unknown output 'seat9'" matrices "$P" --state-space --outputs seat1,seat9 -o "$T/ssx"
check_no_file ss_bad_output_no_dir "$T/ssx"
check_fails ss_outputs_without_ss 2 "--outputs: only with --state-space" matrices "$P" --outputs seat1 -o "$T/ssy"
