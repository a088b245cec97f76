#include "tools/export/inspect.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runtime/activation.h"
#include "runtime/blob_format.h"
#include "runtime/blob_view.h"
#include "runtime/can/io_binding.h"
#include "runtime/model.h"
#include "tools/common/aligned_bytes.h"
#include "tools/common/tool_error.h"
#include "tools/export/blob_plan.h"
#include "tools/export/export_options.h"
#include "tools/export/inspect_binding.h"
#include "tools/export/number_format.h"
#include "tools/export/runtime_check.h"

namespace flipnet::tools {
namespace {

using blob::TensorRole;

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

std::vector<double> values(const TensorView& v) {
  if (v.record == nullptr) return {};
  return std::vector<double>(v.data, v.data + size_t{v.rows} * v.cols);
}

std::string format_floats(const std::vector<double>& v) {
  return format_list(v, 16, true);
}

// What the first obs_len - 1 steps after a reset see (docs/policy-semantics.md section 2).
const char* padding_meaning(blob::WindowPad pad) {
  switch (pad) {
    case blob::WindowPad::kZeros:
      return "zero network inputs; gymnasium padding_type \"zero\"";
    case blob::WindowPad::kFirst:
      return "the first observation repeated; gymnasium padding_type \"reset\"";
    case blob::WindowPad::kShortHistory:
      return "only the rows received; rfft2 zero-fills the rest after the norm";
  }
  return "?";
}

const char* section_name(uint32_t kind) {
  switch (kind) {
    case 1:
      return "MODEL";
    case 2:
      return "LAYERS";
    case 3:
      return "TENSORS";
    case 4:
      return "WEIGHTS";
    case 5:
      return "IO";
    case 0x8001:
      return "METADATA";
  }
  return "unknown";
}

const char* role_name(uint32_t role) {
  static const char* const kNames[] = {
      "?",           "layer weight", "layer bias",   "input scale",   "input shift",
      "norm scale",  "norm shift",   "spectral G",   "temporal taps", "action low",
      "action high", "Lipschitz K",  "self-test in", "self-test out"};
  return role < sizeof kNames / sizeof kNames[0] ? kNames[role] : "?";
}

void describe_layers(std::ostream& o, const BlobView& v, blob::Network network) {
  for (uint32_t i = 0; i < v.layer_count(); ++i) {
    const blob::LayerRecord& l = v.layer(i);
    if (l.network != static_cast<uint32_t>(network)) continue;
    o << "    " << l.index << ": " << l.inputs << " -> " << l.outputs << "  "
      << activation_name(static_cast<blob::Activation>(l.activation)) << "\n";
  }
}

void describe_model(std::ostream& o, const BlobView& v) {
  const blob::ModelRecord& m = v.model();
  o << "  architecture  " << architecture_name(static_cast<blob::Architecture>(m.architecture))
    << " (source: "
    << source_architecture_name(static_cast<blob::SourceArchitecture>(m.source_architecture))
    << ")\n";
  o << "  dimensions    obs_dim " << m.obs_dim << ", obs_len " << m.obs_len << ", action_dim "
    << m.action_dim << "\n";
  const auto scale = values(v.find(TensorRole::kInputScale));
  const auto shift = values(v.find(TensorRole::kInputShift));
  o << "  input         (obs + shift) * scale: scale "
    << (scale.empty() ? "1" : format_floats(scale)) << ", shift "
    << (shift.empty() ? "0" : format_floats(shift)) << "\n";
  const auto ns = values(v.find(TensorRole::kNormScale));
  const auto nb = values(v.find(TensorRole::kNormShift));
  if (m.input_norm == static_cast<uint32_t>(blob::InputNorm::kLayerNorm))
    o << "  norm          LayerNorm over obs_dim, eps " << format_float(m.norm_eps) << ", weight "
      << format_floats(ns) << ", bias " << format_floats(nb) << "\n";
  else if (m.input_norm == static_cast<uint32_t>(blob::InputNorm::kAffine))
    o << "  norm          BatchNorm (eval, folded): x * " << format_floats(ns) << " + "
      << format_floats(nb) << "\n";
  else
    o << "  norm          none\n";
  if (m.filter == static_cast<uint32_t>(blob::FilterKind::kSpectral2d))
    o << "  filter        2-D spectral, G " << m.obs_len << " x " << m.obs_dim / 2 + 1
      << " complex\n";
  else if (m.filter == static_cast<uint32_t>(blob::FilterKind::kTemporalFir))
    o << "  filter        1-D spectral folded into taps " << m.obs_len << " x " << m.obs_dim
      << "\n";
  else
    o << "  filter        none\n";
  if (m.filter != 0) {
    const auto pad = static_cast<blob::WindowPad>(m.window_pad);
    o << "  window        "
      << window_order_flag_name(static_cast<blob::WindowOrder>(m.window_order)) << ", padding "
      << window_pad_flag_name(pad) << " (" << padding_meaning(pad) << ")\n";
  }
  o << "  policy layers " << m.policy_layer_count << "\n";
  describe_layers(o, v, blob::Network::kPolicy);
  if (m.lipschitz_k == static_cast<uint32_t>(blob::LipschitzK::kGlobal))
    o << "  lipschitz     global K = "
      << format_floats(values(v.find(TensorRole::kLipschitzConstant))) << ", eps "
      << format_float(m.lips_eps) << "\n";
  if (m.lipschitz_k == static_cast<uint32_t>(blob::LipschitzK::kLocal)) {
    o << "  lipschitz     local K network, " << m.k_layer_count << " layers, eps "
      << format_float(m.lips_eps) << "\n";
    describe_layers(o, v, blob::Network::kLipschitzK);
  }
  o << "  output map    " << output_map_flag_name(static_cast<blob::OutputMap>(m.output_map));
  if (m.output_map == static_cast<uint32_t>(blob::OutputMap::kLimits))
    o << ", low " << format_floats(values(v.find(TensorRole::kActionLow))) << ", high "
      << format_floats(values(v.find(TensorRole::kActionHigh)));
  o << "\n";
}

void describe_container(std::ostream& o, const BlobView& v) {
  const blob::Header& h = v.header();
  const auto* sections =
      reinterpret_cast<const blob::SectionRecord*>(v.bytes().data + h.section_table_offset);
  o << "sections (" << h.section_count << "):\n";
  for (uint32_t i = 0; i < h.section_count; ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-9s offset %8u  bytes %8u  count %u\n",
                  section_name(sections[i].kind), sections[i].offset, sections[i].bytes,
                  sections[i].count);
    o << line;
  }
  o << "tensors (" << v.tensor_count() << "):\n";
  for (uint32_t i = 0; i < v.tensor_count(); ++i) {
    const blob::TensorRecord& t = *v.tensor(i).record;
    char line[160];
    std::snprintf(line, sizeof line,
                  "  %2u %-13s %-6s %2u  %5u x %-5u %-9s offset %8u  bytes %8u\n", i,
                  role_name(t.role), t.network == 1 ? "K" : "policy", t.index, t.rows, t.cols,
                  t.dtype == 2 ? "complex64" : "float32", t.offset, t.bytes);
    o << line;
  }
  o << "metadata:\n";
  std::string meta(v.metadata().data, v.metadata().size);
  std::istringstream lines(meta);
  for (std::string line; std::getline(lines, line);) o << "  " << line << "\n";
}

}  // namespace

bool looks_like_blob(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  std::ifstream in(path, std::ios::binary);
  char magic[sizeof blob::kMagic] = {};
  in.read(magic, sizeof magic);
  return in.gcount() == sizeof magic && std::memcmp(magic, blob::kMagic, sizeof magic) == 0;
}

InspectReport inspect_blob(const std::vector<uint8_t>& bytes, const std::string& path) {
  const AlignedBytes aligned(bytes);
  BlobView view;
  const Status open = BlobView::open(aligned.span(), &view);
  if (!open.ok()) throw ToolError(path + ": not a valid FlipNet blob: " + status_text(open));
  const RuntimeCheck check = check_with_runtime(aligned.data(), aligned.size());
  std::ostringstream o;
  const blob::Header& h = view.header();
  o << path << ": FlipNet blob v" << h.version_major << "." << h.version_minor << ", "
    << h.blob_bytes << " bytes, CRC-32 " << hex32(h.crc32) << " (verified)\n";
  describe_model(o, view);
  const TensorView st = view.find(TensorRole::kSelfTestInput);
  o << "  self-test     " << (st.record ? std::to_string(st.rows) + " steps" : "none")
    << ", tolerance " << format_float(view.model().self_test_tolerance);
  if (st.record)
    o << ", expected action " << format_floats(values(view.find(TensorRole::kSelfTestOutput)));
  if (check.ok()) o << ": pass (worst error " << format_float(check.worst_error) << ")";
  o << "\n  runtime       ";
  if (check.prepare.ok() && check.open.ok())
    o << "arena " << check.arena_bytes << " bytes (Policy::arena_bytes)";
  if (!check.ok()) o << (check.prepare.ok() ? "; " : "") << "REFUSED: " << check.first_error();
  o << "\n";
  Model model;
  can::IoBinding binding;
  if (view.has_io_section() && prepare_model(view, &model).ok() &&
      can::prepare_io_binding(view, model, &binding).ok())
    describe_binding(o, binding);
  describe_container(o, view);
  return {o.str(), check.ok(), check.first_error()};
}

}  // namespace flipnet::tools
