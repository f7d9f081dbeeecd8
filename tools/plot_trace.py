#!/usr/bin/python3
"""Plot an afodrive trace the way the paper shows its results: reference, actual and estimated
speed; torque; currents; stator resistance. Needs Debian's python3-matplotlib (/usr/bin/python3).
A trace may be plain CSV or gzip-compressed (the regression traces, tests/traces/NAME.csv.gz,
which carry fewer columns: what a trace lacks is not drawn).
usage: plot_trace.py TRACE.csv OUT.png [--title T] [--overlay OTHER.csv]"""
import argparse
import csv
import gzip
import io
import math

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def open_text(path):
    """The file as text, decompressed if it starts with the gzip magic bytes."""
    with open(path, "rb") as f:
        compressed = f.read(2) == b"\x1f\x8b"
    if compressed:
        return io.TextIOWrapper(gzip.open(path, "rb"), newline="")
    return open(path, newline="")


def load(path):
    with open_text(path) as f:
        r = csv.reader(f)
        head = [h.strip() for h in next(r)]
        cols = {h: [] for h in head}
        for row in r:
            if not row or row[0].startswith("#"):
                continue
            for h, v in zip(head, row):
                try:
                    cols[h].append(float(v))
                except ValueError:
                    cols[h].append(math.nan)
    return cols


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trace")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    ap.add_argument("--overlay", default=None, help="second trace drawn dashed (regression comparison)")
    a = ap.parse_args()
    c = load(a.trace)
    o = load(a.overlay) if a.overlay else None
    t = c["t"]
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    ax[0].plot(t, c["omega_ref"], "k--", lw=1, label="reference")
    ax[0].plot(t, c["omega_m"], "b", lw=1, label="actual")
    ax[0].plot(t, c["omega_hat"], "r", lw=0.8, label="estimated / used")
    if "omega_hat_obs" in c:
        ax[0].plot(t, c["omega_hat_obs"], "m:", lw=0.8, label="observer")
    if o:
        ax[0].plot(o["t"], o["omega_m"], "c--", lw=0.8, label="actual (overlay)")
    ax[0].set_ylabel("speed [rad/s mech]")
    ax[0].legend(loc="best", fontsize=8)
    ax[1].plot(t, c["torque_e"], "b", lw=0.8, label="T_e")
    ax[1].plot(t, c["torque_load"], "k--", lw=1, label="T_load")
    ax[1].set_ylabel("torque [N m]")
    ax[1].legend(loc="best", fontsize=8)
    ax[2].plot(t, c["i_sd"], "g", lw=0.8, label="i_sd")
    ax[2].plot(t, c["i_sq"], "r", lw=0.8, label="i_sq")
    if "i_a" in c:
        ax[2].plot(t, c["i_a"], color="0.6", lw=0.4, label="i_a")
    ax[2].set_ylabel("current [A]")
    ax[2].legend(loc="best", fontsize=8)
    ax[3].plot(t, c["rs_true"], "k--", lw=1, label="Rs true")
    ax[3].plot(t, c["rs_hat"], "r", lw=1, label="Rs estimated")
    ax[3].set_ylabel("Rs [ohm]")
    ax[3].set_xlabel("t [s]")
    ax[3].legend(loc="best", fontsize=8)
    faults = [ti for ti, f in zip(t, c["fault"]) if f != 0]
    if faults:
        for a_ in ax:
            a_.axvline(faults[0], color="r", lw=1)
        ax[0].set_title("TRIP at t = %.4f s" % faults[0], color="r")
    for a_ in ax:
        a_.grid(True, lw=0.3)
    fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
