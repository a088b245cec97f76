// What flipnet-ecu reports at shutdown: a text summary for a person (stdout) and the same figures
// as JSON for scripts (--stats-json; docs/ecu.md, "Summary JSON"). Latency figures come from the
// loop's fixed-bin histograms (1 us bins; input age 10 us), quantiles as upper bin edges.
#pragma once

#include <string>

#include "ports/linux/can_socket.h"
#include "ports/linux/loop_driver.h"
#include "ports/linux/realtime_setup.h"
#include "runtime/control/control_loop.h"
#include "tools/ecu/ecu_options.h"

namespace flipnet::tools::ecu {

struct EcuRun {
  const EcuPlan& plan;
  const can::IoBinding& binding;
  const control::ControlLoop& loop;
  const linux_port::CanSocket& socket;
  const linux_port::DriverResult& driver;
  const linux_port::RealtimeResult& realtime;
  uint32_t events_dropped;
};

std::string summary_json(const EcuRun& run);
std::string summary_text(const EcuRun& run);

}  // namespace flipnet::tools::ecu
