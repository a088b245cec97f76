// Fuzz target: checkpoint bytes through the whole exporter, as `flipnet-export CHECKPOINT -o
// MODEL.flip --activation relu` runs it: export_blob, the entry flipnet-export's main calls
// (read_checkpoint: a torch.save zip or safetensors by its first bytes; key layout detection;
// model spec; self-test; blob plan; serialisation; the runtime's check of the blob). export_blob
// reads a path, as main does, so the bytes are written to one file of this process in TMPDIR
// first, a page-cache write of at most the input's size. A blob it returns must open, prepare and
// init in the runtime; any refusal must be a ToolError with a message.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "runtime/blob_view.h"
#include "runtime/model.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/tool_input.h"
#include "tools/export/exporter.h"

namespace {

const std::string& checkpoint_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string p = std::string(dir != nullptr && dir[0] != '\0' ? dir : "/tmp") +
                    "/flipnet-fuzz-export-" + std::to_string(::getpid()) + ".pt";
    std::atexit([] { std::remove(checkpoint_path().c_str()); });
    return p;
  }();
  return path;
}

bool write_checkpoint(const uint8_t* data, size_t size) {
  FILE* file = std::fopen(checkpoint_path().c_str(), "wb");
  if (file == nullptr) return false;
  const bool written = std::fwrite(data, 1, size, file) == size;
  return std::fclose(file) == 0 && written;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!write_checkpoint(data, size)) {
    std::perror(checkpoint_path().c_str());
    std::abort();  // the harness itself failed: not the input's fault, but no run is valid
  }
  flipnet::tools::ExportOptions options;
  options.input = checkpoint_path();
  // FlipNet and plain MLP checkpoints need the hidden activation; every seed exports with it.
  options.activation = flipnet::blob::Activation::kRelu;
  flipnet::testing::expect_tool_error_or_success([&] {
    const flipnet::tools::ExportResult result = flipnet::tools::export_blob(options);
    flipnet::testing::AlignedInput blob(result.blob.data(), result.blob.size());
    flipnet::BlobView view;
    FLIPNET_FUZZ_REQUIRE(flipnet::BlobView::open({blob.data(), blob.size()}, &view).ok());
    flipnet::Model model;
    FLIPNET_FUZZ_REQUIRE(flipnet::prepare_model(view, &model).ok());
    FLIPNET_FUZZ_REQUIRE(model.obs_dim == result.spec.obs_dim);
    FLIPNET_FUZZ_REQUIRE(model.action_dim == result.spec.action_dim);
  });
  return 0;
}
