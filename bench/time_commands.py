#!/usr/bin/python3
"""time_commands.py - wall-clock time of `modal` commands as a user runs them.

    time_commands.py MODAL PARAMS OUT.json TMPDIR

Each command runs 5 times (process start, parameter loading and output
included, stdout to /dev/null or a file); the best time is kept, as the
least disturbed by other load on the machine.  A failing command makes the
exit status 1.
"""
import json
import os
import subprocess
import sys
import time


def main():
    modal, params, out, tmp = sys.argv[1:5]
    cmds = [
        ("modal modes", [modal, "modes", params]),
        ("modal frf --points 2000", [modal, "frf", params, "--points", "2000"]),
        ("modal comfort --road C --speed 20", [modal, "comfort", params, "--road", "C", "--speed", "20"]),
        ("modal step -o step.csv", [modal, "step", params, "-o", os.path.join(tmp, "step.csv")]),
        ("modal sweep --vary seat.stiffness=8000:30000:1000",
         [modal, "sweep", params, "--vary", "seat.stiffness=8000:30000:1000", "--format", "csv"]),
        ("modal optimize (2 keys, seat travel <= 10 mm)",
         [modal, "optimize", params, "--vary", "seat.stiffness=8000:40000", "--vary",
          "seat.damping=100:1500", "--minimize", "head_aw_max", "--subject-to",
          "seat_travel_rms_max<=0.010"]),
    ]
    res, status = {}, 0
    for name, argv in cmds:
        best = None
        for _ in range(5):
            t0 = time.perf_counter()
            p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               stdin=subprocess.DEVNULL)
            dt = time.perf_counter() - t0
            if p.returncode != 0:
                print("bench: FAILED: %s: %s" % (" ".join(argv), p.stderr.decode()[:300]), file=sys.stderr)
                status = 1
                break
            best = dt if best is None else min(best, dt)
        res[name] = best
    with open(out, "w") as f:
        json.dump(res, f, indent=1)
    return status


if __name__ == "__main__":
    sys.exit(main())
