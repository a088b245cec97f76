#include "tools/export/exporter.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_reader.h"
#include "tools/export/blob_plan.h"
#include "tools/export/blob_writer.h"
#include "tools/export/can_binding.h"
#include "tools/export/key_layout.h"
#include "tools/export/model_detection.h"
#include "tools/export/number_format.h"
#include "tools/export/runtime_check.h"
#include "tools/export/self_test.h"

namespace flipnet::tools {

ExportResult export_from_source(const CheckpointSource& source, const ExportOptions& options) {
  if (!options.iteration_file.empty() && !source.gops)
    throw ToolError("--iteration-file applies only to a GOPS run directory, but " + source.path +
                    " was read as " + source.format);
  ExportResult result;
  result.notes = source.notes;
  result.spec = build_model_spec(source, options, &result.warnings);
  if (!result.spec.source.stochastic_head.empty())
    result.notes.push_back("stochastic head: exported " + result.spec.source.stochastic_head);
  const SelfTestVector self_test = make_self_test(result.spec);
  BlobPlan plan = plan_blob(result.spec, self_test);
  if (!options.can.dbc.empty()) {
    const DbcDatabase db = read_dbc_file(options.can.dbc);
    result.warnings.insert(result.warnings.end(), db.warnings.begin(), db.warnings.end());
    plan.io = plan_can_binding(db, options.can, result.spec.obs_dim, result.spec.action_dim);
  }
  result.blob = serialize_blob(plan);
  const RuntimeCheck check = check_with_runtime(result.blob.data(), result.blob.size());
  if (check.open.ok() && check.prepare.ok() && check.arena_bytes == 0)
    throw ToolError("the runtime cannot run this model: Policy::arena_bytes is 0 (obs_dim " +
                    std::to_string(result.spec.obs_dim) + ", obs_len " +
                    std::to_string(result.spec.obs_len) + ": FFT length not supported)");
  if (!check.ok())
    throw ToolError("internal error: the runtime refuses the exported blob (" +
                    check.first_error() +
                    "); nothing was written. This is a bug in the exporter or the runtime: please "
                    "report it with the checkpoint and flags");
  result.runtime_worst_error = check.worst_error;
  return result;
}

namespace {

// A wrapper's state dict is taken when its keys hold a policy layout and no part of its path
// names a training network ('critic', 'actor_target', ...).
bool is_policy_state_dict(const std::string& path, const TensorMap& tensors,
                          const std::optional<std::string>& prefix) {
  size_t start = 0;
  while (start <= path.size()) {
    const size_t slash = std::min(path.find('/', start), path.size());
    if (is_training_network_name(path.substr(start, slash - start))) return false;
    start = slash + 1;
  }
  return !find_key_layouts(tensors, prefix).empty();
}

}  // namespace

ExportResult export_blob(const ExportOptions& options) {
  check_flag_combinations(options);  // before the (possibly slow) read
  StateDictChoice choice;
  choice.key = options.state_dict_key;
  choice.recognised = [&options](const std::string& path, const TensorMap& tensors) {
    return is_policy_state_dict(path, tensors, options.prefix);
  };
  const CheckpointSource source = read_checkpoint(options.input, options.iteration_file, choice);
  return export_from_source(source, options);
}

std::string describe_export(const ExportResult& r) {
  const ModelSpec& s = r.spec;
  uint32_t crc = 0;
  std::memcpy(&crc, r.blob.data() + 32, sizeof crc);
  char crc_text[16];
  std::snprintf(crc_text, sizeof crc_text, "0x%08x", crc);
  return std::string(architecture_name(s.architecture)) + " (" + s.source.layout + "), obs_dim " +
         std::to_string(s.obs_dim) + ", obs_len " + std::to_string(s.obs_len) + ", action_dim " +
         std::to_string(s.action_dim) + ", " + std::to_string(s.policy.size()) +
         " policy layers, " + std::to_string(r.blob.size()) + " bytes, CRC-32 " + crc_text +
         ", runtime self-test error " + format_float(r.runtime_worst_error);
}

}  // namespace flipnet::tools
