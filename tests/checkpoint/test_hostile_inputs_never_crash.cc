// Truncated and bit-flipped files must end in a value or a ToolError; never a crash, a hang, an
// unbounded allocation or any other exception. Meant to run under ASan/UBSan
// (-DFLIPNET_SANITIZE=ON); the mutations are seeded so failures reproduce.
#include <catch2/catch.hpp>
#include <random>

#include "tests/checkpoint/test_support.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/pickle_machine.h"
#include "tools/export/checkpoint/safetensors_file.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

namespace flipnet::tools {
namespace {

// Runs `read`; a ToolError is a fine outcome, anything else escapes and fails the test.
template <typename Read>
bool survives(Read&& read) {
  try {
    read();
    return true;
  } catch (const ToolError&) {
    return false;
  }
}

std::vector<size_t> prefix_lengths(size_t size) {
  std::vector<size_t> lengths;
  for (size_t n = 0; n < size; n += n < 200 ? 1 : 7) lengths.push_back(n);
  return lengths;
}

std::vector<uint8_t> flipped(std::vector<uint8_t> bytes, std::mt19937& rng, int flips) {
  std::uniform_int_distribution<size_t> where(0, bytes.size() - 1);
  std::uniform_int_distribution<int> what(0, 255);
  for (int i = 0; i < flips; ++i) {
    // Half the time a whole random byte, half a single bit.
    uint8_t& byte = bytes[where(rng)];
    if (what(rng) & 1) {
      byte = static_cast<uint8_t>(what(rng));
    } else {
      byte ^= static_cast<uint8_t>(1u << (what(rng) & 7));
    }
  }
  return bytes;
}

TEST_CASE("hostile: every prefix of a torch zip") {
  const std::vector<uint8_t> file = testing::read_bytes(testing::fixture("mlp_state_dict.pt"));
  size_t accepted = 0;
  for (size_t n : prefix_lengths(file.size())) {
    const std::vector<uint8_t> prefix(file.begin(), file.begin() + static_cast<std::ptrdiff_t>(n));
    accepted += survives([&] { read_torch_zip(prefix, "prefix.pt"); });
  }
  CHECK(accepted == 0);  // the central directory is at the end
  CHECK(survives([&] { read_torch_zip(file, "whole.pt"); }));
}

TEST_CASE("hostile: every prefix of a safetensors file") {
  const std::vector<uint8_t> file = testing::read_bytes(testing::fixture("good.safetensors"));
  for (size_t n : prefix_lengths(file.size())) {
    const std::vector<uint8_t> prefix(file.begin(), file.begin() + static_cast<std::ptrdiff_t>(n));
    CHECK_FALSE(survives([&] { read_safetensors(prefix, "prefix.safetensors"); }));
  }
}

TEST_CASE("hostile: every prefix of data.pkl") {
  for (const char* name : {"mlp_state_dict.pt", "mlp_protocol4.pt", "views.pt"}) {
    std::vector<uint8_t> pickle;
    for (const auto& [entry, bytes] :
         testing::read_zip_entries(testing::read_bytes(testing::fixture(name)))) {
      if (entry.size() >= 8 && entry.compare(entry.size() - 8, 8, "data.pkl") == 0) pickle = bytes;
    }
    REQUIRE_FALSE(pickle.empty());
    for (size_t n = 0; n < pickle.size(); ++n) {  // every length: STOP is the last byte
      CHECK_FALSE(survives([&] { unpickle(pickle.data(), n, "prefix.pkl"); }));
    }
  }
}

TEST_CASE("hostile: random byte flips in whole files") {
  std::mt19937 rng(20240601);
  for (const char* name :
       {"mlp_state_dict.pt", "views.pt", "pytorch2_records.pt", "good.safetensors"}) {
    const std::vector<uint8_t> file = testing::read_bytes(testing::fixture(name));
    for (int round = 0; round < 600; ++round) {
      const std::vector<uint8_t> bytes = flipped(file, rng, 1 + round % 4);
      survives([&] { read_torch_zip(bytes, "flipped.pt"); });
      survives([&] { read_safetensors(bytes, "flipped.safetensors"); });
    }
  }
}

// Flips inside data.pkl or a storage, re-zipped with correct CRCs so the mutation reaches the
// unpickler and the tensor builder instead of stopping at the zip's CRC check.
TEST_CASE("hostile: random flips inside data.pkl, re-zipped") {
  std::mt19937 rng(77);
  for (const char* name : {"mlp_state_dict.pt", "views.pt", "mlp_protocol4.pt", "batchnorm.pt"}) {
    const auto entries = testing::read_zip_entries(testing::read_bytes(testing::fixture(name)));
    size_t pickle_index = entries.size();
    for (size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].first.find("data.pkl") != std::string::npos) pickle_index = i;
    }
    REQUIRE(pickle_index < entries.size());
    for (int round = 0; round < 400; ++round) {
      auto mutated = entries;
      mutated[pickle_index].second = flipped(mutated[pickle_index].second, rng, 1 + round % 3);
      const std::vector<uint8_t>& pickle = mutated[pickle_index].second;
      survives([&] { unpickle(pickle.data(), pickle.size(), "flipped.pkl"); });
      if (round % 4 == 0) {
        const std::vector<uint8_t> zip = testing::make_stored_zip(mutated);
        survives([&] { read_torch_zip(zip, "flipped.pt"); });
      }
    }
  }
}

TEST_CASE("hostile: random opcode soup") {
  // Bytes drawn from the supported opcodes and small operands: deep in the state machine.
  const uint8_t alphabet[] = {0x80, 0x02, 0x04, 'c',  '\n', 'q',  'r',  'h',  'j',  '(',
                              ')',  '}',  ']',  't',  0x85, 0x86, 0x87, 'X',  0x8c, 'K',
                              'M',  'J',  0x88, 0x89, 'N',  'Q',  'R',  'b',  's',  'u',
                              'a',  'e',  0x94, 0x93, 0x8a, 'G',  0x00, 0x01, 0xff, '.'};
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> pick(0, sizeof alphabet - 1);
  std::uniform_int_distribution<size_t> length(1, 64);
  for (int round = 0; round < 5000; ++round) {
    std::vector<uint8_t> bytes(length(rng));
    for (uint8_t& b : bytes) b = alphabet[pick(rng)];
    survives([&] { unpickle(bytes.data(), bytes.size(), "soup.pkl"); });
  }
}

}  // namespace
}  // namespace flipnet::tools
