// read_checkpoint: recognises each format by its bytes (never the extension), reports the format
// and the SHA-256 of the file it read, and dispatches GOPS run folders.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "tests/checkpoint/test_support.h"
#include "tools/common/file_bytes.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/checkpoint/sha256_hex.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;
namespace fs = std::filesystem;

std::string expected_sha(const std::string& name) {
  return testing::expected_json().at(name).at("sha256").get<std::string>();
}

TEST_CASE("reader: torch zip") {
  const CheckpointSource source = read_checkpoint(testing::fixture("mlp_state_dict.pt"));
  CHECK(source.path == testing::fixture("mlp_state_dict.pt"));
  CHECK(source.format == "torch-zip");
  CHECK(source.sha256 == expected_sha("mlp_state_dict.pt"));
  CHECK_FALSE(source.gops.has_value());
  testing::check_matches_expected("mlp_state_dict.pt", source.tensors);
}

TEST_CASE("reader: safetensors") {
  const CheckpointSource source = read_checkpoint(testing::fixture("good.safetensors"));
  CHECK(source.format == "safetensors");
  CHECK(source.sha256 == expected_sha("good.safetensors"));
  testing::check_matches_expected("good.safetensors", source.tensors);
}

TEST_CASE("reader: GOPS run folder, the hash is the .pkl's") {
  const CheckpointSource source = read_checkpoint(testing::fixture("gops_run_multi"));
  CHECK(source.format == "gops-run");
  REQUIRE(source.gops.has_value());
  CHECK(source.gops->iteration_file == "apprfunc_10000.pkl");
  CHECK(source.sha256 == expected_sha("gops_run_multi/apprfunc/apprfunc_10000.pkl"));
  REQUIRE(source.notes.size() == 1);
  CHECK_THAT(source.notes[0], Contains("GOPS run: read apprfunc_10000.pkl"));
  const CheckpointSource named =
      read_checkpoint(testing::fixture("gops_run_multi"), "apprfunc_2000.pkl");
  CHECK(named.sha256 == expected_sha("gops_run_multi/apprfunc/apprfunc_2000.pkl"));
  CHECK(named.tensors.at("policy.pi.K.K").values == std::vector<double>{2000.0});
}

TEST_CASE("reader: the extension does not matter") {
  testing::ScratchDir dir;
  fs::copy_file(testing::fixture("good.safetensors"), dir.path("weights.pt"));
  fs::copy_file(testing::fixture("mlp_state_dict.pt"), dir.path("weights.safetensors"));
  CHECK(read_checkpoint(dir.path("weights.pt")).format == "safetensors");
  CHECK(read_checkpoint(dir.path("weights.safetensors")).format == "torch-zip");
}

TEST_CASE("reader: an iteration file only makes sense for a run folder") {
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("mlp_state_dict.pt"), "apprfunc_1.pkl"),
                    Contains("can only be chosen for a GOPS run folder"));
}

TEST_CASE("reader: files above their kind's cap and folders-as-files are refused") {
  const FileKind small{"checkpoint", 1000};
  CHECK_THROWS_WITH(read_file_bytes(testing::fixture("views.pt"), small),
                    Contains("views.pt: checkpoint of ") && Contains("the limit is 1000"));
  CHECK(read_file_bytes(testing::fixture("views.pt"), FileKind{"checkpoint", 1u << 20}).size() >
        1000);
  testing::ScratchDir dir;
  CHECK_THROWS_WITH(read_file_bytes(dir.path(), kCheckpointFile), Contains("not a regular file"));
  CHECK_THROWS_WITH(read_file_bytes(dir.path("absent"), kCheckpointFile), Contains("no such file"));
}

TEST_CASE("reader: a file is read up to its declared size, and one that yields more is refused") {
  CHECK_THROWS_WITH(read_file_bytes("/proc/self/status", kJsonConfigFile),
                    Contains("/proc/self/status: JSON config yields more bytes than its declared "
                             "size of 0"));
  testing::ScratchDir dir;
  { std::ofstream(dir.path("empty.json")); }
  CHECK(read_file_bytes(dir.path("empty.json"), kJsonConfigFile).empty());
}

TEST_CASE("sha256_hex: known digests") {
  CHECK(sha256_hex({}) == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex({'a', 'b', 'c'}) ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
}  // namespace flipnet::tools
