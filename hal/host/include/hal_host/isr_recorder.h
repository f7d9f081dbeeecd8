#pragma once
// Records, for every ISR of a host closed-loop run, what the firmware read (ADC frame, encoder
// count, command) and what it produced (compare values and state values), in the PIL record
// format of hal/cortex_m/include/hal_cortex_m/pil_format.h, with the DriveConfig at the head.
// The recording is replayed by the same firmware on the Cortex-M4F under QEMU (hal/cortex_m) and
// natively (tests/pil), and the outputs are compared.
#include <cstdint>
#include <string>
#include <vector>

#include "hal_host/hil_simulation.h"
// The shared, target-side format header (C++03). Included by path because afo_hal_host has no
// include path into hal/cortex_m; see the PIL notes in hal/cortex_m/README.md.
#include "../../../cortex_m/include/hal_cortex_m/pil_format.h"

namespace afo::host {

struct IsrRecording {
  afo::fw::DriveConfig config{};
  int32_t dlog_prescaler = 1;
  std::vector<afo::pil::IsrInput> inputs;
  std::vector<afo::pil::IsrOutput> outputs;  // what the host build produced, ISR by ISR
};

// Output file of a replay: per-ISR outputs and the trailer (hal_cortex_m/replay.h).
struct ReplayOutputs {
  std::vector<afo::pil::IsrOutput> outputs;
  bool has_trailer = false;
  uint32_t stack_used_bytes = 0, max_ticks = 0, total_ticks = 0, calibration_empty = 0, calibration_loop = 0;
};

// Runs `periods` control periods of `sim`, recording each ISR. The loop is HilSimulation::run's
// (command_at(t), the ISR, advance_plant), with the ISR called through a recording wrapper of
// HostHal: the ADC frame carries seeded noise, so it must be captured as the firmware reads it,
// not sampled a second time.
IsrRecording record_isrs(HilSimulation& sim, uint64_t periods);
IsrRecording record_isrs(FixedHilSimulation& sim, uint64_t periods);  // the firmware in Q24

// Files (pil_format.h); throw std::runtime_error naming the file on failure.
void write_recording(const std::string& path, const IsrRecording& recording);
IsrRecording read_recording(const std::string& path);
void write_outputs(const std::string& path, const std::vector<afo::pil::IsrOutput>& outputs);
ReplayOutputs read_outputs(const std::string& path);

// Words of an output record except cost_ticks, for bit-for-bit comparison.
std::vector<uint32_t> comparable_words(const afo::pil::IsrOutput& o);

}  // namespace afo::host
