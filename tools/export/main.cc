// flipnet-export: checkpoint (PyTorch zip / safetensors / GOPS run) -> validated FlipNet blob.
//   flipnet-export CHECKPOINT_OR_RUN_DIR -o MODEL.flip [options]
//   flipnet-export CHECKPOINT_OR_RUN_DIR -o MODEL.h --c-array NAME [options]
//   flipnet-export MODEL.flip -o MODEL.h --c-array NAME
//   flipnet-export --inspect MODEL.flip
// Every error is printed as "flipnet-export: error: ..." with exit status 1 (docs/exporter.md).
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "tools/common/file_bytes.h"
#include "tools/common/file_io.h"
#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"
#include "tools/common/tool_main.h"
#include "tools/export/activation_names.h"
#include "tools/export/c_array.h"
#include "tools/export/export_options.h"
#include "tools/export/exporter.h"
#include "tools/export/inspect.h"
#include "tools/export/runtime_check.h"
#include "tools/export/version.h"

namespace {

using flipnet::tools::ToolError;
namespace ft = flipnet::tools;

constexpr const char* kFooter = R"(Defaults (docs/exporter.md says where each comes from):
  --arch, --prefix, --norm   detected from the checkpoint keys
  --fft                      from the filter_kernel shape (2d: (L, D//2+1, 2), 1d: (L//2+1, D, 2))
  --obs-len                  2d: filter_kernel.shape[0]; 1d: required unless the kernel has 1 row
  --activation               GOPS: config.json policy_hidden_activation; public LipsNet: relu;
                             FlipNet, plain MLP and GOPS without config.json: required
  --output-activation        FlipNet: tanh; GOPS: config.json policy_output_activation, else
                             identity ('linear'); LipsNet and plain MLP: identity
  --k-activation             local K, hidden: tanh (GOPS and public LipsNet)
  --k-output-activation      local K, last: softplus (GOPS), identity (public LipsNet)
  --lips-eps                 GOPS config.json policy_eps, else 1e-4
  --obs-scale, --obs-shift   GOPS config.json obs_scale/obs_shift, else 1 and 0
  --output-map               limits for GOPS DetermPolicy (and GOPS LipsNet with
                             policy_squash_action), else none (public LipsNet: pass tanh if
                             trained with squash_action); limits with --action-low/-high
  --action-low/-high         checkpoint act_low_lim/act_high_lim, else config.json limits
  --window-order, --window-pad   oldest-first, first: gymnasium FrameStackObservation's
                             defaults (a warning says so when either is left out)
--c-array NAME writes a C/C++ header (not the .flip) to -o, which must end in .h; the input may
be a checkpoint or an existing .flip blob. An existing output is replaced only with --force.)";

struct Cli {
  std::string input, output, inspect, c_array, iteration_file, key;
  bool force = false;
  std::map<std::string, std::string> values;  // model flag -> text, as given
  std::string dbc, obs, act;                  // the CAN binding (docs/exporter.md)
  std::vector<std::string> e2e, rx_timeout;

  bool has_binding_flags() const {
    return !dbc.empty() || !obs.empty() || !act.empty() || !e2e.empty() || !rx_timeout.empty();
  }
};

const char* const kModelFlags[] = {
    "--arch",      "--prefix",         "--activation",          "--output-activation",
    "--fft",       "--norm",           "--window-order",        "--window-pad",
    "--lips-eps",  "--k-activation",   "--k-output-activation", "--obs-scale",
    "--obs-shift", "--output-map",     "--action-low",          "--action-high",
    "--obs-len",   "--stochastic-head"};

ft::ExportOptions to_options(const Cli& cli) {
  ft::ExportOptions o;
  o.input = cli.input;
  o.iteration_file = cli.iteration_file;
  o.state_dict_key = cli.key;
  auto get = [&cli](const char* flag) -> const std::string* {
    const auto it = cli.values.find(flag);
    return it == cli.values.end() ? nullptr : &it->second;
  };
  if (auto v = get("--arch")) o.arch = ft::parse_arch_flag(*v);
  if (auto v = get("--prefix")) o.prefix = *v;
  if (auto v = get("--activation")) o.activation = ft::parse_activation(*v, "--activation");
  if (auto v = get("--output-activation"))
    o.output_activation = ft::parse_activation(*v, "--output-activation");
  if (auto v = get("--fft")) o.fft = ft::parse_fft_flag(*v);
  if (auto v = get("--norm")) o.norm = ft::parse_norm_flag(*v);
  if (auto v = get("--window-order")) o.window_order = ft::parse_window_order_flag(*v);
  if (auto v = get("--window-pad")) o.window_pad = ft::parse_window_pad_flag(*v);
  if (auto v = get("--lips-eps")) o.lips_eps = ft::parse_number(*v, "--lips-eps");
  if (auto v = get("--k-activation")) o.k_activation = ft::parse_activation(*v, "--k-activation");
  if (auto v = get("--k-output-activation"))
    o.k_output_activation = ft::parse_activation(*v, "--k-output-activation");
  if (auto v = get("--obs-scale")) o.obs_scale = ft::parse_number_list(*v, "--obs-scale");
  if (auto v = get("--obs-shift")) o.obs_shift = ft::parse_number_list(*v, "--obs-shift");
  if (auto v = get("--output-map")) o.output_map = ft::parse_output_map_flag(*v);
  if (auto v = get("--action-low")) o.action_low = ft::parse_number_list(*v, "--action-low");
  if (auto v = get("--action-high")) o.action_high = ft::parse_number_list(*v, "--action-high");
  if (auto v = get("--obs-len"))
    o.obs_len = static_cast<uint32_t>(ft::parse_count(*v, "--obs-len", 1, UINT32_MAX));
  if (auto v = get("--stochastic-head"))
    o.stochastic_head_mean = ft::parse_stochastic_head_flag(*v);
  o.can.dbc = cli.dbc;
  if (!cli.obs.empty()) o.can.obs = ft::parse_signal_list(cli.obs, "--obs");
  if (!cli.act.empty()) o.can.act = ft::parse_signal_list(cli.act, "--act");
  o.can.e2e = cli.e2e;
  o.can.rx_timeout = cli.rx_timeout;
  return o;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int run_inspect(const Cli& cli) {
  if (!cli.input.empty() || !cli.output.empty() || !cli.c_array.empty() || !cli.values.empty() ||
      cli.force || !cli.iteration_file.empty() || !cli.key.empty() || cli.has_binding_flags())
    throw ToolError("--inspect takes only the blob to inspect, no other arguments");
  const ft::InspectReport report =
      ft::inspect_blob(ft::read_file_bytes(cli.inspect, ft::kBlobFile), cli.inspect);
  std::cout << report.text;
  if (!report.ok) throw ToolError(cli.inspect + ": the runtime refuses this blob: " + report.error);
  return 0;
}

int run_export(const Cli& cli) {
  if (cli.input.empty()) throw ToolError("no checkpoint given (see --help)");
  if (cli.output.empty()) throw ToolError("no output given: pass -o MODEL.flip");
  if (!cli.c_array.empty()) {
    ft::check_c_identifier(cli.c_array);
    if (!ends_with(cli.output, ".h"))
      throw ToolError("--c-array writes a C header: -o " + cli.output + " must end in .h");
  } else if (ends_with(cli.output, ".h")) {
    throw ToolError("-o " + cli.output + " looks like a C header; add --c-array NAME to write one");
  }
  if (ft::looks_like_blob(cli.input)) {  // .flip -> header conversion
    if (cli.c_array.empty())
      throw ToolError(cli.input +
                      " is already a FlipNet blob; use --inspect, or --c-array NAME to "
                      "turn it into a header");
    if (!cli.values.empty() || !cli.iteration_file.empty() || !cli.key.empty() ||
        cli.has_binding_flags()) {
      const std::string flag = !cli.values.empty()       ? cli.values.begin()->first
                               : cli.has_binding_flags() ? "--dbc/--obs/--act"
                               : !cli.key.empty()        ? "--key"
                                                         : "--iteration-file";
      throw ToolError(flag + " does not apply when the input " + cli.input + " is already a blob");
    }
    const std::vector<uint8_t> blob = ft::read_file_bytes(cli.input, ft::kBlobFile);
    ft::require_runtime_accepts(blob.data(), blob.size(), cli.input);
    ft::write_file_atomically(cli.output, ft::make_c_array_header(blob, cli.c_array, cli.input),
                              cli.force);
    std::cout << "flipnet-export: wrote " << cli.output << " (" << blob.size() << "-byte blob as "
              << cli.c_array << "[])\n";
    return 0;
  }
  const ft::ExportOptions options = to_options(cli);
  const ft::ExportResult result = ft::export_blob(options);
  for (const std::string& w : result.warnings)
    std::cerr << "flipnet-export: warning: " << w << "\n";
  if (cli.c_array.empty()) {
    ft::write_file_atomically(cli.output, result.blob, cli.force);
  } else {
    ft::write_file_atomically(
        cli.output, ft::make_c_array_header(result.blob, cli.c_array, cli.input), cli.force);
  }
  for (const std::string& n : result.notes) std::cout << "flipnet-export: note: " << n << "\n";
  std::cout << "flipnet-export: wrote " << cli.output << ": " << ft::describe_export(result)
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{std::string(flipnet::tools::kExporterVersion) +
               ": PyTorch/safetensors/GOPS checkpoint -> validated FlipNet blob"};
  app.footer(kFooter);
  Cli cli;
  app.add_option("input", cli.input,
                 "checkpoint file (.pt/.pth/.pkl zip, .safetensors), GOPS run "
                 "directory, or a .flip blob (with --c-array)");
  app.add_option("-o,--output", cli.output, "output blob (.flip), or header (.h) with --c-array");
  app.add_option("--inspect", cli.inspect, "describe a blob (validated by the runtime) and exit");
  app.add_option("--c-array", cli.c_array, "write a C/C++ header with this array NAME to -o (.h)");
  app.add_option(
      "--iteration-file", cli.iteration_file,
      "GOPS run: apprfunc file to use (default: highest apprfunc_<N>.pkl, else highest _opt.pkl)");
  app.add_option("--key", cli.key,
                 "torch.save dict holding several objects: the state dict to read, e.g. 'model' "
                 "or 'actor/state_dict' (default: the one with a policy layout)");
  app.add_flag("--force", cli.force, "replace an existing output");
  const char* help[] = {
      "flipnet|mlp|mlp-sn|lipsnet (default: detected)",
      "key prefix of the policy, e.g. 'policy.' (default: detected)",
      "hidden activation: relu leaky_relu elu selu gelu silu tanh sigmoid softplus "
      "identity|linear, or PyTorch names (LeakyReLU, nn.GELU)",
      "last-layer activation (FlipNet default tanh)",
      "FlipNet filter: 2d|1d (default: from the filter_kernel shape)",
      "FlipNet input norm: none|batch|layer (default: detected; must agree with the keys)",
      "FlipNet window rows: oldest-first (default)|newest-first",
      "FlipNet padding until the window fills: first|reset (default: the first observation "
      "repeated), zeros|zero, short (only the rows received)",
      "LipsNet eps in K f / (||J_f|| + eps) (default: config.json policy_eps, else 1e-4)",
      "LipsNet local K hidden activation (default tanh)",
      "LipsNet local K last activation (default: GOPS softplus, public LipsNet identity)",
      "a,b,...: network input = (obs + shift) * scale (default: config.json obs_scale, else 1)",
      "a,b,...: observation shift (default: config.json obs_shift, else 0)",
      "none|tanh|limits (default: see below)",
      "a,b,...: action lower limits for --output-map limits",
      "a,b,...: action upper limits for --output-map limits",
      "FlipNet window length (needed for a 1-D kernel of more than one row)",
      "mean: export the first half of a plain MLP's outputs, the mean of a Gaussian head "
      "(detected heads: always)"};
  static_assert(sizeof help / sizeof help[0] == sizeof kModelFlags / sizeof kModelFlags[0], "");
  for (size_t i = 0; i < sizeof kModelFlags / sizeof kModelFlags[0]; ++i) {
    const std::string flag = kModelFlags[i];
    app.add_option_function<std::string>(
        flag, [&cli, flag](const std::string& v) { cli.values[flag] = v; }, help[i]);
  }
  app.add_option("--dbc", cli.dbc, "DBC file: bind model inputs/outputs to its CAN signals");
  app.add_option("--obs", cli.obs, "SIGNAL[,SIGNAL...]: received signals, one per model input");
  app.add_option("--act", cli.act, "SIGNAL[,SIGNAL...]: sent signals, one per model output");
  app.add_option("--e2e", cli.e2e, "MESSAGE:DATA_ID[:MAX_DELTA]: E2E Profile 05 (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--rx-timeout-ms", cli.rx_timeout,
                 "MESSAGE:MS: receive staleness limit (repeatable; default 3 cycle times); MS "
                 "alone: for every received message without a cycle time")
      ->allow_extra_args(false);
  app.set_version_flag("--version", std::string(flipnet::tools::kExporterVersion));
  return flipnet::tools::run_tool("flipnet-export", app, argc, argv, [&] {
    return cli.inspect.empty() ? run_export(cli) : run_inspect(cli);
  });
}
