#pragma once
// The closed-loop cases that afodrive-bench times and tests/plant (test_exact_accuracy) checks
// against a tight CVODE reference: the base scenario with the averaged inverter, with the
// switching inverter, and with the switching inverter at 1 us dead time and the firmware's
// dead-time compensation, all with the plant's exact method, at 10 kHz PWM and control rate.
#include <string>
#include <vector>

#include "hal_host/scenario.h"

namespace afo::bench {

struct BenchCase {
  std::string name;
  afo::host::Scenario scenario;  // duration included
};

inline std::vector<BenchCase> bench_cases(const afo::host::Scenario& base) {
  using afo::plant::Integrator;
  using afo::plant::InverterModel;
  afo::host::Scenario averaged = base;
  averaged.plant.inverter.model = InverterModel::averaged;
  averaged.plant.integrator.method = Integrator::exact;
  afo::host::Scenario switching = averaged;
  switching.plant.inverter.model = InverterModel::switching;
  switching.duration = 1.0;
  afo::host::Scenario dead_time = switching;
  dead_time.plant.inverter.dead_time = 1e-6;
  dead_time.drive.board.dead_time = 1e-6f;
  dead_time.drive.control.deadtime_compensation = true;
  return {{"averaged inverter", averaged},
          {"switching inverter, no dead time", switching},
          {"switching inverter, 1 us dead time", dead_time}};
}

}  // namespace afo::bench
