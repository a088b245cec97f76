#include "tools/latency/report_csv.h"

#include <cstdio>

namespace flipnet::tools::latency {

std::string report_csv(const LatencyReport& r) {
  std::string text;
  char line[96];
  const std::vector<int64_t>& first = r.has_can ? r.can.run->latency_ns : r.samples;
  const std::vector<int64_t>* second = r.has_can ? &r.can.run->from_send_ns : r.wake_ns;
  text.reserve(first.size() * 24);
  for (size_t i = 0; i < first.size(); ++i) {
    if (second != nullptr) {
      std::snprintf(line, sizeof line, "%zu,%lld,%lld\n", i, static_cast<long long>(first[i]),
                    static_cast<long long>((*second)[i]));
    } else {
      std::snprintf(line, sizeof line, "%zu,%lld\n", i, static_cast<long long>(first[i]));
    }
    text += line;
  }
  return text;
}

}  // namespace flipnet::tools::latency
