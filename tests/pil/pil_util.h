#pragma once
// Shared by the PIL test and afo-pil-bench: recording a scenario, running the replays, comparing.
#include <cmath>
#include <cstdio>
#include <string>

#include "../common/run_command.h"
#include "hal_host/isr_recorder.h"
#include "hal_host/scenario.h"

namespace afo::pil_test {

using afo::test::run_command;

// The Cortex-M4F image under QEMU: deterministic instruction-driven clock (-icount shift=10: one
// instruction = 1024 ns of virtual time, about 25.6 SysTick ticks at the board's 25 MHz).
// isr_budget_us (optional): the ISR deadline of the replay in microseconds of virtual time
// (hal/cortex_m/src/main.cpp); without it the deadline is off.
inline std::string qemu_command(const std::string& qemu, const std::string& elf, const std::string& in,
                                const std::string& out, const std::string& isr_budget_us = "") {
  return "timeout 600 " + qemu + " -M mps2-an386 -nographic -monitor none -icount shift=10,align=off,sleep=off" +
         " -semihosting-config enable=on,target=native,arg=" + elf + ",arg=" + in + ",arg=" + out +
         (isr_budget_us.empty() ? std::string() : ",arg=" + isr_budget_us) + " -kernel " + elf + " > " + out +
         ".log 2>&1";
}

template <class Sim = afo::host::HilSimulation>
inline afo::host::IsrRecording record_scenario(const std::string& scenario_path, double seconds) {
  afo::host::Scenario sc = afo::host::load_scenario(scenario_path);
  Sim sim(sc);
  const auto periods = static_cast<uint64_t>(std::llround(seconds * sc.drive.board.pwm_frequency));
  return afo::host::record_isrs(sim, periods);
}

// Instructions per tick from the calibration in the trailer (hal/cortex_m/src/main.cpp: an empty
// measurement, and a call of a loop of 2003 instructions: bl, movw, 1000 x (subs, bne), bx lr).
constexpr double kCalibrationInstructions = 2003.0;
inline double instructions(uint32_t ticks, const afo::host::ReplayOutputs& r) {
  const double per_instruction = (static_cast<double>(r.calibration_loop) - r.calibration_empty) / kCalibrationInstructions;
  return (static_cast<double>(ticks) - r.calibration_empty) / per_instruction;
}

}  // namespace afo::pil_test
