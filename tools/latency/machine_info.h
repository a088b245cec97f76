// Where and with what a figure was measured, for the report: the CPU, the kernel, the date, the
// compiler and the build's target flags (portable or native, from CMake).
#pragma once

#include <string>

namespace flipnet::tools::latency {

struct MachineInfo {
  std::string cpu;  // /proc/cpuinfo "model name" (x86) or "Hardware"/"CPU part" (Arm)
  int online_cpus = 0;
  std::string kernel;    // uname: sysname release machine
  std::string governor;  // cpu0's cpufreq scaling governor, "" when there is none
  std::string date;      // UTC, ISO 8601, when the run started
};

struct BuildInfo {
  std::string compiler;    // "gcc 12.2.0"
  std::string build_type;  // CMAKE_BUILD_TYPE
  std::string flags;       // CMAKE_CXX_FLAGS and the build type's flags, plus native flags
  std::string target;      // "portable" or "native"
};

MachineInfo machine_info();
BuildInfo build_info();

}  // namespace flipnet::tools::latency
