// afo-pil-bench: the ISR's cost on the Cortex-M4F under QEMU over a recorded closed-loop run.
//   afo-pil-bench [--fixed] [--elf IMAGE.elf] [SCENARIO.toml [SECONDS]]
//     (--elf: another build of the replay image, e.g. with other compiler flags, instead of the
//      one this build made)
//     (defaults: scenarios/paper_fig12_reversal_3.toml, the heaviest ISR: switching inverter with
//      dead-time compensation, Rs adaptation on from 0.5 s, reversals through zero; its duration)
// Prints instructions per ISR call (worst and mean, overall and per drive state), the timer
// calibration, code and RAM size (arm-none-eabi-size), the measured ISR stack depth (painted
// stack) and the largest frames from -fstack-usage.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../common/source_path.h"
#include "pil_util.h"

namespace {
// The slow-task period of the scenario's drive (control.speed_decimation), in ISRs.
int load_scenario_slots(const std::string& scenario) {
  const int n = afo::host::load_scenario(scenario).drive.control.speed_decimation;
  return n > 0 ? n : 1;
}
const char* state_label(int32_t id) {
  switch (id) {
    case afo::fw::kStateIdle: return "idle";
    case afo::fw::kStateCalibrating: return "calibrating";
    case afo::fw::kStateMagnetising: return "magnetising";
    case afo::fw::kStateRunning: return "running";
    case afo::fw::kStateFault: return "fault";
    default: return "?";
  }
}
}  // namespace

int main(int argc, char** argv) {
  // --fixed: the fixed-point image (AFO_SCALAR=fixed: control Q24, estimator Q26) on a recording of
  // that build's closed loop.
  const bool fixed = argc > 1 && std::string(argv[1]) == "--fixed";
  if (fixed) {
    --argc;
    ++argv;
  }
  std::string elf = fixed ? AFO_PIL_M4_FIXED_ELF : AFO_PIL_M4_ELF;
  if (argc > 2 && std::string(argv[1]) == "--elf") {
    elf = argv[2];
    argc -= 2;
    argv += 2;
  }
  const std::string qemu = AFO_QEMU_ARM, size_tool = AFO_ARM_SIZE_TOOL;
  if (elf.empty() || qemu.empty() || !std::filesystem::exists(elf)) {
    std::printf("afo-pil-bench: skipped (needs arm-none-eabi-g++ and qemu-system-arm; image: '%s')\n", elf.c_str());
    return 0;
  }
  const std::string scenario = argc > 1 ? argv[1] : afo::test::source_path("scenarios/paper_fig12_reversal_3.toml");
  double seconds = argc > 2 ? std::atof(argv[2]) : afo::host::load_scenario(scenario).duration;
  const std::string dir = std::filesystem::temp_directory_path().string() + "/afo_pil_bench_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const afo::host::IsrRecording rec =
      fixed ? afo::pil_test::record_scenario<afo::host::FixedHilSimulation>(scenario, seconds)
            : afo::pil_test::record_scenario(scenario, seconds);
  afo::host::write_recording(dir + "/in.bin", rec);
  const int rc = afo::pil_test::run_command(afo::pil_test::qemu_command(qemu, elf, dir + "/in.bin", dir + "/out.bin"));
  if (rc != 0) {
    std::printf("afo-pil-bench: QEMU run failed with exit status %d (log %s/out.bin.log)\n", rc, dir.c_str());
    return 1;
  }
  const afo::host::ReplayOutputs r = afo::host::read_outputs(dir + "/out.bin");
  if (!r.has_trailer || r.outputs.empty()) {
    std::printf("afo-pil-bench: incomplete output\n");
    return 1;
  }
  std::printf("Cortex-M4F PIL (QEMU mps2-an386, -icount shift=10), %s, %zu ISRs (%.2f s)\n", scenario.c_str(),
              r.outputs.size(), seconds);
  std::printf("  timer calibration: empty measurement %u ticks, %g-instruction loop %u ticks -> %.4f ticks/instruction\n",
              r.calibration_empty, afo::pil_test::kCalibrationInstructions, r.calibration_loop,
              (double(r.calibration_loop) - r.calibration_empty) / afo::pil_test::kCalibrationInstructions);
  struct Acc { double sum = 0, worst = 0; size_t n = 0; };
  std::map<int32_t, Acc> by_state;
  Acc all;
  for (const auto& o : r.outputs) {
    const double i = afo::pil_test::instructions(o.cost_ticks, r);
    for (Acc* a : {&all, &by_state[o.state_id]}) {
      a->sum += i;
      a->worst = std::max(a->worst, i);
      ++a->n;
    }
  }
  std::printf("  instructions per ISR (Drive<%s>::on_pwm_interrupt, incl. DLOG record):\n", fixed ? "Fixed<24>" : "float");
  std::printf("    %-12s %8s %10s %10s\n", "state", "ISRs", "mean", "worst");
  for (const auto& [id, a] : by_state)
    std::printf("    %-12s %8zu %10.0f %10.0f\n", state_label(id), a.n, a.sum / static_cast<double>(a.n), a.worst);
  std::printf("    %-12s %8zu %10.0f %10.0f   (budget: 2000 per sensorless step)\n", "all", all.n, all.sum / static_cast<double>(all.n), all.worst);
  // The running ISRs by slow-task slot (firmware/drive.h, SlowTask: the slot counter runs through
  // 0 .. N - 1 in every ISR and restarts, next ISR slot 1, when the control is reset on entering
  // magnetising), so that the staggering of the slow tasks shows.
  const int n_slots = load_scenario_slots(scenario);
  if (n_slots > 1) {
    std::vector<Acc> slots(static_cast<size_t>(n_slots));
    int counter = 0;
    int32_t previous = -1;
    for (const auto& o : r.outputs) {
      const int slot = counter + 1 >= n_slots ? 0 : counter + 1;
      counter = slot;
      if (o.state_id == afo::fw::kStateMagnetising && previous != afo::fw::kStateMagnetising) counter = 0;
      previous = o.state_id;
      if (o.state_id != afo::fw::kStateRunning) continue;
      const double i = afo::pil_test::instructions(o.cost_ticks, r);
      Acc& a = slots[static_cast<size_t>(slot)];
      a.sum += i;
      a.worst = std::max(a.worst, i);
      ++a.n;
    }
    std::printf("  running ISRs by slow-task slot (speed_decimation %d):\n    %-14s %8s %10s %10s\n", n_slots, "slot",
                "ISRs", "mean", "worst");
    static const char* const kTasks[] = {"speed, stall", "limits", "balance", "open phase"};
    for (int k = 0; k < n_slots; ++k)
      std::printf("    %d %-12s %8zu %10.0f %10.0f\n", k, k < 4 ? kTasks[k] : "", slots[k].n,
                  slots[k].n ? slots[k].sum / static_cast<double>(slots[k].n) : 0.0, slots[k].worst);
  }
  // The targets on the heaviest paper scenario (docs/performance.md, section 6), over the running
  // ISRs: float at most 1000 mean and 1150 worst, Q format at most 2500 mean.
  if (std::filesystem::path(scenario).filename() == "paper_fig12_reversal_3.toml" && by_state.count(afo::fw::kStateRunning)) {
    const Acc& run = by_state[afo::fw::kStateRunning];
    const double mean = run.sum / static_cast<double>(run.n);
    if (fixed)
      std::printf("  target (Q format, running): mean %.0f <= 2500 %s; worst %.0f\n", mean, mean <= 2500.0 ? "met" : "NOT met",
                  run.worst);
    else
      std::printf("  target (float, running): mean %.0f <= 1000 %s, worst %.0f <= 1150 %s\n", mean,
                  mean <= 1000.0 ? "met" : "NOT met", run.worst, run.worst <= 1150.0 ? "met" : "NOT met");
  }
  std::printf("  ISR stack depth (painted stack, deepest over the run): %u bytes\n", r.stack_used_bytes);
  if (!size_tool.empty()) {
    std::printf("  size (%s):\n", size_tool.c_str());
    std::fflush(stdout);
    afo::pil_test::run_command(size_tool + " -A " + elf + " | grep -E '^(section|\\.text|\\.data|\\.bss|\\.stack)'");
  }
  // -fstack-usage: the largest frames of the image.
  std::vector<std::pair<long, std::string>> frames;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::filesystem::path(elf).parent_path()))
    if (e.path().extension() == ".su") {
      std::ifstream f(e.path());
      std::string line;
      while (std::getline(f, line)) {
        std::istringstream s(line);
        std::string where, bytes, kind;
        if (std::getline(s, where, '\t') && std::getline(s, bytes, '\t')) frames.emplace_back(std::atol(bytes.c_str()), where);
      }
    }
  std::sort(frames.rbegin(), frames.rend());
  std::printf("  largest stack frames (-fstack-usage, bytes):\n");
  for (size_t k = 0; k < std::min<size_t>(6, frames.size()); ++k) {
    const std::string& w = frames[k].second;
    std::printf("    %6ld  %s\n", frames[k].first, w.substr(w.rfind('/') + 1).c_str());
  }
  if (std::getenv("AFO_PIL_KEEP")) std::printf("  recording kept in %s (AFO_PIL_KEEP)\n", dir.c_str());
  else std::filesystem::remove_all(dir);
  return 0;
}
