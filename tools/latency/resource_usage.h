// What getrusage says about the measuring thread: page faults (minor: a page mapped on first
// touch; major: read from disk) and the process's peak resident set. Sampled before and after
// the measured steps, so the difference is the faults the steps themselves took.
#pragma once

#include <cstdint>

namespace flipnet::tools::latency {

struct ResourceSample {
  int64_t minor_faults = 0;
  int64_t major_faults = 0;
  int64_t peak_rss_kib = 0;  // ru_maxrss of the process
};

// The calling thread's faults (RUSAGE_THREAD) and the process's peak RSS.
ResourceSample sample_resources();

struct FaultCount {
  int64_t minor = 0;
  int64_t major = 0;
  int64_t total() const { return minor + major; }
};

inline FaultCount faults_between(const ResourceSample& before, const ResourceSample& after) {
  return {after.minor_faults - before.minor_faults, after.major_faults - before.major_faults};
}

}  // namespace flipnet::tools::latency
