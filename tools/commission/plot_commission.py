#!/usr/bin/env python3
"""Plot of an identification run (afodrive-commission's NAME_commission.csv): phase currents,
commanded voltages and the run's progress against time."""
import argparse
import csv

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trace")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    cols = {}
    with open(a.trace) as f:
        r = csv.DictReader(f)
        for row in r:
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    t = cols["t"]
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(10, 8))
    for k, n in enumerate(("i_a", "i_b", "i_c")):
        ax[0].plot(t, cols[n], label=n, lw=0.8)
    ax[0].set_ylabel("phase current [A]")
    ax[0].legend(loc="upper right")
    ax[1].plot(t, cols["v_alpha"], label="v_alpha", lw=0.8)
    ax[1].plot(t, cols["v_beta"], label="v_beta", lw=0.8)
    ax[1].set_ylabel("voltage [V]")
    ax[1].legend(loc="upper right")
    ax[2].plot(t, cols["identify_percent"], label="progress [%]")
    ax[2].plot(t, [10 * s for s in cols["identify_step"]], label="step x 10")
    ax[2].set_xlabel("t [s]")
    ax[2].legend(loc="upper left")
    fig.suptitle("identification run " + a.title)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
