"""PyTorch definitions of the networks flipnet-rt runs, with the parameter names of the public code.

FlipNet (= LipsNet++ / LipsNet_v2) follows the public FlipNet.py: `filter_kernel` (complex as a
trailing (re, im) axis), optional `norm_layer` (2-D filter only), `mlp.{2j}` Linear layers. Used by
the training scripts here and by tests/golden/generate.py; never by the build or the runtime.
"""

import torch
import torch.nn as nn


# --------------------------------------------------------------------------------------------
# Activations (export flag value -> torch module class). 'linear' is GOPS's name for identity.
ACTS = {
    "relu": nn.ReLU,
    "leaky_relu": nn.LeakyReLU,  # slope 0.01
    "elu": nn.ELU,  # alpha 1
    "selu": nn.SELU,
    "gelu": nn.GELU,  # exact erf form (torch default)
    "silu": nn.SiLU,
    "tanh": nn.Tanh,
    "sigmoid": nn.Sigmoid,
    "softplus": nn.Softplus,  # beta 1, threshold 20
    "identity": nn.Identity,
    "linear": nn.Identity,
}


def mlp(sizes, act, out_act):
    """Linear layers at even indices, activation modules at odd ones (GOPS / LipsNet / FlipNet)."""
    layers = []
    for j in range(len(sizes) - 1):
        layers += [nn.Linear(sizes[j], sizes[j + 1]), (act if j < len(sizes) - 2 else out_act)()]
    return nn.Sequential(*layers)


# --------------------------------------------------------------------------------------------
# FlipNet (= LipsNet++ / LipsNet_v2): parameter names and forward as in the public FlipNet.py.
class FlipNet(nn.Module):
    def __init__(self, sizes, obs_dim, obs_len, act, out_act=nn.Tanh, fft_2d=True, norm="none"):
        super().__init__()
        self.enable_fft_2d = fft_2d
        self.norm_layer_type = norm  # "none" | "batch_norm" | "layer_norm" (2-D only)
        self.obs_dim, self.obs_len = obs_dim, obs_len
        if fft_2d:
            if norm == "batch_norm":
                self.norm_layer = nn.BatchNorm1d(obs_dim)
            elif norm == "layer_norm":
                self.norm_layer = nn.LayerNorm(obs_dim)
            shape = (obs_len, obs_dim // 2 + 1)
        else:
            assert norm == "none"
            shape = (obs_len // 2 + 1, obs_dim)
        self.filter_kernel = nn.Parameter(torch.zeros(*shape, 2))
        self.mlp = mlp(sizes, act, out_act)

    def apply_norm(self, x):
        if self.enable_fft_2d and self.norm_layer_type == "batch_norm":
            return self.norm_layer(x.reshape(-1, self.obs_dim)).reshape(x.shape)
        if self.enable_fft_2d and self.norm_layer_type == "layer_norm":
            return self.norm_layer(x)
        return x

    def filt(self, x):
        """x (B, L, D) -> filtered (B, L, D), norm included."""
        k = torch.view_as_complex(self.filter_kernel)
        if self.enable_fft_2d:
            x = self.apply_norm(x)
            s = (self.obs_len, self.obs_dim)
            xf = torch.fft.rfft2(x, s=s, dim=(1, 2), norm="ortho") * k
            return torch.fft.irfft2(xf, s=s, dim=(1, 2), norm="ortho")
        xf = torch.fft.rfft(x, n=self.obs_len, dim=1, norm="ortho") * k
        return torch.fft.irfft(xf, n=self.obs_len, dim=1, norm="ortho")

    def forward(self, x):
        return self.mlp(self.filt(x)[..., 0, :])
