// CRC-32/ISO-HDLC (the zip and Ethernet CRC: reflected 0xEDB88320, init and xorout 0xFFFFFFFF),
// over the whole blob. Hand-written because the runtime may link no library beyond KISS FFT and
// Eigen; check value "123456789" -> 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet {

// Feed bytes in pieces: state starts at 0 and the final state is the CRC.
uint32_t crc32_update(uint32_t crc, const uint8_t* data, size_t size);

// The blob's checksum: CRC-32 over all `size` bytes with the header's crc32 field read as zero
// (docs/blob-format.md). The writer stores it, BlobView::open recomputes it. size >= 64.
uint32_t blob_checksum(const uint8_t* blob, size_t size);

}  // namespace flipnet
