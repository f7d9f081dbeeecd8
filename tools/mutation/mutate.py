#!/usr/bin/env python3
"""Mutation check of the protection (docs/reliability.md, "Every detection is guarded").

Removes each detection of the firmware in turn (and a few control and estimator terms that only the
regression traces used to guard), rebuilds the tests that must catch it in a separate build tree,
runs them, restores the source, and prints a table: for every mutation the tests that failed. A
mutation that no test catches is a protection without a test.

    tools/mutation/mutate.py [--build-dir build/mutation] [--only ID[,ID...]] [--list] [--jobs 2]

The mutations are made in a copy of the working tree (BUILD_DIR/src: the tracked and untracked,
not ignored files, refreshed at each start; unchanged files keep their times, so the build there is
incremental), never in the working tree itself, which can be edited and built meanwhile. Each
mutation is an exact text replacement that must match once (a mutation that no longer matches the
source is reported as stale, not skipped silently). In the copy, the original is saved in
BUILD_DIR/mutation-backup with a journal before the file is touched, and restored after each
mutation, on Ctrl-C, on a signal and at exit; a run that was killed outright (SIGKILL, power loss)
is repaired by the next run, which restores from the journal first. The regression traces are not
re-recorded.
"""

import argparse
import atexit
import json
import os
import shutil
import signal
import subprocess
import sys
import time

TREE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ROOT = TREE  # the copy the mutations are made in (main() sets it)

# The fault tests (ctest label "faults", the slow realistic drift run excluded).
FAULT_TESTS = ["-L", "faults", "-LE", "slow"]
FAULT_TARGETS = ["test_fault_codes", "test_faults", "test_isr_deadline", "test_isr_any_input", "test_rs_thermal_drift"]
# The focused checks of control and estimator terms, and the closed-loop tests of the same
# blocks; no trace comparison (Paper/PaperScenario, RegressionTeeth) is among them.
FOCUSED_TESTS = ["-R", "ClosedForm|ObserverGain|DeadTime|SensoredIfoc|Protection|Faults\\.|FaultCodes"]
FOCUSED_TARGETS = ["test_control_closed_form", "test_observer_gain", "test_hil", "test_faults", "test_fault_codes"]

P = "firmware/include/firmware/protection/"

# (id, fault code or "-", what is removed, file, text, replacement, ctest selection, targets)
MUTATIONS = [
    ("overcurrent", 1, "overcurrent rule", P + "measurement.h",
     "  if (largest > p.overcurrent) trip(s, kFaultOvercurrent);\n", "", FAULT_TESTS, FAULT_TARGETS),
    ("hardware_trip", 2, "fault line (fault_inputs bit 0)", P + "measurement.h",
     "  if (adc.fault_inputs & 1u) trip(s, kFaultHardwareTrip);\n", "", FAULT_TESTS, FAULT_TARGETS),
    ("overvoltage", 3, "DC-link overvoltage", P + "dc_link.h",
     "  if (s.vdc > p.vdc_max) trip(s, kFaultOvervoltage);\n", "", FAULT_TESTS, FAULT_TARGETS),
    ("undervoltage", 4, "DC-link undervoltage", P + "dc_link.h",
     "  if (gates_on && s.vdc < p.vdc_min) trip(s, kFaultUndervoltage);\n", "  (void)gates_on;\n",
     FAULT_TESTS, FAULT_TARGETS),
    ("overspeed", 5, "overspeed", P + "overspeed.h",
     "  if (!(num::abs(s.omega_r) > p.overspeed)) return false;\n", "  (void)p;\n  return false;\n", FAULT_TESTS, FAULT_TARGETS),
    ("adc_rail", 6, "ADC rail", P + "measurement.h",
     "    trip(s, kFaultAdcRail);\n", "    (void)0;\n", FAULT_TESTS, FAULT_TARGETS),
    ("adc_rail_after_overcurrent", 6, "rail checked after overcurrent (the old order)", P + "measurement.h",
     "  if (at_rail(static_cast<int32_t>(adc.current[0]), p.adc_max) || at_rail(static_cast<int32_t>(adc.current[1]), p.adc_max) ||\n"
     "      at_rail(static_cast<int32_t>(adc.current[2]), p.adc_max))\n"
     "    trip(s, kFaultAdcRail);\n"
     "  // One code for every phase: the largest magnitude decides (shared with the sum rule).\n"
     "  const T largest = num::max_of(num::abs(s.i_phase[0]), num::max_of(num::abs(s.i_phase[1]), num::abs(s.i_phase[2])));\n"
     "  if (largest > p.overcurrent) trip(s, kFaultOvercurrent);\n",
     "  // One code for every phase: the largest magnitude decides (shared with the sum rule).\n"
     "  const T largest = num::max_of(num::abs(s.i_phase[0]), num::max_of(num::abs(s.i_phase[1]), num::abs(s.i_phase[2])));\n"
     "  if (largest > p.overcurrent) trip(s, kFaultOvercurrent);\n"
     "  if (at_rail(static_cast<int32_t>(adc.current[0]), p.adc_max) || at_rail(static_cast<int32_t>(adc.current[1]), p.adc_max) ||\n"
     "      at_rail(static_cast<int32_t>(adc.current[2]), p.adc_max))\n"
     "    trip(s, kFaultAdcRail);\n",
     FAULT_TESTS, FAULT_TARGETS),
    ("estimator_non_finite", 7, "estimator guard: non-finite state", "estimator/include/estimator/adaptive_flux_observer.h",
     "  if (!num::is_finite(sum)) {\n", "  (void)sum;\n  if (false) {\n", FAULT_TESTS, FAULT_TARGETS),
    ("estimator_flux", 8, "estimator guard: flux beyond max_flux_rel", "estimator/include/estimator/adaptive_flux_observer.h",
     "  if (num::norm2(lam_next) > p.max_flux_sq) {\n", "  if (false) {\n", FAULT_TESTS, FAULT_TARGETS),
    ("estimator_speed", 9, "estimator guard: speed at its clamp", "estimator/include/estimator/adaptive_flux_observer.h",
     "  if (!(num::abs(s.speed.estimate) < p.speed.max_speed)) {\n", "  if (false) {\n", FAULT_TESTS, FAULT_TARGETS),
    ("estimator_diverged", 10, "estimator guard: persistent innovation", "estimator/include/estimator/adaptive_flux_observer.h",
     "  if (s.divergence_count > p.divergence_steps) {\n", "  if (false) {\n", FAULT_TESTS, FAULT_TARGETS),
    ("estimator_fault_mapping", "7-10", "estimator faults not turned into trips", P + "estimator_faults.h",
     "  if (s.observer.fault == est::kEstimatorOk) return false;\n", "  return false;\n", FAULT_TESTS, FAULT_TARGETS),
    ("stall", 11, "stall", P + "stall.h",
     "  if (!(s.stall_count > p.stall_steps)) return false;\n", "  return false;\n", FAULT_TESTS, FAULT_TARGETS),
    ("open_phase", 12, "open phase", P + "open_phase.h",
     "    if (s.open_phase_count[k] >= p.open_phase_steps) {\n", "    if (false) {\n", FAULT_TESTS, FAULT_TARGETS),
    ("adc_stuck", 13, "stuck channel (reported as a current-sensor fault instead)", P + "measurement.h",
     "  if (n_frozen == 1) trip_channel(s, kFaultAdcStuck, frozen);\n  else trip(s, kFaultCurrentSensor);\n",
     "  (void)frozen;\n  trip(s, kFaultCurrentSensor);\n", FAULT_TESTS, FAULT_TARGETS),
    ("current_sensor", 14, "current-sum rule without a frozen channel", P + "measurement.h",
     "  else trip(s, kFaultCurrentSensor);\n", "", FAULT_TESTS, FAULT_TARGETS),
    ("isr_overrun", 15, "ISR deadline", "firmware/include/firmware/isr.h",
     "    if (params_.isr_budget_ticks == 0u || !(ticks > params_.isr_budget_ticks) || state_.id == kStateFault) return false;\n",
     "    if (params_.isr_budget_ticks == 0u || !(ticks > params_.isr_budget_ticks) || state_.id == kStateFault || true) return false;\n",
     FAULT_TESTS, FAULT_TARGETS),
    ("rs_at_clamp", 16, "Rs at its clamp", P + "estimator_faults.h",
     "    if (++s.rs_clamp_count > p.rs_clamp_steps) {\n", "    if (false) {\n", FAULT_TESTS, FAULT_TARGETS),
    ("invalid_command", 17, "non-finite command", P + "command.h",
     "    trip(s, kFaultInvalidCommand);\n", "    (void)s;\n", FAULT_TESTS, FAULT_TARGETS),
    ("command_speed_clamp", "-", "speed reference clamped to max_speed", P + "command.h",
     "  c.speed_ref = num::clamp(c.speed_ref, -p.speed_ref_max, p.speed_ref_max);\n", "", FAULT_TESTS, FAULT_TARGETS),
    ("wrap_pi_loop", "-", "bounded wrap_pi (the old loop back)", "numeric/include/numeric/scalar.h",
     "  if (!(angle < pi)) angle = angle - two_pi;\n  else if (angle < -pi) angle = angle + two_pi;\n"
     "  if (angle < pi && !(angle < -pi)) return angle;\n  angle = ScalarOps<T>::reduce_angle(angle);\n"
     "  if (!(angle < pi)) angle = angle - two_pi;\n  else if (angle < -pi) angle = angle + two_pi;\n  return angle;\n",
     "  while (!(angle < pi)) angle = angle - two_pi;\n  while (angle < -pi) angle = angle + two_pi;\n  return angle;\n",
     FAULT_TESTS, FAULT_TARGETS),
    # Control and estimator terms (docs/equations.md 7.3, 8.1, 8.6).
    ("observer_gain_beta", "-", "observer gain: stabilisation weight beta = 1 at every speed",
     "estimator/include/estimator/observer_gain.h",
     "  const T trdw = g.tr_over_h_128 * num::times_int(weighted_d_w(g, w_r), 128);\n",
     "  const T trdw = g.tr_over_h_128 * num::times_int(g.d * w_r, 128);\n",
     FOCUSED_TESTS, FOCUSED_TARGETS),
    ("observer_gain_speed_term", "-", "observer gain: speed term K2 + n H2 20 % high", "estimator/include/estimator/observer_gain.h",
     "  const T h2 = (trdw - k2) * g.inv_n;\n",
     "  const T h2 = (T(1.2f) * trdw - k2) * g.inv_n;\n", FOCUSED_TESTS, FOCUSED_TARGETS),
    ("observer_gain_k1", "-", "observer gain: K1 without a5 (pole factors k != 1)", "estimator/include/estimator/observer_gain.h",
     "  g.k1 = km1 * (a1 + m.a5);\n", "  g.k1 = km1 * a1;\n", FOCUSED_TESTS, FOCUSED_TARGETS),
    ("decoupling_d", "-", "current controller: d-axis decoupling removed", "control/include/control/current_controller.h",
     "  const T ff_d = -omega_e * p.x_sigma * i_ref.im;\n", "  const T ff_d = T(0.0f) * omega_e;\n", FOCUSED_TESTS, FOCUSED_TARGETS),
    ("decoupling_q_emf", "-", "current controller: back-EMF feedforward removed", "control/include/control/current_controller.h",
     "  const T ff_q = omega_e * (p.x_sigma * i_ref.re + p.lm_over_lr * lam_r);\n",
     "  const T ff_q = omega_e * (p.x_sigma * i_ref.re) + T(0.0f) * lam_r;\n", FOCUSED_TESTS, FOCUSED_TARGETS),
    ("deadtime_compensation_off", "-", "modulator: dead-time compensation never applied", "control/include/control/modulator.h",
     "  if (p.compensate) {\n", "  if (false) {\n", FOCUSED_TESTS, FOCUSED_TARGETS),
    ("deadtime_compensation_sign", "-", "modulator: dead-time compensation with the wrong sign", "control/include/control/modulator.h",
     "    v_a = v_a + loss[0];\n    v_b = v_b + loss[1];\n    v_c = v_c + loss[2];\n",
     "    v_a = v_a - loss[0];\n    v_b = v_b - loss[1];\n    v_c = v_c - loss[2];\n",
     FOCUSED_TESTS, FOCUSED_TARGETS),
]


class Tree:
    """The source files under mutation, with a journal that survives a killed run."""

    def __init__(self, build_dir):
        self.backup_dir = os.path.join(build_dir, "mutation-backup")
        self.journal = os.path.join(self.backup_dir, "journal.json")

    def recover(self, announce=True):
        if not os.path.exists(self.journal):
            return
        with open(self.journal) as f:
            saved = json.load(f)
        for rel, copy in saved.items():
            shutil.copyfile(copy, os.path.join(ROOT, rel))
            if announce:
                print(f"mutate.py: restored {rel} from an interrupted run", file=sys.stderr)
        os.remove(self.journal)

    def save(self, rel):
        os.makedirs(self.backup_dir, exist_ok=True)
        copy = os.path.join(self.backup_dir, rel.replace("/", "__"))
        shutil.copyfile(os.path.join(ROOT, rel), copy)
        tmp = self.journal + ".tmp"
        with open(tmp, "w") as f:
            json.dump({rel: copy}, f)
        os.replace(tmp, self.journal)  # the journal names the copy only once the copy exists

    def restore(self):
        self.recover(announce=False)


def snapshot(src_dir):
    """Copies the working tree's files (tracked and untracked, not ignored) to src_dir, writing
    only files whose content differs, and removes files that are gone."""
    listed = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=TREE, check=True,
                            stdout=subprocess.PIPE).stdout.decode().split("\0")
    wanted = {rel for rel in listed if rel and os.path.isfile(os.path.join(TREE, rel))}
    for rel in wanted:
        src, dst = os.path.join(TREE, rel), os.path.join(src_dir, rel)
        with open(src, "rb") as f:
            data = f.read()
        if os.path.exists(dst):
            with open(dst, "rb") as f:
                if f.read() == data:
                    continue
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        with open(dst, "wb") as f:
            f.write(data)
        shutil.copymode(src, dst)
    for base, _dirs, files in os.walk(src_dir):
        for name in files:
            rel = os.path.relpath(os.path.join(base, name), src_dir)
            if rel not in wanted:
                os.remove(os.path.join(src_dir, rel))


CHILD = None  # the build or test command running now (its own process group)


def call(cmd, out):
    """Runs cmd in its own process group (so that an interrupt can stop its whole tree)."""
    global CHILD
    CHILD = subprocess.Popen(cmd, cwd=ROOT, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        return CHILD.wait()
    finally:
        CHILD = None


def stop_child():
    if CHILD is not None and CHILD.poll() is None:
        try:
            os.killpg(CHILD.pid, signal.SIGTERM)
            CHILD.wait(timeout=30)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            os.killpg(CHILD.pid, signal.SIGKILL)


def run(cmd, log):
    with open(log, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        return call(cmd, f)


def failed_tests(build_dir, selection, jobs, log):
    """Runs the selected tests; returns (ok, names of failed tests)."""
    out = os.path.join(build_dir, "mutation-ctest.log")
    cmd = ["ctest", "--test-dir", build_dir, "-j", str(jobs), "--timeout", "600"] + selection
    with open(out, "w") as f:
        rc = call(cmd, f)
    with open(out) as f:
        text = f.read()
    with open(log, "a") as f:
        f.write(text)
    failed = []
    in_list = False
    for line in text.splitlines():
        if line.startswith("The following tests FAILED:"):
            in_list = True
            continue
        if in_list:
            line = line.strip()
            if not line or line.startswith("Errors while running"):
                break
            # "  12 - Name (Failed)"
            name = line.split(" - ", 1)[-1].rsplit(" (", 1)[0]
            failed.append(name.split("  #")[0].strip())
    if "No tests were found" in text:
        return False, ["(no tests selected)"]
    return rc == 0, failed


def configure(build_dir, log):
    env_launcher = ["-DCMAKE_BUILD_TYPE=Release"]
    for var in ("CMAKE_CXX_COMPILER_LAUNCHER", "CMAKE_C_COMPILER_LAUNCHER"):
        if os.environ.get(var):
            env_launcher.append(f"-D{var}={os.environ[var]}")
    return run(["cmake", "-S", ROOT, "-B", build_dir] + env_launcher, log) == 0


def build(build_dir, targets, jobs, log):
    return run(["cmake", "--build", build_dir, "-j", str(jobs), "--target"] + sorted(set(targets)), log) == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build-dir", default=os.path.join(TREE, "build", "mutation"))
    ap.add_argument("--only", default="", help="comma-separated mutation ids")
    ap.add_argument("--list", action="store_true", help="list the mutations and exit")
    ap.add_argument("--check", action="store_true", help="check that every mutation matches the tree once, and exit")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    if args.list:
        for m in MUTATIONS:
            print(f"{m[0]:30s} code {m[1]!s:5s} {m[2]}")
        return 0
    chosen = [m for m in MUTATIONS if not args.only or m[0] in args.only.split(",")]
    if args.check:
        stale = 0
        for m in chosen:
            with open(os.path.join(TREE, m[3])) as f:
                n = f.read().count(m[4])
            if n != 1:
                stale += 1
                print(f"{m[0]}: the text matches {n} times in {m[3]}")
        print(f"{len(chosen) - stale} of {len(chosen)} mutations match once")
        return 1 if stale else 0
    build_dir = os.path.abspath(args.build_dir)
    global ROOT
    ROOT = os.path.join(build_dir, "src")
    os.makedirs(ROOT, exist_ok=True)
    tree = Tree(build_dir)
    tree.recover()
    snapshot(ROOT)
    build_dir = os.path.join(build_dir, "build")
    os.makedirs(build_dir, exist_ok=True)
    log = os.path.join(build_dir, "mutation.log")
    open(log, "w").close()

    def on_signal(signum, _frame):
        stop_child()
        tree.restore()
        print(f"mutate.py: interrupted (signal {signum}); sources restored", file=sys.stderr)
        sys.exit(128 + signum)

    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, on_signal)
    atexit.register(tree.restore)

    if not configure(build_dir, log):
        print(f"mutate.py: configure failed, see {log}", file=sys.stderr)
        return 2
    all_targets = sorted({t for m in chosen for t in m[7]})
    selections = []
    for m in chosen:
        if m[6] not in selections:
            selections.append(m[6])
    print("mutate.py: baseline (no mutation) ...", file=sys.stderr)
    if not build(build_dir, all_targets, args.jobs, log):
        print(f"mutate.py: the unmutated build fails, see {log}", file=sys.stderr)
        return 2
    for sel in selections:
        ok, failed = failed_tests(build_dir, sel, args.jobs, log)
        if not ok:
            print(f"mutate.py: unmutated tests fail ({', '.join(failed)}), see {log}", file=sys.stderr)
            return 2

    rows = []
    for (mid, code, what, rel, text, replacement, selection, targets) in chosen:
        path = os.path.join(ROOT, rel)
        with open(path) as f:
            source = f.read()
        n = source.count(text)
        if n != 1:
            rows.append((mid, code, what, rel, f"STALE: the text matches {n} times", []))
            continue
        tree.save(rel)
        t0 = time.time()
        try:
            with open(path, "w") as f:
                f.write(source.replace(text, replacement))
            if not build(build_dir, targets, args.jobs, log):
                # Not a result: the mutation itself is malformed (for example an unused variable
                # under -Werror), so the tests never ran. Fix the replacement text.
                rows.append((mid, code, what, rel, "INVALID: the mutated source does not compile", []))
                continue
            ok, failed = failed_tests(build_dir, selection, args.jobs, log)
            result = "NOT CAUGHT" if ok else f"caught ({len(failed)} failing)"
            rows.append((mid, code, what, rel, result, failed))
        finally:
            tree.restore()
        print(f"mutate.py: {mid}: {rows[-1][4]} ({time.time() - t0:.0f} s)", file=sys.stderr)
    # The tree is restored; rebuild so that the build directory matches it again.
    build(build_dir, all_targets, args.jobs, log)

    print("| code | detection removed | mutation | file | result | failing tests |")
    print("|---|---|---|---|---|---|")
    for (mid, code, what, rel, result, failed) in rows:
        shown = ", ".join(f"`{t}`" for t in failed[:6]) + (f" and {len(failed) - 6} more" if len(failed) > 6 else "")
        print(f"| {code} | {what} | `{mid}` | `{rel}` | {result} | {shown} |")
    missed = [r for r in rows if r[4] == "NOT CAUGHT" or r[4].startswith("STALE") or r[4].startswith("INVALID")]
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
