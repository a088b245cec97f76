#!/usr/bin/python3
"""Writes the checkpoint-reader test fixtures into tests/checkpoint/fixtures/.

Run with Debian's python3-torch (PyTorch 1.13): /usr/bin/python3 tests/checkpoint/make_fixtures.py
The fixtures are committed; re-running rewrites them (torch.save output is deterministic for a
fixed seed). expected.json holds, for every readable file, each tensor's shape, dtype and values
widened exactly to float64, plus the file's SHA-256.

Hostile and malformed files are assembled byte by byte here (pickle opcodes, zip records,
safetensors headers). Nothing in this script ever unpickles them.
"""
import collections
import hashlib
import json
import os
import shutil
import struct
import zipfile

import torch

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "fixtures")
EXPECTED = {}


def path(name):
    return os.path.join(OUT, name)


def sha256(name):
    with open(path(name), "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def describe(tensor):
    t = tensor.detach()
    if t.is_complex():
        t = torch.view_as_real(t)
    return {
        "shape": list(t.shape),
        "dtype": str(tensor.dtype).replace("torch.", ""),
        "values": t.double().contiguous().reshape(-1).tolist(),
    }


def expect(name, tensors):
    EXPECTED[name] = {"sha256": sha256(name), "tensors": {k: describe(v) for k, v in tensors.items()}}


def save(name, obj, expected=None, **kwargs):
    torch.save(obj, path(name), **kwargs)
    if expected is not None:
        expect(name, expected)


# ---------------------------------------------------------------- pickle assembly (protocol 2)
def op_str(s):
    b = s.encode()
    return b"X" + struct.pack("<I", len(b)) + b


def op_int(v):
    if 0 <= v < 256:
        return b"K" + bytes([v])
    if 0 <= v < 65536:
        return b"M" + struct.pack("<H", v)
    return b"J" + struct.pack("<i", v)


def op_tuple(items):
    if not items:
        return b")"
    return b"(" + b"".join(op_int(i) for i in items) + b"t"


def op_global(module, name):
    return b"c" + module.encode() + b"\n" + name.encode() + b"\n"


EMPTY_ORDERED_DICT = op_global("collections", "OrderedDict") + b")R"


def tensor_ops(storage_class, key, numel, offset, size, stride, extra_args=b""):
    pid = (b"(" + op_str("storage") + op_global("torch", storage_class) + op_str(key) +
           op_str("cpu") + op_int(numel) + b"t")
    return (op_global("torch._utils", "_rebuild_tensor_v2") + b"(" + pid + b"Q" + op_int(offset) +
            op_tuple(size) + op_tuple(stride) + b"\x89" + EMPTY_ORDERED_DICT + extra_args + b"tR")


def state_dict_pickle(entries, ordered=True):
    """entries: list of (name, tensor_ops bytes)."""
    head = b"\x80\x02" + (EMPTY_ORDERED_DICT if ordered else b"}")
    body = b"(" + b"".join(op_str(k) + ops for k, ops in entries) + b"u"
    return head + body + b"."


# ---------------------------------------------------------------- zip assembly
def write_zip(name, prefix, records, align=64, compress=False):
    """records: list of (record name, bytes), written in this order like PyTorch's writer,
    data aligned to `align` with a local 'FB' padding extra field."""
    with zipfile.ZipFile(path(name), "w", zipfile.ZIP_STORED) as zf:
        for record, data in records:
            info = zipfile.ZipInfo(prefix + record, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED if compress else zipfile.ZIP_STORED
            if align and not compress:
                start = zf.fp.tell() + 30 + len(info.filename.encode()) + 4
                pad = (-start) % align
                info.extra = b"FB" + struct.pack("<H", pad) + b"Z" * pad
            zf.writestr(info, data)


def zero_crcs(name):
    """Sets every CRC-32 in the local headers and the central directory to 0."""
    data = bytearray(open(path(name), "rb").read())
    with zipfile.ZipFile(path(name)) as zf:
        infos = zf.infolist()
    for info in infos:
        data[info.header_offset + 14:info.header_offset + 18] = b"\0\0\0\0"
    pos = data.find(b"PK\x01\x02")
    while pos >= 0:
        data[pos + 16:pos + 20] = b"\0\0\0\0"
        pos = data.find(b"PK\x01\x02", pos + 4)
    open(path(name), "wb").write(bytes(data))


def corrupt_record(name, record):
    """Flips one bit of the record's first data byte, keeping its CRC."""
    data = bytearray(open(path(name), "rb").read())
    with zipfile.ZipFile(path(name)) as zf:
        info = zf.getinfo(record)
    name_len, extra_len = struct.unpack("<HH", data[info.header_offset + 26:info.header_offset + 30])
    data[info.header_offset + 30 + name_len + extra_len] ^= 0x01
    open(path(name), "wb").write(bytes(data))


def le_bytes(tensor):
    return tensor.contiguous().numpy().tobytes()


# ---------------------------------------------------------------- safetensors assembly
ST_DTYPES = {torch.float32: "F32", torch.float64: "F64", torch.float16: "F16",
             torch.bfloat16: "BF16", torch.int64: "I64", torch.int32: "I32", torch.int16: "I16",
             torch.int8: "I8", torch.uint8: "U8", torch.bool: "BOOL", torch.complex64: "C64"}


def tensor_bytes(t):
    t = t.contiguous()
    if t.dtype == torch.bfloat16:
        return t.view(torch.int16).numpy().tobytes()
    return t.numpy().tobytes()


def write_safetensors(name, header_text, buffer, pad=True):
    header = header_text.encode()
    if pad:
        header += b" " * ((-len(header)) % 8)
    with open(path(name), "wb") as f:
        f.write(struct.pack("<Q", len(header)) + header + buffer)


def safetensors_layout(tensors, metadata=None):
    """Header JSON text and buffer for {name: tensor}, data in the given order."""
    header, buffer = {}, b""
    if metadata is not None:
        header["__metadata__"] = metadata
    for key, t in tensors.items():
        data = tensor_bytes(t)
        header[key] = {"dtype": ST_DTYPES[t.dtype], "shape": list(t.shape),
                       "data_offsets": [len(buffer), len(buffer) + len(data)]}
        buffer += data
    return header, buffer


# ================================================================ fixtures
class PolicyNet(torch.nn.Module):
    """A user class: torch.save(PolicyNet()) pickles a reference to __main__.PolicyNet."""

    def __init__(self):
        super().__init__()
        self.fc = torch.nn.Linear(2, 1)


def torch_fixtures():
    torch.manual_seed(1234)

    # Every dtype; a plain dict top level (EMPTY_DICT instead of OrderedDict).
    dtypes = {
        "f32": torch.randn(3, 4),
        "f64": torch.randn(5, dtype=torch.float64),
        "f16": torch.tensor([1.0 / 3, 65504.0, 6.103515625e-05, 5.960464477539063e-08, -2.5, 0.0,
                             -0.0, 1000.5], dtype=torch.float16),
        "bf16": torch.tensor([1.0 / 3, 3.0e38, 1.0e-40, -2.5, 7.0], dtype=torch.bfloat16),
        "i64": torch.tensor([-(2 ** 40), 0, 7], dtype=torch.int64),
        "i32": torch.tensor([[-5, 6], [2 ** 30, -(2 ** 31)]], dtype=torch.int32),
        "i16": torch.tensor([-300, 300], dtype=torch.int16),
        "i8": torch.tensor([-128, 127], dtype=torch.int8),
        "u8": torch.tensor([0, 255], dtype=torch.uint8),
        "bool": torch.tensor([True, False, True]),
        "c64": torch.tensor([1.5 + 2.0j, -0.25 - 1.0j], dtype=torch.complex64),
    }
    save("dtypes.pt", dtypes, dtypes)

    # Views into one shared storage: transposes, offsets, rows, columns, expand (stride 0).
    base = torch.randn(4, 6)
    small = torch.randn(3, 1)
    views = {
        "base": base,
        "transposed": base.t(),
        "offset_view": base[1:3, 2:5],
        "row": base[2],
        "column": base[:, 1],
        "element": base[1, 3],
        "expand": small.expand(3, 4),
        "expand_row": torch.randn(4).expand(2, 4),
        "zero_dim": torch.tensor(2.5),
        "empty": torch.zeros(0, 3),
        "empty_f64": torch.zeros(0, dtype=torch.float64),
    }
    save("views.pt", views, views)

    # BatchNorm state dict: int64 0-dim num_batches_tracked, OrderedDict with _metadata.
    bn = torch.nn.BatchNorm1d(4)
    for _ in range(3):
        bn(torch.randn(8, 4))
    save("batchnorm.pt", bn.state_dict(), bn.state_dict())

    # Parameters, not tensors: _rebuild_parameter.
    linear = torch.nn.Linear(3, 2)
    params = dict(linear.named_parameters())
    save("parameters.pt", params, params)

    # A small MLP state dict in protocols 2, 4 and 5.
    mlp = torch.nn.Sequential(torch.nn.Linear(3, 4), torch.nn.ReLU(), torch.nn.Linear(4, 2))
    sd = mlp.state_dict()
    save("mlp_state_dict.pt", sd, sd)
    save("mlp_protocol4.pt", sd, sd, pickle_protocol=4)
    save("mlp_protocol5.pt", sd, sd, pickle_protocol=5)

    # Files that must be refused.
    save("legacy_format.pt", sd, _use_new_zipfile_serialization=False)
    torch.jit.script(mlp).save(path("torchscript.pt"))
    save("whole_module.pt", mlp)

    save("whole_module_user_class.pt", PolicyNet())
    save("nested_training_checkpoint.pt", {"model": sd, "epoch": 3})


def gops_fixture():
    """A GOPS-like run folder with several iterations; 'policy.pi.K.K' holds the iteration so
    the test can tell which file was read."""
    run = path("gops_run_multi")
    shutil.rmtree(run, ignore_errors=True)
    os.makedirs(os.path.join(run, "apprfunc"))
    config = {
        "env_id": "gym_pendulum", "algorithm": "DDPG", "obsv_dim": 3, "action_dim": 1,
        "action_high_limit": [2.0], "action_low_limit": [-2.0],
        "policy_func_type": "LipsNet", "policy_func_name": "DetermPolicy",
        "policy_hidden_sizes": [8, 8], "policy_hidden_activation": "tanh",
        "policy_output_activation": "linear", "obs_scale": 0.5, "obs_shift": [0.1, 0.2, 0.3],
        "policy_eps": 0.0001, "policy_local_lips": False, "policy_lips_hidden_sizes": [4],
        "policy_squash_action": True, "ini_network_dir": None,
    }
    with open(os.path.join(run, "config.json"), "w") as f:
        json.dump(config, f, indent=4)
    torch.manual_seed(7)
    for name, iteration in [("apprfunc_500.pkl", 500), ("apprfunc_2000.pkl", 2000),
                            ("apprfunc_10000.pkl", 10000), ("apprfunc_20000_opt.pkl", 20000)]:
        sd = collections.OrderedDict()
        sd["policy.pi.mlp.0.weight"] = torch.randn(8, 3)
        sd["policy.pi.K.K"] = torch.tensor(float(iteration))
        sd["policy_target.pi.K.K"] = torch.tensor(-1.0)
        rel = os.path.join("gops_run_multi", "apprfunc", name)
        save(rel, sd, sd)


def hostile_fixtures():
    version = b"3\n"
    # GLOBAL posix system, then REDUCE: what a pickle exploit looks like.
    evil = (b"\x80\x02" + op_global("posix", "system") + b"q\x00" + op_str("echo pwned") +
            b"\x85R.")
    write_zip("hostile_posix_system.pt", "archive/", [("data.pkl", evil), ("version", version)])
    # The same through protocol 4's STACK_GLOBAL.
    body = (b"\x8c\x08builtins\x94" + b"\x8c\x04eval\x94\x93\x94" + b"\x8c\x031+1\x94" +
            b"\x85R.")
    evil4 = b"\x80\x04\x95" + struct.pack("<Q", len(body)) + body
    write_zip("hostile_stack_global.pt", "archive/", [("data.pkl", evil4), ("version", version)])


def crafted_zip_fixtures():
    version = b"3\n"
    torch.manual_seed(99)
    # PyTorch 2.x layout: byteorder, .format_version, .storage_alignment, numeric record order
    # (data/10 after data/9), a plain dict top level, .data/serialization_id last.
    tensors, entries, storages = {}, [], []
    for i in range(12):
        if i == 3:
            t = torch.randn(2, 2, dtype=torch.float64)
            entries.append((f"layer{i}", tensor_ops("DoubleStorage", str(i), 4, 0, [2, 2], [2, 1])))
        elif i == 7:
            t = torch.tensor([5, -6, 7], dtype=torch.int64)
            entries.append((f"layer{i}", tensor_ops("LongStorage", str(i), 3, 0, [3], [1])))
        else:
            t = torch.randn(3, 2)
            entries.append((f"layer{i}", tensor_ops("FloatStorage", str(i), 6, 0, [3, 2], [2, 1])))
        tensors[f"layer{i}"] = t
        storages.append((f"data/{i}", le_bytes(t)))
    # A transposed view of storage 0, with an offset.
    entries.append(("layer0_tail_t", tensor_ops("FloatStorage", "0", 6, 2, [2, 2], [1, 2])))
    tensors["layer0_tail_t"] = tensors["layer0"].reshape(-1)[2:].reshape(2, 2).t()
    pkl = state_dict_pickle(entries, ordered=False)

    def v2_records(byteorder=b"little", format_version=b"1"):
        return ([("data.pkl", pkl), (".format_version", format_version),
                 (".storage_alignment", b"64"), ("byteorder", byteorder)] + storages +
                [("version", version), (".data/serialization_id", b"1" * 40)])

    write_zip("pytorch2_records.pt", "pytorch2_records/", v2_records())
    expect("pytorch2_records.pt", tensors)
    # PyTorch >= 2.6 with compute_crc32=False writes CRC 0 ("not computed"): readable.
    write_zip("crc_not_computed.pt", "crc_not_computed/", v2_records())
    zero_crcs("crc_not_computed.pt")
    expect("crc_not_computed.pt", tensors)
    # A flipped data byte under a real CRC: corruption, refused.
    write_zip("crc_mismatch.pt", "crc_mismatch/", v2_records())
    corrupt_record("crc_mismatch.pt", "crc_mismatch/data/5")
    write_zip("byteorder_big.pt", "byteorder_big/", v2_records(byteorder=b"big"))
    write_zip("format_version_9.pt", "format_version_9/", v2_records(format_version=b"9"))
    write_zip("compressed_records.pt", "compressed_records/", v2_records(), compress=True)

    # One-tensor files with a broken tensor description.
    w = torch.arange(6, dtype=torch.float32)
    data = [("data/0", le_bytes(w)), ("version", version)]

    def one(name, ops, records=None, top_level=None):
        pickle_bytes = top_level if top_level is not None else state_dict_pickle([("w", ops)])
        write_zip(name, name[:-3] + "/", [("data.pkl", pickle_bytes)] + (records or data))

    one("view_out_of_bounds.pt", tensor_ops("FloatStorage", "0", 6, 1, [2, 3], [3, 1]))
    one("negative_stride.pt", tensor_ops("FloatStorage", "0", 6, 5, [6], [-1]))
    one("record_size_mismatch.pt", tensor_ops("FloatStorage", "0", 8, 0, [8], [1]))
    one("missing_record.pt", tensor_ops("FloatStorage", "7", 6, 0, [6], [1]))
    one("metadata_not_empty.pt", tensor_ops("FloatStorage", "0", 6, 0, [6], [1],
                                            extra_args=b"}" + op_str("conj") + b"\x88s"))
    one("metadata_empty.pt", tensor_ops("FloatStorage", "0", 6, 0, [2, 3], [3, 1],
                                        extra_args=b"}"))
    expect("metadata_empty.pt", {"w": w.reshape(2, 3)})
    one("untyped_storage.pt", tensor_ops("UntypedStorage", "0", 24, 0, [6], [1]))
    one("top_level_list.pt", b"", top_level=b"\x80\x02]" + b"(" + op_str("x") + b"e.")


def safetensors_fixtures():
    torch.manual_seed(5)
    good = collections.OrderedDict()
    good["z_first_in_buffer"] = torch.randn(2, 3)
    good["f64"] = torch.randn(2, dtype=torch.float64)
    good["f16"] = torch.tensor([1.0 / 3, 65504.0, 5.960464477539063e-08, -2.0], dtype=torch.float16)
    good["bf16"] = torch.tensor([1.0 / 3, -3.0e38, 1.0e-40], dtype=torch.bfloat16)
    good["i64_scalar"] = torch.tensor(-(2 ** 40), dtype=torch.int64)
    good["i32"] = torch.tensor([-7, 2 ** 31 - 1], dtype=torch.int32)
    good["i16"] = torch.tensor([-2, 3], dtype=torch.int16)
    good["i8"] = torch.tensor([-128], dtype=torch.int8)
    good["u8"] = torch.tensor([0, 200], dtype=torch.uint8)
    good["flags"] = torch.tensor([True, False])
    good["c64"] = torch.tensor([0.5 - 1.5j], dtype=torch.complex64)
    good["empty"] = torch.zeros(0, 3)
    header, buffer = safetensors_layout(good, metadata={"format": "pt"})
    write_safetensors("good.safetensors", json.dumps(header), buffer)
    expect("good.safetensors", good)

    small = collections.OrderedDict([("a", torch.tensor([1.0, 2.0])), ("b", torch.tensor([3.0]))])
    header, buffer = safetensors_layout(small)

    def variant(name, mutate, buf=buffer, pad=True):
        h = json.loads(json.dumps(header))
        text = mutate(h)
        write_safetensors(name, text if isinstance(text, str) else json.dumps(h), buf, pad)

    def set_offsets(key, begin, end):
        def f(h):
            h[key]["data_offsets"] = [begin, end]
        return f

    def set_field(key, field, value):
        def f(h):
            h[key][field] = value
        return f

    variant("small_ok.safetensors", lambda h: None)
    expect("small_ok.safetensors", small)
    variant("overlapping_offsets.safetensors", set_offsets("b", 4, 8), buf=buffer[:8])
    variant("gap_in_offsets.safetensors", set_offsets("b", 12, 16), buf=buffer + b"\0" * 4)
    variant("trailing_bytes.safetensors", lambda h: None, buf=buffer + b"\0" * 4)
    variant("truncated_buffer.safetensors", lambda h: None, buf=buffer[:10])
    variant("size_mismatch.safetensors", set_field("a", "shape", [3]))
    variant("dtype_f8.safetensors", set_field("b", "dtype", "F8_E4M3"), buf=buffer[:8] + b"\0")
    variant("dtype_unknown.safetensors", set_field("b", "dtype", "Q4"))
    variant("metadata_not_string.safetensors",
            lambda h: h.update({"__metadata__": {"epochs": 3}}))
    # Duplicate key: written as text, since a Python dict cannot hold one.
    dup = ('{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},'
           '"a":{"dtype":"F32","shape":[1],"data_offsets":[8,12]}}')
    write_safetensors("duplicate_key.safetensors", dup, buffer)
    write_safetensors("header_not_json.safetensors", '{"a": {"dtype": "F32", ', buffer)
    # N larger than the file, and N above the 100,000,000 limit.
    with open(path("header_past_end.safetensors"), "wb") as f:
        f.write(struct.pack("<Q", 4096) + b'{"a":1}')
    with open(path("header_too_large.safetensors"), "wb") as f:
        f.write(struct.pack("<Q", 200_000_000) + b'{"a":1}' + b" " * 8)


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)
    torch_fixtures()
    gops_fixture()
    hostile_fixtures()
    crafted_zip_fixtures()
    safetensors_fixtures()
    with open(path("expected.json"), "w") as f:
        json.dump(EXPECTED, f, indent=1, sort_keys=True)
        f.write("\n")
    total = sum(os.path.getsize(os.path.join(d, n)) for d, _, ns in os.walk(OUT) for n in ns)
    print(f"wrote {OUT} ({total} bytes)")


if __name__ == "__main__":
    main()
