#!/usr/bin/python3
"""compare.py - check that modal (C) and the SciPy reference agree, print times.

    compare.py DIR      (DIR holds py.json, c.json, py_frf.csv, c_frf.csv,
                         py_step.csv, c_step.csv written by bench/run.sh)

Every check prints one line "agree  WHAT  worst error <= tolerance" or
"DIFFER ..."; the exit status is 1 if any check differs.  Then the timing
table and the ratio SciPy/modal in-process; the whole processes (cmd.json of
time_commands.py: the four commands beside SciPy as a process, start-up,
the floor, memory, sweeps); and every target, met or MISSED.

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


def count_numbers(path):
    """Numbers in a CSV file (fields of the lines after the header)."""
    n, first = 0, True
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            if first:
                first = False
                continue
            n += line.count(",") + 1
    return n


def fmt_s(t):
    return "FAILED" if t is None else "%9.1f ms" % (1e3 * t)


def processes(d, c, cmd):
    """The whole-process section: the four commands beside SciPy as a process,
    start-up, the floor, memory, sweeps; returns its targets."""
    print("\n  whole processes, wall clock, medians of %d interleaved rounds (SciPy: %d), "
          "load average %.2f before, %.2f after:"
          % (cmd["rounds"], cmd["scipy_rounds"], cmd["load_before"][0], cmd["load_after"][0]))
    wl = cmd["workload"]
    for name in ("modes", "frf", "comfort", "step"):
        w = wl[name]
        print("  %-74s %s  %5.1f MB  %7d numbers" % (w["command"], fmt_s(w["seconds"]),
                                                   (w["max_rss_kb"] or 0) / 1024.0, w["numbers"]))
    secs = [wl[n]["seconds"] for n in ("modes", "frf", "comfort", "step")]
    total = None if None in secs else sum(secs)
    print("  %-74s %s" % ("the four commands", fmt_s(total)))
    print("  %-74s %s" % (cmd["scipy_as_named_command"] + " (the workload 3 times)",
                          fmt_s(cmd["scipy_as_named_s"])))
    print("  %-74s %s" % (cmd["scipy_command"] + " (once)", fmt_s(cmd["scipy_s"])))
    hello, version = cmd.get("hello_s"), cmd.get("version_s")
    print("  %-74s %s" % ("static C hello world (cc -static -O2)", fmt_s(hello)))
    print("  %-74s %s" % ("modal --version", fmt_s(version)))
    targets = []
    if total and cmd["scipy_s"] and cmd["scipy_as_named_s"]:
        r, r1 = cmd["scipy_as_named_s"] / total, cmd["scipy_s"] / total
        print("  SciPy as a process / the four commands: %.1fx (%.1fx against one pass)" % (r, r1))
        targets.append(("four commands >= 30x faster than `python3 bench/scipy_modal.py`",
                        "%.1fx" % r, r >= 30.0))
        targets.append(("the same against one pass of it (--repeat 1)", "%.1fx" % r1,
                        r1 >= 30.0))
    if hello and version:
        r = version / hello
        targets.append(("modal --version within 2x of a static hello", "%.2fx" % r, r <= 2.0))
    # the floor: four static starts, the warm numerics of bench_modal, and
    # every printed number at the cost per number of modal's fastest writer
    # (the step run's CSV, modal_sim_csv, as bench_modal times it)
    ts, sp = c["seconds"], c["seconds_step_split"]
    per_number = sp["step_csv"] / count_numbers(os.path.join(d, "c_step.csv"))
    numerics = 4 * ts["model"] + 3 * ts["modes"] + ts["frf"] + ts["comfort"] + sp["step_sim"]
    nums = sum(wl[n]["numbers"] for n in wl)
    if hello and total:
        floor = 4 * hello + numerics + nums * per_number
        print("  floor: 4 x start %.2f ms + numerics %.2f ms (4 x model, 3 x modes, response, "
              "comfort, step integration, in-process warm) + %d numbers x %.1f ns = %.1f ms; "
              "the four commands take %.2fx it"
              % (1e3 * hello, 1e3 * numerics, nums, 1e9 * per_number, 1e3 * floor, total / floor))
        targets.append(("four commands within 1.3x of the floor", "%.2fx" % (total / floor),
                        total / floor <= 1.3))
    peak = max((wl[n]["max_rss_kb"] or 0) for n in wl) / 1024.0
    targets.append(("peak memory of the four commands < 20 MB", "%.1f MB" % peak, peak < 20.0))
    s25, s100 = cmd["step_rss_kb"]["25"], cmd["step_rss_kb"]["100"]
    if s25 and s100:
        print("  modal step --duration 25: %.1f MB, --duration 100: %.1f MB (max RSS)"
              % (s25 / 1024.0, s100 / 1024.0))
        targets.append(("step memory flat in its length (100 s <= 1.1 x 25 s)",
                        "%.2fx" % (s100 / s25), s100 <= 1.1 * s25))
    sw = cmd.get("sweeps", {})
    t1, t2, g2 = sw.get("sweep1000_t1"), sw.get("sweep1000_t2"), sw.get("grid100x100_t2")
    print("  modal sweep --vary seat.stiffness=8000:30000:1000 --format csv: --threads 1 %s, "
          "--threads 2 %s" % (fmt_s(t1).strip(), fmt_s(t2).strip()))
    print("  modal sweep --vary seat.stiffness=8000:30000:100 --vary seat.damping=100:1500:100 "
          "--threads 2: %s" % fmt_s(g2).strip())
    if t2:
        targets.append(("1000-option sweep < 0.5 s on 2 threads", "%.3f s" % t2, t2 < 0.5))
    if t1 and t2:
        targets.append(("1000-option sweep >= 1.8x from 1 to 2 threads", "%.2fx" % (t1 / t2),
                        t1 / t2 >= 1.8))
    if g2:
        targets.append(("100 x 100 grid < 5 s on 2 threads", "%.2f s" % g2, g2 < 5.0))
    for name, t in cmd.get("commands", {}).items():
        print("  %-74s %s" % (name + " (best of 3)", fmt_s(t)))
    return targets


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
    targets.append(("standard workload >= 50x faster than SciPy (in-process)", "%.0fx" % ratio,
                    ratio >= 50))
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
        targets.append(("sweep of %d options < 2 s on two cores (in-process)" % sw["options"],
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
        targets += processes(d, c, json.load(open(cmd_path)))
    mb = c["peak_rss_kb"] / 1024.0
    print("  peak memory (max RSS) of bench_modal, the standard workload in one process: %.1f MB"
          % mb)
    print("\n  targets:")
    for name, val, ok in targets:
        print("  %-6s %-54s %s" % ("met" if ok else "MISSED", name, val))
    if FAILED:
        print("\nbench: FAILED: the implementations disagree: " + "; ".join(FAILED))
        return 1
    print("\nbench: numbers agree; %d of %d targets met" % (sum(t[2] for t in targets), len(targets)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
