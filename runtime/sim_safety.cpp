#include "runtime/sim_safety.hpp"

#include "sim/simulator.hpp"

namespace dronebee::runtime {

services::BatteryState SimBatteryMonitor::battery() const { return sim_.battery(); }

}  // namespace dronebee::runtime
