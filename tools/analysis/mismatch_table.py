#!/usr/bin/env python3
"""The parameter-error table of docs/results.md ("Parameter errors").

Runs the paper scenarios Figs. 12-14 and the regeneration scenarios (both variants) with one
firmware parameter wrong at a time ([mismatch]: lm x0.8 / x1.2, rr x0.7 / x1.3, both leakages
x0.8 / x1.2), full-rate traces, and evaluates each run with afodrive-trace (10 ms trailing means,
hal/host trace_stats.h):

  steady estimate error: Figs. 12/13 and the regeneration runs the worst mean |omega_hat - omega_m|
      of the steady segments (1 s after each reference change); Fig. 14 the largest 10 ms mean of
      |omega_hat - omega_m| from 4 s (after the rated load step);
  tracking: the worst |mean omega_m - omega_ref| of the steady segments (Fig. 14: max |omega_m|
      from 4 s);
  limit: 1 % of rated speed, plus for rr the slip error a wrong Rr makes unavoidable
      (docs/equations.md 8.4a): |f - 1| Rr |T_load| / (1.5 p^2 lam_rated^2), mechanical;
  a run passes with no trip and both figures within the limit (a lost segment is a tracking
      figure beyond it).

Usage (from the repository root, after make build):
  python3 tools/analysis/mismatch_table.py [--build build/release] [--out out/mismatch] [--jobs 2]
      [--scenarios a,b] [--cases lm=1.2,rr=0.7] [--extra-toml FILE]

Prints a markdown table; exits 1 if a row misses its limit. Speeds mechanical rad/s.
"""
import argparse
import concurrent.futures as cf
import math
import os
import re
import subprocess
import sys
import tomllib

SCENARIOS = {
    # name: (steady-state kind, |load torque| of the steady parts [N m])
    "paper_fig12_reversal_3": ("segments", 0.75),
    "paper_fig13_reversal_1": ("segments", 0.75),
    "paper_fig14_zero_speed_load_step": ("hold", 1.5),
    "regen_8rads_50pct": ("segments", 0.75),
    "regen_15rads_rated": ("segments", 1.5),
}
CASES = [("none", None, 1.0), ("lm", "lm", 0.8), ("lm", "lm", 1.2), ("rr", "rr", 0.7), ("rr", "rr", 1.3),
         ("leakage", "leakage", 0.8), ("leakage", "leakage", 1.2)]


def motor_numbers(path):
    """Rated speed (mechanical), Rr, p, rated flux of a motor file (the zoo's rated-speed rule)."""
    with open(path, "rb") as f:
        m = tomllib.load(f)
    ec = m["equivalent_circuit"]
    zb = ec.get("base_impedance", 1.0) if ec.get("units") == "pu" else 1.0
    rr = ec["rr"] * zb
    p = m["motor"]["pole_pairs"]
    lam = m["operating_limits"]["rated_flux"]
    t_rated = m["nameplate"]["torque"]
    w_sync = 2 * math.pi * m["nameplate"]["frequency"] / p
    slip_rated = rr * t_rated / (1.5 * p * p * lam * lam)
    rated_speed = m["nameplate"].get("speed_rpm")
    rated_speed = rated_speed * 2 * math.pi / 60 if rated_speed else w_sync - slip_rated
    return rated_speed, rr, p, lam


def scenario_text(src, key, factor, extra):
    text = open(src).read()
    motor = re.search(r'^motor\s*=\s*"([^"]+)"', text, re.M).group(1)
    motor_abs = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(src)), motor))
    text = re.sub(r'^motor\s*=\s*"[^"]+"', f'motor = "{motor_abs}"', text, count=1, flags=re.M)
    if key == "leakage":
        text += f"\n[mismatch]\nstator_leakage = {factor}\nrotor_leakage = {factor}\n"
    elif key is not None:
        text += f"\n[mismatch]\n{key} = {factor}\n"
    return text + extra, motor_abs


def check(trace_tool, trace, *args):
    r = subprocess.run([trace_tool, "check", trace, *map(str, args)], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def run_case(a, base, name, label, key, factor, extra):
    kind, load = SCENARIOS[base]
    out = os.path.join(a.out, f"{name}_{label}{factor}")
    os.makedirs(out, exist_ok=True)
    text, motor = scenario_text(os.path.join("scenarios", name + ".toml"), key, factor, extra)
    scn = os.path.join(out, name + ".toml")
    open(scn, "w").write(text)
    trace = os.path.join(out, name + ".csv")
    r = subprocess.run([os.path.join(a.build, "tools/afodrive-hil"), scn, "--out", out, "--no-plot", "--decimation", "1"],
                       capture_output=True, text=True)
    if r.returncode not in (0, 1):
        return dict(err=float("nan"), track=float("nan"), trip="run failed: " + r.stderr.strip()[-200:], segs=0)
    tt = os.path.join(a.build, "tools/afodrive-trace")
    res = {}
    rc, txt = check(tt, trace, "nofault")
    res["trip"] = "none" if rc == 0 else txt.strip()
    if kind == "segments":
        _, txt = check(tt, trace, "segments", 1e9, 1e9, 1.0)
        m = re.search(r"(\d+) steady segments: worst mean\|omega_hat-omega_m\| = ([-\d.eE+na]+).*worst \|mean omega_m - ref\| = ([-\d.eE+na]+)", txt)
        res["segs"], res["err"], res["track"] = int(m.group(1)), float(m.group(2)), float(m.group(3))
    else:
        dur = tomllib.loads(text)["scenario"]["duration"]
        _, txt = check(tt, trace, "window", 4, dur, "abs_err_hat", "max", 1e9)
        res["err"] = float(re.search(r"= ([-\d.eE+na]+)", txt).group(1))
        _, txt = check(tt, trace, "window", 4, dur, "abs_omega", "max", 1e9)
        res["track"] = float(re.search(r"= ([-\d.eE+na]+)", txt).group(1))
        res["segs"] = 1
    rated_speed, rr, p, lam = motor_numbers(motor)
    limit = 0.01 * rated_speed
    if key == "rr":
        limit += abs(factor - 1.0) * rr * load / (1.5 * p * p * lam * lam)
    res["limit"] = limit
    if not a.keep:
        os.remove(trace)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--out", default="out/mismatch")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--scenarios", default=",".join(SCENARIOS))
    ap.add_argument("--variants", default="ideal,realistic")
    ap.add_argument("--cases", default="", help="e.g. lm=1.2,rr=0.7 (default: all, with the exact run)")
    ap.add_argument("--extra-toml", default="", help="TOML text file appended to every scenario")
    ap.add_argument("--keep", action="store_true", help="keep the full-rate traces")
    a = ap.parse_args()
    extra = open(a.extra_toml).read() if a.extra_toml else ""
    cases = CASES
    if a.cases:
        cases = [(k, None if k == "none" else k, float(v)) for k, v in (c.split("=") for c in a.cases.split(","))]
    jobs = []
    for base in a.scenarios.split(","):
        for variant in a.variants.split(","):
            name = base + ("_ideal" if variant == "ideal" else "")
            for label, key, factor in cases:
                jobs.append((base, variant, name, label, key, factor))
    results = {}
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = {ex.submit(run_case, a, base, name, label, key, factor, extra): (base, variant, label, factor)
                for base, variant, name, label, key, factor in jobs}
        for f in cf.as_completed(futs):
            results[futs[f]] = f.result()
            print(f"done {futs[f]}", file=sys.stderr, flush=True)
    failed = 0
    print("| scenario | variant | mismatch | est. error [rad/s] | tracking [rad/s] | limit [rad/s] | trip | passed |")
    print("|---|---|---|---|---|---|---|---|")
    for base, variant, name, label, key, factor in jobs:
        r = results[(base, variant, label, factor)]
        ok = r["trip"] == "none" and r["err"] <= r["limit"] and r["track"] <= r["limit"]
        failed += 0 if ok else 1
        mism = "exact" if key is None else f"{label} x{factor:g}"
        print(f"| `{base}` | {variant} | {mism} | {r['err']:.3f} | {r['track']:.3f} | {r['limit']:.3f} | "
              f"{r['trip']} | {'yes' if ok else '**no**'} |")
    print(f"\n{len(jobs) - failed} of {len(jobs)} runs pass", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
