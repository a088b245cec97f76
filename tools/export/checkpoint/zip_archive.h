// A torch.save zip (>= 1.6) held in memory, read through libzip: records are addressed by their
// name below the archive prefix ("data.pkl", "data/0", "byteorder").
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

struct zip;

namespace flipnet::tools {

class ZipArchive {
 public:
  // `bytes` must outlive the archive (libzip reads it in place). `display_name` starts every
  // error message. Throws ToolError if libzip cannot open the central directory, the first entry
  // has no '/' (no archive prefix), or two entries share a name.
  ZipArchive(const std::vector<uint8_t>& bytes, std::string display_name);
  ~ZipArchive();
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  // The folder of the first entry including its '/', e.g. "apprfunc_1000/" or "archive/".
  const std::string& prefix() const { return prefix_; }
  const std::string& display_name() const { return display_name_; }

  // Record names relative to the prefix; entries outside the prefix are not records.
  std::vector<std::string> record_names() const;
  bool has_record(const std::string& name) const { return records_.count(name) != 0; }

  // Uncompressed size from the central directory (local headers of torch files say 0).
  std::optional<uint64_t> record_size(const std::string& name) const;

  // The record's bytes. Throws ToolError if it is missing, compressed or encrypted (torch.save
  // writes STORED entries only; refusing others also rules out zip bombs), or its CRC does not
  // match. A CRC of 0 on a non-empty record is accepted: torch >= 2.6 with compute_crc32=False
  // writes 0 for "not computed", and torch.load never checks CRCs.
  std::vector<uint8_t> read_record(const std::string& name) const;

 private:
  std::string place(const std::string& name) const;

  std::string display_name_;
  uint64_t archive_size_ = 0;
  zip* archive_ = nullptr;
  std::string prefix_;
  std::map<std::string, uint64_t> records_;  // record name -> libzip entry index
};

}  // namespace flipnet::tools
