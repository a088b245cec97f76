#include "ports/linux/realtime_setup.h"

#include <alloca.h>
#include <malloc.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace flipnet::linux_port {
namespace {

void warn(RealtimeResult* result, const char* what, int error, const char* hint) {
  if (result->warning_count >= 4) return;
  std::snprintf(result->warnings[result->warning_count++], sizeof result->warnings[0],
                "%s: %s (%s)", what, std::strerror(error), hint);
}

// Touches `bytes` of stack below the caller so later cycles find those pages mapped.
__attribute__((noinline)) void prefault_stack(size_t bytes) {
  // cppcheck-suppress allocaCalled ; the point: a stack region of run-time size, freed on return
  volatile unsigned char* region = static_cast<volatile unsigned char*>(alloca(bytes));
  for (size_t i = 0; i < bytes; i += 4096) region[i] = 0;
}

}  // namespace

RealtimeResult apply_realtime_setup(const RealtimeRequest& request) {
  RealtimeResult result;
  // Freed memory stays in the process and no allocation gets its own mmap: the reporter thread's
  // heap use can then never make the kernel map or unmap pages under the loop.
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_MAX, 0);
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    result.memory_locked = true;
  } else {
    warn(&result, "mlockall", errno, "needs CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK");
  }
  prefault_stack(request.stack_prefault_bytes);
  if (request.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = request.fifo_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
      result.fifo = true;
    } else {
      warn(&result, "SCHED_FIFO", errno, "needs CAP_SYS_NICE or RLIMIT_RTPRIO; kept SCHED_OTHER");
    }
  }
  if (request.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(request.cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) == 0) {
      result.pinned = true;
    } else {
      warn(&result, "CPU affinity", errno, "CPU not available to this process; not pinned");
    }
  }
  return result;
}

}  // namespace flipnet::linux_port
