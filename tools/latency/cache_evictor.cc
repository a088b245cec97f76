#include "tools/latency/cache_evictor.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>

namespace flipnet::tools::latency {
namespace {

size_t sysconf_bytes(int name) {
  const long value = sysconf(name);
  return value > 0 ? static_cast<size_t>(value) : 0;
}

// "32K", "1024K", "8M" as /sys/devices/system/cpu/cpu0/cache/index*/size writes them.
size_t sys_cache_bytes(int index) {
  std::ifstream in("/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(index) + "/size");
  size_t value = 0;
  char unit = 0;
  if (!(in >> value)) return 0;
  in >> unit;
  if (unit == 'K') return value * 1024;
  if (unit == 'M') return value * 1024 * 1024;
  return value;
}

}  // namespace

size_t largest_cache_bytes() {
  size_t largest = 0;
#ifdef _SC_LEVEL3_CACHE_SIZE
  largest = std::max({sysconf_bytes(_SC_LEVEL3_CACHE_SIZE), sysconf_bytes(_SC_LEVEL2_CACHE_SIZE),
                      sysconf_bytes(_SC_LEVEL1_DCACHE_SIZE)});
#endif
  if (largest != 0) return largest;
  for (int index = 0; index < 8; ++index) largest = std::max(largest, sys_cache_bytes(index));
  return largest;
}

size_t default_evict_bytes() {
  const size_t cache = largest_cache_bytes();
  if (cache == 0) return size_t{32} << 20;
  return std::min(std::max(2 * cache, size_t{8} << 20), size_t{256} << 20);
}

CacheEvictor::CacheEvictor(size_t bytes) : buffer_((bytes + 7) / 8, 1) {
  size_t line = 64;
#ifdef _SC_LEVEL1_DCACHE_LINESIZE
  if (sysconf_bytes(_SC_LEVEL1_DCACHE_LINESIZE) >= sizeof(uint64_t))
    line = sysconf_bytes(_SC_LEVEL1_DCACHE_LINESIZE);
#endif
  stride_ = line / sizeof(uint64_t);
}

void CacheEvictor::evict() {
  uint64_t sum = 0;
  for (size_t i = 0; i < buffer_.size(); i += stride_) sum += buffer_[i];
  sink_ = sum;
}

}  // namespace flipnet::tools::latency
