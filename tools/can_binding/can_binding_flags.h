// The command-line half of a CAN binding: --dbc, --obs, --act, --e2e, --rx-timeout-ms as given,
// and the parsers for their MESSAGE:VALUE items. Checked against the DBC in can_binding.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

struct CanBindingFlags {
  std::string dbc;                      // --dbc FILE; "" = no binding
  std::vector<std::string> obs;         // --obs, one entry per signal, in model input order
  std::vector<std::string> act;         // --act, in model output order
  std::vector<std::string> e2e;         // --e2e MESSAGE:DATA_ID[:MAX_DELTA_COUNTER], repeatable
  std::vector<std::string> rx_timeout;  // --rx-timeout-ms MESSAGE:MS (repeatable) or MS (once)

  bool any() const {
    return !dbc.empty() || !obs.empty() || !act.empty() || !e2e.empty() || !rx_timeout.empty();
  }
};

// "A,B,C" -> {"A", "B", "C"}; an empty item is an error naming the flag.
std::vector<std::string> parse_signal_list(const std::string& value, const std::string& flag);

struct E2eFlag {
  std::string message;
  uint16_t data_id = 0;
  uint8_t max_delta_counter = 1;  // AUTOSAR's strictest: any lost frame is WRONGSEQUENCE
};
E2eFlag parse_e2e_flag(const std::string& value);

// "MESSAGE:MS", or "MS" alone (decimal): the default for received messages without a cycle time,
// which has an empty `message`.
struct RxTimeoutFlag {
  std::string message;
  uint32_t timeout_ms = 0;
};
RxTimeoutFlag parse_rx_timeout_flag(const std::string& value);

// --obs/--act/--e2e/--rx-timeout-ms without --dbc, or --dbc without --obs and --act.
void check_can_flag_combinations(const CanBindingFlags& flags);

// " --dbc FILE --obs A,B --act C ..." (leading space) for created_by_flags; "" without a binding.
std::string describe_can_flags(const CanBindingFlags& flags);

}  // namespace flipnet::tools
