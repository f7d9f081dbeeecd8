#pragma once
// The plant's state vector, shared by the equations (plant_system.h) and the integrators.
// Stationary frame, amplitude-invariant Clarke, peak values (docs/equations.md section 0).
namespace afo::plant {

// Core states first; the quadratures follow and are excluded from the error test (huge
// absolute tolerance). kQVAlpha..kQIBeta are the period averages of v and i; kQIn..kQBrake the
// energy ledger (integrated only when asked for).
enum StateIndex : int {
  kIAlpha = 0, kIBeta,      // stator current i [A]
  kLamAlpha, kLamBeta,      // rotor flux lam [Wb]
  kOmegaM,                  // rotor speed [rad/s mech]
  kThetaM,                  // rotor angle [rad mech], unwrapped
  kVdc,                     // DC-link voltage [V]
  kQVAlpha, kQVBeta, kQIAlpha, kQIBeta,  // int v dt [V s], int i dt [A s]
  kQIn, kQCopper, kQMech, kQFriction, kQLoad, kQDcLink, kQDevice, kQSource, kQBrake,  // [J]
  kQIron,                   // core loss [J] (machine with iron loss)
  // The magnetising flux psi_m [Wb]: a state only of the machine with iron loss (machine.h), last
  // so that the ideal machine's integrated states and their order are those of before.
  kPsiMAlpha, kPsiMBeta,
  kStateSize
};
constexpr int kCoreStates = kVdc + 1;
constexpr int kStatesWithoutLedger = kQIBeta + 1;

}  // namespace afo::plant
