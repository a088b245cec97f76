// Writes small safetensors checkpoints for the CLI tests (tests/export/CMakeLists.txt):
//   make_test_checkpoint OUT KIND   KIND: flipnet2d | flipnet-d2 | flipnet1d | lipsnet | mlp
#include <cstdio>
#include <fstream>
#include <string>

#include "tests/support/test_models.h"

int main(int argc, char** argv) {
  using namespace flipnet::tools::testing;
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: make_test_checkpoint OUT flipnet2d|flipnet-d2|flipnet1d|lipsnet|mlp\n");
    return 2;
  }
  const std::string kind = argv[2];
  Rng rng(2024);
  flipnet::tools::TensorMap map;
  if (kind == "flipnet2d")
    map = flipnet_tensors(4, 3, {8}, 2, true, TestNorm::kLayer, rng);
  else if (kind == "flipnet-d2")
    map = flipnet_tensors(4, 2, {8}, 1, true, TestNorm::kNone, rng);
  else if (kind == "flipnet1d")
    map = flipnet_tensors(6, 3, {8}, 1, false, TestNorm::kNone, rng);
  else if (kind == "lipsnet")
    map = lipsnet_tensors(3, {8}, 2, false, {}, false, rng);
  else if (kind == "mlp")
    add_linear_chain(&map, "", {3, 8, 2}, rng);
  else {
    std::fprintf(stderr, "make_test_checkpoint: unknown kind %s\n", kind.c_str());
    return 2;
  }
  const std::vector<uint8_t> bytes = safetensors_bytes(map);
  std::ofstream out(argv[1], std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  return out ? 0 : 1;
}
