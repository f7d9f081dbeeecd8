#pragma once
// Hostile ISR inputs (docs/reliability.md, "Any input"), shared by the host's any-input test
// (tests/faults/test_isr_any_input.cpp) and the Cortex-M4F's (tests/pil/test_pil_hostile.cpp):
// NaN, infinities, denormals and extreme values in every field of the command, every ADC code
// and the encoder count, one field at a time and all at once, and random mixtures of them.
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "hal_host/isr_recorder.h"

namespace afo::test {

using afo::pil::IsrInput;

// The hostile variants of one recorded input: each field in turn, then all at once.
inline std::vector<std::pair<std::string, IsrInput>> hostile_inputs(const IsrInput& base, uint16_t adc_max) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<std::pair<const char*, float>> floats = {
      {"NaN", std::numeric_limits<float>::quiet_NaN()}, {"+inf", inf}, {"-inf", -inf},
      {"+denormal", 1.0e-40f}, {"-denormal", -1.0e-40f}, {"FLT_MIN", std::numeric_limits<float>::min()},
      {"+FLT_MAX", std::numeric_limits<float>::max()}, {"-FLT_MAX", -std::numeric_limits<float>::max()},
      {"+1e30", 1.0e30f}, {"-1e30", -1.0e30f}, {"0", 0.0f}};
  const std::vector<uint16_t> codes = {0, 1, static_cast<uint16_t>(adc_max / 2), static_cast<uint16_t>(adc_max - 1), adc_max,
                                       static_cast<uint16_t>(adc_max + 1), 0x7FFF, 0x8000, 0xFFFF};
  std::vector<std::pair<std::string, IsrInput>> v;
  const char* names[3] = {"speed_ref", "id_ref", "iq_ref"};
  for (int f = 0; f < 3; ++f)
    for (const auto& [name, x] : floats) {
      IsrInput in = base;
      (f == 0 ? in.command.speed_ref : f == 1 ? in.command.id_ref : in.command.iq_ref) = x;
      v.push_back({std::string(names[f]) + "=" + name, in});
    }
  for (int b = 0; b < 3; ++b) {
    IsrInput in = base;
    bool& field = b == 0 ? in.command.run : b == 1 ? in.command.rs_adaptation : in.command.clear_fault;
    field = !field;
    v.push_back({std::string(b == 0 ? "run" : b == 1 ? "rs_adaptation" : "clear_fault") + " toggled", in});
  }
  for (int k = 0; k < 4; ++k)
    for (uint16_t c : codes) {
      IsrInput in = base;
      (k < 3 ? in.adc.current[k] : in.adc.vdc) = c;
      v.push_back({(k < 3 ? "current[" + std::to_string(k) + "]" : std::string("vdc")) + "=" + std::to_string(c), in});
    }
  for (uint16_t bits : {uint16_t(1), uint16_t(0xFFFE), uint16_t(0xFFFF)}) {
    IsrInput in = base;
    in.adc.fault_inputs = bits;
    v.push_back({"fault_inputs=" + std::to_string(bits), in});
  }
  for (uint32_t e : {0u, 1u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu, base.encoder + 0x80000000u, base.encoder + 12345u}) {
    IsrInput in = base;
    in.encoder = e;
    v.push_back({"encoder=" + std::to_string(e), in});
  }
  {
    IsrInput in = base;
    in.command.speed_ref = in.command.id_ref = in.command.iq_ref = std::numeric_limits<float>::quiet_NaN();
    for (auto& c : in.adc.current) c = 0xFFFF;
    in.adc.vdc = 0xFFFF;
    in.adc.fault_inputs = 0xFFFF;
    in.encoder = 0xFFFFFFFFu;
    v.push_back({"everything at its maximum, NaN commands", in});
  }
  {
    IsrInput in = base;
    in.command.speed_ref = -std::numeric_limits<float>::max();
    in.command.id_ref = in.command.iq_ref = 1.0e-40f;
    for (auto& c : in.adc.current) c = 0;
    in.adc.vdc = 0;
    v.push_back({"everything at zero, extreme finite commands", in});
  }
  return v;
}

// One random hostile input: every field drawn from the hostile values or left as recorded.
inline IsrInput random_hostile(const IsrInput& base, uint16_t adc_max, std::mt19937& rng) {
  const auto all = hostile_inputs(base, adc_max);
  IsrInput in = base;
  std::uniform_int_distribution<size_t> pick(0, all.size() - 1);
  std::bernoulli_distribution take(0.3);
  const IsrInput& a = all[pick(rng)].second;
  const IsrInput& b = all[pick(rng)].second;
  const IsrInput& c = all[pick(rng)].second;
  if (take(rng)) in.command = a.command;
  if (take(rng)) in.adc.current[0] = b.adc.current[0];
  if (take(rng)) in.adc.current[1] = c.adc.current[1];
  if (take(rng)) in.adc.current[2] = a.adc.current[2];
  if (take(rng)) in.adc.vdc = b.adc.vdc;
  if (take(rng)) in.adc.fault_inputs = c.adc.fault_inputs;
  if (take(rng)) in.encoder = a.encoder;
  if (take(rng)) in.command.speed_ref = b.command.speed_ref;
  return in;
}

}  // namespace afo::test
