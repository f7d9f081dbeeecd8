#ifndef AFODRIVE_FIRMWARE_DRIVE_COMMAND_H
#define AFODRIVE_FIRMWARE_DRIVE_COMMAND_H
// What the outside world asks of the drive, once per ISR (firmware/drive.h). SI, mechanical
// speed. Checked at the ISR's entry (firmware/protection/command.h).
namespace afo {
namespace fw {

struct DriveCommand {
  float speed_ref;     // [rad/s mech]
  float id_ref;        // [A] current mode only
  float iq_ref;        // [A] current mode only
  bool run;
  bool rs_adaptation;  // enable stator-resistance adaptation
  bool clear_fault;
  bool identify;       // from idle (run off): the identification run (docs/commissioning.md); dropping it aborts
  bool identify_rotate;  // read when the run starts: its rotating steps are allowed (the shaft turns; no load coupled)
  DriveCommand()
      : speed_ref(0.0f),
        id_ref(0.0f),
        iq_ref(0.0f),
        run(false),
        rs_adaptation(false),
        clear_fault(false),
        identify(false),
        identify_rotate(false) {}
};

}  // namespace fw
}  // namespace afo

#endif
