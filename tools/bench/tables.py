#!/usr/bin/env python3
"""Turns the benchmark's reports (build/bench/*.json and their *.mumps.json timings) into
docs/benchmarks.md: our versions of the chapter's Tables 4.7.1-4.7.5, plus problem sizes,
where the time goes and how it scales. Runs that are missing are listed as not run.
    python3 tools/bench/tables.py build/bench docs/benchmarks.md
With --compare, prints the side-by-side table of `tools/benchmark.sh --against` instead: per
case each figure of the old and the new build (the median over the rounds) and new/old.
    python3 tools/bench/tables.py --compare build/bench/against-COMMIT ROUNDS CASE..."""
import json
import os
import statistics
import sys
import time


def load_run(folder, name):
    """A run's report with its timer's figures (None when the run wrote no report)."""
    try:
        with open(os.path.join(folder, name + ".json")) as f:
            r = json.load(f)
    except (OSError, ValueError):
        return None
    try:
        with open(os.path.join(folder, name + ".mumps.json")) as f:
            r["_mumps"] = json.load(f)
    except (OSError, ValueError):
        r["_mumps"] = None
    return r


def figures(r):
    """The compared figures of one run: the report's own MUMPS counts where it has them
    (solver.factorizations, since 0.3), else the preloaded timer's."""
    s, m = r["solver"], r["_mumps"] or {}
    fact = s.get("factorizations")
    if fact is None:
        fact = m.get("factorizations")
    fsec = s.get("factorization_seconds") if s.get("factorizations") is not None else m.get("factorization_seconds")
    entries = s.get("factor_entries") if s.get("factorizations") is not None else m.get("factor_entries")
    flops = s.get("factorization_flops") if s.get("factorizations") is not None else m.get("factorization_flops_total")
    it = s["total_iterations"]
    res, dev = r["residuals"], r["deviation"]
    return {
        "wall s": s["total_seconds"],
        "iterations": it,
        "factorizations": fact,
        "factorizations / iteration": fact / it if fact is not None and it else None,
        "s / factorization": fsec / fact if fact and fsec is not None else None,
        "factor entries": entries,
        "GFLOP (all factorizations)": flops / 1e9 if flops is not None else None,
        "objective": s["steps"][-1]["objective"] if s["steps"] else None,
        "Newton residual max / bw": res["force_max_bw"],
        "Euler residual max / bw m": res["torque_max_bwm"],
        "complementarity max": res["complementarity_max"],
        "link position RMS / mm": dev["link_position_rms_mm"],
        "status": r["status"],
    }


def compare(folder, rounds, cases):
    def median(values):
        nums = [v for v in values if isinstance(v, (int, float))]
        return statistics.median(nums) if nums else None

    def show(v):
        if v is None:
            return "-"
        if isinstance(v, str):
            return v
        return f"{v:.4g}" if abs(v) < 1e6 or isinstance(v, float) else f"{v:,}"

    def rev(which):
        try:
            with open(os.path.join(folder, which + ".rev")) as f:
                return f.read().strip()
        except OSError:
            return which

    out = [f"new: {rev('new')}, old: {rev('old')}; the median of {rounds} round(s), run alternately", ""]
    for case in cases:
        runs = {w: [load_run(os.path.join(folder, f"{w}-{k}"), case) for k in range(1, rounds + 1)] for w in ("old", "new")}
        figs = {w: [figures(r) for r in runs[w] if r] for w in runs}
        out.append(f"## {case}")
        out.append("")
        if not figs["old"] or not figs["new"]:
            out.append("not run (no report; see the .log files in " + folder + ")")
            out.append("")
            continue
        out.append("| figure | old | new | new / old |")
        out.append("|---|---|---|---|")
        for key in figs["new"][0]:
            if key == "status":
                o = ", ".join(f["status"] for f in figs["old"])
                n = ", ".join(f["status"] for f in figs["new"])
                out.append(f"| status | {o} | {n} | |")
                continue
            o, n = median(f[key] for f in figs["old"]), median(f[key] for f in figs["new"])
            ratio = f"{n / o:.3f}" if o not in (None, 0) and n is not None else ""
            out.append(f"| {key} | {show(o)} | {show(n)} | {ratio} |")
        out.append("")
    print("\n".join(out))


if len(sys.argv) > 1 and sys.argv[1] == "--compare":
    compare(sys.argv[2], int(sys.argv[3]), sys.argv[4:])
    sys.exit(0)

bench, out_path = sys.argv[1], sys.argv[2]


def load(name):
    try:
        with open(os.path.join(bench, name + ".json")) as f:
            r = json.load(f)
    except (OSError, ValueError):
        return None
    try:
        with open(os.path.join(bench, name + ".mumps.json")) as f:
            r["_mumps"] = json.load(f)
    except (OSError, ValueError):
        r["_mumps"] = None
    try:
        with open(os.path.join(bench, name + ".cmd")) as f:
            r["_cmd"] = f.read().strip()
    except OSError:
        r["_cmd"] = ""
    return r


def g(x, digits=4):
    return f"{x:.{digits}g}"


lines = []
w = lines.append
w("# Benchmarks")
w("")
w("Generated by `bash tools/benchmark.sh` (which runs the solves, then "
  "`python3 tools/bench/tables.py build/bench docs/benchmarks.md`) on "
  + time.strftime("%Y-%m-%d", time.gmtime()) + ". Machine: 2 cores, no other load promised: "
  "see each run's command line at the end. All solves use the exact Hessian, MUMPS (SCOTCH "
  "ordering, scaling 8) and OpenBLAS; times are wall clock. The chapter's figures are from a "
  "Core i7-3770, one thread.")
w("")

runs = {n: load(n) for n in ["walk-penalty", "walk-penalty-chapter", "jump-penalty-chapter", "walk-penalty-noscaling", "walk-relaxation", "jog-penalty",
                             "jog-relaxation", "jump-penalty", "scale-64", "scale-128", "scale-256"]}


def status(r):
    return r["status"] if r else "not run"


# Where the time goes, per run.
w("## Problem size and where the time goes")
w("")
w("| run | frames | variables | constraints | Jacobian nnz | Hessian nnz | KKT order | factor entries | "
  "iterations | factorizations | s / iteration | factorization | back-solves | evaluations | other | peak RSS MB | status |")
w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for name, r in runs.items():
    if not r:
        w(f"| {name} | | | | | | | | | | | | | | | | not run |")
        continue
    s, z, m = r["solver"], r["solver"]["size"], r["_mumps"]
    tot = max(s["total_seconds"], 1e-9)
    it = max(s["total_iterations"], 1)
    ev = s["eval_seconds"] / tot
    if m:
        fa, so = m["factorization_seconds"] / tot, m["solve_seconds"] / tot
        cols = (f"{m['kkt_order']} | {m['factor_entries']:,} | {s['total_iterations']} | {m['factorizations']} | "
                f"{tot / it:.3f} | {100 * fa:.0f} % | {100 * so:.0f} % | {100 * ev:.1f} % | "
                f"{100 * max(0.0, 1 - fa - so - ev):.0f} % | {m['peak_rss_mb']:.0f}")
    else:
        cols = f" | | {s['total_iterations']} | | {tot / it:.3f} | | | {100 * ev:.1f} % | | "
    w(f"| {name} | {r['frames']} | {z['variables']:,} | {z['constraints']:,} | {z['jacobian_nonzeros']:,} | "
      f"{z['hessian_nonzeros']:,} | {cols} | {r['status']} |")
w("")
w("\"other\" is Ipopt's own work (line search, updates) and the analysis. Factorizations exceed "
  "iterations because most iterations need inertia correction (the penalty's bilinear terms make "
  "the Hessian indefinite): each correction is one more factorization.")
w("")

w("## Table 4.7.1: scaling off and on (cyclic walk, exact penalty)")
w("")
w("| scaling | units (kg, m, s) | iterations | time / s | objective | status |")
w("|---|---|---|---|---|---|")
for name, label in [("walk-penalty-noscaling", "no"), ("walk-penalty", "yes")]:
    r = runs[name]
    if not r:
        w(f"| {label} | | | | | not run |")
        continue
    s = r["solver"]
    sc = s["scaling"]
    units = f"{g(sc['mass_kg'], 3)}, {g(sc['length_m'], 3)}, {g(sc['time_s'], 3)}" if sc["enabled"] else "1, 1, 1"
    obj = s["steps"][-1]["objective"] if s["steps"] else float("nan")
    w(f"| {label} | {units} | {s['total_iterations']} | {s['total_seconds']:.1f} | {g(obj)} | {r['status']} |")
w("")
w("Chapter: no scaling 5196 iterations, 8.7 h, objective 763.0; scaling 1654 iterations, 1.2 h, 126.4.")
w("")

for title, name in [("Table 4.7.2: each step of relaxation (cyclic walk)", "walk-relaxation"),
                    ("Table 4.7.3: each step of exact penalty (cyclic walk, Poise's default schedule)", "walk-penalty"),
                    ("Table 4.7.3 with the chapter's schedule (1e5, 1e6, 1e7)", "walk-penalty-chapter")]:
    w("## " + title)
    w("")
    r = runs[name]
    w("| parameter | iterations | time / s | objective | max complementarity (reference units) | Ipopt status |")
    w("|---|---|---|---|---|---|")
    if r:
        for st in r["solver"]["steps"]:
            w(f"| {g(st['param'], 2)} | {st['iterations']} | {st['seconds']:.1f} | {g(st['objective'])} | "
              f"{st['complementarity_max']:.2g} | {st['ipopt_status']} |")
    else:
        w("| not run | | | | | |")
    w("")

w("## Table 4.7.4: exact penalty against relaxation")
w("")
w("| motion | method | frames | total iterations | total time / s | final objective | max complementarity | status |")
w("|---|---|---|---|---|---|---|---|")
for motion in ["walk", "jog"]:
    for method in ["penalty", "relaxation"]:
        r = runs[f"{motion}-{method}"]
        if not r:
            w(f"| {motion} | {method} | | | | | | not run |")
            continue
        s = r["solver"]
        last = s["steps"][-1] if s["steps"] else {"objective": float("nan"), "complementarity_max": float("nan")}
        w(f"| {motion} | {method} | {r['frames']} | {s['total_iterations']} | {s['total_seconds']:.1f} | "
          f"{g(last['objective'])} | {last['complementarity_max']:.2g} | {r['status']} |")
w("")

w("## Table 4.7.5: typical deviations from the reference, and residuals")
w("")
w("RMS over frames and links. The chapter's figures (its walk): 18 mm, 1.1 mm, 0.69 deg. "
  "Residuals are recomputed from the output by the independent check (sdk/src/validation).")
w("")
w("| run | link position / mm | COM / mm | orientation / deg | Newton max / bw | Euler max / bw m | "
  "joint gap / mm | penetration / mm | complementarity (reference units) | input hand of god max / mean bw | status |")
w("|---|---|---|---|---|---|---|---|---|---|---|")
for name, r in runs.items():
    if not r or name.startswith("scale"):
        continue
    d, res, h = r["deviation"], r["residuals"], r["input_residuals"]
    w(f"| {name} | {d['link_position_rms_mm']:.1f} | {d['com_rms_mm']:.2f} | {d['orientation_rms_deg']:.2f} | "
      f"{res['force_max_bw']:.1e} | {res['torque_max_bwm']:.1e} | {res['joint_gap_max_mm']:.1e} | "
      f"{res['penetration_max_mm']:.2g} | {res['complementarity_max']:.1e} | "
      f"{h['hand_of_god_max_bw']:.2f} / {h['hand_of_god_mean_bw']:.3f} | {r['status']} |")
w("")

w("## Scale: open segments of 64, 128 and 256 frames")
w("")
w("A few iterations of the first penalty step on segments of CMU 131_01 (start, walk, stop): "
  "time per iteration and per factorization, and peak memory.")
w("")
w("| frames | variables | factor entries | iterations | s / iteration | s / iteration / frame | "
  "s / factorization | peak RSS MB |")
w("|---|---|---|---|---|---|---|---|")
for n in [64, 128, 256]:
    r = runs[f"scale-{n}"]
    if not r:
        w(f"| {n} | | | | | | | not run |")
        continue
    s, m = r["solver"], r["_mumps"] or {}
    it = max(s["total_iterations"], 1)
    spf = m.get("factorization_seconds", 0) / max(m.get("factorizations", 1), 1)
    w(f"| {r['frames']} | {s['size']['variables']:,} | {m.get('factor_entries', 0):,} | {s['total_iterations']} | "
      f"{s['total_seconds'] / it:.3f} | {s['total_seconds'] / it / r['frames'] * 1000:.2f} ms | {spf:.3f} | "
      f"{m.get('peak_rss_mb', 0):.0f} |")
w("")

w("## Commands")
w("")
for name, r in runs.items():
    if r and r["_cmd"]:
        w(f"- {name}: `{r['_cmd']}` ({r['solver'].get('blas_kernel', '')})")
w("")

# The hand-kept record of experiments (what helped and what did not) follows the tables.
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "tried.md")) as f:
    lines.append(f.read().rstrip("\n"))
w("")

with open(out_path, "w") as f:
    f.write("\n".join(lines))
print("\n".join(lines))
