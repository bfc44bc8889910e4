#!/bin/sh
# Command-line tests of the core: modes, static, matrices, shapes, defaults,
# help, and every bad-input case of the parameter file and --set.
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"

check_ok help --help && { grep -q '^commands:' "$T/out" && ok help_lists_commands || notok help_lists_commands "no command list"; }
check_ok version --version && { grep -Eq '^modal [0-9]+\.[0-9]+' "$T/out" && ok version_text || notok version_text "$(cat "$T/out")"; }
check_ok help_modes help modes && { grep -q 'usage: modal' "$T/out" && ok help_modes_usage || notok help_modes_usage "no usage"; }
check_ok modes_dash_help modes --help
check_fails help_unknown 2 "unknown command 'nosuch'" help nosuch
check_fails unknown_command 2 "unknown command 'frobnicate'" frobnicate
check_fails unknown_command_typo 2 "unknown command 'optimise' \(did you mean 'optimize'" optimise
check_fails help_unknown_command_typo 2 "help: unknown command 'sweeep' \(did you mean 'sweep'" help sweeep
check_fails unknown_command_no_guess 2 "unknown command 'frobnicate' \(see modal --help\)" frobnicate
check_fails no_args 2 "usage"

# modes: text has the summary and all 39 modes
check_ok modes_text "$P"
n=$(grep -Ec '^ +[0-9]+ +[0-9.]+ ' "$T/out")
[ "$n" -eq 39 ] && ok modes_text_39_rows || notok modes_text_39_rows "$n rows"
grep -q 'body bounce' "$T/out" && grep -q 'occupant head' "$T/out" && ok modes_text_summary || notok modes_text_summary "no summary"

# modes CSV: exact header, 39 rows, numbers as the validated golden file
check_ok modes_csv modes "$P" --format csv
[ "$(csv_head "$T/out")" = "mode,f_undamped_hz,f_damped_hz,wn_hz,damping_ratio,group,energy_share" ] \
  && ok modes_csv_header || notok modes_csv_header "$(csv_head "$T/out")"
[ "$(csv_units "$T/out")" = "# units: f_undamped_hz=Hz, f_damped_hz=Hz, wn_hz=Hz, damping_ratio=1, energy_share=1" ] \
  && ok modes_csv_units || notok modes_csv_units "$(head -1 "$T/out")"
# 1e-7 relative: other LAPACK builds may differ in the last digits of
# near-repeated roots; the golden file itself is checked by test_modes.c
csv_compare modes_csv_golden "$T/out" "$FIX/modes_paper.csv" 1e-7 1e-9
cp "$T/out" "$T/modes.csv"

# wn_hz: f_d = wn sqrt(1 - zeta^2) for an underdamped mode, wn = sqrt(s1 s2)/2pi
# for an overdamped one (its decay rates from the JSON)
python3 -c '
import csv, math, sys
for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")):
    wn, z = float(r["wn_hz"]), float(r["damping_ratio"])
    if r["f_damped_hz"]:
        assert abs(float(r["f_damped_hz"]) - wn * math.sqrt(1 - z * z)) <= 1e-8 * wn, r
' "$T/modes.csv" && ok modes_wn_hz_relation || notok modes_wn_hz_relation "f_d != wn sqrt(1 - zeta^2)"
check_ok modes_json modes "$P" --format json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["ndof"]==39 and len(d["modes"])==39; assert abs(sum(d["modes"][0]["energy"].values())-1)<1e-5' "$T/out" \
  && ok modes_json_valid || notok modes_json_valid "bad JSON"
python3 -c '
import json, math, sys
for m in json.load(open(sys.argv[1]))["modes"]:
    if m["overdamped"]:
        s1, s2 = m["decay_rates"]
        assert abs(m["wn_hz"] - math.sqrt(s1 * s2) / (2 * math.pi)) <= 1e-8 * m["wn_hz"], m
' "$T/out" && ok modes_json_wn_hz_overdamped || notok modes_json_wn_hz_overdamped "wn != sqrt(s1 s2)/2pi"

# modes to a file: same content, no temporary file left behind
check_ok modes_file modes "$P" --format csv -o "$T/m.csv"
cmp -s "$T/m.csv" "$T/modes.csv" && ok modes_file_same || notok modes_file_same "differs"
ls "$T" | grep -q 'tmp\.' && notok modes_no_tmp_left "temporary file left" || ok modes_no_tmp_left

# removed occupants: 32 and 25 DOF
check_ok modes_removed_occupant modes "$P" --format csv --set seat.2.occupied=false
[ "$(csv_rows "$T/out")" -eq 32 ] && ok removed_occupant_32 || notok removed_occupant_32 "$(csv_rows "$T/out")"
check_ok modes_two_removed modes "$P" --format csv --set seat.2.occupied=false --set seat.3.occupied=0
[ "$(csv_rows "$T/out")" -eq 25 ] && ok removed_two_25 || notok removed_two_25 "$(csv_rows "$T/out")"

# defaults: complete, commented, and reads back to the same model
check_ok defaults defaults -o "$T/d.ini"
grep -q '^stiffness = 15000 .*k_as' "$T/d.ini" && ok defaults_commented || notok defaults_commented "no seat stiffness line"
run_modal modes "$T/d.ini" --format csv
csv_compare defaults_round_trip "$T/out" "$T/modes.csv" 0 0
check_ok defaults_override defaults --set seat.2.stiffness=9000
grep -q '^\[seat.2\]' "$T/out" && grep -q '^stiffness = 9000' "$T/out" && ok defaults_instance_section || notok defaults_instance_section "no [seat.2]"

# static
check_ok static_csv static "$P" --format csv
[ "$(csv_head "$T/out")" = "name,kind,static_displacement,k_linear,k_cubic,k_eq" ] && ok static_header || notok static_header "$(csv_head "$T/out")"
csv_compare static_golden "$T/out" "$FIX/static_paper.csv" 1e-9 1e-12
check_ok static_cubic static "$P" --format csv --set seat.stiffness_cubic=2e6
grep -q '^seat1,element,.*,15000,2000000,' "$T/out" && ok static_cubic_keq || notok static_cubic_keq "$(grep '^seat1,element' "$T/out")"
check_fails static_free_body 2 "free body" static "$P" --set wheel.tyre_stiffness=0

# matrices
check_ok matrices_dir matrices "$P" -o "$T/mx"
head -1 "$T/mx/K.mtx" | grep -q '^%%MatrixMarket matrix coordinate real symmetric' && ok matrices_mm_header || notok matrices_mm_header "$(head -1 "$T/mx/K.mtx")"
[ -f "$T/mx/Kt.mtx" ] && [ -f "$T/mx/dofs.csv" ] && ok matrices_all_files || notok matrices_all_files "$(ls "$T/mx")"
check_ok matrices_csv matrices "$P" --format csv --matrix M
[ "$(($(wc -l < "$T/out") - 2))" -eq 39 ] && head -1 "$T/out" | grep -q '^# units: M=kg ' &&
  sed -n 2p "$T/out" | grep -q '^dof,wheel1,' && ok matrices_csv_shape || notok matrices_csv_shape "bad CSV"
check_fails matrices_bad_name 2 "expected M, C, K, Kt or Ct" matrices "$P" --matrix Q
check_fails matrices_needs_output 2 "give -o DIR" matrices "$P"

# shapes
check_ok shapes shapes "$P" --modes 1-3
csv_head "$T/out" | grep -Eq '^dof,mode1,mode2,mode3$' && ok shapes_header || notok shapes_header "$(csv_head "$T/out")"
csv_data "$T/out" | sed -n 2p | grep -Eq '^f_undamped_hz,0\.968[0-9]*,1\.223[0-9]*,1\.232[0-9]*$' && ok shapes_frequency_row || notok shapes_frequency_row "$(csv_data "$T/out" | sed -n 2p)"
# the header does not change with the parameters
check_ok shapes_other_params shapes "$P" --modes 1-3 --set seat.stiffness=9000
csv_head "$T/out" | grep -Eq '^dof,mode1,mode2,mode3$' && ok shapes_header_stable || notok shapes_header_stable "$(csv_head "$T/out")"
# lists and ranges
check_ok shapes_list shapes "$P" --modes 1,3,5-8
csv_head "$T/out" | grep -Eq '^dof,mode1,mode3,mode5,mode6,mode7,mode8$' && ok shapes_list_header || notok shapes_list_header "$(csv_head "$T/out")"
[ "$(csv_rows "$T/out")" -eq 40 ] && ok shapes_list_rows || notok shapes_list_rows "$(csv_rows "$T/out") rows"
check_ok shapes_list_json shapes "$P" --modes 2,39 --format json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert [m["mode"] for m in d["modes"]]==[2,39] and len(d["modes"][1]["shape"])==39' "$T/out" \
  && ok shapes_list_json_modes || notok shapes_list_json_modes "$(head -c 300 "$T/out")"
check_ok shapes_text shapes "$P" --modes 1,10 --format text
awk 'NR > 1 && !/^note: / { if (!w) w = length($0); else if (length($0) != w) exit 1 }' "$T/out" && ok shapes_text_aligned || notok shapes_text_aligned "$(head -5 "$T/out")"
check_fails shapes_bad_item 2 "--modes '1,x' \(the model has 39 modes\): 'x': not a whole number >= 1" shapes "$P" --modes 1,x
check_fails shapes_empty_item 2 "--modes '1,,2' .*'': empty item" shapes "$P" --modes 1,,2
check_fails shapes_zero 2 "'0': not a whole number >= 1" shapes "$P" --modes 0
check_fails shapes_open_range 2 "'2-': expected A-B with whole numbers" shapes "$P" --modes 2-
check_fails shapes_removed_occupant_range 2 "the model has 32 modes.*'33': out of range" shapes "$P" --modes 1,33 --set seat.2.occupied=false
check_fails shapes_no_value 2 "--modes needs a value" shapes "$P" --modes
check_fails shapes_bad_range 2 "expected A-B" shapes "$P" --modes 3-1
check_fails shapes_out_of_range 2 "has 39 modes" shapes "$P" --modes 1-40

# free body: warn and report the rigid-body modes
check_ok free_body_modes modes "$P" --format csv --set wheel.tyre_stiffness=0
grep -q 'rigid-body' "$T/err" && ok free_body_warns || notok free_body_warns "$(cat "$T/err")"
[ "$(grep -c '^[0-9]*,0,' "$T/out")" -eq 3 ] && ok free_body_three_rigid || notok free_body_three_rigid "$(head -4 "$T/out")"

# ---- bad input: status 2, a message naming file, line and key, no output file
printf '[seat]\nmass = 90\nstifness = 15000\n' > "$T/bad_key.ini"
check_fails bad_key 2 "bad_key.ini:3: unknown key 'stifness' in \[seat\] \(did you mean 'stiffness'\?\)" modes "$T/bad_key.ini" -o "$T/never.csv"
check_no_file bad_key_no_output "$T/never.csv"
printf '[vehicle]\nspeed = 20\n[wheels]\nmass = 72\n' > "$T/bad_sec.ini"
check_fails bad_section 2 "bad_sec.ini:3: unknown section \[wheels\] \(did you mean \[wheel\]\?\)" modes "$T/bad_sec.ini"
printf '[body]\nmass = 1506 kg\n' > "$T/bad_num.ini"
check_fails bad_number 2 "bad_num.ini:2: \[body\] mass = '1506 kg': expected a number" modes "$T/bad_num.ini"
printf '[body]\nmass = inf\n' > "$T/bad_inf.ini"
check_fails bad_infinite 2 "bad_inf.ini:2: .*expected a finite number" modes "$T/bad_inf.ini"
printf '[body]\nmass = 0\n' > "$T/zero_mass.ini"
check_fails zero_mass 2 "zero_mass.ini:2: body.mass = 0: expected a finite number > 0" modes "$T/zero_mass.ini"
printf '[body]\npitch_inertia = -1\n' > "$T/neg_inertia.ini"
check_fails negative_inertia 2 "neg_inertia.ini:2: body.pitch_inertia = -1: expected a finite number > 0" modes "$T/neg_inertia.ini"
printf '[seat.3]\nstiffness = -15000\n' > "$T/neg_k.ini"
check_fails negative_stiffness 2 "neg_k.ini:2: seat.3.stiffness = -15000: expected a finite number >= 0" modes "$T/neg_k.ini"
printf '[suspension]\ndamping = -2500\n' > "$T/neg_c.ini"
check_fails negative_damping 2 "neg_c.ini:2: suspension.damping = -2500: expected a finite number >= 0" modes "$T/neg_c.ini"
printf '[body]\nmass 1506\n' > "$T/syntax.ini"
check_fails syntax_error 2 "syntax.ini:2: syntax error" modes "$T/syntax.ini"
check_fails missing_file 2 "cannot open parameter file '/nonexistent/p.ini'" modes /nonexistent/p.ini
mkdir -p "$T/unreadable.ini"
check_fails unreadable_file 2 "cannot read parameter file .*unreadable.ini.*directory" modes "$T/unreadable.ini"
check_fails set_unknown 2 "--set 'seat.stifness=1': unknown parameter 'seat.stifness' \(did you mean 'seat.stiffness'\?\)" modes "$P" --set seat.stifness=1
check_fails set_malformed 2 "expected SECTION\[.N\].KEY=VALUE" modes "$P" --set seat.stiffness
check_fails set_negative 2 "--set 'seat.damping=-5': seat.damping = -5: expected a finite number >= 0" modes "$P" --set seat.damping=-5
check_fails set_missing_value 2 "--set needs a value" modes "$P" --set
check_fails bad_format 2 "--format 'xml': expected text, csv or json" modes "$P" --format xml
check_fails unknown_option 2 "unknown option '--frobnicate'" modes "$P" --frobnicate
check_fails two_files 2 "unexpected argument" modes "$P" "$P"
check_fails output_dir_missing 2 "cannot write output file '/nonexistent/dir/x.csv'" modes "$P" -o /nonexistent/dir/x.csv
printf '[seat]\nstiffness_cubic = -1e7\n' > "$T/collapse.ini"
check_fails softening_collapse 2 "static equilibrium under gravity is unstable: seat1" modes "$T/collapse.ini"

# the shipped parameter file is exactly the paper's vehicle as `modal defaults` writes it
run_modal defaults
cmp -s "$T/out" "$DATA/params.ini" && ok params_ini_is_paper || notok params_ini_is_paper "data/params.ini differs from modal defaults"

# a spring set to 0 leaves a free body: warning and rigid-body modes, never a failure
for k in seat.stiffness suspension.stiffness occupant.cushion_stiffness occupant.back_head_stiffness; do
  check_ok "free_body_$k" modes "$P" --format csv --set "$k=0"
  grep -q 'free body' "$T/err" && [ "$(grep -c '^[0-9]*,0,' "$T/out")" -ge 3 ] && ok "free_body_${k}_rigid_modes" || notok "free_body_${k}_rigid_modes" "$(head -c 300 "$T/err")"
done

# a full disk is an error with a message, not a silent truncation
if [ -w /dev/full ]; then
  "$MODAL" modes "$P" > /dev/full 2>"$T/err"; rc=$?
  [ "$rc" -eq 1 ] && grep -q 'cannot write to standard output' "$T/err" && ok stdout_full || notok stdout_full "status $rc: $(cat "$T/err")"
fi

# an unknown section is refused even when no key follows it
printf '[seat]\nmass = 90\n[sea]\n' > "$T/empty_sec.ini"
check_fails empty_unknown_section 2 "empty_sec.ini:3: unknown section \[sea\] \(did you mean \[seat\]\?\)" modes "$T/empty_sec.ini"

# -o onto a device writes to it and leaves it a device (no rename over /dev/null)
check_ok output_dev_null modes "$P" --format csv -o /dev/null
[ -c /dev/null ] && ok dev_null_still_device || notok dev_null_still_device "/dev/null replaced"
if [ -c /dev/full ]; then
  check_fails output_dev_full 1 "cannot write to /dev/full" modes "$P" -o /dev/full
  [ -c /dev/full ] && ok dev_full_still_device || notok dev_full_still_device "/dev/full replaced"
fi
check_fails output_is_directory 2 "is a directory" modes "$P" -o "$T"
check_fails overflow_value 2 "overflow the model matrices" modes "$P" --set seat.stiffness=1e308

# parameter keys named by meaning; the old seat.x / seat.y still read, with a warning
printf '[seat]\nx = 0.4\n[seat.2]\ny = 0.9\n' > "$T/old_keys.ini"
printf '[seat]\nlateral_offset = 0.4\n[seat.2]\nlongitudinal_offset = 0.9\n' > "$T/new_keys.ini"
check_ok deprecated_keys_file modes "$T/old_keys.ini" --format csv
cp "$T/out" "$T/old_keys.csv"
if grep -qx "modal: warning: $T/old_keys.ini:2: \[seat\] x is deprecated: it is now lateral_offset (the old name still works)" "$T/err" &&
   grep -qx "modal: warning: $T/old_keys.ini:4: \[seat.2\] y is deprecated: it is now longitudinal_offset (the old name still works)" "$T/err"; then
  ok deprecated_keys_file_warning
else notok deprecated_keys_file_warning "$(cat "$T/err")"; fi
check_ok new_keys_file modes "$T/new_keys.ini" --format csv
[ -s "$T/err" ] && notok new_keys_no_warning "$(cat "$T/err")" || ok new_keys_no_warning
cmp -s "$T/out" "$T/old_keys.csv" && ok deprecated_keys_same_model || notok deprecated_keys_same_model "modes differ"
check_ok deprecated_set modes "$P" --format csv --set seat.3.x=0.5
grep -qx "modal: warning: --set 'seat.3.x=0.5': seat.3.x is deprecated: it is now seat.3.lateral_offset (the old name still works)" "$T/err" \
  && ok deprecated_set_warning || notok deprecated_set_warning "$(cat "$T/err")"
check_ok deprecated_vary sweep "$P" --vary seat.y=0.9,1 --format csv
grep -qx "modal: warning: --vary 'seat.y=0.9,1': seat.y is deprecated: it is now seat.longitudinal_offset (the old name still works)" "$T/err" \
  && csv_head "$T/out" | grep -q '^seat.longitudinal_offset,f_bounce_hz' && csv_units "$T/out" | grep -q '^# units: seat.longitudinal_offset=m, f_bounce_hz=Hz' \
  && ok deprecated_vary_warning_and_new_name \
  || notok deprecated_vary_warning_and_new_name "$(head -2 "$T/out"); $(cat "$T/err")"
grep -q '^lateral_offset = 0.45 ' "$DATA/params.ini" && grep -q '^longitudinal_offset = 1 ' "$DATA/params.ini" \
  && ok params_ini_new_names || notok params_ini_new_names "$(grep -n offset "$DATA/params.ini")"

# "-" reads the parameters from standard input
"$MODAL" modes - --format csv <"$P" >"$T/stdin.csv" 2>"$T/err"
cmp -s "$T/stdin.csv" "$T/modes.csv" && ok stdin_params_same || notok stdin_params_same "$(head -c 300 "$T/err")"
printf '[seat]\nmass = 90\nstifness = 1\n' | "$MODAL" modes - >"$T/out" 2>"$T/err"; RC=$?
[ "$RC" -eq 2 ] && grep -q "<stdin>:3: unknown key 'stifness' in \[seat\]" "$T/err" && ok stdin_params_error_names_stdin \
  || notok stdin_params_error_names_stdin "status $RC: $(cat "$T/err")"
"$MODAL" modes - --format json <"$P" | python3 -c 'import json,sys; assert json.load(sys.stdin)["source"]=="<stdin>"' \
  && ok stdin_params_source || notok stdin_params_source "source is not <stdin>"
"$MODAL" defaults --set seat.stiffness=9000 | "$MODAL" compare - "$P" --format csv >"$T/out" 2>"$T/err"
[ "$(grep -c '^<stdin>,\|^/' "$T/out")" -eq 2 ] && grep -q '^<stdin>,' "$T/out" && ok stdin_params_compare || notok stdin_params_compare "$(cat "$T/out" "$T/err")"

# unknown options: "did you mean" the command's nearest option (its own and the shared ones)
check_fails did_you_mean_shared 2 "unknown option '--fmn' \(did you mean '--fmin'\?\)" frf "$P" --fmn 1
check_fails did_you_mean_own 2 "unknown option '--spaceing=log' \(did you mean '--spacing'\?\)" frf "$P" --spaceing=log
check_fails did_you_mean_step 2 "unknown option '--hieght' \(did you mean '--height'\?\)" step "$P" --hieght 0.1
check_fails did_you_mean_compare 2 "unknown option '--with-stpe' \(did you mean '--with-step'\?\)" compare "$P" "$P" --with-stpe
check_fails did_you_mean_merge 2 "--merge: unknown option '--minimise' \(did you mean '--minimize'\?\)" sweep --merge a.csv --minimise x
check_fails did_you_mean_plot 2 "unknown option '--speds' \(did you mean '--speeds'\?\)" plot comfort "$P" --speds 5:10:2 -o "$T/x"
# not an option of this command (frf takes no road class): no suggestion, the command's help
check_fails did_you_mean_none 2 "unknown option '--road-gdd' \(see modal help frf\)" frf "$P" --road-gdd 1
check_fails did_you_mean_far 2 "unknown option '--frobnicate' \(see modal help modes\)" modes "$P" --frobnicate
