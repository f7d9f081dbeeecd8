#!/usr/bin/python3
"""Why Fig. 11 (zero speed, 20 % load, observer Rs 20 % high) is hard: equilibria and their
stability in a reduced continuous-time model of the sensorless IFOC closed loop, and the
steady-state (Rs, slip) ambiguity.

Reduced model (SI, controller frame rotating at omega_e = omega_r_hat + slip*, speeds electrical
unless named _m): current loop as a first-order lag (1571 rad/s, the design bandwidth), rotor flux
and mechanics of the motor (docs/equations.md section 2), the adaptive observer (eq. (4)) with the product's
stabilised gain (k = 1: k_c = 0, k_f = j H2, H2 = s T_r d omega_r_hat / n, d = -Rs_hat/L_sigma;
s = +1 is the product design, docs/equations.md), the PI speed adaptation on
eps_n = Im(conj(e) lam_hat)/|lam_hat|^2 (eqs. (5)-(7), kp 300, ki 30000) and the PI speed loop
(double pole at -alpha_s: 20 rad/s, the design bandwidth, or the product's low-speed 5/T_r).
The published gain (docs/equations.md 7.4) is available as design="published". Equilibria by Newton from a grid of starts, stability from the
eigenvalues of the numerical Jacobian. No discretisation, no limits: a design aid, the closed-loop
host simulation is the reference.

Usage: /usr/bin/python3 tools/analysis/fig11_equilibria.py   (prints its tables)
"""
import warnings
import numpy as np

warnings.filterwarnings("ignore")
# Paper motor (motors/paper_250w.toml), per unit on 577.6 ohm, 50 Hz.
ZB, WB = 577.6, 2 * np.pi * 50
RS, RR = 0.0658 * ZB, 0.0485 * ZB
LS = LR = 0.6274 * ZB / WB
LM = 0.5406 * ZB / WB
PP, JM = 2, 0.0007
L_SIGMA = LS - LM ** 2 / LR
T_R = LR / RR
N = LM / (LR * L_SIGMA)
PSI_REF = 0.85
I_D = PSI_REF / LM
W_CURRENT = 1571.0
BASE = dict(rs_hat=RS, kp=300.0, ki=30000.0, a_s=20.0, t_load=0.3, s=1.0, pole_factor=1.0)


def published_gain(w_hat, p):
    """(k_c, k_f) of the published design (docs/equations.md 7.4), continuous time."""
    gamma = p["rs_hat"] / L_SIGMA
    r_r = LM ** 2 / (LR * T_R * L_SIGMA)
    a1, a4 = -(gamma + r_r), LM / T_R
    alpha_i = p["pole_factor"] * (gamma + r_r)
    b = (0.5 + 0.2 * abs(w_hat * T_R)) / T_R
    k_o = b / (1 / T_R - 1j * w_hat)
    k1 = 1 / T_R - a1 - alpha_i - b
    h1 = (alpha_i * (1 - k_o.real) + b - 1 / T_R) / N - a4
    h2 = (w_hat - alpha_i * k_o.imag) / N
    return k1 - 1j * w_hat, h1 + 1j * h2


def observer_gain(w_hat, p):
    """(k_c, k_f) in continuous time: pole placement with factor k, then the stabilised H2
    (or the published design with p["design"] = "published")."""
    if p.get("design") == "published":
        return published_gain(w_hat, p)
    k = p["pole_factor"]
    gamma = p["rs_hat"] / L_SIGMA
    a1 = -(gamma + LM ** 2 / (LR * T_R * L_SIGMA))
    a4, a5 = LM / T_R, -1 / T_R
    k1 = (k - 1) * (a1 + a5)
    h1 = (k * k - 1) * a4 + (k - 1) * (k * a1 - a5) / N
    k2 = (k - 1) * w_hat
    d = k1 + N * h1 - gamma
    h2 = (p["s"] * T_R * d * w_hat - k2) / N
    return k1 + 1j * k2, h1 + 1j * h2


def derivative(x, p):
    i_s = x[0] + 1j * x[1]
    psi = x[2] + 1j * x[3]
    w_m = x[4]
    i_hat = x[5] + 1j * x[6]
    psi_hat = x[7] + 1j * x[8]
    speed_integral, torque_integral = x[9], x[10]
    e = i_s - i_hat
    eps_n = np.imag(np.conj(e) * psi_hat) / abs(psi_hat) ** 2
    w_hat = p["kp"] * eps_n + speed_integral
    kp_s, ki_s = 2 * p["a_s"] * JM, p["a_s"] ** 2 * JM
    torque_ref = kp_s * (0.0 - w_hat / PP) + torque_integral
    i_q_ref = torque_ref / (1.5 * PP * LM / LR * PSI_REF)
    w_e = w_hat + i_q_ref / (T_R * I_D)
    d_i = W_CURRENT * (I_D + 1j * i_q_ref - i_s)
    d_psi = (LM / T_R) * i_s - psi / T_R - 1j * (w_e - PP * w_m) * psi
    v_s = RS * i_s + L_SIGMA * (d_i + 1j * w_e * i_s) + (LM / LR) * (d_psi + 1j * w_e * psi)
    torque = 1.5 * PP * LM / LR * np.imag(np.conj(psi) * i_s)
    a1_hat = -(p["rs_hat"] / L_SIGMA + LM ** 2 / (LR * T_R * L_SIGMA))
    k_c, k_f = observer_gain(w_hat, p)
    d_i_hat = (a1_hat - 1j * w_e) * i_hat + N * (1 / T_R - 1j * w_hat) * psi_hat + v_s / L_SIGMA + k_c * (i_hat - i_s)
    d_psi_hat = (LM / T_R) * i_hat - (1 / T_R - 1j * w_hat) * psi_hat - 1j * w_e * psi_hat + k_f * (i_hat - i_s)
    out = [d_i.real, d_i.imag, d_psi.real, d_psi.imag, (torque - p["t_load"]) / JM, d_i_hat.real, d_i_hat.imag,
           d_psi_hat.real, d_psi_hat.imag, p["ki"] * eps_n, ki_s * (0.0 - w_hat / PP)]
    return np.array(out), w_hat, i_q_ref, w_e


def jacobian(x, p, h=1e-7):
    f0 = derivative(x, p)[0]
    jac = np.zeros((len(x), len(x)))
    for i in range(len(x)):
        dx = np.zeros(len(x))
        dx[i] = h * max(1.0, abs(x[i]))
        jac[:, i] = (derivative(x + dx, p)[0] - f0) / dx[i]
    return jac


def equilibria(p):
    found = []
    for i_q in np.linspace(-1.4, 1.4, 15):
        for w_m in (-20.0, -5.0, 0.0, 3.0, 10.0):
            i_s = I_D + 1j * i_q
            torque = 1.5 * PP * LM / LR * PSI_REF * i_q
            x = np.array([i_s.real, i_s.imag, PSI_REF, 0, w_m, i_s.real, i_s.imag, PSI_REF, 0, 0, torque])
            for _ in range(60):
                f = derivative(x, p)[0]
                if not np.all(np.isfinite(f)) or np.linalg.norm(f) < 1e-9:
                    break
                try:
                    x = x - np.linalg.solve(jacobian(x, p), f)
                except np.linalg.LinAlgError:
                    break
            f = derivative(x, p)[0]
            if np.all(np.isfinite(f)) and np.linalg.norm(f) < 1e-7 and abs(x[4]) < 50 and \
                    not any(np.linalg.norm(x - y) < 1e-4 for y in found):
                found.append(x)
    return found


def table(label, p):
    rows = []
    for x in equilibria(p):
        _, w_hat, i_q, w_e = derivative(x, p)
        rows.append((np.linalg.eigvals(jacobian(x, p)).real.max(), x[4], i_q, w_e))
    for re, w_m, i_q, w_e in sorted(rows, key=lambda r: r[1]):
        print("| %s | %+.2f | %+.3f | %+.2f | %+.2f | %s |" % (label, w_m, i_q, w_e, re, "stable" if re < 0 else "unstable"))


def mirror_solution(t_load=0.3):
    """Steady state V = Z I at omega_e: Im Z depends on slip^2 only, so (Rs, s) and
    (Rs + 2 omega_e (Lm^2/Lr) s T_r / (1 + s^2 T_r^2), -s) give the same terminal behaviour."""
    # True zero-speed operating point: slip for the load at rated flux (field oriented).
    i_q = t_load / (1.5 * PP * LM / LR * PSI_REF)
    slip = i_q / (T_R * I_D)
    w_e = slip
    g = slip * T_R / (1 + (slip * T_R) ** 2)
    d_rs = 2 * w_e * (LM ** 2 / LR) * g
    print("zero speed, %.2f N m: omega_e = slip = %.3f rad/s el; mirror solution: slip %.3f, Rs %+.2f ohm (%+.1f %%)"
          % (t_load, w_e, -slip, -d_rs, -100 * d_rs / RS))


def slowest_near_zero(p):
    """(max Re(eig), omega_m) of each equilibrium with a non-zero stator frequency (the DC
    equilibrium at omega_e = 0, where the speed is unobservable, is left out)."""
    rows = []
    for x in equilibria(p):
        _, w_hat, i_q, w_e = derivative(x, p)
        if abs(w_e) > 0.5:
            rows.append((np.linalg.eigvals(jacobian(x, p)).real.max(), x[4]))
    return sorted(rows, key=lambda r: r[1])


def bandwidth_scan():
    """The speed-loop bandwidth alpha_s against the +20 % Rs equilibria: the product's fix."""
    print("\nspeed-loop bandwidth alpha_s [rad/s] vs the equilibria near zero speed, observer Rs + 20 %%"
          " (max Re(eig) [1/s] @ omega_m [rad/s]; 5 / T_r = %.1f rad/s)" % (5 / T_R))
    print("| alpha_s | stabilised | published |")
    print("|---|---|---|")
    for a_s in (20, 60, 80, 100, 121.4, 150, 180, 220):
        cells = []
        for design in ("stabilised", "published"):
            r = slowest_near_zero(dict(BASE, rs_hat=1.2 * RS, a_s=float(a_s), design=design))
            cells.append(", ".join("%+.1f @ %+.2f" % e for e in r) or "none (only omega_e = 0)")
        print("| %g | %s | %s |" % (a_s, cells[0], cells[1]))


if __name__ == "__main__":
    print("| case | omega_m [rad/s] | i_q* [A] | omega_e [rad/s el] | max Re(eig) [1/s] | |")
    print("|---|---|---|---|---|---|")
    for rel in (1.0, 1.05, 1.1, 1.2):
        table("stabilised (s = +1), alpha_s = 20, Rs_hat = %.2f Rs" % rel, dict(BASE, rs_hat=rel * RS))
    for rel in (1.0, 1.1, 1.2):
        table("product: stabilised, alpha_s = 5/T_r, Rs_hat = %.2f Rs" % rel, dict(BASE, rs_hat=rel * RS, a_s=5 / T_R))
    for rel in (1.1, 1.2):
        table("paper pole placement k = 1.1, Rs_hat = %.2f Rs" % rel, dict(BASE, rs_hat=rel * RS, pole_factor=1.1, s=0.0))
    for rel in (0.97, 1.0, 1.2):
        table("experiment s = -1, Rs_hat = %.2f Rs" % rel, dict(BASE, rs_hat=rel * RS, s=-1.0))
    mirror_solution()
    bandwidth_scan()
