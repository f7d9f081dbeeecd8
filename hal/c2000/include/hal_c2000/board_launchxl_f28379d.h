#ifndef AFODRIVE_HAL_C2000_BOARD_LAUNCHXL_F28379D_H
#define AFODRIVE_HAL_C2000_BOARD_LAUNCHXL_F28379D_H
// What hal/c2000 assumes about the board: LAUNCHXL-F28379D (TMS320F28379D, CPU1 only) with a
// three-phase power stage on BoosterPack site 1 (a BOOSTXL-DRV8305/DRV8301-like stage: low-side
// shunt amplifiers, active-low open-drain nFAULT). NOT CHECKED AGAINST A SCHEMATIC OR A BOARD:
// every pin below must be verified against the LaunchPad user guide and the power stage's
// schematic before power is applied (docs/target-c2000.md, "Board connections").
#include "hal_c2000/driverlib_api.h"

namespace afo {
namespace c2000 {
namespace board {

// ---- Clock tree (Device_init() of C2000Ware: 10 MHz crystal (X1), PLL -> 200 MHz) --------------
// SYSCLK 200 MHz; EPWMCLK = SYSCLK / 2 = 100 MHz (the F2837xD ePWM maximum; also the reset
// default, set explicitly); TBCLK = EPWMCLK / (CLKDIV 1 x HSPCLKDIV 1) = 100 MHz, 10 ns per count.
// Up-down count: period = 2 x TBPRD / TBCLK, so 10 kHz <=> TBPRD = 5000.
// ADCCLK = SYSCLK / 4 = 50 MHz (the F2837xD maximum).
const float kSysclkHz = 200.0e6f;
const float kTbclkHz = 100.0e6f;
const uint16_t kDeadBandMaxCounts = 0x3FFFu;  // DBRED/DBFED are 14 bits
// Sample-and-hold window in SYSCLK cycles: 20 = 100 ns (12-bit mode needs at least 75 ns); raise
// it if the current amplifiers' output impedance is high.
const uint32_t kAdcSampleWindow = 20u;

// ---- ePWM: phase a, b, c = ePWM1, 2, 3; xA = upper switch, xB = lower switch --------------------
// GPIO0/1 = EPWM1A/B, GPIO2/3 = EPWM2A/B, GPIO4/5 = EPWM3A/B (fixed by the F28379D pin mux).
const uint32_t kPwmBase[3] = {EPWM1_BASE, EPWM2_BASE, EPWM3_BASE};

// ---- ADC: two converters (A, B), two SOCs each, all triggered by ePWM1 SOCA ---------------------
// SOC0 of A and B convert simultaneously (phase a and b), then SOC1 (phase c, DC link).
// Assumed inputs: ADCINA2 = phase-a current, ADCINB2 = phase-b current, ADCINA3 = phase-c
// current, ADCINB3 = DC-link voltage divider. Which LaunchPad header pins these are, and whether
// the power stage puts its outputs there, is unverified.
struct AdcInput {
  uint32_t adc_base;
  uint32_t result_base;
  ADC_SOCNumber soc;
  ADC_Channel channel;
};
const AdcInput kCurrentInput[3] = {
    {ADCA_BASE, ADCARESULT_BASE, ADC_SOC_NUMBER0, ADC_CH_ADCIN2},
    {ADCB_BASE, ADCBRESULT_BASE, ADC_SOC_NUMBER0, ADC_CH_ADCIN2},
    {ADCA_BASE, ADCARESULT_BASE, ADC_SOC_NUMBER1, ADC_CH_ADCIN3}};
const AdcInput kVdcInput = {ADCB_BASE, ADCBRESULT_BASE, ADC_SOC_NUMBER1, ADC_CH_ADCIN3};
// Low-side shunt amplifiers of DRV830x-type stages give a voltage that falls with the current
// into the motor; the firmware wants the code to rise with it. true: code = 4095 - raw.
const bool kCurrentSignInverted = true;

// ---- Trip zone: the power stage's nFAULT (active low) -> GPIO -> INPUT X-BAR 1 -> TZ1 ----------
// Placeholder GPIO: set it to the pin the stage's nFAULT is wired to.
const uint32_t kFaultGpio = 19u;

// ---- eQEP1 on the LaunchPad's QEP header: GPIO20 = EQEP1A, GPIO21 = EQEP1B, GPIO99 = EQEP1I ----
const uint32_t kEqepBase = EQEP1_BASE;

}  // namespace board
}  // namespace c2000
}  // namespace afo

#endif
