// A golden checkpoint exported in-process and brought up as a running Policy, for the streaming
// tests that need many more steps than the recorded PyTorch streams hold.
#pragma once

#include <memory>
#include <string>

#include "ports/linux/loaded_policy.h"
#include "tools/common/aligned_bytes.h"
#include "tools/export/exporter.h"

namespace flipnet::testing {

struct RunningCase {
  tools::ExportResult exported;
  std::unique_ptr<tools::AlignedBytes> blob;
  linux_port::LoadedPolicy opened;
};

inline tools::ExportOptions flipnet_options(tools::FftFlag fft, blob::Activation hidden,
                                            blob::WindowOrder order, blob::WindowPad pad) {
  tools::ExportOptions o;
  o.arch = tools::ArchFlag::kFlipNet;
  o.fft = fft;
  o.activation = hidden;
  o.window_order = order;
  o.window_pad = pad;
  return o;
}

// Exports tests/golden/cases/<name>/policy.pt with `options` and inits a Policy on it; the
// returned object owns everything (it must not move: the policy points into it).
inline std::unique_ptr<RunningCase> run_golden_case(const std::string& name,
                                                    tools::ExportOptions options) {
  options.input = std::string(FLIPNET_SOURCE_DIR) + "/tests/golden/cases/" + name + "/policy.pt";
  auto c = std::make_unique<RunningCase>();
  c->exported = tools::export_blob(options);
  c->blob = std::make_unique<tools::AlignedBytes>(c->exported.blob);
  if (!c->opened.open(c->blob->span())) return nullptr;
  return c;
}

}  // namespace flipnet::testing
