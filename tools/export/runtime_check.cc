#include "tools/export/runtime_check.h"

#include "runtime/blob_view.h"
#include "runtime/can/io_binding.h"
#include "runtime/model.h"
#include "runtime/policy.h"
#include "tools/common/aligned_bytes.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {

std::string status_text(const flipnet::Status& status) {
  char buffer[256];
  return format_status(status, buffer, sizeof buffer);
}

std::string RuntimeCheck::first_error() const {
  if (!open.ok()) return "BlobView::open: " + status_text(open);
  if (!prepare.ok()) return "prepare_model: " + status_text(prepare);
  if (!init.ok()) return "Policy::init: " + status_text(init);
  if (!self_test.ok()) return "Policy::run_self_test: " + status_text(self_test);
  if (!binding.ok()) return "prepare_io_binding: " + status_text(binding);
  return "";
}

RuntimeCheck check_with_runtime(const uint8_t* data, size_t size) {
  RuntimeCheck check;
  const AlignedBytes bytes(data, size);
  BlobView view;
  check.open = BlobView::open(bytes.span(), &view);
  if (!check.open.ok()) return check;
  Model model;
  check.prepare = prepare_model(view, &model);
  if (!check.prepare.ok()) return check;
  if (view.has_io_section()) {
    can::IoBinding binding;
    check.binding = can::prepare_io_binding(view, model, &binding);
  }
  check.arena_bytes = Policy::arena_bytes(model);
  if (check.arena_bytes == 0) {
    check.init = Status::Error(ErrorCode::kFftUnsupported, "Policy::arena_bytes is 0");
    return check;
  }
  AlignedBytes arena(check.arena_bytes);
  Policy policy;
  check.init = policy.init(model, arena.mutable_span());
  if (!check.init.ok()) return check;
  check.self_test = policy.run_self_test(&check.worst_error);
  return check;
}

void require_runtime_accepts(const uint8_t* data, size_t size, const std::string& what) {
  const RuntimeCheck check = check_with_runtime(data, size);
  if (!check.ok()) throw ToolError(what + ": the runtime rejects it: " + check.first_error());
}

}  // namespace flipnet::tools
