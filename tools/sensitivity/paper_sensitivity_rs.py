#!/usr/bin/python3
"""The paper's Fig. 7 in the host closed loop: steady-state speed-estimation error against the
observer's stator-resistance mismatch, at 0.5, 2, 5 and 100 rad/s mechanical with 50 % load,
with Rs adaptation off and on. Runs afodrive-hil on scenarios/paper_sensitivity_rs.toml with the
speed, the mismatch and the adaptation set per case.

The mismatch is made the way it arises in a drive: the drive starts with the right Rs and reaches
its steady state, then the motor's Rs moves ([motor_drift], a 1 s ramp from t = 1.5 s) so that
observer Rs / motor Rs = ratio at the end: ratio > 1 is an observer Rs too high (a cold motor),
ratio < 1 a heated motor. Starting the drive with a wrong Rs instead mixes in the start-up at zero
stator frequency, where a few per cent of Rs error already costs the equilibrium.

usage: paper_sensitivity_rs.py BUILD_DIR OUT_DIR [--jobs N]
writes OUT_DIR/sensitivity_rs.csv and OUT_DIR/sensitivity_rs.png (needs Debian's matplotlib)."""
import argparse
import concurrent.futures as cf
import csv
import math
import os
import subprocess

SPEEDS = [0.5, 2.0, 5.0, 100.0]           # [rad/s mech]
RATIOS = [0.5, 0.67, 0.8, 0.9, 1.0, 1.1, 1.25, 1.5, 2.0]  # observer Rs / motor Rs
RATED_SPEED = 150.0                       # [rad/s mech] for the 2 % criterion
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def case_file(out, speed, ratio, adapt):
    base = open(os.path.join(ROOT, "scenarios", "paper_sensitivity_rs.toml")).read()
    name = "sens_w%g_r%g_%s" % (speed, ratio, "on" if adapt else "off")
    text = base.replace('name = "paper_sensitivity_rs"', 'name = "%s"' % name)
    text = text.replace('motor = "../motors/', 'motor = "%s/motors/' % ROOT)
    text = text.replace("values = [5.0]", "values = [%r]" % speed)
    text = text.replace("duration = 4.0", "duration = 4.5")
    if ratio != 1.0:
        text += "\n[motor_drift]\nrs_rel = %r\nt_start = 1.5\nt_end = 2.5\n" % (1.0 / ratio - 1.0)
    if adapt:
        text = text.replace('gain_design = "stabilised"', 'gain_design = "stabilised"\nrs_adaptation_start = 1.0')
    path = os.path.join(out, "cases", name + ".toml")
    with open(path, "w") as f:
        f.write(text)
    return name, path


def run(build, out, speed, ratio, adapt):
    name, path = case_file(out, speed, ratio, adapt)
    trace = os.path.join(out, "cases", name + ".csv")
    subprocess.run([os.path.join(build, "tools", "afodrive-hil"), path, "--trace", trace, "--no-plot"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(trace) as f:
        r = csv.reader(f)
        head = next(r)
        ix = {k: i for i, k in enumerate(head)}
        rows = [[float(v) for v in row] for row in r]
    t_end = rows[-1][0]
    tail = [row for row in rows if row[0] >= t_end - 1.0]
    err = [row[ix["omega_hat"]] - row[ix["omega_m"]] for row in tail]
    fault = next((row[ix["fault"]] for row in rows if row[ix["fault"]] != 0), 0)
    mean_err = sum(err) / len(err)
    spread = max(err) - min(err)
    finite = all(math.isfinite(e) for e in err)
    stable = fault == 0 and finite and spread < 1.0 and abs(mean_err) < 0.2 * RATED_SPEED
    return dict(speed=speed, ratio=ratio, rs_adaptation=int(adapt), mean_error=mean_err,
                error_pct_of_speed=100.0 * mean_err / speed, spread=spread, fault=int(fault),
                stable=int(stable), rs_hat_final=tail[-1][ix["rs_hat"]], rs_true=tail[-1][ix["rs_true"]])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("out")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    a = ap.parse_args()
    os.makedirs(os.path.join(a.out, "cases"), exist_ok=True)
    cases = [(w, r, ad) for ad in (False, True) for w in SPEEDS for r in RATIOS]
    results = []
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        futs = [ex.submit(run, a.build, a.out, *c) for c in cases]
        for k, fu in enumerate(cf.as_completed(futs)):
            results.append(fu.result())
            print("\r  %d/%d cases" % (k + 1, len(cases)), end="", flush=True)
    print()
    results.sort(key=lambda d: (d["rs_adaptation"], d["speed"], d["ratio"]))
    keys = list(results[0].keys())
    with open(os.path.join(a.out, "sensitivity_rs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        w.writerows(results)
    worst_on = max((abs(d["mean_error"]) for d in results if d["rs_adaptation"] and d["stable"]), default=float("nan"))
    print("worst |steady error| with Rs adaptation, stable cases: %.4f rad/s (limit 2 %% of rated = %.1f rad/s)"
          % (worst_on, 0.02 * RATED_SPEED))
    n_stable_on = sum(d["stable"] for d in results if d["rs_adaptation"])
    print("stable cases with Rs adaptation: %d of %d" % (n_stable_on, len(cases) // 2))
    # The criterion: with Rs adaptation the error stays below 2 % of rated speed wherever
    # the estimator is stable (and the study must have stable cases to judge).
    status = 0 if (n_stable_on > 0 and worst_on <= 0.02 * RATED_SPEED) else 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no plot: needs /usr/bin/python3 with matplotlib")
        return status
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5), sharey=False)
    for k, adapt in enumerate((0, 1)):
        for w in SPEEDS:
            pts = [d for d in results if d["rs_adaptation"] == adapt and d["speed"] == w]
            xs = [100.0 * d["ratio"] for d in pts]
            ys = [d["error_pct_of_speed"] if d["stable"] else math.nan for d in pts]
            ax[k].plot(xs, ys, "o-", label="%g rad/s" % w)
            bad = [100.0 * d["ratio"] for d in pts if not d["stable"]]
            ax[k].plot(bad, [0.0] * len(bad), "kx")
        ax[k].set_xlabel("observer Rs / motor Rs [%]")
        ax[k].set_ylabel("steady speed error [% of speed]")
        ax[k].set_title("Rs adaptation " + ("on" if adapt else "off") + " (x: unstable / tripped)")
        ax[k].grid(True, lw=0.3)
        ax[k].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "sensitivity_rs.png"), dpi=110)
    return status


if __name__ == "__main__":
    raise SystemExit(main())
