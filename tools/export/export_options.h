// What the user asked for on the command line, before looking at the checkpoint. An empty
// optional means "not given": the value is then detected from the keys or taken from the
// GOPS config.json or the public code's default (docs/exporter.md lists each one).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/blob_format.h"
#include "tools/can_binding/can_binding_flags.h"

namespace flipnet::tools {

enum class ArchFlag { kFlipNet, kMlp, kMlpSn, kLipsNet };
enum class FftFlag { k2d, k1d };
enum class NormFlag { kNone, kBatch, kLayer };

struct ExportOptions {
  std::string input;           // checkpoint file or GOPS run directory
  std::string iteration_file;  // --iteration-file: GOPS apprfunc file inside the run ("" = newest)
  std::string state_dict_key;  // --key: the state dict inside a torch.save wrapper ("" = detect)
  std::optional<ArchFlag> arch;
  std::optional<std::string> prefix;
  std::optional<blob::Activation> activation;         // hidden layers (LipsNet: of f)
  std::optional<blob::Activation> output_activation;  // last layer (LipsNet: of f)
  std::optional<FftFlag> fft;
  std::optional<NormFlag> norm;
  std::optional<blob::WindowOrder> window_order;
  std::optional<blob::WindowPad> window_pad;
  std::optional<double> lips_eps;
  std::optional<blob::Activation> k_activation;         // LipsNet local K, hidden layers
  std::optional<blob::Activation> k_output_activation;  // LipsNet local K, last layer
  std::optional<std::vector<double>> obs_scale;
  std::optional<std::vector<double>> obs_shift;
  std::optional<blob::OutputMap> output_map;
  std::optional<std::vector<double>> action_low;
  std::optional<std::vector<double>> action_high;
  std::optional<uint32_t> obs_len;
  bool stochastic_head_mean = false;  // --stochastic-head mean: keep the mean half of a plain MLP
  CanBindingFlags can;                // --dbc, --obs, --act, --e2e, --rx-timeout-ms (can_binding.h)
};

// Flag values as the command line spells them; each throws ToolError naming the flag.
ArchFlag parse_arch_flag(const std::string& value);
FftFlag parse_fft_flag(const std::string& value);
NormFlag parse_norm_flag(const std::string& value);
blob::WindowOrder parse_window_order_flag(const std::string& value);
blob::WindowPad parse_window_pad_flag(const std::string& value);
blob::OutputMap parse_output_map_flag(const std::string& value);
bool parse_stochastic_head_flag(const std::string& value);  // "mean" -> true

const char* arch_flag_name(ArchFlag arch);
const char* fft_flag_name(FftFlag fft);
const char* norm_flag_name(NormFlag norm);
const char* window_order_flag_name(blob::WindowOrder order);
const char* window_pad_flag_name(blob::WindowPad pad);
const char* output_map_flag_name(blob::OutputMap map);

// Conflicts visible without the checkpoint (both halves of a pair, counts, signs, and flags that
// do not apply to an explicitly given --arch). Throws ToolError naming both flags.
void check_flag_combinations(const ExportOptions& options);

// Flags that apply only to FlipNet or only to LipsNet, against the architecture actually exported
// (`where` says whether it was given or detected). Throws ToolError naming the flag.
void check_flags_for_arch(const ExportOptions& options, ArchFlag arch, const std::string& where);

// The model-shaping flags in a fixed order ("--arch flipnet --fft 2d ..."), for the metadata;
// paths, --force and --c-array are left out so the blob does not depend on where it is written.
std::string describe_flags(const ExportOptions& options);

}  // namespace flipnet::tools
