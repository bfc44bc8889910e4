#!/bin/sh
# The lost interrupt (issue 13, class 8), hammered: 200 sweeps, each sent
# SIGINT, SIGTERM or SIGHUP once at a random moment of its life (while it
# starts, checks its options, writes rows, writes its last lines, or after
# it finished), five at a time.  Every one must stop within 15 s of the
# signal, and end in one of three ways:
#   - finished before the signal (or the signal came while the finished
#     process exited: it is discarded, src/main.c): status 0, every row;
#   - stopped before its output was opened: status 128 + the signal, no file;
#   - stopped after: status 128 + the signal, "sweep interrupted: K of N
#     options written", a valid CSV of the header and K whole rows;
# and never leave a temporary file.  Half the sweeps vary a geometry key
# (every option's model is built in the check: ~40 ms of checking), half a
# stiffness (checked at the corners); all run on two worker threads.
. "$(dirname "$0")/lib.sh"
P="$DATA/params.ini"
RUNS=${HAMMER_RUNS:-200}
H="$T/h"
mkdir -p "$H"

# one I SIG DELAY KIND: sweep I, sent SIG after DELAY s; "ok" or the reason in $H/I.res
one() {
    i=$1; sig=$2; delay=$3; kind=$4
    out="$H/$i.csv"
    if [ "$kind" = geometry ]; then vary="seat.longitudinal_offset=0.5:1.5:1200"; n=1200; else vary="seat.stiffness=8000:30000:60"; n=60; fi
    env --default-signal=INT,TERM,HUP "$MODAL" sweep "$P" --vary "$vary" --threads 2 --format csv \
        -o "$out" >/dev/null 2>"$H/$i.err" </dev/null &
    pid=$!
    sleep "$delay"
    kill "-$sig" "$pid" 2>/dev/null
    for _ in $(seq 1 750); do kill -0 "$pid" 2>/dev/null || break; sleep 0.02; done
    if kill -0 "$pid" 2>/dev/null; then
        kill -KILL "$pid"; wait "$pid"
        echo "did not stop within 15 s of SIG$sig at ${delay} s" > "$H/$i.res"; return
    fi
    wait "$pid"
    rc=$?
    want=$((128 + $(signal_number "$sig")))
    if ls "$H/$i.csv".tmp.* >/dev/null 2>&1; then echo "temporary file left (status $rc)" > "$H/$i.res"; return; fi
    if [ "$rc" -eq 0 ]; then
        rows=$(csv_rows "$out")
        if [ "$rows" -eq "$n" ]; then echo ok > "$H/$i.res"; else echo "status 0 with $rows of $n rows" > "$H/$i.res"; fi
        return
    fi
    if [ "$rc" -ne "$want" ]; then echo "status $rc after SIG$sig at ${delay} s: $(head -c 200 "$H/$i.err")" > "$H/$i.res"; return; fi
    if [ ! -e "$out" ]; then
        if grep -q "sweep interrupted" "$H/$i.err"; then echo "said interrupted but left no file" > "$H/$i.res"
        else echo ok > "$H/$i.res"; fi
        return
    fi
    said=$(sed -n 's/.*sweep interrupted.*: \([0-9]*\) of \([0-9]*\) options written (SIG'"$sig"').*/\1 \2/p' "$H/$i.err")
    rows=$(csv_rows "$out")
    bad=$(csv_data "$out" | awk -F, 'NR > 1 && NF != 16' | wc -l)
    if [ -z "$said" ]; then echo "status $rc, a file, but no 'interrupted' line: $(head -c 200 "$H/$i.err")" > "$H/$i.res"
    elif [ "$said" != "$rows $n" ]; then echo "said '$said', file has $rows rows" > "$H/$i.res"
    elif [ "$bad" -ne 0 ] || ! csv_head "$out" | grep -q "^${vary%%=*},f_bounce_hz"; then echo "malformed CSV ($bad bad rows)" > "$H/$i.res"
    else echo ok > "$H/$i.res"; fi
}

# the moments: uniform over the start-up time of this binary (a sanitized
# one starts slower) plus 0.5 s, with a fixed seed: the same plan every
# time; the timing it meets is the machine's
t0=$(date +%s%N)
"$MODAL" sweep "$P" --vary seat.stiffness=8000,9000 --format csv -o "$T/t0.csv" 2>/dev/null
start=$(( ($(date +%s%N) - t0) / 1000000 ))
awk -v n="$RUNS" -v span="$(echo "$start" | awk '{ print $1 / 1000 + 0.5 }')" 'BEGIN {
    srand(13); split("INT TERM HUP", s, " ");
    for (i = 1; i <= n; i++) printf "%d %s %.3f %s\n", i, s[1 + int(rand() * 3)], rand() * span,
        (i % 2) ? "geometry" : "stiffness" }' > "$T/plan"
while read -r i sig delay kind; do
    one "$i" "$sig" "$delay" "$kind" &
    [ $((i % 5)) -eq 0 ] && wait
done < "$T/plan"
wait
fails=$(grep -L '^ok$' "$H"/*.res | wc -l)
done_runs=$(ls "$H"/*.res | wc -l)
outcomes=$(for f in "$H"/*.err; do
    if grep -q "while checking" "$f"; then echo check; elif grep -q "interrupted" "$f"; then echo rows
    elif grep -q "best" "$f"; then echo finished; else echo start; fi; done | sort | uniq -c | tr -s ' \n' ' ')
if [ "$done_runs" -eq "$RUNS" ] && [ "$fails" -eq 0 ]; then
    ok "sweep_hammer ($RUNS signals; stopped at:$outcomes)"
else
    notok sweep_hammer "$fails of $done_runs runs wrong: $(grep -vh '^ok$' "$H"/*.res | head -3)"
fi
