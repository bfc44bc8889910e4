#!/usr/bin/python3
"""time_commands.py - `modal` as a user runs it: whole processes, wall clock.

    time_commands.py MODAL PARAMS OUT.json TMPDIR

In one run, interleaved round by round so that load from elsewhere falls on
all of them alike:
  - a statically linked C "hello world" (built here in TMPDIR with
    `cc -static -O2`) and `modal --version`: the cost of starting a process;
  - the four commands of the standard workload, each to /dev/null:
    `modal modes PARAMS --format csv`,
    `modal frf PARAMS --fmin 0.1 --fmax 100 --points 2000 --format csv`,
    `modal comfort PARAMS --road C --speed 20 --format csv`,
    `modal step PARAMS --format csv`;
  - the SciPy implementation as a whole process, imports included, in fewer
    rounds (it takes a second or two): as the target names it,
    `python3 bench/scipy_modal.py PARAMS` (its default --repeat 3 runs the
    workload three times and reports the median), and one pass of the same
    workload, `... --repeat 1`, the like-for-like figure.
Medians of the rounds; the peak RSS of each command (GNU time, apart from
the timed runs); how many numbers each command prints (its CSV fields), for
the floor that compare.py estimates.  Then the step run's memory at 25 s and 100 s of simulated time,
the 1000-option sweep on 1 and 2 threads and the 100 x 100 grid on 2
(interleaved, medians of 3), and the other commands (best of 3).  A failing
command makes the exit status 1.
"""
import json
import os
import statistics
import subprocess
import sys
import time

ROUNDS = 15      # rounds of the C processes
PY_EVERY = 3     # the SciPy process in every third round


def run(argv):
    """Wall time (s) of one process, stdout to /dev/null; None if it fails."""
    t0 = time.perf_counter()
    p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       stdin=subprocess.DEVNULL)
    dt = time.perf_counter() - t0
    if p.returncode != 0:
        print("bench: FAILED: %s: %s" % (" ".join(argv), p.stderr.decode()[:300]), file=sys.stderr)
        return None
    return dt


def max_rss_kb(argv, runs=3):
    """Peak RSS (KB) of a process, the largest of `runs`, by GNU time (%M).
    Not from this script's own wait4(): Linux carries the parent's RSS high
    mark into a forked child across exec, so every child would show at
    least this Python process's size; time(1) is small and exec'd first."""
    best = None
    for _ in range(runs):
        p = subprocess.run(["/usr/bin/time", "-f", "%M"] + argv, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
        if p.returncode != 0:
            return None
        kb = int(p.stderr.decode().strip().splitlines()[-1])
        best = kb if best is None else max(best, kb)
    return best


def numbers_printed(argv):
    """Fields of the CSV data lines a command writes to stdout."""
    out = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         stdin=subprocess.DEVNULL).stdout.decode()
    lines = [ln for ln in out.splitlines() if ln and not ln.startswith("#")]
    return sum(len(ln.split(",")) for ln in lines[1:])


def hello(tmp):
    src, exe = os.path.join(tmp, "hello.c"), os.path.join(tmp, "hello")
    with open(src, "w") as f:
        f.write('#include <stdio.h>\nint main(void) { puts("hello, world"); return 0; }\n')
    r = subprocess.run(["cc", "-static", "-O2", "-o", exe, src], stderr=subprocess.PIPE)
    if r.returncode != 0:
        print("bench: cannot build a static hello world: %s" % r.stderr.decode()[:200],
              file=sys.stderr)
        return None
    return exe


def median_or_none(v):
    return statistics.median(v) if v and None not in v else None


def main():
    modal, params, out, tmp = sys.argv[1:5]
    here = os.path.dirname(os.path.abspath(__file__))
    status = 0
    load0 = os.getloadavg()
    workload = [
        ("modes", [modal, "modes", params, "--format", "csv"]),
        ("frf", [modal, "frf", params, "--fmin", "0.1", "--fmax", "100", "--points", "2000",
                 "--format", "csv"]),
        ("comfort", [modal, "comfort", params, "--road", "C", "--speed", "20", "--format", "csv"]),
        ("step", [modal, "step", params, "--format", "csv"]),
    ]
    # the SciPy implementation as the target names it (its default --repeat 3:
    # the workload three times, the median reported) and one pass of it
    scipy_as_named = ["/usr/bin/python3", os.path.join(here, "scipy_modal.py"), params]
    scipy = scipy_as_named + ["--repeat", "1"]
    exe = hello(tmp)
    starts = ([("hello", [exe])] if exe else []) + [("version", [modal, "--version"])]
    times = {name: [] for name, _ in starts + workload}
    times["scipy"], times["scipy_as_named"] = [], []
    env_py = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    for r in range(ROUNDS):
        for name, argv in starts + workload:
            times[name].append(run(argv))
        if r % PY_EVERY == 0:
            for key, argv in (("scipy", scipy), ("scipy_as_named", scipy_as_named)):
                t0 = time.perf_counter()
                p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                   stdin=subprocess.DEVNULL, env=env_py)
                times[key].append(time.perf_counter() - t0 if p.returncode == 0 else None)
                if p.returncode != 0:
                    print("bench: FAILED: %s: %s" % (" ".join(argv), p.stderr.decode()[:300]),
                          file=sys.stderr)
    res = {"rounds": ROUNDS, "scipy_rounds": len(times["scipy"]),
           "scipy_command": "python3 bench/scipy_modal.py PARAMS --repeat 1",
           "scipy_as_named_command": "python3 bench/scipy_modal.py PARAMS",
           "load_before": load0}
    for name in times:
        res[name + "_s"] = median_or_none(times[name])
        if None in times[name]:
            status = 1
    res["workload"] = {}
    for name, argv in workload:
        res["workload"][name] = {
            "command": " ".join(["modal"] + argv[1:]).replace(params, os.path.basename(params)),
            "seconds": median_or_none(times[name]),
            "max_rss_kb": max_rss_kb(argv),
            "numbers": numbers_printed(argv)}
        status |= res["workload"][name]["max_rss_kb"] is None
    if exe:
        res["hello_rss_kb"] = max_rss_kb([exe])

    # the step run's memory against its length
    res["step_rss_kb"] = {}
    for dur in ("25", "100"):
        kb = max_rss_kb([modal, "step", params, "--format", "csv", "--duration", dur])
        res["step_rss_kb"][dur] = kb
        status |= kb is None

    # sweeps: 1000 options on 1 and 2 threads, the 100 x 100 grid on 2
    sweeps = {
        "sweep1000_t1": [modal, "sweep", params, "--vary", "seat.stiffness=8000:30000:1000",
                         "--format", "csv", "--threads", "1", "-o", "/dev/null"],
        "sweep1000_t2": [modal, "sweep", params, "--vary", "seat.stiffness=8000:30000:1000",
                         "--format", "csv", "--threads", "2", "-o", "/dev/null"],
        "grid100x100_t2": [modal, "sweep", params, "--vary", "seat.stiffness=8000:30000:100",
                           "--vary", "seat.damping=100:1500:100", "--format", "csv",
                           "--threads", "2", "-o", "/dev/null"],
    }
    st = {k: [] for k in sweeps}
    for _ in range(3):
        for k, argv in sweeps.items():
            st[k].append(run(argv))
    res["sweeps"] = {k: median_or_none(v) for k, v in st.items()}
    status |= any(None in v for v in st.values())

    others = [
        ("modal optimize (2 keys, seat travel <= 10 mm)",
         [modal, "optimize", params, "--vary", "seat.stiffness=8000:40000", "--vary",
          "seat.damping=100:1500", "--minimize", "head_aw_max", "--subject-to",
          "seat_travel_rms_max<=0.010"]),
    ]
    res["commands"] = {}
    for name, argv in others:
        ts = [run(argv) for _ in range(3)]
        res["commands"][name] = None if None in ts else min(ts)
        status |= None in ts
    res["load_after"] = os.getloadavg()
    with open(out, "w") as f:
        json.dump(res, f, indent=1)
    return 1 if status else 0


if __name__ == "__main__":
    sys.exit(main())
