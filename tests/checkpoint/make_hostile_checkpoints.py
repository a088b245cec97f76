#!/usr/bin/python3
"""Writes one hostile checkpoint input for a bounded test of flipnet-export.

    make_hostile_checkpoints.py CASE PATH

Each case is a file (or a GOPS run folder) with one defect that once cost the exporter more than
a clean error within 20 s and 1 GiB; tests/checkpoint/CMakeLists.txt runs each through the real
binary under tests/support/bounded_run.py. Standard library only: torch.save zips are written as
a hand-made protocol-2 pickle in a stored zip, the way torch lays them out
(docs/checkpoint-formats.md sections 2-4).
"""
import json
import os
import struct
import sys
import zipfile


# --- pickle opcodes (protocol 2), enough for a state dict -----------------------------------

def text(s):
    data = s.encode("utf-8")
    if len(data) < 256:
        return b"\x8c" + bytes([len(data)]) + data
    return b"X" + struct.pack("<I", len(data)) + data


def integer(v):
    if 0 <= v < 256:
        return b"K" + bytes([v])
    if 0 <= v < 65536:
        return b"M" + struct.pack("<H", v)
    if -(2 ** 31) <= v < 2 ** 31:
        return b"J" + struct.pack("<i", v)
    return b"\x8a\x08" + struct.pack("<q", v)


def put(index):
    return b"r" + struct.pack("<I", index)


def get(index):
    return b"j" + struct.pack("<I", index)


def int_tuple(values):
    return b"(" + b"".join(integer(v) for v in values) + b"t"


class Memo:
    """Globals and the one storage, written at their first use and fetched from the memo after
    (the machine reads no POP, so nothing is written that would stay on the stack)."""

    def __init__(self, numel):
        self.numel = numel
        self.stored = set()

    def _once(self, index, opcodes):
        if index in self.stored:
            return get(index)
        self.stored.add(index)
        return opcodes + put(index)

    def rebuild(self):
        return self._once(0, b"ctorch._utils\n_rebuild_tensor_v2\n")

    def ordered_dict(self):
        return self._once(1, b"ccollections\nOrderedDict\n")

    def storage(self):
        return self._once(2, b"(" + text("storage") + b"ctorch\nFloatStorage\n" + text("0") +
                          text("cpu") + integer(self.numel) + b"tQ")


PROTO = b"\x80\x02"


def tensor(memo, size, stride, offset=0):
    """_rebuild_tensor_v2(storage, offset, size, stride, False, OrderedDict())."""
    return (memo.rebuild() + b"(" + memo.storage() + integer(offset) + int_tuple(size) +
            int_tuple(stride) + b"\x89" + memo.ordered_dict() + b")R" + b"tR")


def state_dict(memo, items):
    """An OrderedDict of (key, size, stride), set in batches of 1000 (as pickle does)."""
    out = memo.ordered_dict() + b")R"
    for start in range(0, len(items), 1000):
        out += b"(" + b"".join(text(k) + tensor(memo, size, stride)
                               for k, size, stride in items[start:start + 1000]) + b"u"
    return out


def write_torch_zip(path, pickle_body, storage):
    with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED) as z:
        z.writestr("archive/data.pkl", pickle_body + b".")
        z.writestr("archive/data/0", storage)
        z.writestr("archive/version", "3\n")


def numbered_tensors(path, count):
    """`count` one-float tensors named '0', '1', ...: every prefix of every key is a failed
    dense-chain candidate."""
    items = [(str(i), [1], [1]) for i in range(count)]
    write_torch_zip(path, PROTO + state_dict(Memo(1), items), struct.pack("<f", 1.0))


def stride_zero_views(path, count, elements):
    """`count` views of one float, each (elements,) with stride 0: under the per-tensor cap, but
    count * elements doubles together."""
    items = [("v%d" % i, [elements], [0]) for i in range(count)]
    write_torch_zip(path, PROTO + state_dict(Memo(1), items), struct.pack("<f", 1.0))


def shared_long_key(path, key_bytes, dicts):
    """One `key_bytes`-long string, memoized, as the key of `dicts` small dicts in a list beside
    no state dict at all."""
    key = text("k" * key_bytes) + put(3)
    parts = [PROTO + b"}" + text("junk") + b"]"]
    for start in range(0, dicts, 1000):
        parts.append(b"(")
        for i in range(start, min(dicts, start + 1000)):
            parts.append(b"}" + (key if i == 0 else get(3)) + integer(0) + b"s")
        parts.append(b"e")
    body = b"".join(parts) + b"s"
    write_torch_zip(path, body, struct.pack("<f", 1.0))


def named_tensors(path, names):
    """One-float tensors under the given names."""
    items = [(name, [1], [1]) for name in names]
    write_torch_zip(path, PROTO + state_dict(Memo(1), items), struct.pack("<f", 1.0))


def nested_chains(path, chains, fillers):
    """Linear chains at '', '0.', '0.0.', ... and `fillers` keys deep under all of them: every
    key belongs to every chain's candidate layout."""
    names = ["0." * j + "0.weight" for j in range(chains)]
    names += ["0." * chains + "%d.x" % i for i in range(fillers)]
    named_tensors(path, names)


def shared_module_pairs(path, depth):
    """A whole module whose _modules holds one submodule twice, `depth` levels down: 2^depth
    paths through `depth` + 1 objects."""
    memo = Memo(1)
    cls = [b"cmynet\nNet\n" + put(10)]

    def module(children):
        ref = cls[0]
        cls[0] = get(10)
        od = memo.ordered_dict() + b")R"
        kids = od + ((b"(" + b"".join(text(n) + c for n, c in children) + b"u") if children
                     else b"")
        return (ref + b")\x81" + b"}(" + text("_parameters") + od + text("_buffers") +
                memo.ordered_dict() + b")R" + text("_modules") + kids + b"ub")

    body = PROTO + module([]) + put(100)
    for k in range(1, depth + 1):
        body += module([("a", get(99 + k)), ("b", get(99 + k))]) + put(100 + k)
    write_torch_zip(path, body, struct.pack("<f", 1.0))


def set_copies(path, items, sets):
    """One memoized list of `items` ints passed to set() `sets` times: each call copies it."""
    def call(i):
        if i == 0:
            return (b"cbuiltins\nset\n" + put(6) + b"(" + b"](" + b"K\x00" * items + b"e" +
                    put(5) + b"tR")
        return get(6) + b"(" + get(5) + b"tR"

    body = PROTO + b"}" + text("junk") + b"]"
    for start in range(0, sets, 100):
        body += b"(" + b"".join(call(i) for i in range(start, min(sets, start + 100))) + b"e"
    body += b"s"
    write_torch_zip(path, body, struct.pack("<f", 1.0))


# --- safetensors ------------------------------------------------------------------------------

def write_safetensors(path, header_text, data=b""):
    header = header_text.encode("utf-8")
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(header)) + header + data)


def safetensors_many_entries(path, count):
    """`count` F32 scalars in one header: one object with `count` members."""
    entries = ['"t%d":{"dtype":"F32","shape":[],"data_offsets":[%d,%d]}' % (i, 4 * i, 4 * i + 4)
               for i in range(count)]
    write_safetensors(path, "{" + ",".join(entries) + "}", b"\0" * (4 * count))


def safetensors_wide_u8(path, tensors, elements):
    """`tensors` U8 tensors of `elements` bytes each: widened to double they need 8x the file."""
    entries = ['"u%d":{"dtype":"U8","shape":[%d],"data_offsets":[%d,%d]}' %
               (i, elements, i * elements, (i + 1) * elements) for i in range(tensors)]
    header = "{" + ",".join(entries) + "}"
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(header)) + header.encode())
        f.truncate(8 + len(header) + tensors * elements)  # sparse zeros


def safetensors_deep(path, depth):
    """A header that is `depth` nested arrays under one tensor's metadata."""
    write_safetensors(path, '{"__metadata__":' + "[" * depth + "]" * depth + "}")


def safetensors_metadata_keys(path, count):
    """__metadata__ with `count` keys."""
    write_safetensors(path, '{"__metadata__":{' + ",".join('"k%d":""' % i for i in range(count)) +
                      "}}")


def safetensors_long_shape(path, rank):
    """One tensor whose shape lists `rank` dimensions of 1."""
    write_safetensors(path, '{"t":{"dtype":"F32","shape":[' + ",".join(["1"] * rank) +
                      '],"data_offsets":[0,4]}}', b"\0" * 4)


# --- GOPS run folders -------------------------------------------------------------------------

GOPS_CONFIG = {"obsv_dim": 3, "action_dim": 1, "policy_func_type": "MLP",
               "policy_func_name": "DetermPolicy"}


def gops_run(path, config_text, apprfunc=None):
    os.makedirs(os.path.join(path, "apprfunc"))
    with open(os.path.join(path, "config.json"), "w") as f:
        f.write(config_text)
    if apprfunc is None:
        numbered_tensors(os.path.join(path, "apprfunc", "apprfunc_1.pkl"), 1)
    else:
        os.symlink(apprfunc, os.path.join(path, "apprfunc", "apprfunc_1.pkl"))


def gops_huge_obsv_dim(path):
    """121 bytes: obsv_dim 2e8 and a scalar obs_scale broadcast to it."""
    config = dict(GOPS_CONFIG, obsv_dim=200_000_000, obs_scale=1.0)
    gops_run(path, json.dumps(config))


def gops_deep_config(path, depth):
    """config.json whose value of one key is `depth` nested arrays."""
    gops_run(path, '{"obsv_dim":3,"x":' + "[" * depth + "]" * depth + "}")


def gops_pagemap(path):
    """An apprfunc file that is a link to /proc/self/pagemap: size 0, yet gigabytes to read."""
    gops_run(path, json.dumps(GOPS_CONFIG), apprfunc="/proc/self/pagemap")


def sparse_file(path, size):
    """A file of `size` zero bytes that takes no disk."""
    with open(path, "wb") as f:
        f.truncate(size)


CASES = {
    "numbered_tensors_60k": lambda p: numbered_tensors(p, 60_000),
    "numbered_tensors_over_limit": lambda p: numbered_tensors(p, 70_000),
    "chain_prefixes_65": lambda p: named_tensors(p, ["a%d.0.weight" % i for i in range(65)]),
    "nested_chains_64": lambda p: nested_chains(p, 64, 60_000),
    "long_tensor_name": lambda p: named_tensors(p, ["w" * 2000]),
    "shared_module_pairs_30": lambda p: shared_module_pairs(p, 30),
    "set_copies_2000": lambda p: set_copies(p, 100_000, 2000),
    "stride_zero_views_3g": lambda p: stride_zero_views(p, 6, (1 << 26) - 1),
    "shared_long_key_10k_dicts": lambda p: shared_long_key(p, 1 << 20, 10_000),
    "safetensors_60k_entries": lambda p: safetensors_many_entries(p, 60_000),
    "safetensors_70k_entries": lambda p: safetensors_many_entries(p, 70_000),
    "safetensors_wide_u8": lambda p: safetensors_wide_u8(p, 4, 1 << 24),
    "safetensors_deep_20m": lambda p: safetensors_deep(p, 20_000_000),
    "safetensors_metadata_5m_keys": lambda p: safetensors_metadata_keys(p, 5_000_000),
    "safetensors_long_shape": lambda p: safetensors_long_shape(p, 10_000_000),
    "gops_huge_obsv_dim": gops_huge_obsv_dim,
    "gops_deep_config_20m": lambda p: gops_deep_config(p, 20_000_000),
    "gops_deep_config_2m": lambda p: gops_deep_config(p, 2_000_000),
    "gops_pagemap_apprfunc": gops_pagemap,
    "checkpoint_3g_sparse": lambda p: sparse_file(p, 3 << 30),
    "blob_300m_sparse": lambda p: sparse_file(p, 300 << 20),
}


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in CASES:
        sys.exit("usage: make_hostile_checkpoints.py {%s} PATH" % "|".join(sorted(CASES)))
    CASES[sys.argv[1]](sys.argv[2])


if __name__ == "__main__":
    main()
