#!/usr/bin/python3
"""compare.py - check that modal (C) and the SciPy reference agree, print times.

    compare.py DIR      (DIR holds py.json, c.json, py_frf.csv, c_frf.csv,
                         py_step.csv, c_step.csv written by bench/run.sh)

Every check prints one line "agree  WHAT  worst error <= tolerance" or
"DIFFER ..."; the exit status is 1 if any check differs.  Then the timing
table, the ratio SciPy/modal, and the three targets of the benchmark.

Tolerances, and why:
  undamped frequencies   1e-9 relative: both solve K phi = w^2 M phi with a
                         symmetric-definite LAPACK solver; rounding is ~1e-13.
  damped eigenvalues     1e-7 |lambda|, each C eigenvalue matched to the
                         nearest SciPy one: nonsymmetric 78 x 78 problem with
                         four-fold (semisimple) eigenvalues.
  response (complex)     1e-7 of each output's largest |H|: modal superposition
                         (C) against one direct solve per frequency (SciPy);
                         issue 3 holds the two C methods to 1e-8.
  a_w, rms               1e-6 relative: same rule (Simpson in ln f) and grid;
                         only the response method differs.
  step run (every sample 1e-6 of each column's largest value (roll, zero
  of all 33 columns)     with equal tracks: of 1e-3); both
                         integrators are exact for a step at sample instants
                         (ZOH by expm in SciPy, modal's exponential
                         integrator); the CSVs carry 9 and 10 significant
                         digits.
"""
import csv
import json
import os
import sys

import numpy as np

FAILED = []


def check(what, worst, tol):
    ok = bool(worst <= tol)
    print("  %-6s %-44s worst %.3g (tolerance %.3g)" % ("agree" if ok else "DIFFER", what, worst, tol))
    if not ok:
        FAILED.append(what)


def read_csv(path):
    with open(path) as f:
        rd = csv.reader(f)
        head = next(rd)
        data = np.array([[float(x) for x in row] for row in rd])
    return head, data


def compare_modes(py, c):
    fp, fc = np.array(py["modes_hz"]), np.array(c["modes_hz"])
    if fp.shape != fc.shape:
        check("number of modes", 1.0, 0.0)
        return
    check("undamped frequencies (%d)" % len(fp), np.max(np.abs(fp - fc) / fp), 1e-9)
    lp = [complex(a, b) for a, b in py["damped_eigenvalues"]]
    lc = [complex(a, b) for a, b in c["damped_eigenvalues"]]
    worst = 0.0
    pool = list(lp)
    for z in lc:
        j = int(np.argmin([abs(z - w) for w in pool]))
        worst = max(worst, abs(z - pool[j]) / abs(pool[j]))
        pool.pop(j)
    check("damped eigenvalues (%d)" % len(lc), worst, 1e-7)


def compare_frf(d):
    hp, p = read_csv(os.path.join(d, "py_frf.csv"))
    hc, c = read_csv(os.path.join(d, "c_frf.csv"))
    if hp != hc or p.shape != c.shape:
        check("response: same grid and outputs", 1.0, 0.0)
        return
    check("response frequencies", np.max(np.abs(p[:, 0] - c[:, 0]) / p[:, 0]), 1e-12)
    worst = 0.0
    for j in range(1, len(hp), 2):
        zp = p[:, j] + 1j * p[:, j + 1]
        zc = c[:, j] + 1j * c[:, j + 1]
        # roll is zero with equal tracks: both give rounding noise (~1e-13 rad/m),
        # so its scale is floored at 1e-3 rad/m (pitch peaks at ~0.6 rad/m)
        scale = max(np.max(np.abs(zp)), 1e-3)
        worst = max(worst, np.max(np.abs(zp - zc)) / scale)
    check("response, %d outputs x %d frequencies" % ((len(hp) - 1) // 2, len(p)), worst, 1e-7)


def compare_comfort(py, c):
    for q in ("aw", "rms"):
        a, b = py["comfort"][q], c["comfort"][q]
        if sorted(a) != sorted(b):
            check("comfort locations", 1.0, 0.0)
            return
        worst = max(abs(a[k] - b[k]) / abs(a[k]) for k in a)
        check("comfort %s at %d locations" % (q, len(a)), worst, 1e-6)


def compare_step(d, py, c):
    hp, p = read_csv(os.path.join(d, "py_step.csv"))
    hc, cc = read_csv(os.path.join(d, "c_step.csv"))
    if hp != hc or p.shape != cc.shape:
        check("step CSV: same header and rows (%s vs %s)" % (p.shape, cc.shape), 1.0, 0.0)
        return
    worst = 0.0
    for j in range(1, len(hp)):
        scale = max(np.max(np.abs(p[:, j])), 1e-3)
        worst = max(worst, np.max(np.abs(p[:, j] - cc[:, j])) / scale)
    check("step run, %d columns x %d samples" % (len(hp) - 1, len(p)), worst, 1e-6)
    worst = 0.0
    for ch, e in py["step"]["channels"].items():
        for k in "xva":
            ce = c["step"]["channels"][ch][k]
            worst = max(worst, abs(e[k]["final"] - ce["final"]) / max(abs(e[k]["final"]), 0.3),
                        abs(e[k]["peak_abs"] - ce["peak_abs"]) / max(e[k]["peak_abs"], 1e-3))
    check("step final values and peaks", worst, 1e-6)


def timings(py, c):
    tp, tc = py["seconds"], c["seconds"]
    rows = [("model", tp["model"], tc["model"]),
            ("modes (undamped + damped)", tp["modes"] + tp["damped"], tc["modes"]),
            ("response, 2000 freq x 11 outputs", tp["frf"], tc["frf"]),
            ("comfort, road C at 20 m/s", tp["comfort"], tc["comfort"]),
            ("step run 25 s at 1 ms + CSV", tp["step"], tc["step"])]
    print("\n  %-34s %12s %12s %9s" % ("part (median of runs)", "SciPy ms", "modal ms", "ratio"))
    for name, a, b in rows:
        print("  %-34s %12.3f %12.3f %8.0fx" % (name, 1e3 * a, 1e3 * b, a / b))
    sp, sc = py.get("seconds_step_split", {}), c.get("seconds_step_split", {})
    if sp and sc:
        print("  %-34s %12.3f %12.3f %8.0fx" % ("  of which the integration", 1e3 * sp["step_lsim"],
                                                 1e3 * sc["step_sim"], sp["step_lsim"] / sc["step_sim"]))
        print("  %-34s %12.3f %12.3f %8.0fx" % ("  of which writing the CSV", 1e3 * sp["step_csv"],
                                                 1e3 * sc["step_csv"], sp["step_csv"] / sc["step_csv"]))
    total_p = sum(r[1] for r in rows)
    total_c = sum(r[2] for r in rows)
    print("  %-34s %12.3f %12.3f %8.0fx" % ("standard workload", 1e3 * total_p, 1e3 * total_c,
                                             total_p / total_c))
    if sp and sc:
        np_, nc = total_p - sp["step_csv"], total_c - sc["step_csv"]
        print("  %-34s %12.3f %12.3f %8.0fx" % ("  the same without writing the CSV", 1e3 * np_,
                                                 1e3 * nc, np_ / nc))
    return total_p / total_c


def main():
    d = sys.argv[1]
    py = json.load(open(os.path.join(d, "py.json")))
    c = json.load(open(os.path.join(d, "c.json")))
    print("bench: numbers (%s vs %s, %d DOF)" % (py["implementation"], c["implementation"], c["ndof"]))
    if py["ndof"] != c["ndof"]:
        check("number of DOFs", 1.0, 0.0)
    else:
        compare_modes(py, c)
        compare_frf(d)
        compare_comfort(py, c)
        compare_step(d, py, c)
    ratio = timings(py, c)
    targets = []
    targets.append(("standard workload >= 50x faster than SciPy", "%.0fx" % ratio, ratio >= 50))
    rd = c.get("ride")
    if rd:
        # the new figures on one road against what `modal comfort` costs
        r = rd["seconds"] / c["seconds"]["comfort"]
        print("\n  ride, every figure on road C at 20 m/s: %.3f ms = %.2f x comfort (modal only)"
              % (1e3 * rd["seconds"], r))
        seat2 = c["comfort"]["aw"].get("seat2")
        if seat2 is not None:
            check("ride aw_z seat2 = comfort a_w seat2", abs(rd["seat2_aw"] - seat2) / seat2, 1e-9)
        targets.append(("ride figures of one road < 2x comfort", "%.2fx" % r, r < 2.0))
    sw = c.get("sweep")
    if sw:
        print("\n  sweep of %d %s options (modes, response, comfort): %.3f s on 1 thread, "
              "%.3f s on 2 threads (%.2fx), rows identical: %s"
              % (sw["options"], sw["key"], sw["seconds_1_thread"], sw["seconds_2_threads"],
                 sw["seconds_1_thread"] / sw["seconds_2_threads"], sw["identical"]))
        tp = py["seconds"]
        est = sw["options"] * (tp["model"] + tp["modes"] + tp["damped"] + tp["comfort"])
        print("  (SciPy estimate for the same sweep: %d x (model + modes + comfort) = %.1f s)"
              % (sw["options"], est))
        if not sw["identical"]:
            check("sweep rows, 1 thread == 2 threads", 1.0, 0.0)
        targets.append(("sweep of %d options < 2 s on two cores" % sw["options"],
                        "%.3f s" % sw["seconds_2_threads"], sw["seconds_2_threads"] < 2.0))
    swr = c.get("sweep_ride")
    if sw and swr:
        # the default sweep computes no ride figure; a constraint on one costs this
        print("  the same sweep with a ride column (%s): %.3f s on 2 threads (%.2fx the default)"
              % (swr["column"], swr["seconds_2_threads"],
                 swr["seconds_2_threads"] / sw["seconds_2_threads"]))
    op = c.get("optimize")
    if op:
        print("\n  optimization of two keys (%s): %.3f s, %d evaluations, head_aw_max %.6g at %s"
              % (", ".join(op["keys"]), op["seconds"], op["evaluations"], op["head_aw_max"],
                 ", ".join("%.6g" % v for v in op["x"])))
        targets.append(("optimization of two keys < 0.5 s", "%.3f s" % op["seconds"],
                        op["seconds"] < 0.5))
    cmd_path = os.path.join(d, "cmd.json")
    if os.path.exists(cmd_path):
        cmd = json.load(open(cmd_path))
        print("\n  commands (wall clock, best of 5, process start included):")
        for name, t in cmd.items():
            print("  %-58s %s" % (name, "FAILED" if t is None else "%8.1f ms" % (1e3 * t)))
    mb = c["peak_rss_kb"] / 1024.0
    print("  peak memory (max RSS) of the standard workload: %.1f MB" % mb)
    targets.append(("peak memory of the standard workload < 20 MB", "%.1f MB" % mb, mb < 20.0))
    print("\n  targets:")
    for name, val, ok in targets:
        print("  %-6s %-46s %s" % ("met" if ok else "MISSED", name, val))
    if FAILED:
        print("\nbench: FAILED: the implementations disagree: " + "; ".join(FAILED))
        return 1
    print("\nbench: numbers agree; %d of %d targets met" % (sum(t[2] for t in targets), len(targets)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
