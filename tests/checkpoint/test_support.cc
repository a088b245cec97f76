#include "tests/checkpoint/test_support.h"

#include <zip.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>

namespace flipnet::tools::testing {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) {
  return std::string(FLIPNET_CHECKPOINT_FIXTURES) + "/" + name;
}

std::string third_party_fixture(const std::string& name) {
  return std::string(FLIPNET_THIRD_PARTY_FIXTURES) + "/" + name;
}

const nlohmann::json& expected_json() {
  static const nlohmann::json parsed = [] {
    std::ifstream in(fixture("expected.json"));
    if (!in) throw std::runtime_error("cannot open " + fixture("expected.json"));
    return nlohmann::json::parse(in);
  }();
  return parsed;
}

void check_matches_expected(const std::string& fixture_name, const TensorMap& tensors) {
  INFO("fixture " << fixture_name);
  REQUIRE(expected_json().contains(fixture_name));
  const nlohmann::json& expected = expected_json().at(fixture_name).at("tensors");
  CHECK(tensors.size() == expected.size());
  for (const auto& item : expected.items()) {
    INFO("tensor " << item.key());
    const auto found = tensors.find(item.key());
    REQUIRE(found != tensors.end());
    const Tensor& tensor = found->second;
    CHECK(tensor.shape == item.value().at("shape").get<std::vector<int64_t>>());
    CHECK(tensor.source_dtype == item.value().at("dtype").get<std::string>());
    const auto values = item.value().at("values").get<std::vector<double>>();
    REQUIRE(tensor.values.size() == values.size());
    CHECK(static_cast<int64_t>(values.size()) == tensor.numel());
    size_t mismatches = 0;
    for (size_t i = 0; i < values.size(); ++i) {
      // Bit-for-bit: -0.0 and subnormals must survive the widening too.
      if (std::memcmp(&values[i], &tensor.values[i], sizeof(double)) != 0) {
        if (mismatches++ < 5) {
          UNSCOPED_INFO("element " << i << ": expected " << values[i] << ", read "
                                   << tensor.values[i]);
        }
      }
    }
    CHECK(mismatches == 0);
  }
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_text(const std::string& path, const std::string& text) {
  write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
}

ScratchDir::ScratchDir() {
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    root_ = fs::temp_directory_path() / ("flipnet_checkpoint_test_" + std::to_string(device()));
    if (fs::create_directory(root_)) return;
  }
  throw std::runtime_error("cannot create a scratch folder");
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

std::vector<uint8_t> make_stored_zip(
    const std::vector<std::pair<std::string, std::vector<uint8_t>>>& entries) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* memory = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (memory == nullptr) throw std::runtime_error("zip_source_buffer_create failed");
  zip_source_keep(memory);  // read the finished archive back after zip_close
  zip_t* archive = zip_open_from_source(memory, ZIP_TRUNCATE, &error);
  if (archive == nullptr) {
    zip_source_free(memory);
    throw std::runtime_error("zip_open_from_source failed");
  }
  for (const auto& [name, bytes] : entries) {
    zip_source_t* data = zip_source_buffer(archive, bytes.data(), bytes.size(), 0);
    const zip_int64_t index =
        data == nullptr ? -1 : zip_file_add(archive, name.c_str(), data, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      if (data != nullptr) zip_source_free(data);
      zip_discard(archive);
      zip_source_free(memory);
      throw std::runtime_error("zip_file_add failed for " + name);
    }
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0);
  }
  if (zip_close(archive) != 0) {
    zip_discard(archive);
    zip_source_free(memory);
    throw std::runtime_error("zip_close failed");
  }
  zip_stat_t stat;
  zip_stat_init(&stat);
  std::vector<uint8_t> out;
  if (zip_source_stat(memory, &stat) == 0 && zip_source_open(memory) == 0) {
    out.resize(static_cast<size_t>(stat.size));
    const zip_int64_t n = zip_source_read(memory, out.data(), out.size());
    zip_source_close(memory);
    if (n != static_cast<zip_int64_t>(out.size())) out.clear();
  }
  zip_source_free(memory);
  if (out.empty()) throw std::runtime_error("cannot read the written zip back");
  return out;
}

std::vector<std::pair<std::string, std::vector<uint8_t>>> read_zip_entries(
    const std::vector<uint8_t>& zip_bytes) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(zip_bytes.data(), zip_bytes.size(), 0, &error);
  zip_t* archive = source == nullptr ? nullptr : zip_open_from_source(source, ZIP_RDONLY, &error);
  if (archive == nullptr) {
    if (source != nullptr) zip_source_free(source);
    throw std::runtime_error("not a zip");
  }
  std::vector<std::pair<std::string, std::vector<uint8_t>>> entries;
  const zip_int64_t count = zip_get_num_entries(archive, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    zip_stat_t stat;
    zip_stat_index(archive, static_cast<zip_uint64_t>(i), 0, &stat);
    std::vector<uint8_t> bytes(static_cast<size_t>(stat.size));
    zip_file_t* file = zip_fopen_index(archive, static_cast<zip_uint64_t>(i), 0);
    if (file != nullptr) {
      zip_fread(file, bytes.data(), bytes.size());
      zip_fclose(file);
    }
    entries.emplace_back(stat.name, std::move(bytes));
  }
  zip_discard(archive);
  return entries;
}

}  // namespace flipnet::tools::testing
