// LoadedPolicy, the loader of flipnet-replay, flipnet-latency, flipnet-sim and the ECU firmware,
// checks before it works: a file's header before the rest of it (no 3 GiB read for a file that is
// no blob, or not the blob its header declares, or larger than kMaxBlobFileBytes), the
// self-test's rows and work before any step (runtime/self_test_budget.h), and the I/O section
// whenever it is present, each refusal naming its limit or section.
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/blob_format.h"
#include "runtime/crc32.h"

namespace {

using flipnet::linux_port::LoadedPolicy;
namespace blob = flipnet::blob;

// 16-byte aligned bytes, as LoadedPolicy::open requires.
class Bytes {
 public:
  explicit Bytes(size_t size) : storage_(size + 16, 0), size_(size) {}
  uint8_t* data() {
    const auto address = reinterpret_cast<uintptr_t>(storage_.data());
    return storage_.data() + (16 - address % 16) % 16;
  }
  size_t size() const { return size_; }
  template <typename T>
  void put(size_t offset, const T& value) {
    std::memcpy(data() + offset, &value, sizeof value);
  }
  template <typename T>
  T get(size_t offset) {
    T value;
    std::memcpy(&value, data() + offset, sizeof value);
    return value;
  }
  void seal() { put<uint32_t>(blob::kCrcFieldOffset, flipnet::blob_checksum(data(), size_)); }

 private:
  std::vector<uint8_t> storage_;
  size_t size_;
};

size_t align(size_t n) {
  return (n + 15) / 16 * 16;
}

// A valid MLP blob made field by field (docs/blob-format.md): widths [obs_dim, hidden..., action],
// zero weights and biases, and `rows` zero observations whose expected action is 0.
Bytes mlp_blob(const std::vector<uint32_t>& widths, uint32_t rows) {
  const auto layers = static_cast<uint32_t>(widths.size() - 1);
  std::vector<blob::TensorRecord> tensors;
  const auto tensor = [&](blob::TensorRole role, uint32_t index, uint32_t r, uint32_t c) {
    blob::TensorRecord t{};
    t.role = static_cast<uint32_t>(role), t.index = index, t.rows = r, t.cols = c;
    t.dtype = static_cast<uint32_t>(blob::DataType::kFloat32), t.bytes = 4 * r * c;
    tensors.push_back(t);
  };
  for (uint32_t i = 0; i < layers; ++i) {
    tensor(blob::TensorRole::kLayerWeight, i, widths[i + 1], widths[i]);
    tensor(blob::TensorRole::kLayerBias, i, widths[i + 1], 1);
  }
  tensor(blob::TensorRole::kSelfTestInput, 0, rows, widths.front());
  tensor(blob::TensorRole::kSelfTestOutput, 0, 1, widths.back());
  const uint32_t model_at = 128, layers_at = 256;
  const size_t tensors_at = align(layers_at + sizeof(blob::LayerRecord) * layers);
  const size_t weights_at = align(tensors_at + sizeof(blob::TensorRecord) * tensors.size());
  size_t end = weights_at;
  for (blob::TensorRecord& t : tensors) {
    t.offset = static_cast<uint32_t>(end);
    end = align(end + t.bytes);
  }
  Bytes b(end);
  blob::Header h{};
  std::memcpy(h.magic, blob::kMagic, sizeof h.magic);
  h.version_major = blob::kVersionMajor, h.version_minor = blob::kVersionMinor;
  h.byte_order_mark = blob::kByteOrderMark, h.header_bytes = uint32_t{sizeof h};
  h.blob_bytes = static_cast<uint32_t>(end), h.section_count = 4, h.section_table_offset = 64;
  b.put(0, h);
  const blob::SectionRecord sections[] = {
      {static_cast<uint32_t>(blob::SectionKind::kModel), model_at, 128, 1},
      {static_cast<uint32_t>(blob::SectionKind::kLayers), layers_at,
       static_cast<uint32_t>(sizeof(blob::LayerRecord) * layers), layers},
      {static_cast<uint32_t>(blob::SectionKind::kTensors), static_cast<uint32_t>(tensors_at),
       static_cast<uint32_t>(sizeof(blob::TensorRecord) * tensors.size()),
       static_cast<uint32_t>(tensors.size())},
      {static_cast<uint32_t>(blob::SectionKind::kWeights), static_cast<uint32_t>(weights_at),
       static_cast<uint32_t>(end - weights_at), 0}};
  for (size_t i = 0; i < 4; ++i) b.put(64 + 16 * i, sections[i]);
  blob::ModelRecord m{};
  m.architecture = static_cast<uint32_t>(blob::Architecture::kMlp);
  m.source_architecture = static_cast<uint32_t>(blob::SourceArchitecture::kMlp);
  m.obs_dim = widths.front(), m.obs_len = 1, m.action_dim = widths.back();
  m.policy_layer_count = layers, m.self_test_tolerance = 1e-4f;
  b.put(model_at, m);
  for (uint32_t i = 0; i < layers; ++i) {
    blob::LayerRecord l{};
    l.index = i, l.inputs = widths[i], l.outputs = widths[i + 1];
    l.activation = static_cast<uint32_t>(blob::Activation::kRelu);
    b.put(layers_at + sizeof l * i, l);
  }
  for (size_t i = 0; i < tensors.size(); ++i)
    b.put(tensors_at + sizeof(blob::TensorRecord) * i, tensors[i]);
  b.seal();
  return b;
}

std::string open_error(Bytes& bytes, bool self_test) {
  LoadedPolicy loaded;
  char error[512] = "";
  if (loaded.open(flipnet::ByteSpan(bytes.data(), bytes.size()), self_test, error, sizeof error))
    return "";
  return error;
}

std::string temporary_path(const char* name) {
  return std::string(FLIPNET_PORT_TEST_DIR) + "/" + name;
}

std::string load_error(const std::string& path) {
  LoadedPolicy loaded;
  char error[512] = "";
  if (loaded.load(path.c_str(), true, error, sizeof error)) return "";
  return error;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

TEST_CASE("a valid blob built here loads and passes its self-test") {
  Bytes small = mlp_blob({1, 16, 1}, 16);
  CHECK(open_error(small, true).empty());
}

TEST_CASE("10^5 self-test rows are refused at prepare, before any of them runs") {
  // 300 us a step: the old loader ran these for 42 s.
  Bytes hostile = mlp_blob({1, 2048, 2048, 1}, 100000);
  const auto start = std::chrono::steady_clock::now();
  CHECK(open_error(hostile, true) ==
        "blob: self-test is larger than the runtime runs at load (self-test rows 100000; the "
        "limit is 8192)");
  CHECK(open_error(hostile, false).find("self-test rows 100000") != std::string::npos);
  CHECK(seconds_since(start) < 10.0);
}

TEST_CASE("self-test rows under their limit but over the work limit are refused") {
  Bytes hostile = mlp_blob({1, 2048, 2048, 1}, 8192);
  CHECK(open_error(hostile, true) ==
        "blob: self-test is larger than the runtime runs at load (self-test multiply-adds (rows "
        "x step) 34393325568; the limit is 4294967296)");
}

TEST_CASE("an I/O section claiming 2^32-1 messages is refused, self-test or not") {
  std::ifstream in(std::string(FLIPNET_SOURCE_DIR) + "/models/double-integrator/flipnet.flip",
                   std::ios::binary);
  const std::vector<char> file((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  REQUIRE(!file.empty());
  Bytes bytes(file.size());
  std::memcpy(bytes.data(), file.data(), file.size());
  {
    LoadedPolicy intact;
    REQUIRE(intact.open(flipnet::ByteSpan(bytes.data(), bytes.size()), true));
    CHECK(intact.io_binding().prepared());
  }
  const auto count = bytes.get<uint32_t>(24), table = bytes.get<uint32_t>(28);
  for (uint32_t i = 0; i < count; ++i) {
    if (bytes.get<uint32_t>(table + 16 * i) == static_cast<uint32_t>(blob::SectionKind::kIo))
      bytes.put<uint32_t>(bytes.get<uint32_t>(table + 16 * i + 4),
                          0xFFFFFFFFu);  // IoHeader.message_count
  }
  bytes.seal();
  const std::string expected =
      "blob: I/O section (CAN binding): dimension is zero or too large (I/O message count "
      "#4294967295)";
  CHECK(open_error(bytes, false) == expected);
  CHECK(open_error(bytes, true) == expected);
  const std::string path = temporary_path("io_message_count.flip");
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  CHECK(load_error(path) ==
        path +
            ": I/O section (CAN binding): dimension is zero or too large (I/O message count "
            "#4294967295)");
  std::remove(path.c_str());
}

// A sparse 3 GiB file starting with `head`.
std::string sparse_file(const char* name, const std::vector<uint8_t>& head) {
  const std::string path = temporary_path(name);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::write(fd, head.data(), head.size()) == static_cast<ssize_t>(head.size()));
  REQUIRE(::ftruncate(fd, off_t{3} << 30) == 0);
  ::close(fd);
  return path;
}

TEST_CASE("a 3 GiB file is refused from its header, none of the rest read") {
  Bytes blob = mlp_blob({1, 4, 1}, 4);
  std::vector<uint8_t> header(blob.data(), blob.data() + 64);
  const long rss_before = peak_rss_kib();
  const auto start = std::chrono::steady_clock::now();

  const std::string zeros = sparse_file("sparse_zeros.flip", {});
  CHECK(load_error(zeros) == zeros + ": not a FlipNet blob (bad magic in the header)");
  const std::string after = sparse_file("sparse_after_blob.flip", header);
  CHECK(load_error(after) == after + ": the header declares a " + std::to_string(blob.size()) +
                                 "-byte blob, but the file has 3221225472 bytes");
  const uint32_t three_gib = uint32_t{3} << 30;
  std::memcpy(header.data() + 20, &three_gib, sizeof three_gib);
  const std::string claims = sparse_file("sparse_claims_it.flip", header);
  CHECK(load_error(claims) == claims + ": blob file size 3221225472 bytes; the limit is " +
                                  std::to_string(flipnet::linux_port::kMaxBlobFileBytes));

  CHECK(seconds_since(start) < 10.0);
  CHECK(peak_rss_kib() - rss_before < 64 * 1024);  // the old loader read 3 GB
  for (const std::string& path : {zeros, after, claims}) std::remove(path.c_str());
}

TEST_CASE("files shorter than a header are refused as BlobView names them") {
  const std::string path = temporary_path("short.flip");
  std::ofstream(path, std::ios::binary) << "FLIPNET";
  CHECK(load_error(path) == path + ": not a FlipNet blob (bad magic in the header)");
  std::ofstream(path, std::ios::binary).write("FLIPNET\0xxxx", 12);
  CHECK(load_error(path) ==
        path + ": blob is truncated: shorter than its header or size field (header)");
  std::remove(path.c_str());
}

}  // namespace
