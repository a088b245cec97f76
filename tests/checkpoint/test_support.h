// Shared helpers of the checkpoint tests: fixture paths, expected values, scratch folders and an
// in-memory zip writer for mutated pickles.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools::testing {

std::string fixture(const std::string& name);              // tests/checkpoint/fixtures/<name>
std::string third_party_fixture(const std::string& name);  // tests/fixtures/third_party/<name>

// fixtures/expected.json, parsed once.
const nlohmann::json& expected_json();

// Every tensor of `tensors` matches expected.json's entry for `fixture_name` bit for bit
// (shape, source dtype, values), and there are no others.
void check_matches_expected(const std::string& fixture_name, const TensorMap& tensors);

std::vector<uint8_t> read_bytes(const std::string& path);
void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes);
void write_text(const std::string& path, const std::string& text);

// A fresh folder under the system temp dir, removed with everything in it on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string path(const std::string& name = "") const { return (root_ / name).string(); }

 private:
  std::filesystem::path root_;
};

// A STORED zip of (entry name, bytes), written by libzip, returned as bytes.
std::vector<uint8_t> make_stored_zip(
    const std::vector<std::pair<std::string, std::vector<uint8_t>>>& entries);

// The entries of a zip (name, bytes), read with libzip.
std::vector<std::pair<std::string, std::vector<uint8_t>>> read_zip_entries(
    const std::vector<uint8_t>& zip_bytes);

}  // namespace flipnet::tools::testing
