// The window tensor kept the plain way, for the implementations that need all of it: newest row
// first, padded with the first row since reset (the benchmark models' order), every row shifted
// down by one on each push.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace flipnet::microbench {

class StreamWindow {
 public:
  StreamWindow(uint32_t obs_len, uint32_t obs_dim)
      : len_(obs_len), dim_(obs_dim), rows_(size_t{obs_len} * obs_dim) {}

  void push(const float* row) {
    if (!started_) {
      for (uint32_t t = 0; t < len_; ++t) std::memcpy(at(t), row, dim_ * sizeof(float));
      started_ = true;
      return;
    }
    std::memmove(at(1), at(0), size_t{len_ - 1} * dim_ * sizeof(float));
    std::memcpy(at(0), row, dim_ * sizeof(float));
  }
  void reset() { started_ = false; }

  const float* data() const { return rows_.data(); }
  std::vector<double> as_double() const { return std::vector<double>(rows_.begin(), rows_.end()); }

 private:
  float* at(uint32_t t) { return rows_.data() + size_t{t} * dim_; }
  uint32_t len_;
  uint32_t dim_;
  std::vector<float> rows_;
  bool started_ = false;
};

}  // namespace flipnet::microbench
