# Helpers for CLI tests: source this, then call check_* ; each prints
# "ok NAME" or "not ok NAME: reason".  $MODAL is the binary, $T a temp dir.
: "${MODAL:?}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
DATA=$(cd "$(dirname "$0")/../../data" && pwd)
FIX=$(cd "$(dirname "$0")/fixtures" 2>/dev/null && pwd)

ok() { echo "ok $1"; }
notok() { echo "not ok $1: $2"; }

# run_modal ARGS... : runs $MODAL, stdout -> $T/out, stderr -> $T/err, status -> $RC
run_modal() {
  "$MODAL" "$@" >"$T/out" 2>"$T/err" </dev/null
  RC=$?
}

# check_fails NAME STATUS PATTERN ARGS... : expects exit STATUS and stderr
# matching the grep -E PATTERN, and no crash.
check_fails() {
  name=$1; want=$2; pat=$3; shift 3
  run_modal "$@"
  if [ "$RC" -ne "$want" ]; then notok "$name" "status $RC, want $want; stderr: $(head -c 300 "$T/err")"; return; fi
  if ! grep -Eq -- "$pat" "$T/err"; then notok "$name" "stderr lacks /$pat/: $(head -c 300 "$T/err")"; return; fi
  ok "$name"
}

# check_ok NAME ARGS... : expects exit 0
check_ok() {
  name=$1; shift
  run_modal "$@"
  if [ "$RC" -ne 0 ]; then notok "$name" "status $RC; stderr: $(head -c 300 "$T/err")"; return 1; fi
  ok "$name"
}

# CSV files start with comment lines ("# units: ...", "# note: ..."; a
# shard's "# modal sweep shard ..."), then the header.  csv_data FILE: the
# file without its comment lines; csv_head FILE: the header line;
# csv_rows FILE: the number of data rows; csv_units FILE: the units line.
csv_data() { grep -v '^#' "$1"; }
csv_head() { grep -v '^#' "$1" | head -1; }
csv_rows() { echo $(($(grep -vc '^#' "$1") - 1)); }
csv_units() { grep -m1 '^# units: ' "$1"; }

# csv_compare NAME GOT WANT RTOL ATOL : same header, same shape, every numeric
# field |got-want| <= atol + rtol*|want|, text fields equal.
csv_compare() {
  name=$1; got=$2; want=$3; rtol=$4; atol=$5
  msg=$(awk -F, -v rtol="$rtol" -v atol="$atol" '
    /^#/ { next }  # the units and notes lines: their own tests check them
    NR == FNR { w[++nw] = $0; next }
    { ng++
      if (ng > nw) { print "extra row " ng; exit 1 }
      n = split(w[ng], b, ","); m = split($0, a, ",")
      if (n != m) { print "row " ng ": " m " fields, want " n; exit 1 }
      for (i = 1; i <= n; i++) {
        if (a[i] ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/ && b[i] ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) {
          d = a[i] - b[i]; if (d < 0) d = -d; s = b[i]; if (s < 0) s = -s
          if (d > atol + rtol * s) { print "row " ng " col " i ": " a[i] " vs " b[i]; exit 1 }
        } else if (a[i] != b[i]) { print "row " ng " col " i ": \"" a[i] "\" vs \"" b[i] "\""; exit 1 }
      }
    }
    END { if (ng < nw) { print "missing rows: " ng " of " nw; exit 1 } }' "$want" "$got")
  if [ $? -ne 0 ]; then notok "$name" "$msg"; else ok "$name"; fi
}

# same_text NAME GOT WANT : the two files are equal (a golden file)
same_text() {
  if cmp -s "$2" "$3"; then ok "$1"; else notok "$1" "$(diff "$3" "$2" | head -6 | tr '\n' ' ')"; fi
}

# check_no_file NAME PATH : the path must not exist (no partial output)
check_no_file() {
  if [ -e "$2" ]; then notok "$1" "$2 exists"; else ok "$1"; fi
}

# interrupt_sweep OUT ARGS...: run `$MODAL ARGS... -o OUT` in the background
# (stderr -> $T/int.err), Ctrl-C it once OUT's temporary file holds a few
# rows (waiting at most 120 s: every option is validated before the first row,
# 20 000 take ~4 s under ASan on a loaded machine), and wait for it (at most
# 10 s more: it stops after the options in progress, milliseconds); its
# status in $RC.  The sweep must run well past its first rows.
interrupt_sweep() {
    iout=$1; shift
    "$MODAL" "$@" -o "$iout" 2>"$T/int.err" &
    pid=$!
    for _ in $(seq 1 1200); do
        tmp=$(ls "$iout".tmp.* 2>/dev/null | head -1)
        [ -n "$tmp" ] && [ "$(wc -l < "$tmp")" -gt 3 ] && break
        sleep 0.1
    done
    kill -INT "$pid"
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid"
    RC=$?
}

# signal_number INT|TERM|HUP
signal_number() {
    case $1 in INT) echo 2 ;; TERM) echo 15 ;; HUP) echo 1 ;; *) echo 0 ;; esac
}

# wait_until TRIES CMD...: run CMD every 0.1 s until it succeeds, at most
# TRIES times; status 0 if it did.
wait_until() {
    tries=$1; shift
    for _ in $(seq 1 "$tries"); do "$@" && return 0; sleep 0.1; done
    return 1
}

# has_temp DIR: a temporary output file (*.tmp.*) is in DIR
has_temp() { ls "$1"/*.tmp.* >/dev/null 2>&1; }

# children_of PID: the pids whose parent is PID
children_of() {
    grep -l "^PPid:[[:space:]]*$1\$" /proc/[0-9]*/status 2>/dev/null | sed 's|/proc/\([0-9]*\)/status|\1|'
}

# signal_midway NAME SIG DIR TARGET ARGS...: run `$MODAL ARGS` in the
# background with the output writer paused after its first write call
# (MODAL_TEST_WRITE=pause:1, cli_fault.h) and SIGINT, SIGTERM, SIGHUP at
# their default actions; once a temporary file is in DIR, send SIG to it
# and wait (at most 30 s each).  Checks: exit status 128 + SIG, no
# temporary file left in DIR, no child process left, and TARGET (a file
# that held "original" before; "-" for none) unchanged.  The status is in $RC.
signal_midway() {
    name=$1; sig=$2; dir=$3; target=$4; shift 4
    [ "$target" = - ] || printf 'original\n' > "$target"
    MODAL_TEST_WRITE=pause:1 env --default-signal=INT,TERM,HUP "$MODAL" "$@" \
        >"$T/sig.out" 2>"$T/sig.err" </dev/null &
    pid=$!
    if ! wait_until 300 has_temp "$dir"; then
        kill -KILL "$pid" 2>/dev/null; wait "$pid"
        notok "$name" "no temporary file appeared in $dir; stderr: $(head -c 300 "$T/sig.err")"
        return
    fi
    kids=$(children_of "$pid")
    kill "-$sig" "$pid"
    wait_until 300 eval '! kill -0 "$pid" 2>/dev/null' || kill -KILL "$pid" 2>/dev/null
    wait "$pid"
    RC=$?
    want=$((128 + $(signal_number "$sig")))
    left=""
    for k in $kids; do kill -0 "$k" 2>/dev/null && left="$left $k"; done
    if [ "$RC" -ne "$want" ]; then notok "$name" "status $RC, want $want; stderr: $(head -c 300 "$T/sig.err")"
    elif has_temp "$dir"; then notok "$name" "temporary file left: $(ls "$dir"/*.tmp.*)"
    elif [ -n "$left" ]; then notok "$name" "child process(es)$left still running"
    elif [ "$target" != - ] && [ "$(cat "$target" 2>/dev/null)" != original ]; then notok "$name" "$target changed"
    else ok "$name"; fi
}
