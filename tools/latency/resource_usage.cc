#include "tools/latency/resource_usage.h"

#include <sys/resource.h>

namespace flipnet::tools::latency {

ResourceSample sample_resources() {
  ResourceSample sample;
  rusage thread{};
  if (getrusage(RUSAGE_THREAD, &thread) == 0) {
    sample.minor_faults = thread.ru_minflt;
    sample.major_faults = thread.ru_majflt;
  }
  rusage process{};
  if (getrusage(RUSAGE_SELF, &process) == 0) sample.peak_rss_kib = process.ru_maxrss;
  return sample;
}

}  // namespace flipnet::tools::latency
