#include "dc_link.h"

namespace afo::plant {

DcLinkFlows DcLink::flows(double vdc, double i_inverter) const {
  DcLinkFlows o;
  // rectifier: the source current only flows into the link (a kink, not a jump: no root)
  o.i_source = (source_voltage_ - vdc) / config_.source_resistance;
  if (config_.rectifier && o.i_source < 0.0) o.i_source = 0.0;
  if (brake_on_) o.i_brake = vdc / config_.brake_resistance;
  o.dvdc = (o.i_source - i_inverter - o.i_brake) / config_.capacitance;
  return o;
}

}  // namespace afo::plant
