// The on-disk layout of a FlipNet blob (docs/blob-format.md is the prose version). Shared by the
// runtime, which reads it in place, and the exporter, which writes it. Every field is
// little-endian; every struct here is plain data with a fixed size checked below.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::blob {

constexpr char kMagic[8] = {'F', 'L', 'I', 'P', 'N', 'E', 'T', '\0'};
constexpr uint16_t kVersionMajor = 1;
constexpr uint16_t kVersionMinor = 0;
// Written as a native u32; read back on a big-endian machine it would differ.
constexpr uint32_t kByteOrderMark = 0x0A0B0C0Du;
// Sections and tensors start at multiples of this, so SIMD loads of weights are aligned.
constexpr uint32_t kAlignment = 16;
// Callers must hand the blob at an address aligned to this.
constexpr uint32_t kBlobAlignment = 16;
// Layers per network (policy or K): the deepest real ones have 3 (GOPS runs, humanoid 348-256-
// 256-17); the runtime's fixed-size layer tables hold 16.
constexpr uint32_t kMaxLayers = 16;
// No model uses more tensors than this (2 per layer of two networks, plus the singletons); the
// cap keeps a hostile directory from making validation quadratic in a huge count.
constexpr uint32_t kMaxTensors = 4 * kMaxLayers + 16;

constexpr uint64_t align_to_blob(uint64_t value) {
  return (value + kAlignment - 1) / kAlignment * kAlignment;
}

struct Header {
  char magic[8];
  uint16_t version_major;
  uint16_t version_minor;
  uint32_t byte_order_mark;
  uint32_t header_bytes;  // sizeof(Header)
  uint32_t blob_bytes;    // the whole blob, header included
  uint32_t section_count;
  uint32_t section_table_offset;
  uint32_t crc32;  // CRC-32 (ISO-HDLC) over all blob_bytes with this field read as zero
  uint32_t flags;  // 0
  uint8_t reserved[24];
};
constexpr uint32_t kCrcFieldOffset = 32;

// Kinds with kOptionalSectionBit set may be skipped by a runtime that does not know them; any
// other unknown kind is refused, so a newer blob never runs half-understood.
constexpr uint32_t kOptionalSectionBit = 0x8000u;
enum class SectionKind : uint32_t {
  kModel = 1,         // one ModelRecord
  kLayers = 2,        // LayerRecord[count]
  kTensors = 3,       // TensorRecord[count], a directory into kWeights
  kWeights = 4,       // raw tensor data
  kIo = 5,            // the CAN binding: records in runtime/can/io_section_format.h
                      // (required: an older runtime that cannot honour it refuses the blob)
  kMetadata = 0x8001  // UTF-8 "key=value\n" lines for people (source, hash, exporter version)
};

struct SectionRecord {
  uint32_t kind;
  uint32_t offset;  // from the blob start, multiple of kAlignment
  uint32_t bytes;
  uint32_t count;  // entries for kLayers/kTensors, 1 for kModel and kIo, 0 otherwise
};

enum class Architecture : uint32_t { kFlipNet = 1, kMlp = 2, kLipsNet = 3 };
// What the checkpoint was; the runtime needs only Architecture (a spectrally normalized MLP is
// folded into a plain MLP at export).
enum class SourceArchitecture : uint32_t {
  kFlipNet = 1,
  kMlp = 2,
  kLipsNet = 3,
  kSpectralNormMlp = 4,
};
enum class FilterKind : uint32_t {
  kNone = 0,
  kSpectral2d = 1,   // incremental 2-D Fourier filter, tensor kSpectralKernel
  kTemporalFir = 2,  // 1-D Fourier filter folded into per-feature taps, tensor kTemporalTaps
};
enum class InputNorm : uint32_t {
  kNone = 0,
  kAffine = 1,     // BatchNorm in eval, folded: x * kNormScale + kNormShift
  kLayerNorm = 2,  // over obs_dim, then x * kNormScale + kNormShift
};
enum class WindowOrder : uint32_t { kOldestFirst = 0, kNewestFirst = 1 };
// docs/policy-semantics.md section 2: zero network inputs, x_0 repeated, or only the rows
// received (rfft2 zero-fills the rest after the norm).
enum class WindowPad : uint32_t { kZeros = 0, kFirst = 1, kShortHistory = 2 };
enum class OutputMap : uint32_t { kNone = 0, kTanh = 1, kLimits = 2 };
enum class LipschitzK : uint32_t { kNone = 0, kGlobal = 1, kLocal = 2 };
enum class Activation : uint32_t {
  kIdentity = 0,
  kRelu = 1,
  kLeakyRelu = 2,  // slope 0.01
  kElu = 3,        // alpha 1
  kSelu = 4,
  kGelu = 5,  // exact, with erf
  kSilu = 6,
  kTanh = 7,
  kSigmoid = 8,
  kSoftplus = 9,  // beta 1, linear above 20 as PyTorch
};
constexpr uint32_t kActivationCount = 10;

struct ModelRecord {
  uint32_t architecture;  // Architecture
  uint32_t obs_dim;       // observation features per step
  uint32_t obs_len;       // window length in steps; 1 without a filter
  uint32_t action_dim;
  uint32_t filter;  // FilterKind
  uint32_t input_norm;
  uint32_t window_order;
  uint32_t window_pad;
  uint32_t output_map;
  uint32_t lipschitz_k;
  uint32_t policy_layer_count;   // layers of the policy MLP (LipsNet: of f)
  uint32_t k_layer_count;        // layers of LipsNet's local K network, else 0
  float lips_eps;                // LipsNet: action = K f / (||J_f||_F + lips_eps)
  float norm_eps;                // LayerNorm epsilon
  float self_test_tolerance;     // |a - e| <= tol * max(1, |e|) per action
  uint32_t source_architecture;  // SourceArchitecture, informational
  uint32_t reserved[16];
};

enum class Network : uint32_t { kPolicy = 0, kLipschitzK = 1 };

struct LayerRecord {
  uint32_t network;  // Network
  uint32_t index;    // 0.. within its network, in evaluation order
  uint32_t inputs;
  uint32_t outputs;
  uint32_t activation;  // Activation applied after this layer
  uint32_t reserved;
};

enum class DataType : uint32_t { kFloat32 = 1, kComplex64 = 2 /* (re, im) float pairs */ };

enum class TensorRole : uint32_t {
  kLayerWeight = 1,         // (outputs, inputs) row-major, of layer (network, index)
  kLayerBias = 2,           // (outputs, 1)
  kInputScale = 3,          // (obs_dim, 1): model input = (observation + shift) * scale
  kInputShift = 4,          // (obs_dim, 1)
  kNormScale = 5,           // (obs_dim, 1)
  kNormShift = 6,           // (obs_dim, 1)
  kSpectralKernel = 7,      // complex (obs_len, obs_dim/2+1): G of docs/blob-format.md, pre-scaled
  kTemporalTaps = 8,        // (obs_len, obs_dim): y[d] = sum_t taps[t][d] * window[t][d]
  kActionLow = 9,           // (action_dim, 1)
  kActionHigh = 10,         // (action_dim, 1)
  kLipschitzConstant = 11,  // (1, 1): LipsNet global K, softplus already applied
  kSelfTestInput = 12,      // (steps, obs_dim): raw observations fed in order from reset
  kSelfTestOutput = 13,     // (1, action_dim): the action after the last of them
};

struct TensorRecord {
  uint32_t role;     // TensorRole
  uint32_t network;  // Network, for layer tensors; 0 otherwise
  uint32_t index;    // layer index, for layer tensors; 0 otherwise
  uint32_t rows;
  uint32_t cols;
  uint32_t dtype;   // DataType
  uint32_t offset;  // from the blob start, inside kWeights, multiple of kAlignment
  uint32_t bytes;   // rows * cols * element size
};

static_assert(sizeof(Header) == 64, "blob header layout");
static_assert(sizeof(SectionRecord) == 16, "section record layout");
static_assert(sizeof(ModelRecord) == 128, "model record layout");
static_assert(sizeof(LayerRecord) == 24, "layer record layout");
static_assert(sizeof(TensorRecord) == 32, "tensor record layout");

}  // namespace flipnet::blob
