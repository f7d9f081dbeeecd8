#ifndef AFODRIVE_FIRMWARE_FAULTS_H
#define AFODRIVE_FIRMWARE_FAULTS_H
// Fault codes latched by the drive (docs/reliability.md, section 1; the rules in
// firmware/protection/). Every trip turns the PWM off in the ISR that detects it and stays latched
// until an explicit clear with the run command off.
namespace afo {
namespace fw {

enum FaultCode {
  kFaultNone = 0,
  kFaultOvercurrent = 1,       // |i_x| above the software threshold
  kFaultHardwareTrip = 2,      // fault input line (comparator / trip zone)
  kFaultOvervoltage = 3,       // DC link above vdc_max
  kFaultUndervoltage = 4,      // DC link below vdc_min while the gates are enabled
  kFaultOverspeed = 5,         // speed used by the control beyond the limit
  kFaultAdcRail = 6,           // a current channel at a rail code: sensor or wiring fault
  kFaultEstimatorNonFinite = 7,
  kFaultEstimatorFlux = 8,     // estimated flux out of range
  kFaultEstimatorSpeed = 9,    // estimated speed out of range
  kFaultEstimatorDiverged = 10,// current error persistently large: the estimator lost the machine
  kFaultStall = 11,            // torque at its limit, speed far from and not approaching the reference
  kFaultOpenPhase = 12,        // a phase current near zero while its reference is not small
  kFaultAdcStuck = 13,         // current sum implausible and one channel's code frozen meanwhile
  kFaultCurrentSensor = 14,    // |i_a + i_b + i_c| persistently large: offset or gain fault of a channel
  kFaultIsrOverrun = 15,       // the ISR took longer than its budget (HAL tick counter, isr.h)
  kFaultRsAtClamp = 16,        // Rs adaptation's integral at its rs_min/rs_max clamp for too long
  kFaultInvalidCommand = 17    // a non-finite command field (NaN or infinity) at the ISR's entry
};
enum { kFaultCodeCount = 18 };  // codes 0 .. kFaultCodeCount - 1

}  // namespace fw
}  // namespace afo

#endif
