#!/usr/bin/env python3
"""Golden-equivalence fixtures for flipnet-rt.

Run from the repository root (Debian's python3-torch 1.13; the first python3 on PATH may lack torch):

    /usr/bin/python3 tests/golden/generate.py

It deletes and rewrites tests/golden/cases/ and tests/golden/manifest.json. Everything is seeded
(per case, from a CRC of the case name), so a rerun reproduces the same bytes.

For every case it writes
  cases/<case>/<checkpoint>        torch.save(state_dict) file, safetensors file or a GOPS run folder
  cases/<case>/observations.csv    one row per step, obs_dim values, '%.9g' of float32 values
  cases/<case>/expected_actions.csv one row per step, action_dim values, '%.17g'
and one manifest entry (see README.md). The two real GOPS runs live in tests/fixtures/third_party/gops
and are referenced, not copied.

Reference = the PyTorch module converted to float64 (module.double(), eval, no grad) run on the
window built exactly as docs/policy-semantics.md says, one forward per step; inputs are the float32
values written to observations.csv. Self-checks (asserted): the doc's incremental 2-D formula and
folded 1-D taps against torch.fft, LipsNet's Jacobian norm via torch.autograd.functional.jacobian
against functorch vmap(jacrev) (the public code's way), and the written CSVs parse back exactly.
"""

import copy
import json
import math
import re
import shutil
import struct
import sys
import zlib
from pathlib import Path

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "golden"
CASES = GOLDEN / "cases"
GOPS_REAL = ROOT / "tests" / "fixtures" / "third_party" / "gops"

torch.set_num_threads(1)  # reproducible reductions

sys.path.insert(0, str(ROOT / "tools" / "train"))
from flipnet_torch import ACTS, FlipNet, mlp  # noqa: E402  (the shared module definitions)


# --------------------------------------------------------------------------------------------
# LipsNet, xjsong99/LipsNet lipsnet.py layout: f_net.{2j}.*, k_net.k (0-dim) or k_net.k.{2j}.*
class KNet(nn.Module):
    def __init__(self, global_lips, k_init, sizes=None, hid=nn.Tanh, out=nn.Identity):
        super().__init__()
        self.global_lips = global_lips
        if global_lips:
            self.k = nn.Parameter(torch.tensor(float(k_init)))
        else:
            self.k = mlp(sizes, hid, out)
            with torch.no_grad():
                self.k[-2].bias += float(k_init)

    def forward(self, x):
        if self.global_lips:
            return F.softplus(self.k).repeat(x.shape[0]).unsqueeze(1)
        return self.k(x)


def jac_frobenius(f, x):
    """||J_f(x_b)||_F per batch row, via torch.autograd.functional.jacobian (shape (B, 1))."""
    norms = []
    for b in range(x.shape[0]):
        j = torch.autograd.functional.jacobian(lambda v: f(v.unsqueeze(0)).squeeze(0), x[b])
        norms.append(torch.sqrt((j * j).sum()))
    return torch.stack(norms).unsqueeze(1)


def jac_frobenius_functorch(f, x):
    """The public code's way: vmap(jacrev(f)) and torch.norm(J, 2, dim=(1,2))."""
    from functorch import jacrev, vmap

    return torch.norm(vmap(jacrev(f))(x), 2, dim=(1, 2)).unsqueeze(1)


class LipsNet(nn.Module):
    def __init__(self, f_sizes, f_hid, f_out, global_lips, k_init, k_sizes=None, k_hid=nn.Tanh,
                 k_out=nn.Identity, eps=1e-4, squash_action=True):
        super().__init__()
        self.f_net = mlp(f_sizes, f_hid, f_out)
        self.k_net = KNet(global_lips, k_init, k_sizes, k_hid, k_out)
        self.eps, self.squash_action = eps, squash_action

    def forward(self, x):
        k = self.k_net(x)
        f = self.f_net(x)
        a = k * f / (jac_frobenius(self.f_net, x) + self.eps)
        return torch.tanh(a) if self.squash_action else a


# GOPS gops/apprfunc/lipsnet.py layout: pi.mlp.{2j}.*, pi.K.K (0-dim) or pi.K.K.{2j}.* (Tanh/Softplus)
class GopsLipsK(nn.Module):
    def __init__(self, local, init, sizes):
        super().__init__()
        self.local = local
        if local:
            layers = []
            for j in range(len(sizes) - 2):
                layers += [nn.Linear(sizes[j], sizes[j + 1]), nn.Tanh()]
            layers += [nn.Linear(sizes[-2], sizes[-1]), nn.Softplus()]
            self.K = nn.Sequential(*layers)
            with torch.no_grad():
                self.K[-2].bias += float(init)
        else:
            self.K = nn.Parameter(torch.tensor(float(init)))

    def forward(self, x):
        if self.local:
            return self.K(x)
        return F.softplus(self.K).repeat(x.shape[0]).unsqueeze(1)


class GopsLipsNet(nn.Module):
    def __init__(self, sizes, act, out_act, init, eps, local, lips_sizes):
        super().__init__()
        self.mlp = mlp(sizes, act, out_act)
        self.K = GopsLipsK(local, init, lips_sizes)
        self.eps = eps

    def forward(self, x):
        return self.K(x) * self.mlp(x) / (jac_frobenius(self.mlp, x) + self.eps)


class GopsDetermPolicy(nn.Module):
    """GOPS DetermPolicy (MLP or LipsNet pi) with act_high_lim / act_low_lim buffers."""

    def __init__(self, pi, high, low, squash=True, lim_dtype=torch.float32):
        super().__init__()
        self.pi = pi
        self.squash = squash
        self.register_buffer("act_high_lim", torch.tensor(high, dtype=lim_dtype))
        self.register_buffer("act_low_lim", torch.tensor(low, dtype=lim_dtype))

    def forward(self, obs):
        y = self.pi(obs)
        if not self.squash:
            return y
        hi, lo = self.act_high_lim.to(y.dtype), self.act_low_lim.to(y.dtype)
        return (hi - lo) / 2 * torch.tanh(y) + (hi + lo) / 2


class GopsContainer(nn.Module):
    """ApproxContainer-like: q first, then policy, then targets (as in shipped GOPS files)."""

    def __init__(self, policy, obs_dim, act_dim):
        super().__init__()
        self.q = nn.Module()
        self.q.q = mlp([obs_dim + act_dim, 16, 1], nn.ReLU, nn.Identity)
        self.policy = policy
        self.q_target = copy.deepcopy(self.q)
        self.policy_target = copy.deepcopy(policy)
        with torch.no_grad():  # targets differ from the live nets, so taking them is detectable
            for p in list(self.q_target.parameters()) + list(self.policy_target.parameters()):
                p.add_(0.3 * torch.randn_like(p))


class Wrapper(nn.Module):
    """Nests a policy under an attribute path, e.g. 'actor.policy.' or 'module.'."""

    def __init__(self, path, net):
        super().__init__()
        head, _, rest = path.partition(".")
        setattr(self, head, Wrapper(rest, net) if rest else net)


# --------------------------------------------------------------------------------------------
# Randomization helpers
def randomize_kernel(net, imag=0.5):
    with torch.no_grad():
        k = net.filter_kernel
        k[..., 0].copy_(1.0 + 0.5 * torch.randn(k.shape[:-1], dtype=k.dtype))
        k[..., 1].copy_(imag * torch.randn(k.shape[:-1], dtype=k.dtype))


def randomize_norm(net):
    if not hasattr(net, "norm_layer"):
        return
    n = net.norm_layer
    d = net.obs_dim
    with torch.no_grad():
        n.weight.copy_(1.0 + 0.4 * torch.randn(d, dtype=n.weight.dtype))
        n.bias.copy_(0.3 * torch.randn(d, dtype=n.bias.dtype))
    if isinstance(n, nn.BatchNorm1d):
        # a few train-mode forwards on shifted / scaled data: running stats become non-trivial
        mean = 0.7 * torch.randn(d, dtype=n.weight.dtype)
        std = torch.exp(0.5 * torch.randn(d, dtype=n.weight.dtype))
        net.train()
        with torch.no_grad():
            for _ in range(6):
                net.apply_norm(mean + std * torch.randn(16, net.obs_len, d, dtype=n.weight.dtype))
        net.eval()
        assert int(n.num_batches_tracked) == 6


def zero_some_biases(seq, count):
    """Sets a few first-layer biases to 0 so all-zero inputs hit ReLU'(0) exactly."""
    with torch.no_grad():
        seq[0].bias[:count] = 0.0


# --------------------------------------------------------------------------------------------
# Saving
def cast_state(sd, dtype):
    return {k: (v.to(dtype) if v.is_floating_point() else v.clone()) for k, v in sd.items()}


def as_ordered(sd, metadata=None):
    from collections import OrderedDict

    out = OrderedDict(sd)
    if metadata is not None:
        out._metadata = metadata
    return out


ST_DTYPES = {torch.float32: "F32", torch.float64: "F64", torch.float16: "F16", torch.int64: "I64"}


def save_safetensors(sd, path):
    """u64 LE header length N | JSON header (space-padded to a multiple of 8) | LE raw data."""
    assert sys.byteorder == "little"
    header, blobs, off = {"__metadata__": {"format": "pt"}}, [], 0
    for name, t in sd.items():
        data = t.detach().contiguous().cpu().numpy().tobytes()  # host order, asserted little-endian
        header[name] = {"dtype": ST_DTYPES[t.dtype], "shape": list(t.shape), "data_offsets": [off, off + len(data)]}
        blobs.append(data)
        off += len(data)
    h = json.dumps(header, separators=(",", ":")).encode()
    h += b" " * ((8 - len(h) % 8) % 8)
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(h)))
        f.write(h)
        for b in blobs:
            f.write(b)


# --------------------------------------------------------------------------------------------
# Streams, windows and references
def fmt_row(vals, spec):
    return ",".join(spec % v for v in vals)


def make_obs(rng, steps, dim, scale, zero_rows=()):
    o = (rng.standard_normal((steps, dim)) * np.asarray(scale, dtype=np.float64)).astype(np.float32)
    for r in zero_rows:
        o[r, :] = 0.0
    return o


def windows(x, L, order, padding):
    """x (T, D) float64 network inputs -> list of windows per docs/policy-semantics.md sec. 2: (L, D),
    or with padding "short" only the min(t+1, L) rows received, the tensor FlipNet is handed then."""
    out = []
    T, D = x.shape
    for t in range(T):
        n = min(t + 1, L)
        rows = [x[i] for i in range(t - n + 1, t + 1)]  # oldest .. newest
        if padding != "short":
            pad = np.zeros(D) if padding == "zeros" else x[0]
            rows = [pad] * (L - n) + rows  # padding is older than every real row
        w = np.stack(rows)
        out.append(w if order == "oldest-first" else w[::-1].copy())
    return out


def zero_rows_to(X, L):
    """What rfft2(x, s=(L, D)) / rfft(x, n=L) do to a tensor of fewer than L rows: zero rows at the end."""
    return np.concatenate([X, np.zeros((L - X.shape[0], X.shape[1]))]) if X.shape[0] < L else X


def c2r_doc(Z, N):
    """Unscaled c2r of docs sec. 3: Re Z0 + 2 sum Re(Z_k e^{+2 pi i k n / N}) + [N even] (-1)^n Re Z_{N/2}."""
    n = np.arange(N)
    out = np.full(N, Z[0].real)
    for k in range(1, (N + 1) // 2):
        out += 2.0 * (Z[k] * np.exp(2j * np.pi * k * n / N)).real
    if N % 2 == 0:
        out += ((-1.0) ** n) * Z[N // 2].real
    return out


def check_flip_formulas(net, wins):
    """Asserts docs sec. 3 (incremental 2-D form / folded 1-D taps) == torch.fft row 0, float64."""
    L, D = net.obs_len, net.obs_dim
    K = torch.view_as_complex(net.filter_kernel.detach()).numpy()
    worst = 0.0
    with torch.no_grad():
        for w in wins:
            xt = torch.from_numpy(w)[None]
            y_torch = net.filt(xt)[0, 0].numpy()
            if net.enable_fft_2d:
                X = zero_rows_to(net.apply_norm(xt)[0].numpy(), L)  # a short window's zeros follow the norm
                u = np.arange(L)
                # G[t, v] = sum_u K[u, v] e^{-2 pi i u t / L} / (L D)
                G = np.exp(-2j * np.pi * np.outer(u, u) / L) @ K / (L * D)
                Fr = np.stack([np.fft.rfft(X[t]) for t in range(L)])  # unscaled row spectra
                y_doc = c2r_doc((Fr * G).sum(axis=0), D)
            else:
                X = zero_rows_to(w, L)
                t = np.arange(L)
                h = np.tile(K[0].real, (L, 1)).astype(np.float64)
                for k in range(1, (L + 1) // 2):
                    h += 2.0 * (K[k][None, :] * np.exp(-2j * np.pi * k * t / L)[:, None]).real
                if L % 2 == 0:
                    h += (K[L // 2][None, :] * ((-1.0) ** t)[:, None]).real
                h /= L
                y_doc = (h * X).sum(axis=0)
            err = np.max(np.abs(y_doc - y_torch)) / max(1.0, np.max(np.abs(y_torch)))
            worst = max(worst, err)
    assert worst < 1e-12, f"doc formula disagrees with torch.fft: {worst}"
    return worst


def rel_err(a, e, floor=1e-3):
    """The golden metric (README): max_{t,i} |a_ti - e_ti| / max(floor, max_{t,i} |e_ti|), i.e. the
    worst absolute error relative to the full scale of the expected action stream."""
    a, e = np.asarray(a, np.float64), np.asarray(e, np.float64)
    return float(np.max(np.abs(a - e)) / max(floor, float(np.max(np.abs(e)))))


def rel_err_per_step(a, e, floor=1e-3):
    """Stricter alternative: per step, max_i |a_i - e_i| / max(floor, max_i |e_i|); worst step."""
    a, e = np.asarray(a, np.float64), np.asarray(e, np.float64)
    den = np.maximum(floor, np.max(np.abs(e), axis=1))
    return float(np.max(np.max(np.abs(a - e), axis=1) / den))


# --------------------------------------------------------------------------------------------
MANIFEST = []


def out_map(y, kind, low=None, high=None):
    if kind == "tanh":
        return torch.tanh(y)
    if kind == "limits":
        lo = torch.tensor(low, dtype=y.dtype)
        hi = torch.tensor(high, dtype=y.dtype)
        return (hi - lo) / 2 * torch.tanh(y) + (hi + lo) / 2
    return y


def emit(name, ckpt_rel, export_args, net, obs, *, L=1, order="oldest-first", padding="zeros",
         scale=None, shift=None, omap="none", low=None, high=None, description="", windowed=False,
         flip_check=False, lips_check=False, extra=None):
    """Computes expected actions with `net` (any float dtype; copied to float64), writes CSVs and the
    manifest entry. `windowed`: net takes (B, L, D); otherwise (B, D)."""
    case_dir = CASES / name
    case_dir.mkdir(parents=True, exist_ok=True)
    T, D = obs.shape
    # observations.csv, and check it parses back to the same float32 values
    lines = [fmt_row(r, "%.9g") for r in obs.astype(np.float64)]
    back = np.array([[float(v) for v in ln.split(",")] for ln in lines], dtype=np.float32)
    assert np.array_equal(back.view(np.uint32), obs.view(np.uint32)), name
    (case_dir / "observations.csv").write_text("\n".join(lines) + "\n")

    net64 = copy.deepcopy(net).double().eval()
    net32 = copy.deepcopy(net).float().eval()
    sc = np.ones(D) if scale is None else np.asarray(scale, np.float64)
    sh = np.zeros(D) if shift is None else np.asarray(shift, np.float64)
    x64 = (obs.astype(np.float64) + sh) * sc
    x32 = ((obs + sh.astype(np.float32)) * sc.astype(np.float32)).astype(np.float32)
    if windowed:  # one (1, rows, D) tensor per step: with padding "short" fewer than L rows at first
        w64, w32 = windows(x64, L, order, padding), windows(x32.astype(np.float64), L, order, padding)
        step64 = [torch.from_numpy(w[None]) for w in w64]
        step32 = [torch.from_numpy(w[None]).float() for w in w32]
    else:
        in64, in32 = torch.from_numpy(x64), torch.from_numpy(x32)
        step64 = [in64[t:t + 1] for t in range(T)]
        step32 = [in32[t:t + 1] for t in range(T)]
    grad_ctx = torch.enable_grad if lips_check else torch.no_grad
    with grad_ctx():
        exp = np.stack([out_map(net64(x), omap, low, high).detach()[0].numpy() for x in step64])
        f32 = np.stack([out_map(net32(x), omap, low, high).detach()[0].numpy() for x in step32])
    assert np.all(np.isfinite(exp)), name
    info = {}
    if flip_check:
        info["doc_formula_vs_torch_fft"] = check_flip_formulas(net64, w64)
    if lips_check:
        f = net64.f_net if hasattr(net64, "f_net") else net64.pi.mlp
        a = jac_frobenius(f, in64)
        b = jac_frobenius_functorch(f, in64)
        d = float(torch.max(torch.abs(a - b) / torch.clamp(b, min=1e-300)))
        assert d < 1e-12, (name, d)
        info["autograd_vs_functorch_jacobian_norm"] = d
    A = exp.shape[1]
    (case_dir / "expected_actions.csv").write_text("\n".join(fmt_row(r, "%.17g") for r in exp) + "\n")
    e32 = rel_err(f32, exp)
    info["torch_float32_rel_err"] = e32  # PyTorch's own float32 forward under the golden metric
    info["torch_float32_rel_err_per_step"] = rel_err_per_step(f32, exp)
    entry = {
        "name": name,
        "checkpoint": ckpt_rel,
        "export_args": export_args,
        "obs_dim": D,
        "action_dim": A,
        "obs_len": L,
        "steps": T,
        "description": description,
        "observations": f"tests/golden/cases/{name}/observations.csv",
        "expected_actions": f"tests/golden/cases/{name}/expected_actions.csv",
        # 1e-5 unless PyTorch's own float32 forward already needs more than 1e-6 of it
        "tolerance": 1e-5 if e32 < 1e-6 else 1e-4,
        "semantics": dict({"window_order": order, "padding": padding, "output_map": omap}, **(extra or {})),
        "checks": info,
    }
    assert e32 < 1e-5, (name, e32)
    MANIFEST.append(entry)
    print(f"{name:34s} T={T:3d} D={D:3d} A={A} L={L:2d} f32err={e32:.2e}")


def report_padding_differences(family, L):
    """Prints how far apart the paddings' actions are in the first L - 1 steps (after that they agree)."""
    actions = {e["name"][len(family) + 1:]: np.loadtxt(ROOT / e["expected_actions"], delimiter=",", ndmin=2)
               for e in MANIFEST if e["name"].startswith(family + "_")}
    for a, b in (("zeros", "first"), ("zeros", "short"), ("first", "short")):
        for order in ("oldest", "newest"):
            x, y = actions[f"{order}_{a}"], actions[f"{order}_{b}"]
            assert np.array_equal(x[L - 1:], y[L - 1:]), (family, order, a, b)
            print(f"  {family} {order}-first: max |{a} - {b}| over steps 0..{L - 2} = "
                  f"{np.max(np.abs(x[:L - 1] - y[:L - 1])):.3g}")


def seed(name):
    s = zlib.crc32(name.encode())
    torch.manual_seed(s)
    return np.random.default_rng(s)


def steps_for(L, long=False):
    return 200 if long else max(3 * L + 7, 16)


def rel(p):
    return str(p.relative_to(ROOT))


def flip_args(L, act, order, padding, fft="2d", out_act=None, more=()):
    # The 2-D window length is the kernel's first dimension; the 1-D kernel leaves it ambiguous.
    a = ["--arch", "flipnet", "--fft", fft, "--activation", act,
         "--window-order", order, "--window-pad", padding]
    if fft == "1d":
        a += ["--obs-len", str(L)]
    if out_act is not None:
        a += ["--output-activation", out_act]
    return a + list(more)


def fmt_list(v):
    return ",".join(repr(float(x)) for x in v)


# --------------------------------------------------------------------------------------------
def flipnet_case(name, L, D, hidden, act, A, *, norm="none", order="oldest-first", padding="zeros",
                 out_act=None, fft="2d", long=False, obs_scale=1.0, steps=None, dtype=torch.float32,
                 save="pt", prefix="", explicit_prefix=True, flag_obs_scale=None, limits=None, desc="",
                 seed_name=None):
    rng = seed(seed_name or name)  # cases sharing a seed_name share the network and the stream
    out_cls = ACTS[out_act] if out_act else nn.Tanh
    norm_t = {"none": "none", "batch": "batch_norm", "layer": "layer_norm"}[norm]
    net = FlipNet([D] + hidden + [A], D, L, ACTS[act], out_cls, fft_2d=(fft == "2d"), norm=norm_t)
    if dtype == torch.float64:
        net = net.double()
        with torch.no_grad():  # values that float32 cannot hold
            for p in net.parameters():
                p.mul_(1.0 + 1e-3 * torch.randn_like(p))
    randomize_kernel(net)
    randomize_norm(net)
    net.eval()
    root = Wrapper(prefix[:-1], net) if prefix else net  # keys '<prefix>filter_kernel', ...
    sd = root.state_dict()
    meta = sd._metadata
    if dtype in (torch.float16, torch.bfloat16):
        sd = cast_state(sd, dtype)
        # the float32 module now holds exactly the rounded values; the reference widens them to f64
        root.load_state_dict(cast_state(sd, torch.float32))
    case_dir = CASES / name
    case_dir.mkdir(parents=True, exist_ok=True)
    more = []
    if prefix and explicit_prefix:
        more += ["--prefix", prefix]
    if save == "safetensors":
        ck = case_dir / "policy.safetensors"
        save_safetensors(sd, ck)
    else:
        ck = case_dir / "policy.pt"
        kw = {"pickle_protocol": 4} if save == "pickle4" else {}
        torch.save(as_ordered(sd, meta), ck, **kw)
    scale = None
    if flag_obs_scale is not None:
        scale = flag_obs_scale
        more += ["--obs-scale", fmt_list(scale)]
    omap, low, high = "none", None, None
    if limits is not None:
        low, high = limits
        omap = "limits"
        more += ["--output-map", "limits", "--action-low", fmt_list(low), "--action-high", fmt_list(high)]
    T = steps or steps_for(L, long)
    obs = make_obs(rng, T, D, obs_scale)
    args = flip_args(L, act, order, padding, fft, out_act, more)
    emit(name, rel(ck), args, net, obs, L=L, order=order, padding=padding, scale=scale, omap=omap,
         low=low, high=high, description=desc, windowed=True, flip_check=True,
         extra={"arch": "flipnet", "fft": fft, "norm": norm, "hidden_activation": act,
                "output_activation": out_act or "tanh", "dtype": str(dtype).replace("torch.", ""),
                "format": save})


def build_cases():
    # ---------------- FlipNet, 2-D filter ----------------
    flipnet_case("flip2d_L10_D10_relu", 10, 10, [16, 16], "relu", 2,
                 desc="2-D filter, square window, no norm, oldest-first, zero padding, default tanh head")
    flipnet_case("flip2d_L9_D7_leakyrelu_bn", 9, 7, [16], "leaky_relu", 3, norm="batch", order="newest-first",
                 padding="first",
                 desc="odd L and odd D (last bin keeps its imaginary part), BatchNorm eval folded, newest-first, first-padding")
    flipnet_case("flip2d_L16_D17_elu_ln_long", 16, 17, [24, 24], "elu", 2, norm="layer", padding="first",
                 out_act="identity", long=True,
                 desc="long stream (200 steps): ring wrap-around many times; LayerNorm; identity output activation")
    flipnet_case("flip2d_L6_D9_selu_bn", 6, 9, [12, 12], "selu", 1, norm="batch", out_act="sigmoid",
                 desc="BatchNorm with zero padding (padding rows become the folded bias), sigmoid output")
    flipnet_case("flip2d_L8_D348_gelu_ln_big", 8, 348, [32, 32], "gelu", 4, norm="layer", order="newest-first",
                 steps=3 * 8 + 7, desc="wide observation (348 features, even D), LayerNorm, newest-first, exact GELU")
    flipnet_case("flip2d_L1_D5_silu", 1, 5, [8], "silu", 1, order="newest-first", padding="first",
                 desc="window of one row: the filter is a per-row frequency-domain map")
    flipnet_case("flip2d_L4_D1_tanh_bn", 4, 1, [8, 8], "tanh", 1, norm="batch", padding="first", out_act="identity", obs_scale=3.0,
                 desc="a single feature (D=1, one bin whose imaginary part is dropped), BatchNorm")
    flipnet_case("flip2d_L5_D2_sigmoid_ln", 5, 2, [8], "sigmoid", 2, norm="layer", order="newest-first",
                 desc="D=2 (DC and Nyquist only), LayerNorm on zero padding rows gives its bias")
    flipnet_case("flip2d_L12_D3_softplus", 12, 3, [16, 16], "softplus", 2, padding="first", obs_scale=8.0,
                 desc="softplus hidden with large inputs (x>20 branch), first-padding")
    flipnet_case("flip2d_L7_D4_linear", 7, 4, [10, 10], "linear", 2, order="newest-first", padding="zeros",
                 out_act="identity", desc="GOPS alias 'linear' = identity hidden; the whole policy is linear")
    flipnet_case("flip2d_L3_D6_identity_sigmoid", 3, 6, [8], "identity", 2, norm="layer", out_act="sigmoid",
                 padding="first", desc="'identity' hidden flag value, sigmoid output")
    flipnet_case("flip2d_L10_D6_obsscale_limits", 10, 6, [16, 16], "relu", 2, norm="batch", padding="first",
                 obs_scale=[10, 0.5, 3, 100, 1, 0.01],
                 flag_obs_scale=[0.1, 2.0, 0.25, 0.01, 1.0, 100.0],
                 limits=([-0.5, 0.0], [0.5, 4.0]),
                 desc="--obs-scale applied before window/norm; --output-map limits with asymmetric limits")
    # ---------------- FlipNet, 1-D filter ----------------
    flipnet_case("flip1d_L8_D5_relu_long", 8, 5, [16, 16], "relu", 2, fft="1d", long=True,
                 desc="1-D filter, even L (Nyquist tap), odd D, 200 steps")
    flipnet_case("flip1d_L7_D6_tanh", 7, 6, [16], "tanh", 3, fft="1d", order="newest-first", padding="first",
                 desc="1-D filter, odd L, even D, newest-first, first-padding")
    flipnet_case("flip1d_L5_D3_gelu", 5, 3, [12, 12], "gelu", 1, fft="1d", padding="first", out_act="identity", obs_scale=3.0,
                 desc="1-D filter, odd L, odd D")
    flipnet_case("flip1d_L6_D4_elu", 6, 4, [8], "elu", 2, fft="1d", order="newest-first",
                 desc="1-D filter, even L, even D, zero padding")
    flipnet_case("flip1d_L1_D4_selu", 1, 4, [8], "selu", 2, fft="1d", out_act="sigmoid",
                 desc="1-D filter with L=1: kernel (1, D), taps = Re K[0]")
    # ---------------- episode start: every padding x order x filter ----------------
    # One network and stream per family, so the families' cases differ only in the window.
    families = [
        ("window_2d_ln_L6_D5", dict(L=6, D=5, hidden=[12, 12], act="gelu", A=2, norm="layer")),
        ("window_2d_bn_L7_D4", dict(L=7, D=4, hidden=[12], act="elu", A=2, norm="batch", out_act="identity")),
        ("window_1d_L6_D3", dict(L=6, D=3, hidden=[12], act="tanh", A=2, fft="1d")),
    ]
    for family, k in families:
        for order in ("oldest-first", "newest-first"):
            for padding in ("zeros", "first", "short"):
                name = f"{family}_{order.split('-')[0]}_{padding}"
                how = {"zeros": "zero network inputs", "first": "x_0 repeated",
                       "short": "only the rows received (a shorter tensor; rfft zero-fills the end)"}[padding]
                flipnet_case(name, k["L"], k["D"], k["hidden"], k["act"], k["A"], norm=k.get("norm", "none"),
                             order=order, padding=padding, out_act=k.get("out_act"), fft=k.get("fft", "2d"),
                             seed_name=family, desc=f"episode start, {order}, padding {padding}: {how}")
        report_padding_differences(family, k["L"])
    # ---------------- dtype / container variants ----------------
    flipnet_case("dtype_f64_flip2d_L6_D5_ln", 6, 5, [12], "tanh", 2, norm="layer", dtype=torch.float64,
                 desc="checkpoint stored as float64 (DoubleStorage) with genuinely double values")
    flipnet_case("dtype_f16_flip2d_L5_D4_bn", 5, 4, [12], "relu", 2, norm="batch", dtype=torch.float16,
                 order="newest-first", desc="float16 (HalfStorage) checkpoint; reference from the fp16 values")
    flipnet_case("dtype_bf16_flip1d_L4_D3", 4, 3, [8], "silu", 1, fft="1d", dtype=torch.bfloat16,
                 desc="bfloat16 (BFloat16Storage) checkpoint; reference from the bf16 values")
    flipnet_case("format_pickle4_flip2d_L4_D6", 4, 6, [12], "elu", 2, save="pickle4", padding="first",
                 desc="torch.save(pickle_protocol=4): FRAME / SHORT_BINUNICODE / MEMOIZE / STACK_GLOBAL")
    flipnet_case("format_safetensors_flip2d_L5_D5_bn", 5, 5, [12], "gelu", 2, norm="batch", save="safetensors",
                 desc="safetensors file (F32 plus an I64 0-dim num_batches_tracked), space-padded header")
    flipnet_case("prefix_explicit_flip2d_L4_D4", 4, 4, [8], "relu", 2, norm="layer", prefix="actor.policy.",
                 desc="keys 'actor.policy.filter_kernel', 'actor.policy.mlp.0.weight', ... with --prefix actor.policy.")
    flipnet_case("prefix_detected_flip1d_L6_D3", 6, 3, [8], "tanh", 1, fft="1d", prefix="module.",
                 explicit_prefix=False,
                 desc="DataParallel-style 'module.' prefix, no --prefix flag: the exporter must detect it")

    # ---------------- plain MLP ----------------
    def mlp_case(name, sizes, act, out_act, *, keys="mlp.", omap="none", limits=None, flag_obs_scale=None,
                 obs_scale=1.0, dtype=torch.float32, sn=False, steps=16, desc=""):
        rng = seed(name)
        seq = mlp(sizes, ACTS[act], ACTS[out_act])
        if sn:
            for i in range(0, len(seq), 2):
                seq[i] = torch.nn.utils.spectral_norm(seq[i])
            seq.train()
            with torch.no_grad():
                for _ in range(4):  # power iterations move weight_u / weight_v
                    seq(torch.randn(8, sizes[0]))
            seq.eval()
        with torch.no_grad():  # scale up so the nets are not near-linear
            for n, p in seq.named_parameters():
                if n.endswith("weight") or n.endswith("weight_orig"):
                    p.mul_(1.5)
        root = Wrapper(keys[:-1], seq) if keys else seq
        sd = root.state_dict()
        meta = sd._metadata
        if dtype != torch.float32:
            sd = cast_state(sd, dtype)
            root.load_state_dict(cast_state(sd, torch.float32))
        case_dir = CASES / name
        case_dir.mkdir(parents=True, exist_ok=True)
        ck = case_dir / "policy.pt"
        torch.save(as_ordered(sd, meta), ck)
        args = ["--arch", "mlp-sn" if sn else "mlp", "--activation", act, "--output-activation", out_act]
        low = high = None
        scale = None
        if flag_obs_scale is not None:
            scale = flag_obs_scale
            args += ["--obs-scale", fmt_list(scale)]
        if omap == "tanh":
            args += ["--output-map", "tanh"]
        if omap == "limits":
            low, high = limits
            args += ["--output-map", "limits", "--action-low", fmt_list(low), "--action-high", fmt_list(high)]
        obs = make_obs(rng, steps, sizes[0], obs_scale)
        emit(name, rel(ck), args, seq, obs, scale=scale, omap=omap, low=low, high=high, description=desc,
             extra={"arch": "mlp-sn" if sn else "mlp", "keys": keys or "(none)", "hidden_activation": act,
                    "output_activation": out_act, "dtype": str(dtype).replace("torch.", "")})

    mlp_case("mlp_flipnet_keys_elu", [6, 16, 16, 2], "elu", "tanh", keys="mlp.",
             desc="plain MLP with FlipNet-style keys mlp.{2j}.weight/bias")
    mlp_case("mlp_gops_keys_gelu", [5, 16, 16, 3], "gelu", "identity", keys="pi.", omap="limits",
             limits=([-2.0, -1.0, 0.0], [2.0, 3.0, 0.5]),
             desc="GOPS-style keys pi.{2j}.* (no limit buffers), limits via flags")
    mlp_case("mlp_sequential_keys_leakyrelu", [4, 12, 12, 12, 1], "leaky_relu", "identity", keys="",
             omap="tanh", desc="bare nn.Sequential state_dict keys {2j}.weight, four layers, --output-map tanh")
    mlp_case("mlp_obsscale_softplus", [3, 8, 2], "softplus", "sigmoid", keys="mlp.", obs_scale=[50, 0.1, 5],
             flag_obs_scale=[0.02, 10.0, 0.2], desc="--obs-scale on a plain MLP, softplus hidden, sigmoid output")
    mlp_case("mlp_big_silu", [64, 256, 256, 8], "silu", "tanh", keys="mlp.", steps=12,
             desc="the big one: 64 -> 256 -> 256 -> 8 (about 83k parameters)")
    mlp_case("dtype_bf16_mlp_relu", [5, 16, 2], "relu", "identity", keys="mlp.", dtype=torch.bfloat16,
             desc="bfloat16 MLP checkpoint; reference from the bf16 values")
    mlp_case("mlpsn_relu", [6, 16, 16, 2], "relu", "tanh", keys="mlp.", sn=True,
             desc="spectral_norm on every Linear (weight_orig/weight_u/weight_v after 4 power iterations); eval sigma = u^T W v")
    mlp_case("mlpsn_sequential_tanh", [3, 8, 8, 1], "tanh", "identity", keys="", sn=True, omap="limits",
             limits=([-3.0], [1.0]), desc="spectrally normalized bare Sequential, limits map")

    # ---------------- LipsNet (xjsong99 layout) ----------------
    def lips_case(name, f_sizes, act, out_act, *, global_lips, k_init, k_sizes=None, k_act="tanh",
                  k_out="identity", eps=1e-4, squash=True, zero_rows=(), obs_scale=1.0, steps=16, desc=""):
        rng = seed(name)
        net = LipsNet(f_sizes, ACTS[act], ACTS[out_act], global_lips, k_init, k_sizes, ACTS[k_act], ACTS[k_out],
                      eps=eps, squash_action=False)
        if zero_rows:
            zero_some_biases(net.f_net, 3)
        net.eval()
        case_dir = CASES / name
        case_dir.mkdir(parents=True, exist_ok=True)
        ck = case_dir / "policy.pt"
        torch.save(net.state_dict(), ck)
        args = ["--arch", "lipsnet", "--activation", act, "--output-activation", out_act, "--lips-eps", repr(eps)]
        if not global_lips:
            args += ["--k-activation", k_act, "--k-output-activation", k_out]
        omap = "tanh" if squash else "none"
        if squash:
            args += ["--output-map", "tanh"]
        obs = make_obs(rng, steps, f_sizes[0], obs_scale, zero_rows)
        emit(name, rel(ck), args, net, obs, omap=omap, description=desc, lips_check=True,
             extra={"arch": "lipsnet", "global_lips": global_lips, "eps": eps, "hidden_activation": act,
                    "output_activation": out_act, "k_activation": None if global_lips else k_act,
                    "k_output_activation": None if global_lips else k_out, "squash_action": squash})

    lips_case("lipsnet_global_relu_tanh", [5, 16, 16, 2], "relu", "identity", global_lips=True, k_init=0.0,
              zero_rows=(3, 9), desc="global K = softplus(k_net.k) (0-dim); squash tanh; all-zero rows with zero "
              "biases hit ReLU'(0) = 0 in the Jacobian")
    lips_case("lipsnet_global_tanh_noout", [4, 12, 3], "tanh", "tanh", global_lips=True, k_init=-0.7, eps=1e-3,
              squash=False, desc="global K, tanh output activation inside f (in the Jacobian), eps 1e-3, no squash")
    lips_case("lipsnet_local_softplusK", [6, 16, 16, 3], "elu", "identity", global_lips=False, k_init=1.0,
              k_sizes=[6, 12, 1], k_act="tanh", k_out="softplus", squash=False,
              desc="local K MLP k_net.k.{2j} (tanh hidden, softplus out), no squash")
    lips_case("lipsnet_local_identityK_gelu", [3, 16, 2], "gelu", "identity", global_lips=False, k_init=0.5,
              k_sizes=[3, 8, 8, 1], k_act="tanh", k_out="identity", eps=1e-5,
              desc="local K with the public default Identity output (K may go negative), two K hidden layers, squash")

    # ---------------- GOPS synthetic run folders ----------------
    def gops_case(name, cfg_extra, pi, obs_dim, act_dim, high, low, *, squash=True, lim_dtype=torch.float32,
                  scale=None, shift=None, obs_scale=1.0, steps=16, iters=(500, 1500), desc=""):
        rng = seed(name)
        run = CASES / name / "run"
        (run / "apprfunc").mkdir(parents=True, exist_ok=True)
        cfg = {
            "env_id": "synthetic_env",
            "algorithm": "DDPG",
            "enable_cuda": False,
            "action_type": "continu",
            "obsv_dim": obs_dim,
            "action_dim": act_dim,
            "action_high_limit": high,
            "action_low_limit": low,
            "policy_act_distribution": "default",
            "value_func_type": "MLP",
            "value_hidden_sizes": [16],
            "value_hidden_activation": "relu",
            "value_output_activation": "linear",
        }
        cfg.update(cfg_extra)
        if scale is not None:
            cfg["obs_scale"] = scale
        if shift is not None:
            cfg["obs_shift"] = shift
        (run / "config.json").write_text(json.dumps(cfg, indent=4) + "\n")
        policy = GopsDetermPolicy(pi, high, low, squash=squash, lim_dtype=lim_dtype)
        for it in sorted(iters):
            pol = policy
            if it != max(iters):  # the lower iteration holds other weights
                pol = copy.deepcopy(policy)
                with torch.no_grad():
                    for p in pol.parameters():
                        p.add_(0.5 * torch.randn_like(p))
            torch.save(GopsContainer(pol, obs_dim, act_dim).state_dict(), run / "apprfunc" / f"apprfunc_{it}.pkl")
        obs = make_obs(rng, steps, obs_dim, obs_scale)
        emit(name, rel(run), [], policy, obs, scale=scale, shift=shift, description=desc,
             lips_check=isinstance(pi, GopsLipsNet),
             extra={"arch": "gops", "func_type": cfg["policy_func_type"], "iterations": list(iters),
                    "squash": squash, "output_map": "limits" if squash else "none"})

    torch.manual_seed(zlib.crc32(b"gops_synth_mlp_obsscale"))
    gops_case("gops_synth_mlp_obsscale",
              {"policy_func_name": "DetermPolicy", "policy_func_type": "MLP", "policy_hidden_sizes": [16, 16],
               "policy_hidden_activation": "elu", "policy_output_activation": "linear"},
              mlp([5, 16, 16, 2], nn.ELU, nn.Identity), 5, 2, [1.5, 4.0], [-0.5, -4.0], lim_dtype=torch.float64,
              scale=[0.5, 0.1, 2.0, 1.0, 0.25], shift=[1.0, -3.0, 0.0, 0.5, 2.0], obs_scale=[2, 10, 0.5, 1, 4],
              desc="GOPS MLP DetermPolicy run folder: whole-container state dict (q, q_target, policy_target noise), "
                   "iterations 500 and 1500 (1500 sorts before 500 as a string), float64 limit buffers, "
                   "obs_scale + obs_shift from config.json, asymmetric limits")
    torch.manual_seed(zlib.crc32(b"gops_synth_lipsnet_global"))
    gops_case("gops_synth_lipsnet_global",
              {"policy_func_name": "DetermPolicy", "policy_func_type": "LipsNet", "policy_hidden_sizes": [16, 16],
               "policy_hidden_activation": "gelu", "policy_output_activation": "linear",
               "policy_lips_init_value": -1.0, "policy_lips_auto_adjust": True, "policy_lips_learning_rate": 1e-3,
               "policy_lips_hidden_sizes": None, "policy_eps": 1e-4, "policy_lambda": 0.1,
               "policy_local_lips": False, "policy_squash_action": True, "policy_learning_rate": 1e-3},
              GopsLipsNet([4, 16, 16, 2], nn.GELU, nn.Identity, -1.0, 1e-4, False, None), 4, 2,
              [1.0, 2.0], [-1.0, 0.0], squash=True, iters=(2000, 10000),
              desc="GOPS LipsNet DetermPolicy, global K policy.pi.K.K (0-dim), squash_action -> limits map")
    torch.manual_seed(zlib.crc32(b"gops_synth_lipsnet_local"))
    gops_case("gops_synth_lipsnet_local",
              {"policy_func_name": "DetermPolicy", "policy_func_type": "LipsNet", "policy_hidden_sizes": [12],
               "policy_hidden_activation": "tanh", "policy_output_activation": "tanh",
               "policy_lips_init_value": 1.5, "policy_lips_auto_adjust": True, "policy_lips_learning_rate": 1e-3,
               "policy_lips_hidden_sizes": [8], "policy_eps": 1e-3, "policy_lambda": 0.1,
               "policy_local_lips": True, "policy_squash_action": False, "policy_learning_rate": 1e-3},
              GopsLipsNet([5, 12, 3], nn.Tanh, nn.Tanh, 1.5, 1e-3, True, [5, 8, 1]), 5, 3,
              [1.0, 1.0, 1.0], [-1.0, -1.0, -1.0], squash=False, scale=[1.0, 0.5, 0.5, 2.0, 1.0],
              desc="GOPS LipsNet DetermPolicy, local K policy.pi.K.K.{2j} (Tanh hidden, Softplus out), "
                   "squash_action false -> raw output (no limits map), eps 1e-3, tanh output activation")

    # ---------------- real GOPS runs (referenced, not copied) ----------------
    def real_gops(name, folder, sampler, desc):
        rng = seed(name)
        run = GOPS_REAL / folder
        cfg = json.loads((run / "config.json").read_text())
        pkls = {int(m.group(1)): p for p in (run / "apprfunc").iterdir()
                if (m := re.fullmatch(r"apprfunc_(\d+)\.pkl", p.name))}
        sd = torch.load(pkls[max(pkls)], map_location="cpu")
        sizes = [cfg["obsv_dim"]] + cfg["policy_hidden_sizes"] + [cfg["action_dim"]]
        assert cfg["policy_func_type"] == "MLP" and cfg["policy_func_name"] == "DetermPolicy"
        pi = mlp(sizes, ACTS[cfg["policy_hidden_activation"]], ACTS[cfg.get("policy_output_activation", "linear")])
        pol = GopsDetermPolicy(pi, [0.0] * cfg["action_dim"], [0.0] * cfg["action_dim"])
        pol.load_state_dict({k[len("policy."):]: v for k, v in sd.items() if k.startswith("policy.")})
        obs = sampler(rng).astype(np.float32)
        ck = "tests/fixtures/third_party/gops/" + folder
        emit(name, ck, [], pol, obs, scale=cfg.get("obs_scale"), shift=cfg.get("obs_shift"), description=desc,
             extra={"arch": "gops", "func_type": "MLP", "iterations": sorted(pkls), "squash": True,
                    "output_map": "limits"})

    def pendulum(rng):
        th = rng.uniform(-np.pi, np.pi, 50)
        return np.stack([np.cos(th), np.sin(th), rng.uniform(-8, 8, 50)], axis=1)

    def veh3dof(rng):
        sc = np.array(json.loads((GOPS_REAL / "infadp_veh3dofconti" / "config.json").read_text())["obs_scale"])
        return rng.uniform(-1.0, 1.0, (50, sc.size)) / sc  # network input (o * scale) in [-1, 1]

    real_gops("gops_ddpg_gym_pendulum", "ddpg_gym_pendulum", pendulum,
              "real GOPS DDPG pendulum run (apprfunc_8000.pkl), relu 64x64, limits +-2; obs [cos, sin, thdot]")
    real_gops("gops_infadp_veh3dofconti", "infadp_veh3dofconti", veh3dof,
              "real GOPS INFADP veh3dofconti run (apprfunc_4000.pkl), 26-dim obs with obs_scale from config")


def main():
    if CASES.exists():
        shutil.rmtree(CASES)
    CASES.mkdir(parents=True)
    build_cases()
    names = [e["name"] for e in MANIFEST]
    assert len(names) == len(set(names))
    (GOLDEN / "manifest.json").write_text(json.dumps(MANIFEST, indent=2) + "\n")
    total = sum(p.stat().st_size for p in GOLDEN.rglob("*") if p.is_file())
    print(f"{len(MANIFEST)} cases, tests/golden = {total / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
