// Writes the small blobs the flipnet-sim CLI tests need into DIR (tests/sim/CMakeLists.txt):
//   mlp_2x1.flip   MLP 2-16-1, tanh: a baseline that fits both plants
//   flipnet_3x1.flip  FlipNet with obs_dim 3: wrong for every plant (obs_dim 2)
//   mlp_2x2.flip   MLP 2-8-2: wrong action_dim
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/test_models.h"
#include "tools/export/exporter.h"

namespace {

using namespace flipnet::tools;

bool write(const std::string& path, const TensorMap& tensors, ExportOptions options) {
  const ExportResult result = export_from_source(testing::source_of(tensors), options);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(result.blob.data()),
            static_cast<std::streamsize>(result.blob.size()));
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_sim_test_blobs DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  testing::Rng rng(2025);
  ExportOptions mlp;
  mlp.arch = ArchFlag::kMlp;
  mlp.activation = flipnet::blob::Activation::kTanh;
  mlp.output_activation = flipnet::blob::Activation::kTanh;
  TensorMap baseline, wide_action;
  testing::add_linear_chain(&baseline, "", {2, 16, 1}, rng);
  testing::add_linear_chain(&wide_action, "", {2, 8, 2}, rng);
  ExportOptions flipnet;
  flipnet.activation = flipnet::blob::Activation::kGelu;
  const TensorMap three =
      testing::flipnet_tensors(4, 3, {8}, 1, true, testing::TestNorm::kNone, rng);
  const bool ok = write(dir + "/mlp_2x1.flip", baseline, mlp) &&
                  write(dir + "/mlp_2x2.flip", wide_action, mlp) &&
                  write(dir + "/flipnet_3x1.flip", three, flipnet);
  return ok ? 0 : 1;
}
