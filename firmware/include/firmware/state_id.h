#ifndef AFODRIVE_FIRMWARE_STATE_ID_H
#define AFODRIVE_FIRMWARE_STATE_ID_H
// The states of the drive's state machine (firmware/drive.h, docs/architecture.md section 3).
namespace afo {
namespace fw {

enum DriveStateId {
  kStateIdle = 0,
  kStateCalibrating = 1,
  kStateMagnetising = 2,
  kStateRunning = 3,
  kStateFault = 4,
  kStateIdentifying = 5   // the identification run (firmware/identify/, docs/commissioning.md)
};

}  // namespace fw
}  // namespace afo

#endif
