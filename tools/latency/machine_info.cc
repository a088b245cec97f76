#include "tools/latency/machine_info.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <ctime>
#include <fstream>

#ifndef FLIPNET_LATENCY_BUILD_TYPE
#define FLIPNET_LATENCY_BUILD_TYPE "unknown"
#endif
#ifndef FLIPNET_LATENCY_CXX_FLAGS
#define FLIPNET_LATENCY_CXX_FLAGS ""
#endif
#ifndef FLIPNET_LATENCY_TARGET
#define FLIPNET_LATENCY_TARGET "portable"
#endif

namespace flipnet::tools::latency {
namespace {

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  const size_t end = text.find_last_not_of(" \t\r\n");
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

// The value of the first "key : value" line of /proc/cpuinfo whose key is `key`.
std::string cpuinfo_value(const std::string& key) {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    const size_t colon = line.find(':');
    if (colon != std::string::npos && trim(line.substr(0, colon)) == key)
      return trim(line.substr(colon + 1));
  }
  return "";
}

std::string first_line(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return trim(line);
}

}  // namespace

MachineInfo machine_info() {
  MachineInfo m;
  m.cpu = cpuinfo_value("model name");
  if (m.cpu.empty()) m.cpu = cpuinfo_value("Hardware");
  if (m.cpu.empty()) {
    const std::string part = cpuinfo_value("CPU part");
    if (!part.empty())
      m.cpu = "CPU implementer " + cpuinfo_value("CPU implementer") + " part " + part;
  }
  if (m.cpu.empty()) m.cpu = "unknown";
  m.online_cpus = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  utsname name{};
  if (uname(&name) == 0)
    m.kernel = std::string(name.sysname) + " " + name.release + " " + name.machine;
  m.governor = first_line("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor");
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  char text[32] = "";
  if (gmtime_r(&now, &utc) != nullptr) std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  m.date = text;
  return m;
}

BuildInfo build_info() {
  BuildInfo b;
#if defined(__clang__)
  b.compiler = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  b.compiler = std::string("gcc ") + __VERSION__;
#else
  b.compiler = "unknown";
#endif
  b.build_type = FLIPNET_LATENCY_BUILD_TYPE;
  b.flags = trim(FLIPNET_LATENCY_CXX_FLAGS);
  b.target = FLIPNET_LATENCY_TARGET;
  return b;
}

}  // namespace flipnet::tools::latency
