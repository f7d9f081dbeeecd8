#ifndef AFODRIVE_HAL_CORTEX_M_PIL_FORMAT_H
#define AFODRIVE_HAL_CORTEX_M_PIL_FORMAT_H
// The processor-in-the-loop record format, shared by the host recorder
// (hal/host/include/hal_host/isr_recorder.h) and the replay on target (hal/cortex_m) or on the
// host (tests/pil). Target code: C++03, no double, no 8-bit types.
//
// Every file is a sequence of 32-bit little-endian words (written byte by byte, so the format
// does not depend on the machine's endianness or struct layout). Floats are their IEEE-754 bit
// patterns, integers are sign-extended, bools are 0 or 1.
//
//   input file  (the recording):  kInputMagic, kVersion, record_count, dlog_prescaler,
//                                 DriveConfig (firmware/config_fields.h order),
//                                 record_count x IsrInput (visit_input order)
//   output file (per-ISR outputs): kOutputMagic, kVersion, record_count,
//                                 record_count x IsrOutput (visit_output order),
//                                 trailer (replay only): kTrailerMagic, stack_used_bytes,
//                                 max_cost_ticks, total_cost_ticks (low 32 bits), and the
//                                 timer calibration: ticks of an empty measurement and of
//                                 kCalibrationInstructions instructions (0 where not measured)
//
// One field list per struct (visit_*) serves reading and writing: the visitor has an overload
// per field type, so the two directions cannot disagree.
#include <stdint.h>

#include "firmware/config_fields.h"
#include "firmware/drive.h"
#include "firmware/drive_config.h"
#include "hal/hal_types.h"
#include "numeric/scalar.h"

namespace afo {
namespace pil {

enum { kVersion = 4 };  // 3: no research options in the configuration; 4: the motor's saturation table
static const uint32_t kInputMagic = 0x4C495041u;   // "APIL"
static const uint32_t kOutputMagic = 0x4F495041u;  // "APIO"
static const uint32_t kTrailerMagic = 0x54495041u;  // "APIT"
enum { kTrailerWords = 6 };

// What one ISR read: the ADC frame, the encoder count, the command.
struct IsrInput {
  hal::AdcFrame adc;
  uint32_t encoder;
  fw::DriveCommand command;
};

// What one ISR produced: the compare values and a few state values (as float, SI or per unit as
// in DriveState), plus its cost on target (0 where not measured).
enum { kStateFloats = 14 };
struct IsrOutput {
  hal::PwmCommand pwm;
  int32_t state_id;
  int32_t fault;
  int32_t counter;
  float state[kStateFloats];
  uint32_t cost_ticks;  // timer ticks of the ISR call (target only; not compared)
  uint32_t isr_ticks;   // the ISR's own measurement (DriveState::isr_ticks, HAL clock; not compared)
  uint32_t overrun_ticks;  // DriveState::overrun_ticks: latched with kFaultIsrOverrun (compared)
};

// Names of IsrOutput::state, in order (for reports).
inline const char* state_name(int32_t k) {
  static const char* const names[kStateFloats] = {
      "theta_e", "omega_r", "omega_e", "speed_hat", "rs_hat", "lam_hat_a", "lam_hat_b", "i_hat_a",
      "i_hat_b", "v_pending_a", "v_pending_b", "torque_ref", "flux_ref", "eps_n"};
  return k >= 0 && k < kStateFloats ? names[k] : "?";
}

template <typename T>
inline IsrOutput make_output(const fw::DriveState<T>& s, const hal::PwmCommand& pwm) {
  IsrOutput o;
  o.pwm = pwm;
  o.state_id = static_cast<int32_t>(s.id);
  o.fault = static_cast<int32_t>(s.fault);
  o.counter = s.counter;
  // Each group's scalar (firmware/scalar_groups.h) converted to float exactly as it is.
  const float v[kStateFloats] = {
      num::to_float(s.theta_e),         num::to_float(s.omega_r),        num::to_float(s.omega_e),
      num::to_float(s.observer.speed.estimate), num::to_float(s.observer.rs.estimate),
      num::to_float(s.observer.lam_hat.re), num::to_float(s.observer.lam_hat.im),
      num::to_float(s.observer.i_hat.re), num::to_float(s.observer.i_hat.im),
      num::to_float(s.v_pending.re),    num::to_float(s.v_pending.im),   num::to_float(s.torque_ref),
      num::to_float(s.flux_ref),        num::to_float(s.observer.speed.eps_n)};
  for (int32_t k = 0; k < kStateFloats; ++k) o.state[k] = v[k];
  o.cost_ticks = 0u;
  o.isr_ticks = s.isr_ticks;
  o.overrun_ticks = s.overrun_ticks;
  return o;
}

// The configuration's fields, in the order of the one declared field list
// (firmware/config_fields.h): the format cannot miss a field the firmware has.
template <class V>
struct ConfigValues {
  V& v;
  template <typename X>
  void operator()(const fw::ConfigField&, X& x) {
    v(x);
  }
};
template <class V>
inline void visit_config(V& v, fw::DriveConfig& c) {
  ConfigValues<V> values = {v};
  fw::visit_config_fields(values, c);
}

template <class V>
inline void visit_input(V& v, IsrInput& r) {
  for (int k = 0; k < hal::kPhaseCount; ++k) v(r.adc.current[k]);
  v(r.adc.vdc); v(r.adc.fault_inputs); v(r.encoder);
  v(r.command.speed_ref); v(r.command.id_ref); v(r.command.iq_ref);
  v(r.command.run); v(r.command.rs_adaptation); v(r.command.clear_fault);
}

template <class V>
inline void visit_output(V& v, IsrOutput& o) {
  for (int k = 0; k < hal::kPhaseCount; ++k) v(o.pwm.compare[k]);
  v(o.pwm.enable); v(o.state_id); v(o.fault); v(o.counter);
  for (int k = 0; k < kStateFloats; ++k) v(o.state[k]);
  v(o.cost_ticks); v(o.isr_ticks); v(o.overrun_ticks);
}

// Words per record, from the field lists (a counting visitor).
struct WordCounter {
  int32_t n;
  WordCounter() : n(0) {}
  template <typename X>
  void operator()(X&) { ++n; }
};
inline int32_t input_words() {
  WordCounter c;
  IsrInput r;
  visit_input(c, r);
  return c.n;
}
inline int32_t output_words() {
  WordCounter c;
  IsrOutput o;
  visit_output(c, o);
  return c.n;
}
inline int32_t config_words() {
  WordCounter c;
  fw::DriveConfig d;
  visit_config(c, d);
  return c.n;
}

// Bit-exact float <-> word without type punning through pointers.
union FloatWord {
  float f;
  uint32_t u;
};
inline uint32_t float_bits(float x) {
  FloatWord w;
  w.f = x;
  return w.u;
}
inline float bits_float(uint32_t u) {
  FloatWord w;
  w.u = u;
  return w.f;
}

// Packs fields into words (the I/O layer writes each word as 4 little-endian bytes).
class WordWriter {
 public:
  explicit WordWriter(uint32_t* words) : p_(words), n_(0) {}
  void operator()(float& x) { p_[n_++] = float_bits(x); }
  void operator()(uint32_t& x) { p_[n_++] = x; }
  void operator()(int32_t& x) { p_[n_++] = static_cast<uint32_t>(x); }
  void operator()(uint16_t& x) { p_[n_++] = x; }
  void operator()(int16_t& x) { p_[n_++] = static_cast<uint32_t>(static_cast<int32_t>(x)); }
  void operator()(bool& x) { p_[n_++] = x ? 1u : 0u; }
  int32_t words() const { return n_; }

 private:
  uint32_t* p_;
  int32_t n_;
};

class WordReader {
 public:
  explicit WordReader(const uint32_t* words) : p_(words), n_(0) {}
  void operator()(float& x) { x = bits_float(p_[n_++]); }
  void operator()(uint32_t& x) { x = p_[n_++]; }
  void operator()(int32_t& x) { x = to_int32(p_[n_++]); }
  void operator()(uint16_t& x) { x = static_cast<uint16_t>(p_[n_++] & 0xFFFFu); }
  void operator()(int16_t& x) { x = static_cast<int16_t>(to_int32(p_[n_++])); }
  void operator()(bool& x) { x = p_[n_++] != 0u; }
  int32_t words() const { return n_; }

 private:
  static int32_t to_int32(uint32_t u) {
    return u < 0x80000000u ? static_cast<int32_t>(u) : -static_cast<int32_t>(~u) - 1;
  }
  const uint32_t* p_;
  int32_t n_;
};

// Largest record or header, in words (buffers are sized with it).
enum { kMaxRecordWords = 128 };

}  // namespace pil
}  // namespace afo

#endif
