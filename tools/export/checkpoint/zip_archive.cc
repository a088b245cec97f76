#include "tools/export/checkpoint/zip_archive.h"

#include <zip.h>

#include <set>

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

std::string libzip_message(zip_error_t* error) {
  const char* text = zip_error_strerror(error);
  return text != nullptr ? text : "unknown libzip error";
}

}  // namespace

ZipArchive::ZipArchive(const std::vector<uint8_t>& bytes, std::string display_name)
    : display_name_(std::move(display_name)), archive_size_(bytes.size()) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (source == nullptr) {
    const std::string message = libzip_message(&error);
    zip_error_fini(&error);
    throw ToolError(display_name_ + ": cannot read zip: " + message);
  }
  // ZIP_CHECKCONS makes libzip compare local headers with the central directory.
  archive_ = zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error);
  if (archive_ == nullptr) {
    const std::string message = libzip_message(&error);
    zip_source_free(source);
    zip_error_fini(&error);
    throw ToolError(display_name_ + ": not a readable zip archive (" + message + ")");
  }
  zip_error_fini(&error);

  try {
    const zip_int64_t count = zip_get_num_entries(archive_, 0);
    if (count <= 0) throw ToolError(display_name_ + ": zip archive has no entries");
    std::set<std::string> seen;
    for (zip_int64_t i = 0; i < count; ++i) {
      const char* raw = zip_get_name(archive_, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW);
      if (raw == nullptr)
        throw ToolError(display_name_ + ": zip entry " + std::to_string(i) +
                        " has no readable name");
      const std::string name = raw;
      if (!seen.insert(name).second) {
        throw ToolError(display_name_ + ": zip entry '" + printable(name) + "' appears twice");
      }
      if (i == 0) {
        // PyTorchStreamReader takes the archive prefix from the first entry.
        const size_t slash = name.find('/');
        if (slash == std::string::npos) {
          throw ToolError(display_name_ + ": first zip entry '" + printable(name) +
                          "' has no folder; a torch.save zip keeps its records under one folder");
        }
        prefix_ = name.substr(0, slash + 1);
      }
      if (name.compare(0, prefix_.size(), prefix_) == 0) {
        records_.emplace(name.substr(prefix_.size()), static_cast<uint64_t>(i));
      }
    }
  } catch (...) {
    zip_discard(archive_);
    throw;
  }
}

ZipArchive::~ZipArchive() {
  if (archive_ != nullptr) zip_discard(archive_);
}

std::string ZipArchive::place(const std::string& name) const {
  return display_name_ + ": zip record '" + printable(prefix_ + name) + "'";
}

std::vector<std::string> ZipArchive::record_names() const {
  std::vector<std::string> names;
  for (const auto& entry : records_) names.push_back(entry.first);
  return names;
}

std::optional<uint64_t> ZipArchive::record_size(const std::string& name) const {
  const auto it = records_.find(name);
  if (it == records_.end()) return std::nullopt;
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat_index(archive_, it->second, 0, &stat) != 0 || (stat.valid & ZIP_STAT_SIZE) == 0) {
    return std::nullopt;
  }
  return stat.size;
}

std::vector<uint8_t> ZipArchive::read_record(const std::string& name) const {
  const auto it = records_.find(name);
  if (it == records_.end()) throw ToolError(place(name) + " is missing");
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat_index(archive_, it->second, 0, &stat) != 0) {
    throw ToolError(place(name) + ": cannot stat: " + zip_strerror(archive_));
  }
  const zip_uint64_t needed = ZIP_STAT_SIZE | ZIP_STAT_COMP_SIZE | ZIP_STAT_COMP_METHOD |
                              ZIP_STAT_ENCRYPTION_METHOD | ZIP_STAT_CRC;
  if ((stat.valid & needed) != needed) {
    throw ToolError(place(name) + ": central directory entry is incomplete");
  }
  if (stat.encryption_method != ZIP_EM_NONE) throw ToolError(place(name) + " is encrypted");
  if (stat.comp_method != ZIP_CM_STORE) {
    throw ToolError(place(name) + " is compressed (zip method " + std::to_string(stat.comp_method) +
                    "); torch.save writes uncompressed (STORED) records only; save the file "
                    "again with torch.save, or re-zip it without compression (zip -0)");
  }
  // A STORED record cannot be larger than the archive; checked before allocating.
  if (stat.size != stat.comp_size || stat.size > archive_size_) {
    throw ToolError(place(name) + ": size " + std::to_string(stat.size) +
                    " does not fit the archive (" + std::to_string(archive_size_) + " bytes)");
  }

  zip_file_t* file = zip_fopen_index(archive_, it->second, 0);
  if (file == nullptr) {
    throw ToolError(place(name) + ": cannot open: " + zip_strerror(archive_));
  }
  std::vector<uint8_t> bytes(static_cast<size_t>(stat.size));
  size_t done = 0;
  std::string failure;
  while (done < bytes.size()) {
    const zip_int64_t n = zip_fread(file, bytes.data() + done, bytes.size() - done);
    if (n <= 0) {
      failure = n < 0 ? zip_file_strerror(file) : "ends early";
      break;
    }
    done += static_cast<size_t>(n);
  }
  if (failure.empty()) {
    // libzip verifies the CRC when the read reaches the end of the entry.
    char extra;
    const zip_int64_t n = zip_fread(file, &extra, 1);
    if (n > 0) {
      failure = "is longer than its central directory size";
    } else if (n < 0) {
      const int code = zip_error_code_zip(zip_file_get_error(file));
      if (!(code == ZIP_ER_CRC && stat.crc == 0)) failure = zip_file_strerror(file);
    }
  }
  zip_fclose(file);
  if (!failure.empty()) throw ToolError(place(name) + ": " + failure);
  return bytes;
}

}  // namespace flipnet::tools
