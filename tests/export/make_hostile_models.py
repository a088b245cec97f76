#!/usr/bin/python3
"""Writes one hostile model input for a bounded test (tests/support/bounded_test.cmake).

    make_hostile_models.py CASE OUTPUT

Checkpoints are safetensors files written here; blobs start from a committed blob under models/
and are edited field by field with the CRC re-computed (docs/blob-format.md), so each carries
exactly one defect. Python 3 standard library only.
"""
import json
import os
import struct
import sys
import zlib

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

HEADER_CRC = 32
SECTION_WEIGHTS = 4
SECTION_IO = 5


def safetensors(path, tensors):
    """tensors: [(name, shape, floats)] written as F32, in order."""
    header, data = {}, bytearray()
    for name, shape, values in tensors:
        raw = struct.pack("<%df" % len(values), *values)
        header[name] = {"dtype": "F32", "shape": list(shape),
                        "data_offsets": [len(data), len(data) + len(raw)]}
        data += raw
    text = json.dumps(header, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 8)
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(text)) + text + data)


def flipnet_checkpoint(path, obs_len, obs_dim, hidden):
    """FlipNet.py's names: a 2-D filter_kernel (obs_len, obs_dim//2+1, 2) near 1 and a
    two-layer mlp; small deterministic weights, so every action stays out of tanh's flat part."""
    bins = obs_dim // 2 + 1
    kernel = []
    for i in range(obs_len * bins):
        kernel += [1.0 - 0.5 * ((i * 37) % 101) / 101.0, 0.25 * ((i * 53) % 89) / 89.0 - 0.125]
    w0 = [0.1 * (((i * 29) % 23) / 23.0 - 0.5) for i in range(hidden * obs_dim)]
    w2 = [0.1 * (((i * 31) % 19) / 19.0 - 0.5) for i in range(hidden)]
    safetensors(path, [
        ("filter_kernel", (obs_len, bins, 2), kernel),
        ("mlp.0.weight", (hidden, obs_dim), w0),
        ("mlp.0.bias", (hidden,), [0.01] * hidden),
        ("mlp.2.weight", (1, hidden), w2),
        ("mlp.2.bias", (1,), [0.0]),
    ])


def read_blob(name):
    with open(os.path.join(SOURCE, "models", name), "rb") as f:
        return bytearray(f.read())


def sections(blob):
    count, table = struct.unpack_from("<II", blob, 24)
    return [(table + 16 * i,) + struct.unpack_from("<IIII", blob, table + 16 * i)
            for i in range(count)]


def section(blob, kind):
    for record, k, offset, size, count in sections(blob):
        if k == kind:
            return record, offset, size, count
    raise SystemExit("no section of kind %d" % kind)


def seal(blob):
    """blob_bytes and the CRC-32 over every byte with the CRC field read as zero."""
    struct.pack_into("<I", blob, 20, len(blob))
    struct.pack_into("<I", blob, HEADER_CRC, 0)
    struct.pack_into("<I", blob, HEADER_CRC, zlib.crc32(bytes(blob)) & 0xFFFFFFFF)
    return blob


def mlp_blob(obs_dim, widths, rows):
    """A valid MLP blob built field by field (docs/blob-format.md): zero weights and biases, so
    the action is 0 and the self-test's `rows` zero observations expect exactly that."""
    shapes, inputs = [], obs_dim
    for outputs in widths:
        shapes.append((inputs, outputs))
        inputs = outputs
    tensors = []  # (role, index, rows, cols)
    for i, (n_in, n_out) in enumerate(shapes):
        tensors += [(1, i, n_out, n_in), (2, i, n_out, 1)]
    tensors += [(12, 0, rows, obs_dim), (13, 0, 1, widths[-1])]
    align = lambda n: n + (-n % 16)
    model_at, layers_at = 128, 256
    tensors_at = align(layers_at + 24 * len(shapes))
    weights_at = align(tensors_at + 32 * len(tensors))
    records, offset = bytearray(), weights_at
    for role, index, t_rows, cols in tensors:
        records += struct.pack("<8I", role, 0, index, t_rows, cols, 1, offset, 4 * t_rows * cols)
        offset = align(offset + 4 * t_rows * cols)
    blob = bytearray(offset)
    blob[0:8] = b"FLIPNET\0"
    struct.pack_into("<HHIIIII", blob, 8, 1, 0, 0x0A0B0C0D, 64, offset, 4, 64)
    for i, (kind, at, size, count) in enumerate([
            (1, model_at, 128, 1), (2, layers_at, 24 * len(shapes), len(shapes)),
            (3, tensors_at, 32 * len(tensors), len(tensors)),
            (SECTION_WEIGHTS, weights_at, offset - weights_at, 0)]):
        struct.pack_into("<4I", blob, 64 + 16 * i, kind, at, size, count)
    # MLP, obs_dim, obs_len 1, action_dim, no filter/norm/order/pad/map/K, layer counts, eps 0,
    # norm eps 0, self-test tolerance, source architecture MLP.
    struct.pack_into("<12I3fI", blob, model_at, 2, obs_dim, 1, widths[-1], 0, 0, 0, 0, 0, 0,
                     len(shapes), 0, 0.0, 0.0, 1e-4, 2)
    for i, (n_in, n_out) in enumerate(shapes):
        struct.pack_into("<6I", blob, layers_at + 24 * i, 0, i, n_in, n_out, 1, 0)
    blob[tensors_at:tensors_at + len(records)] = records
    return seal(blob)


def with_io_message_count(name, count):
    blob = read_blob(name)
    _, offset, _, _ = section(blob, SECTION_IO)
    struct.pack_into("<I", blob, offset, count)  # IoHeader.message_count
    return seal(blob)


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


def sparse(path, size, head=b""):
    with open(path, "wb") as f:
        f.write(head)
        f.truncate(size)


def main():
    case, path = sys.argv[1], sys.argv[2]
    if case == "flipnet_obs_len_4096":  # 66 KB of filter kernel: the runtime's longest window
        flipnet_checkpoint(path, 4096, 3, 8)
    elif case == "flipnet_obs_len_4097":
        flipnet_checkpoint(path, 4097, 3, 8)
    elif case == "self_test_rows_1e5":  # 17 MB of weights, 400 KB of self-test rows
        write(path, mlp_blob(1, [2048, 2048, 1], 100000))
    elif case == "self_test_work_8192_rows":  # rows within their limit, rows x weights not
        write(path, mlp_blob(1, [2048, 2048, 1], 8192))
    elif case == "io_message_count_2e32":
        write(path, with_io_message_count("double-integrator/flipnet.flip", 0xFFFFFFFF))
    elif case == "sparse_3gib_zeros":  # no magic at all
        sparse(path, 3 << 30)
    elif case == "sparse_3gib_after_blob":  # a real blob's header, then holes
        sparse(path, 3 << 30, bytes(read_blob("double-integrator/flipnet.flip")))
    elif case == "sparse_3gib_header_claims_it":  # the header declares the file's own size
        blob = read_blob("double-integrator/flipnet.flip")
        struct.pack_into("<I", blob, 20, 3 << 30)
        sparse(path, 3 << 30, bytes(blob[:64]))
    else:
        raise SystemExit("unknown case " + case)


if __name__ == "__main__":
    main()
