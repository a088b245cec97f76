#include "tools/export/export_options.h"

#include <sstream>

#include "tools/common/tool_error.h"
#include "tools/export/activation_names.h"
#include "tools/export/number_format.h"

namespace flipnet::tools {
namespace {

template <typename T>
struct Choice {
  const char* name;
  T value;
};

template <typename T, size_t N>
T parse_choice(const std::string& value, const Choice<T> (&choices)[N], const std::string& flag) {
  std::string known;
  for (const auto& c : choices) {
    if (value == c.name) return c.value;
    known += std::string(known.empty() ? "" : "|") + c.name;
  }
  throw ToolError(flag + ": unknown value '" + value + "' (expected " + known + ")");
}

template <typename T, size_t N>
const char* choice_name(T value, const Choice<T> (&choices)[N]) {
  for (const auto& c : choices) {
    if (c.value == value) return c.name;
  }
  return "?";
}

constexpr Choice<ArchFlag> kArchs[] = {{"flipnet", ArchFlag::kFlipNet},
                                       {"mlp", ArchFlag::kMlp},
                                       {"mlp-sn", ArchFlag::kMlpSn},
                                       {"lipsnet", ArchFlag::kLipsNet}};
constexpr Choice<FftFlag> kFfts[] = {{"2d", FftFlag::k2d}, {"1d", FftFlag::k1d}};
constexpr Choice<NormFlag> kNorms[] = {
    {"none", NormFlag::kNone}, {"batch", NormFlag::kBatch}, {"layer", NormFlag::kLayer}};
constexpr Choice<blob::WindowOrder> kOrders[] = {{"oldest-first", blob::WindowOrder::kOldestFirst},
                                                 {"newest-first", blob::WindowOrder::kNewestFirst}};
// Gymnasium's FrameStackObservation padding_type names ("zero", "reset") come after ours, so a
// blob's metadata always names a padding the same way.
constexpr Choice<blob::WindowPad> kPads[] = {{"zeros", blob::WindowPad::kZeros},
                                             {"first", blob::WindowPad::kFirst},
                                             {"short", blob::WindowPad::kShortHistory},
                                             {"zero", blob::WindowPad::kZeros},
                                             {"reset", blob::WindowPad::kFirst}};
constexpr Choice<blob::OutputMap> kMaps[] = {{"none", blob::OutputMap::kNone},
                                             {"tanh", blob::OutputMap::kTanh},
                                             {"limits", blob::OutputMap::kLimits}};

std::string join(const std::vector<double>& values) {
  std::string out;
  for (size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + format_number(values[i]);
  return out;
}

}  // namespace

ArchFlag parse_arch_flag(const std::string& v) {
  return parse_choice(v, kArchs, "--arch");
}
FftFlag parse_fft_flag(const std::string& v) {
  return parse_choice(v, kFfts, "--fft");
}
NormFlag parse_norm_flag(const std::string& v) {
  return parse_choice(v, kNorms, "--norm");
}
blob::WindowOrder parse_window_order_flag(const std::string& v) {
  return parse_choice(v, kOrders, "--window-order");
}
blob::WindowPad parse_window_pad_flag(const std::string& v) {
  return parse_choice(v, kPads, "--window-pad");
}
blob::OutputMap parse_output_map_flag(const std::string& v) {
  return parse_choice(v, kMaps, "--output-map");
}
bool parse_stochastic_head_flag(const std::string& v) {
  constexpr Choice<bool> kHeads[] = {{"mean", true}};
  return parse_choice(v, kHeads, "--stochastic-head");
}
const char* arch_flag_name(ArchFlag a) {
  return choice_name(a, kArchs);
}
const char* fft_flag_name(FftFlag f) {
  return choice_name(f, kFfts);
}
const char* norm_flag_name(NormFlag n) {
  return choice_name(n, kNorms);
}
const char* window_order_flag_name(blob::WindowOrder o) {
  return choice_name(o, kOrders);
}
const char* window_pad_flag_name(blob::WindowPad p) {
  return choice_name(p, kPads);
}
const char* output_map_flag_name(blob::OutputMap m) {
  return choice_name(m, kMaps);
}

void check_flag_combinations(const ExportOptions& o) {
  if (o.action_low.has_value() != o.action_high.has_value())
    throw ToolError(std::string(o.action_low ? "--action-low" : "--action-high") + " needs " +
                    (o.action_low ? "--action-high" : "--action-low") +
                    " too: the limits come as a pair");
  if (o.action_low) {
    if (o.action_low->size() != o.action_high->size())
      throw ToolError("--action-low has " + std::to_string(o.action_low->size()) +
                      " values but --action-high has " + std::to_string(o.action_high->size()));
    for (size_t i = 0; i < o.action_low->size(); ++i) {
      if ((*o.action_low)[i] > (*o.action_high)[i])
        throw ToolError("--action-low value " + std::to_string(i + 1) + " (" +
                        format_number((*o.action_low)[i]) + ") is above --action-high (" +
                        format_number((*o.action_high)[i]) + ")");
    }
    if (o.output_map && *o.output_map != blob::OutputMap::kLimits)
      throw ToolError(std::string("--action-low/--action-high are used only by --output-map "
                                  "limits, but --output-map is ") +
                      output_map_flag_name(*o.output_map));
  }
  if (o.obs_scale && o.obs_shift && o.obs_scale->size() != o.obs_shift->size())
    throw ToolError("--obs-scale has " + std::to_string(o.obs_scale->size()) +
                    " values but --obs-shift has " + std::to_string(o.obs_shift->size()));
  if (o.lips_eps && !(*o.lips_eps > 0.0))
    throw ToolError("--lips-eps must be positive (the runtime divides by ||J_f|| + eps), got " +
                    format_number(*o.lips_eps));
  if (o.fft && *o.fft == FftFlag::k1d && o.norm && *o.norm != NormFlag::kNone)
    throw ToolError(std::string("--norm ") + norm_flag_name(*o.norm) +
                    " conflicts with --fft 1d: FlipNet applies its input norm only before the "
                    "2-D filter");
  if (o.arch) check_flags_for_arch(o, *o.arch, std::string("--arch ") + arch_flag_name(*o.arch));
  check_can_flag_combinations(o.can);
}

void check_flags_for_arch(const ExportOptions& o, ArchFlag arch, const std::string& where) {
  if (arch != ArchFlag::kFlipNet) {
    const char* flag = o.fft            ? "--fft"
                       : o.norm         ? "--norm"
                       : o.window_order ? "--window-order"
                       : o.window_pad   ? "--window-pad"
                       : o.obs_len      ? "--obs-len"
                                        : nullptr;
    if (flag != nullptr)
      throw ToolError(std::string(flag) + " applies only to FlipNet, but the model is " + where);
  }
  if (arch != ArchFlag::kLipsNet) {
    const char* flag = o.lips_eps              ? "--lips-eps"
                       : o.k_activation        ? "--k-activation"
                       : o.k_output_activation ? "--k-output-activation"
                                               : nullptr;
    if (flag != nullptr)
      throw ToolError(std::string(flag) + " applies only to LipsNet, but the model is " + where);
  }
  if (o.stochastic_head_mean && arch != ArchFlag::kMlp && arch != ArchFlag::kMlpSn)
    throw ToolError("--stochastic-head applies only to MLP policies, but the model is " + where);
}

std::string describe_flags(const ExportOptions& o) {
  std::ostringstream s;
  auto add = [&s](const char* flag, const std::string& value) {
    if (s.tellp() > 0) s << ' ';
    s << flag << ' ' << value;
  };
  if (!o.iteration_file.empty()) add("--iteration-file", o.iteration_file);
  if (!o.state_dict_key.empty()) add("--key", "'" + o.state_dict_key + "'");
  if (o.arch) add("--arch", arch_flag_name(*o.arch));
  if (o.prefix) add("--prefix", "'" + *o.prefix + "'");
  if (o.activation) add("--activation", activation_flag_name(*o.activation));
  if (o.output_activation) add("--output-activation", activation_flag_name(*o.output_activation));
  if (o.fft) add("--fft", fft_flag_name(*o.fft));
  if (o.norm) add("--norm", norm_flag_name(*o.norm));
  if (o.obs_len) add("--obs-len", std::to_string(*o.obs_len));
  if (o.window_order) add("--window-order", window_order_flag_name(*o.window_order));
  if (o.window_pad) add("--window-pad", window_pad_flag_name(*o.window_pad));
  if (o.lips_eps) add("--lips-eps", format_number(*o.lips_eps));
  if (o.k_activation) add("--k-activation", activation_flag_name(*o.k_activation));
  if (o.k_output_activation)
    add("--k-output-activation", activation_flag_name(*o.k_output_activation));
  if (o.obs_scale) add("--obs-scale", join(*o.obs_scale));
  if (o.obs_shift) add("--obs-shift", join(*o.obs_shift));
  if (o.output_map) add("--output-map", output_map_flag_name(*o.output_map));
  if (o.action_low) add("--action-low", join(*o.action_low));
  if (o.action_high) add("--action-high", join(*o.action_high));
  if (o.stochastic_head_mean) add("--stochastic-head", "mean");
  // Appended only with a binding, so blobs without one keep their exact bytes.
  const std::string can = describe_can_flags(o.can);
  return s.tellp() > 0 ? s.str() + can : (can.empty() ? "" : can.substr(1));
}

}  // namespace flipnet::tools
