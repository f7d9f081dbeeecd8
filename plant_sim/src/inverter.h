#pragma once
// The inverter: three legs between DC+ and DC-, averaged over the period or switching (centred
// PWM, carrier peak at the period boundary, dead time on every turn-on), conduction through the
// switches or the diodes with the device drop and slope resistance, floating legs, and the
// disconnected phases of the open-phase fault. plant_sim/README.md describes the model.
#include <cstdint>

#include "machine.h"
#include "plant_sim/plant_config.h"

namespace afo::plant {

// Switch state of a leg over a sub-interval of the period.
enum class LegSwitch : int { averaged, upper, lower, off };

// The stator circuit for one conduction pattern: machine side and terminal potentials.
struct StatorCircuit {
  double f[2];      // the machine's free current derivative (machine.h): p i = f + L^-1 v [A/s]
  double e[3];      // leg (terminal) potentials against DC- [V]
  double v[2];      // stator voltage alpha-beta [V]
  double di[2];     // p i [A/s]
  double vph[3];    // phase voltages (all-blocked case) [V]
  double i_inv;     // current drawn from DC+ by the inverter [A]
  double dev_loss;  // conduction loss [W]
  int nblocked;     // legs carrying no current (3: all currents zero)
  int blocked;      // index of the blocked leg when nblocked == 1
};

// Root functions of the legs (fixed count, inactive ones return 1):
//  0..2 conducting leg k: s_k i_k;  3..5 blocked leg k (one blocked): e_k - lo_k;
//  6..8 blocked leg k: hi_k - e_k;  9..14 all blocked, ordered pair (j,k): hi_j - lo_k - (v_j - v_k)
constexpr int kLegRoots = 15;

// The sub-intervals of one switching period: interval s ends at end[s] (relative to the period
// start, the last at T) with the leg states sw[s].
struct PeriodPlan {
  static constexpr int kMaxIntervals = 16;
  int count = 0;
  double end[kMaxIntervals];
  LegSwitch sw[kMaxIntervals][3];
};

// A run of a period's intervals over which every leg keeps one potential while its current keeps
// its present sign: in dead time a leg conducts through the diode of the side its current flows
// to, which puts it at the potential of that side's switch (i > 0: lower, i < 0: upper).
struct EquivalentRun {
  int last = 0;          // the run is the plan's intervals first..last
  LegSwitch sw[3];       // the switch equivalent to each leg over the run
  bool diode[3];         // the leg conducts through a diode somewhere in the run
};

class Inverter {
 public:
  Inverter(const InverterConfig& config, double period) : config_(config), period_(period) {}

  // --- the period's switch pattern ---
  void set_gates_off();                      // all legs off (diodes only), turn-on delays cleared
  void set_averaged(const double duty[3]);   // averaged legs at these duties
  // Switching: the sub-intervals of the period for the (clamped) duties; call finish_period after
  // integrating them.
  PeriodPlan plan_period(const double duty[3]);
  void finish_period(const double duty[3]);
  void set_gates_state(bool enabled) { last_gates_ = enabled; }
  // Sets the legs' switch states; true when any changed.
  bool set_switches(const LegSwitch sw[3]);
  // The longest equivalent run of plan from interval `first` for the currents in y; false when a
  // current is too small for its sign to be taken from it.
  bool equivalent_run(const PeriodPlan& plan, int first, const double* y, EquivalentRun& run) const;
  // Sets the run's equivalent switches; its diode legs stay sign sensitive.
  void set_equivalent_switches(const EquivalentRun& run);

  // --- conduction ---
  // Terminal potentials, stator voltage and p i = f + L^-1 v for conduction pattern c (+1 / -1
  // conducting with that current sign, 0 blocked), given o.f and L from the machine.
  void solve(const double* x, const int* c, const StatorInductance& l, StatorCircuit& o) const;
  // Root functions 0..14 with the present pattern, o = solve(x, cond()).
  void leg_roots(const double* x, const StatorCircuit& o, double* g) const;
  bool any_leg_root_needed() const;
  // Chooses the pattern consistent with the state and projects the state onto its constraint;
  // f and l are the machine's free current derivative and stator inductance at y.
  void resolve(double* y, const double f[2], const StatorInductance& l);
  // Disconnected phases carry no current: project the state onto i_k = 0 (two open: all zero).
  void project_open_phases(double* y) const;
  bool any_switching_leg() const;
  // With every leg conducting (averaged, or switching with its conduction sign) the stator voltage
  // is v = v0 - r_series i with v0 independent of the current: solve()'s leg potentials without
  // the slope resistance, whose drops on the three legs add up to r_series i
  // (sum_k U[k] U[k]^T = 3/2 I). False when a leg floats or a phase is open.
  bool linear_voltage(double vdc, double v0[2], double& r_series) const;
  // A switching leg whose potential jumps with the sign of its current (a diode leg, or a switch
  // with a device drop): a zero crossing of its current is an event.
  bool sign_sensitive(int k) const;
  bool leg_is_averaged(int k) const { return sw_[k] == LegSwitch::averaged; }
  const int* cond() const { return cond_; }
  void reset_conduction() { for (int k = 0; k < 3; ++k) cond_[k] = 1; }
  void set_open(int phase, bool open) { open_[phase] = open; }

 private:
  // Band of leg potentials for a leg in switch state sw_[k]: conducting with i > 0 the leg sits at
  // lo (minus R i), with i < 0 at hi; a blocked leg floats within [lo, hi].
  void band(int k, double vdc, double& lo, double& hi) const;
  // Leg potential [V] of conducting leg k with current sign c, without the slope resistance.
  double leg_potential(int k, double vdc, int c) const;
  // Leg switch state at time trel (relative to the period start) for duty d.
  LegSwitch leg_state(int k, double d, double trel) const;

  InverterConfig config_;
  double period_;
  LegSwitch sw_[3] = {LegSwitch::lower, LegSwitch::lower, LegSwitch::lower};
  double duty_[3] = {0, 0, 0};
  int cond_[3] = {1, 1, 1};
  double carry_[3] = {0, 0, 0};  // turn-on delay carried into the next period [s]
  LegSwitch last_cmd_[3] = {LegSwitch::lower, LegSwitch::lower, LegSwitch::lower};
  bool last_gates_ = true;
  bool open_[3] = {false, false, false};
  bool diode_[3] = {false, false, false};  // an equivalent switch standing for a diode (sign sensitive)
};

}  // namespace afo::plant
