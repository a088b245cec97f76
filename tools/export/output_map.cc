#include "tools/export/output_map.h"

#include <cmath>
#include <optional>

#include "tools/common/tool_error.h"
#include "tools/export/number_format.h"
#include "tools/export/tensor_access.h"

namespace flipnet::tools {
namespace {

struct Limits {
  std::vector<double> low, high;
  std::string from;
};

void warn(std::vector<std::string>* warnings, const std::string& message) {
  if (warnings != nullptr) warnings->push_back(message);
}

std::optional<Limits> checkpoint_limits(const TensorMap& t, const KeyLayout& layout,
                                        uint32_t action_dim) {
  const std::string high = layout.prefix + "act_high_lim", low = layout.prefix + "act_low_lim";
  if (layout.keys.count(high) == 0 && layout.keys.count(low) == 0) return std::nullopt;
  return Limits{get_vector(t, low, action_dim), get_vector(t, high, action_dim),
                "the checkpoint's " + layout.prefix + "act_low_lim/act_high_lim"};
}

std::optional<Limits> config_limits(const GopsConfig* gops) {
  if (gops == nullptr || (gops->action_low.empty() && gops->action_high.empty()))
    return std::nullopt;
  return Limits{gops->action_low, gops->action_high,
                "config.json action_low_limit/action_high_limit"};
}

// Config values are doubles printed from the float32 buffers: agree to float32 precision.
bool close(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::fabs(a[i] - b[i]) > 1e-6 * std::fmax(1.0, std::fabs(b[i]))) return false;
  }
  return true;
}

void check_limits(const Limits& l, uint32_t action_dim) {
  if (l.low.size() != action_dim || l.high.size() != action_dim)
    throw ToolError(l.from + " have " + std::to_string(l.low.size()) + "/" +
                    std::to_string(l.high.size()) + " values but the network gives action_dim " +
                    std::to_string(action_dim));
  check_float32_values(l.low, l.from + " (low)");
  check_float32_values(l.high, l.from + " (high)");
  for (uint32_t i = 0; i < action_dim; ++i) {
    if (l.low[i] > l.high[i])
      throw ToolError(l.from + ": low " + format_number(l.low[i]) + " is above high " +
                      format_number(l.high[i]) + " for action " + std::to_string(i));
  }
}

}  // namespace

void settle_output_map(const TensorMap& tensors, const KeyLayout& layout, const GopsConfig* gops,
                       const ExportOptions& o, ModelSpec* spec,
                       std::vector<std::string>* warnings) {
  const uint32_t n = spec->action_dim;
  std::optional<Limits> source = checkpoint_limits(tensors, layout, n);
  if (const auto config = config_limits(gops)) {
    check_limits(*config, n);
    if (source && !(close(source->low, config->low) && close(source->high, config->high)))
      throw ToolError(source->from + " " + format_list(source->low) + "/" +
                      format_list(source->high) + " disagree with " + config->from + " " +
                      format_list(config->low) + "/" + format_list(config->high));
    if (!source) source = config;
  }
  if (source) check_limits(*source, n);

  // What the source network itself does after its last layer.
  blob::OutputMap natural = blob::OutputMap::kNone;
  std::string natural_from;
  switch (layout.kind) {
    case LayoutKind::kGopsMlp:
      if (source) natural = blob::OutputMap::kLimits, natural_from = "GOPS DetermPolicy";
      break;
    case LayoutKind::kGopsLipsNet:
      if (gops != nullptr && gops->squash_action) {
        natural = *gops->squash_action ? blob::OutputMap::kLimits : blob::OutputMap::kNone;
        natural_from = "config.json policy_squash_action";
      } else if (source) {
        natural = blob::OutputMap::kLimits;
        natural_from = "GOPS LipsNet";
        if (!o.output_map)
          warn(warnings,
               "policy_squash_action unknown (no config.json): assuming true, output "
               "map 'limits'; pass --output-map none if the policy was not squashed");
      }
      break;
    case LayoutKind::kLipsNet:
      if (!o.output_map && !o.action_low)
        warn(warnings,
             "the public LipsNet's squash_action is not stored in a state dict: output "
             "map 'none'; pass --output-map tanh if it was trained with lipsnet.py's "
             "default squash_action=True");
      break;
    case LayoutKind::kStochastic: {
      const std::string& d = spec->stochastic_distribution;
      if (d == "TanhGaussDistribution") {
        natural = blob::OutputMap::kLimits, natural_from = "TanhGaussDistribution.mode()";
      } else if (o.output_map && d == "GaussDistribution") {
        warn(warnings, std::string("--output-map ") + output_map_flag_name(*o.output_map) +
                           ": GaussDistribution.mode() clamps the mean to the action limits, "
                           "which the exported policy does not");
      } else if (!o.output_map && d == "GaussDistribution") {
        throw ToolError(
            "GaussDistribution.mode() clamps the mean to the action limits, and the runtime has "
            "no clamp output map: pass --output-map none to export the unclamped mean (clamp it "
            "on the ECU)");
      } else if (!o.output_map && !o.action_low) {
        throw ToolError(
            "a Gaussian policy's squash is not stored" +
            std::string(d.empty() ? " (no config.json policy_act_distribution)"
                                  : " (unknown action distribution '" + d + "')") +
            ": pass --output-map limits for a tanh squash to the action limits (GOPS "
            "TanhGaussDistribution, the SAC/DSAC default), --output-map tanh for a plain tanh, "
            "or --output-map none for the mean itself");
      }
      break;
    }
    case LayoutKind::kFlipNet:
    case LayoutKind::kMlp:
      break;
  }

  blob::OutputMap map = natural;
  if (o.action_low && !o.output_map) map = blob::OutputMap::kLimits;
  if (o.output_map) {
    if (!natural_from.empty() && *o.output_map != natural)
      warn(warnings, std::string("--output-map ") + output_map_flag_name(*o.output_map) +
                         " overrides '" + output_map_flag_name(natural) + "' (" + natural_from +
                         ")");
    map = *o.output_map;
  }
  spec->output_map = map;
  if (map != blob::OutputMap::kLimits) return;

  Limits limits;
  if (o.action_low) {
    limits = {*o.action_low, *o.action_high, "--action-low/--action-high"};
    if (source && !(close(source->low, limits.low) && close(source->high, limits.high)))
      warn(warnings, "--action-low/--action-high override " + source->from + " " +
                         format_list(source->low) + "/" + format_list(source->high));
  } else if (source) {
    limits = *source;
  } else {
    throw ToolError(
        "--output-map limits needs action limits, but neither the checkpoint nor a "
        "config.json has any; pass --action-low and --action-high");
  }
  check_limits(limits, n);
  spec->action_low = limits.low;
  spec->action_high = limits.high;
}

}  // namespace flipnet::tools
