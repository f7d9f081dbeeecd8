// The C2000 target's main: build level, the global command, the ADC interrupt that runs the
// firmware, and the background loop. The only globals of the build are here (the firmware has
// none).
//
// Build levels in the manner of TI's motor-control references, chosen here and only here:
//   AFO_BUILD_LEVEL 1  open-loop V/f                (fw::kModeVoltsPerHertz): PWM, ADC, scaling
//   AFO_BUILD_LEVEL 2  current loops, encoder angle (fw::kModeCurrent): id/iq references
//   AFO_BUILD_LEVEL 3  sensored speed loop          (fw::kModeSensored): eQEP speed
//   AFO_BUILD_LEVEL 4  sensorless speed loop        (fw::kModeSensorless): the estimator
// e.g. cmake ... -DAFO_BUILD_LEVEL=2 (hal/c2000/CMakeLists.txt passes it as a define).
#include "firmware/drive_config.h"
#include "firmware/drive_params.h"
#include "firmware/isr.h"
#include "hal_c2000/c2000_hal.h"
#include "hal_c2000/driverlib_api.h"
#include "hal_c2000/c2000_drive_config.h"

#ifndef AFO_BUILD_LEVEL
#define AFO_BUILD_LEVEL 1
#endif

namespace {

#if AFO_BUILD_LEVEL == 1
const int16_t kBuildLevelMode = afo::fw::kModeVoltsPerHertz;
#elif AFO_BUILD_LEVEL == 2
const int16_t kBuildLevelMode = afo::fw::kModeCurrent;
#elif AFO_BUILD_LEVEL == 3
const int16_t kBuildLevelMode = afo::fw::kModeSensored;
#elif AFO_BUILD_LEVEL == 4
const int16_t kBuildLevelMode = afo::fw::kModeSensorless;
#else
#error "AFO_BUILD_LEVEL must be 1 (V/f), 2 (current), 3 (sensored speed) or 4 (sensorless)"
#endif

const int16_t kDlogPrescaler = 1;  // one DLOG record per ISR (10 kHz) into the ring

}  // namespace

// The command, written by the background loop (or from CCS's expression window) and read by the
// ISR once per period. Plain 16/32-bit fields: each write is a single C28x store, so the ISR
// never sees half a value; a change of several fields may span two ISRs.
struct CommandInput {
  float speed_ref;         // [rad/s mech]
  float id_ref;            // [A]  build level 2
  float iq_ref;            // [A]  build level 2
  uint16_t run;            // 0/1
  uint16_t rs_adaptation;  // 0/1
  uint16_t clear_fault;    // 0/1
};
volatile CommandInput g_command = {0.0f, 0.0f, 0.0f, 0u, 0u, 0u};

// The board's two objects, reached by the interrupt (which has no arguments). Every count the
// ISR keeps lives in one of them (the drive's state, the HAL's interrupt and DLOG counters):
// no other global is written in the ISR. The drive's coefficients are computed once, during the
// C++ start-up before main (make_drive_params: float, init only), from the build level's
// configuration; nothing runs the drive before main enables the interrupt.
afo::c2000::C2000Hal g_hal;
afo::fw::Drive<float> g_drive(afo::fw::make_drive_params<float>(afo::c2000::c2000_drive_config(kBuildLevelMode)),
                              kDlogPrescaler);

extern "C" AFO_C2000_INTERRUPT void afo_adca1_isr(void);

// ADCA interrupt 1: end of the last conversion started at the carrier peak t_k.
extern "C" AFO_C2000_INTERRUPT void afo_adca1_isr(void) {
  afo::fw::DriveCommand cmd;
  cmd.speed_ref = g_command.speed_ref;
  cmd.id_ref = g_command.id_ref;
  cmd.iq_ref = g_command.iq_ref;
  cmd.run = g_command.run != 0u;
  cmd.rs_adaptation = g_command.rs_adaptation != 0u;
  cmd.clear_fault = g_command.clear_fault != 0u;
  g_drive.on_pwm_interrupt(g_hal, cmd);
  g_hal.acknowledge_interrupt();  // counts the interrupt (C2000Hal::interrupt_count)
}

int main(void) {
  Device_init();      // clocks (200 MHz), watchdog off, flash wait states, ramfunc copy
  Device_initGPIO();
  Interrupt_initModule();
  Interrupt_initVectorTable();

  const afo::fw::DriveConfig config = afo::c2000::c2000_drive_config(kBuildLevelMode);
  if (!g_hal.init(config.board)) {
    for (;;) {
    }  // clock tree and pwm_period_counts disagree: PWM stays tripped
  }

  Interrupt_register(INT_ADCA1, &afo_adca1_isr);
  Interrupt_enable(INT_ADCA1);
  g_hal.start();
  EINT;
  ERTM;

  for (;;) {
    // Background loop: g_command is set from the debugger for bring-up; a serial or CAN command
    // interface would write it here. clear_fault is a request: drop it once the drive is Idle.
    if (g_command.clear_fault != 0u && g_drive.state().id == afo::fw::kStateIdle) g_command.clear_fault = 0u;
  }
}
