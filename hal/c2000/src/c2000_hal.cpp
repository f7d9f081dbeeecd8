// hal/c2000: the HAL over C2000Ware driverlib (see hal_c2000/c2000_hal.h for the timing).
#include "hal_c2000/c2000_hal.h"

#include "firmware/dlog.h"
#include "hal_c2000/board_launchxl_f28379d.h"
#include "hal_c2000/driverlib_api.h"

namespace afo {
namespace c2000 {

namespace {

const uint16_t kAdcMaxCode = 4095u;     // 12-bit mode
const uint16_t kAdcWaitLimit = 200u;    // polls of ADCB's flag in read_adc (a few us at most)

uint16_t current_code(uint16_t raw) {
  return board::kCurrentSignInverted ? static_cast<uint16_t>(kAdcMaxCode - raw) : raw;
}

}  // namespace

DlogBuffer::DlogBuffer()
    : write_index(0u), post_trigger(kDlogBufferLength / 4), remaining(0u), freeze_on_fault(true),
      triggered(false), frozen(false) {
  channel[0] = fw::kDlogSpeed;
  channel[1] = fw::kDlogIsd;
  channel[2] = fw::kDlogIsq;
  channel[3] = fw::kDlogThetaE;
  for (int16_t c = 0; c < kDlogBufferChannels; ++c)
    for (int16_t i = 0; i < kDlogBufferLength; ++i) data[c][i] = 0.0f;
}

void DlogBuffer::record(const hal::DlogRecord& r) {
  if (frozen) return;
  for (int16_t c = 0; c < kDlogBufferChannels; ++c) {
    const int16_t ch = channel[c];
    data[c][write_index] = (ch >= 0 && ch < hal::kDlogChannels) ? r.channel[ch] : 0.0f;
  }
  write_index = static_cast<uint16_t>(write_index + 1u);
  if (write_index >= kDlogBufferLength) write_index = 0u;
  if (freeze_on_fault && !triggered && r.channel[fw::kDlogFault] != 0.0f) {
    triggered = true;
    remaining = post_trigger;
  }
  if (triggered) {
    if (remaining == 0u) frozen = true;
    else remaining = static_cast<uint16_t>(remaining - 1u);
  }
}

C2000Hal::C2000Hal() : period_counts_(0u), dead_band_counts_(0u), adc_wait_timeouts_(0u), interrupt_count_(0u) {}

bool C2000Hal::init(const fw::BoardConfig& board) {
  // TBPRD of a symmetric (up-down) carrier at pwm_frequency.
  const float tbprd = board::kTbclkHz / (2.0f * board.pwm_frequency);
  const uint16_t expected = static_cast<uint16_t>(tbprd + 0.5f);
  float db = board.dead_time * board::kTbclkHz + 0.5f;  // dead-band counter at TBCLK (10 ns)
  if (db > static_cast<float>(board::kDeadBandMaxCounts)) db = static_cast<float>(board::kDeadBandMaxCounts);
  dead_band_counts_ = db > 0.0f ? static_cast<uint16_t>(db) : static_cast<uint16_t>(0u);
  period_counts_ = board.pwm_period_counts;

  SysCtl_setEPWMClockDivider(SYSCTL_EPWMCLK_DIV_2);
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_EPWM1);
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_EPWM2);
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_EPWM3);
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_ADCA);
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_ADCB);
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_EQEP1);
  // Time bases stopped while they are configured; start() releases them together.
  SysCtl_disablePeripheral(SYSCTL_PERIPH_CLK_TBCLKSYNC);

  init_trip_input();
  for (int16_t k = 0; k < 3; ++k) init_pwm(board::kPwmBase[k], k == 0);
  pwm_off();
  init_adc();
  init_eqep();
  init_timer();

  // The trip zone was configured before the pins were handed to the ePWM: the gates never see
  // an untripped output before the firmware asks for one.
  GPIO_setPadConfig(0u, GPIO_PIN_TYPE_STD);
  GPIO_setPadConfig(1u, GPIO_PIN_TYPE_STD);
  GPIO_setPadConfig(2u, GPIO_PIN_TYPE_STD);
  GPIO_setPadConfig(3u, GPIO_PIN_TYPE_STD);
  GPIO_setPadConfig(4u, GPIO_PIN_TYPE_STD);
  GPIO_setPadConfig(5u, GPIO_PIN_TYPE_STD);
  GPIO_setPinConfig(GPIO_0_EPWM1A);
  GPIO_setPinConfig(GPIO_1_EPWM1B);
  GPIO_setPinConfig(GPIO_2_EPWM2A);
  GPIO_setPinConfig(GPIO_3_EPWM2B);
  GPIO_setPinConfig(GPIO_4_EPWM3A);
  GPIO_setPinConfig(GPIO_5_EPWM3B);

  return expected == board.pwm_period_counts && board.pwm_period_counts > 0u;
}

void C2000Hal::init_pwm(uint32_t base, bool master) {
  EPWM_setEmulationMode(base, EPWM_EMULATION_FREE_RUN);  // a breakpoint must not freeze the gates mid-pulse
  EPWM_setClockPrescaler(base, EPWM_CLOCK_DIVIDER_1, EPWM_HSCLOCK_DIVIDER_1);
  EPWM_setTimeBasePeriod(base, period_counts_);
  EPWM_setTimeBaseCounter(base, 0u);
  EPWM_setTimeBaseCounterMode(base, EPWM_COUNTER_MODE_UP_DOWN);
  EPWM_setPhaseShift(base, 0u);
  if (master) {
    EPWM_disablePhaseShiftLoad(base);
    EPWM_setSyncOutPulseMode(base, EPWM_SYNC_OUT_PULSE_ON_COUNTER_ZERO);
  } else {
    EPWM_enablePhaseShiftLoad(base);
    EPWM_setCountModeAfterSync(base, EPWM_COUNT_MODE_UP_AFTER_SYNC);
    EPWM_setSyncOutPulseMode(base, EPWM_SYNC_OUT_PULSE_ON_EPWMxSYNCIN);
  }

  // Compare A: shadowed, loaded at the carrier peak only (see the header).
  EPWM_setCounterCompareShadowLoadMode(base, EPWM_COUNTER_COMPARE_A, EPWM_COMP_LOAD_ON_CNTR_PERIOD);
  EPWM_setCounterCompareValue(base, EPWM_COUNTER_COMPARE_A, static_cast<uint16_t>(period_counts_ / 2u));

  // xA (upper) high while TBCTR < CMPA: on-time = 2 CMPA / TBCLK, centred on TBCTR == 0.
  EPWM_setActionQualifierAction(base, EPWM_AQ_OUTPUT_A, EPWM_AQ_OUTPUT_LOW, EPWM_AQ_OUTPUT_ON_TIMEBASE_UP_CMPA);
  EPWM_setActionQualifierAction(base, EPWM_AQ_OUTPUT_A, EPWM_AQ_OUTPUT_HIGH, EPWM_AQ_OUTPUT_ON_TIMEBASE_DOWN_CMPA);

  // Dead band, active high complementary: xA = A delayed on its rising edge, xB = NOT A delayed
  // on its rising edge (FED of A, inverted). Both edges by the board's dead time.
  EPWM_setRisingEdgeDeadBandDelayInput(base, EPWM_DB_INPUT_EPWMA);
  EPWM_setFallingEdgeDeadBandDelayInput(base, EPWM_DB_INPUT_EPWMA);
  EPWM_setDeadBandDelayPolarity(base, EPWM_DB_RED, EPWM_DB_POLARITY_ACTIVE_HIGH);
  EPWM_setDeadBandDelayPolarity(base, EPWM_DB_FED, EPWM_DB_POLARITY_ACTIVE_LOW);
  EPWM_setDeadBandDelayMode(base, EPWM_DB_RED, true);
  EPWM_setDeadBandDelayMode(base, EPWM_DB_FED, true);
  EPWM_setDeadBandCounterClock(base, EPWM_DB_COUNTER_CLOCK_FULL_CYCLE);
  EPWM_setRisingEdgeDelayCount(base, dead_band_counts_);
  EPWM_setFallingEdgeDelayCount(base, dead_band_counts_);

  // Trip zone: TZ1 one-shot, and the software-forced one-shot of write_pwm(enable = false),
  // drive both outputs low (both switches off). Acts after the dead band, asynchronously.
  EPWM_enableTripZoneSignals(base, EPWM_TZ_SIGNAL_OSHT1);
  EPWM_setTripZoneAction(base, EPWM_TZ_ACTION_EVENT_TZA, EPWM_TZ_ACTION_LOW);
  EPWM_setTripZoneAction(base, EPWM_TZ_ACTION_EVENT_TZB, EPWM_TZ_ACTION_LOW);

  if (master) {
    // SOCA at TBCTR == TBPRD, every period: the sample at the carrier peak t_k.
    EPWM_setADCTriggerSource(base, EPWM_SOC_A, EPWM_SOC_TBCTR_PERIOD);
    EPWM_setADCTriggerEventPrescale(base, EPWM_SOC_A, 1u);
    EPWM_enableADCTrigger(base, EPWM_SOC_A);
  }
}

void C2000Hal::init_adc() {
  const uint32_t adcs[2] = {ADCA_BASE, ADCB_BASE};
  for (int16_t i = 0; i < 2; ++i) {
    ADC_setPrescaler(adcs[i], ADC_CLK_DIV_4_0);
    ADC_setMode(adcs[i], ADC_RESOLUTION_12BIT, ADC_MODE_SINGLE_ENDED);  // also loads the trims
    ADC_setInterruptPulseMode(adcs[i], ADC_PULSE_END_OF_CONV);
    ADC_enableConverter(adcs[i]);
  }
  DEVICE_DELAY_US(1000u);  // converter power-up
  for (int16_t k = 0; k < 3; ++k) {
    const board::AdcInput& in = board::kCurrentInput[k];
    ADC_setupSOC(in.adc_base, in.soc, ADC_TRIGGER_EPWM1_SOCA, in.channel, board::kAdcSampleWindow);
  }
  ADC_setupSOC(board::kVdcInput.adc_base, board::kVdcInput.soc, ADC_TRIGGER_EPWM1_SOCA, board::kVdcInput.channel,
               board::kAdcSampleWindow);
  // ADCINT1 at the end of SOC1 on both converters; only ADCA's goes to the PIE (the ISR), and
  // read_adc polls ADCB's so that a frame is never read half-converted.
  for (int16_t i = 0; i < 2; ++i) {
    ADC_setInterruptSource(adcs[i], ADC_INT_NUMBER1, ADC_SOC_NUMBER1);
    ADC_disableContinuousMode(adcs[i], ADC_INT_NUMBER1);
    ADC_enableInterrupt(adcs[i], ADC_INT_NUMBER1);
    ADC_clearInterruptStatus(adcs[i], ADC_INT_NUMBER1);
  }
}

void C2000Hal::init_trip_input() {
  // nFAULT: open drain, active low -> pull-up, 6-sample qualification (a few SYSCLK of glitch
  // rejection), then INPUT X-BAR 1, which is TZ1 of every ePWM.
  GPIO_setPadConfig(board::kFaultGpio, GPIO_PIN_TYPE_PULLUP);
  GPIO_setDirectionMode(board::kFaultGpio, GPIO_DIR_MODE_IN);
  GPIO_setQualificationMode(board::kFaultGpio, GPIO_QUAL_6SAMPLE);
  XBAR_setInputPin(XBAR_INPUT1, static_cast<uint16_t>(board::kFaultGpio));
}

void C2000Hal::init_eqep() {
  GPIO_setPinConfig(GPIO_20_EQEP1A);
  GPIO_setPinConfig(GPIO_21_EQEP1B);
  GPIO_setPinConfig(GPIO_99_EQEP1I);
  GPIO_setQualificationMode(20u, GPIO_QUAL_SYNC);
  GPIO_setQualificationMode(21u, GPIO_QUAL_SYNC);
  GPIO_setQualificationMode(99u, GPIO_QUAL_SYNC);
  // Quadrature, both edges of both channels (4 x lines per revolution), free-running 32-bit
  // counter that wraps: reset only at the maximum, never on the index.
  EQEP_setDecoderConfig(board::kEqepBase, EQEP_CONFIG_2X_RESOLUTION | EQEP_CONFIG_QUADRATURE | EQEP_CONFIG_NO_SWAP);
  EQEP_setEmulationMode(board::kEqepBase, EQEP_EMULATIONMODE_RUNFREE);
  EQEP_setPositionCounterConfig(board::kEqepBase, EQEP_POSITION_RESET_MAX_POS, 0xFFFFFFFFUL);
  EQEP_setPosition(board::kEqepBase, 0u);
  EQEP_enableModule(board::kEqepBase);
}

void C2000Hal::init_timer() {
  // CPU Timer 1 (Timer 0 is TI's usual system tick, Timer 2 the RTOS's): period 2^32 - 1, no
  // prescaler (one count per SYSCLK), no interrupt, running on through debugger halts.
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_TIMER1);
  CPUTimer_stopTimer(CPUTIMER1_BASE);
  CPUTimer_setPeriod(CPUTIMER1_BASE, 0xFFFFFFFFUL);
  CPUTimer_setPreScaler(CPUTIMER1_BASE, 0u);
  CPUTimer_setEmulationMode(CPUTIMER1_BASE, CPUTIMER_EMULATIONMODE_RUNFREE);
  CPUTimer_reloadTimerCounter(CPUTIMER1_BASE);
  CPUTimer_startTimer(CPUTIMER1_BASE);
}

uint32_t C2000Hal::timer_ticks() {
  return 0xFFFFFFFFUL - CPUTimer_getTimerCount(CPUTIMER1_BASE);
}

void C2000Hal::start() {
  SysCtl_enablePeripheral(SYSCTL_PERIPH_CLK_TBCLKSYNC);
}

bool C2000Hal::fault_line_active() const {
  return GPIO_readPin(board::kFaultGpio) == 0u;
}

void C2000Hal::pwm_off() {
  for (int16_t k = 0; k < 3; ++k) EPWM_forceTripZoneEvent(board::kPwmBase[k], EPWM_TZ_FORCE_EVENT_OST);
}

hal::AdcFrame C2000Hal::read_adc() {
  // ADCA's ADCINT1 raised this interrupt; ADCB converts in lock-step, but do not rely on it.
  uint16_t n = 0u;
  while (!ADC_getInterruptStatus(ADCB_BASE, ADC_INT_NUMBER1) && n < kAdcWaitLimit) ++n;
  if (n >= kAdcWaitLimit) ++adc_wait_timeouts_;
  ADC_clearInterruptStatus(ADCB_BASE, ADC_INT_NUMBER1);

  hal::AdcFrame f;
  for (int16_t k = 0; k < hal::kPhaseCount; ++k) {
    const board::AdcInput& in = board::kCurrentInput[k];
    f.current[k] = current_code(ADC_readResult(in.result_base, in.soc));
  }
  f.vdc = ADC_readResult(board::kVdcInput.result_base, board::kVdcInput.soc);

  // Bit 0: the TZ1 one-shot fired since the last frame (reported once, then its source flag is
  // cleared; the outputs stay tripped until write_pwm enables them), or the line is still low.
  f.fault_inputs = 0u;
  bool tz1 = false;
  for (int16_t k = 0; k < 3; ++k) {
    if ((EPWM_getOneShotTripZoneFlagStatus(board::kPwmBase[k]) & EPWM_TZ_OST_FLAG_OST1) != 0u) {
      tz1 = true;
      EPWM_clearOneShotTripZoneFlag(board::kPwmBase[k], EPWM_TZ_OST_FLAG_OST1);
    }
  }
  if (tz1 || fault_line_active()) f.fault_inputs = 1u;
  return f;
}

uint32_t C2000Hal::read_encoder() {
  return EQEP_getPosition(board::kEqepBase);
}

void C2000Hal::write_pwm(const hal::PwmCommand& command) {
  for (int16_t k = 0; k < hal::kPhaseCount; ++k) {
    const uint16_t cmp = command.compare[k] > period_counts_ ? period_counts_ : command.compare[k];
    EPWM_setCounterCompareValue(board::kPwmBase[k], EPWM_COUNTER_COMPARE_A, cmp);  // shadow; active at t_{k+1}
  }
  if (!command.enable) {
    pwm_off();  // immediate (asynchronous), not at the next period
    return;
  }
  // Enable: release the one-shot latch, unless the fault line is still asserted (the hardware
  // would re-trip at once; the firmware sees fault_inputs and stays in Fault).
  if (fault_line_active()) return;
  for (int16_t k = 0; k < 3; ++k) {
    if ((EPWM_getTripZoneFlagStatus(board::kPwmBase[k]) & EPWM_TZ_FLAG_OST) != 0u)
      EPWM_clearTripZoneFlag(board::kPwmBase[k], static_cast<uint16_t>(EPWM_TZ_INTERRUPT | EPWM_TZ_FLAG_OST));
  }
}

void C2000Hal::dlog(const hal::DlogRecord& record) {
  dlog_.record(record);
}

uint16_t C2000Hal::pwm_period_counts() const {
  return period_counts_;
}

void C2000Hal::acknowledge_interrupt() {
  ADC_clearInterruptStatus(ADCA_BASE, ADC_INT_NUMBER1);
  Interrupt_clearACKGroup(INTERRUPT_ACK_GROUP1);
  interrupt_count_ = interrupt_count_ + 1u;
}

}  // namespace c2000
}  // namespace afo
