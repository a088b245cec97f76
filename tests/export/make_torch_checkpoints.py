#!/usr/bin/python3
"""Writes tests/export/fixtures/torch/: policies saved the ways users save them.

Run with Debian's python3-torch (PyTorch 1.13): /usr/bin/python3 tests/export/make_torch_checkpoints.py
The output is committed; the tests only read it. expected.json holds, per checkpoint that exports,
observations and the action PyTorch computes for each (in float64, model.double()): the
deterministic action of the network as its own code defines it.

- state dicts and whole modules (torch.save(model), protocols 1, 2, 4) of nn.Sequential MLPs
  with Dropout between the layers, PReLU/BatchNorm/LeakyReLU(0.2)/GELU(tanh) that must be refused;
- FlipNet (tools/train/flipnet_torch.py) saved both ways;
- a GOPS-like DetermPolicy module (its class named gops.apprfunc.mlp.DetermPolicy);
- training checkpoints wrapping state dicts ({'model': ..., 'optimizer': ..., 'epoch': ...});
- stochastic actors: GOPS StochaPolicy runs (mlp_shared, mlp_separated, parameter), key-named
  mean/log_std heads, a plain MLP with 2 * action_dim outputs.
"""
import collections
import json
import os
import shutil
import sys
import types

import numpy as np
import torch
import torch.nn as nn

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "fixtures", "torch")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "train"))
from flipnet_torch import FlipNet  # noqa: E402

EXPECTED = {}


def path(name):
    return os.path.join(OUT, name)


def observations(obs_dim, rows=5):
    return torch.rand(rows, obs_dim, dtype=torch.float64) * 3.0 - 1.5


def expect(name, forward, obs_dim):
    """forward: float64 observations (rows, obs_dim) -> actions (rows, action_dim)."""
    obs = observations(obs_dim)
    with torch.no_grad():
        actions = forward(obs)
    EXPECTED[name] = {"observations": obs.tolist(), "actions": actions.tolist()}


def as_double(model):
    import copy
    return copy.deepcopy(model).double().eval()


# A module named as GOPS names it, so a whole-module pickle refers to gops.apprfunc.mlp.
def fake_module(name):
    parts = name.split(".")
    for i in range(1, len(parts) + 1):
        sys.modules.setdefault(".".join(parts[:i]), types.ModuleType(".".join(parts[:i])))
    return sys.modules[name]


gops_mlp = fake_module("gops.apprfunc.mlp")
gops_dist = fake_module("gops.utils.act_distribution_type")


class DiracDistribution:
    pass


DiracDistribution.__module__ = gops_dist.__name__
gops_dist.DiracDistribution = DiracDistribution


class DetermPolicy(nn.Module):
    """GOPS DetermPolicy's attributes and forward (gops/apprfunc/mlp.py)."""

    def __init__(self, obs_dim, act_dim, hidden, act_high):
        super().__init__()
        sizes = [obs_dim] + hidden + [act_dim]
        layers = []
        for j in range(len(sizes) - 1):
            layers += [nn.Linear(sizes[j], sizes[j + 1]),
                       nn.ReLU() if j < len(sizes) - 2 else nn.Identity()]
        self.pi = nn.Sequential(*layers)
        self.register_buffer("act_high_lim", torch.tensor(act_high, dtype=torch.float32))
        self.register_buffer("act_low_lim", -torch.tensor(act_high, dtype=torch.float32))
        self.action_distribution_cls = DiracDistribution

    def forward(self, obs):
        return (self.act_high_lim - self.act_low_lim) / 2 * torch.tanh(self.pi(obs)) + (
            self.act_high_lim + self.act_low_lim) / 2


DetermPolicy.__module__ = gops_mlp.__name__
gops_mlp.DetermPolicy = DetermPolicy


def sequential_fixtures():
    torch.manual_seed(2024)
    drop = nn.Sequential(nn.Linear(3, 8), nn.ReLU(), nn.Dropout(0.1), nn.Linear(8, 8), nn.ReLU(),
                         nn.Dropout(0.2), nn.Linear(8, 2)).eval()
    torch.save(drop.state_dict(), path("dropout_mlp_state_dict.pt"))
    expect("dropout_mlp_state_dict.pt", as_double(drop), 3)
    torch.save(drop, path("dropout_mlp_module.pt"))
    expect("dropout_mlp_module.pt", as_double(drop), 3)
    torch.save(drop, path("dropout_mlp_module_protocol1.pt"), pickle_protocol=1)
    expect("dropout_mlp_module_protocol1.pt", as_double(drop), 3)
    torch.save(drop, path("dropout_mlp_module_protocol4.pt"), pickle_protocol=4)
    expect("dropout_mlp_module_protocol4.pt", as_double(drop), 3)

    mixed = nn.Sequential(nn.Dropout(0.1), nn.Linear(4, 6), nn.LeakyReLU(), nn.Linear(6, 6),
                          nn.Tanh(), nn.Dropout(0.3), nn.Linear(6, 3), nn.Sigmoid()).eval()
    torch.save(mixed, path("mixed_activations_module.pt"))
    expect("mixed_activations_module.pt", as_double(mixed), 4)
    torch.save(mixed.state_dict(), path("leading_dropout_state_dict.pt"))

    torch.save(nn.Sequential(nn.Linear(3, 8), nn.PReLU(), nn.Linear(8, 2)).state_dict(),
               path("prelu_state_dict.pt"))
    torch.save(nn.Sequential(nn.Linear(3, 8), nn.PReLU(8), nn.Linear(8, 2)).state_dict(),
               path("prelu_per_channel_state_dict.pt"))
    torch.save(nn.Sequential(nn.Linear(3, 8), nn.BatchNorm1d(8), nn.ReLU(),
                             nn.Linear(8, 2)).state_dict(), path("batchnorm_in_mlp_state_dict.pt"))
    torch.save(nn.Sequential(nn.Linear(3, 8), nn.LeakyReLU(0.2), nn.Linear(8, 2)),
               path("leaky_relu_0_2_module.pt"))
    torch.save(nn.Sequential(nn.Linear(3, 8), nn.GELU(approximate="tanh"), nn.Linear(8, 2)),
               path("gelu_tanh_module.pt"))
    odd = nn.Sequential(nn.Linear(3, 8), nn.ReLU(), nn.Linear(8, 2))
    odd.stats = np.zeros(3)
    torch.save(odd, path("module_with_numpy_attribute.pt"))


def flipnet_fixtures():
    torch.manual_seed(77)
    net = FlipNet([6, 16, 16, 2], obs_dim=6, obs_len=4, act=nn.GELU, norm="layer_norm").eval()
    with torch.no_grad():
        net.filter_kernel.copy_(1.0 + 0.2 * torch.randn_like(net.filter_kernel))
        net.norm_layer.weight.copy_(1.0 + 0.1 * torch.randn(6))
        net.norm_layer.bias.copy_(0.1 * torch.randn(6))
    torch.save(net, path("flipnet_module.pt"))
    torch.save(net.state_dict(), path("flipnet_state_dict.pt"))


def gops_module_fixture():
    torch.manual_seed(31)
    policy = DetermPolicy(5, 2, [16, 16], [2.0, 0.5]).eval()
    torch.save(policy, path("gops_determ_policy_module.pt"))
    expect("gops_determ_policy_module.pt", as_double(policy), 5)


def wrapped_fixtures():
    torch.manual_seed(5)
    model = nn.Sequential(nn.Linear(3, 8), nn.Tanh(), nn.Linear(8, 2))
    optimizer = torch.optim.Adam(model.parameters(), lr=3e-4)
    model(torch.randn(4, 3)).sum().backward()
    optimizer.step()
    model.eval()
    torch.save({"model": model.state_dict(), "optimizer": optimizer.state_dict(), "epoch": 7,
                "lr": 3e-4, "name": "run-1", "losses": [0.5, 0.25], "done": True},
               path("training_checkpoint.pt"))
    expect("training_checkpoint.pt", as_double(model), 3)

    actor = nn.Sequential(nn.Linear(3, 8), nn.Tanh(), nn.Linear(8, 2)).eval()
    critic = nn.Sequential(nn.Linear(5, 8), nn.Tanh(), nn.Linear(8, 1)).eval()
    target = nn.Sequential(nn.Linear(3, 8), nn.Tanh(), nn.Linear(8, 2)).eval()
    actor_opt = torch.optim.SGD(actor.parameters(), lr=0.1, momentum=0.9)
    torch.save({"actor": {"state_dict": actor.state_dict(), "optimizer": actor_opt.state_dict()},
                "critic": {"state_dict": critic.state_dict()},
                "actor_target": target.state_dict(), "step": 100},
               path("actor_critic_checkpoint.pt"))
    expect("actor_critic_checkpoint.pt", as_double(actor), 3)
    EXPECTED["actor_critic_checkpoint.pt critic/state_dict"] = {
        "observations": (obs := observations(5)).tolist(),
        "actions": as_double(critic)(obs).tolist()}

    torch.save({"pi_a": actor.state_dict(), "pi_b": target.state_dict()},
               path("two_policies_checkpoint.pt"))
    torch.save({"model": model, "epoch": 3}, path("wrapped_module_checkpoint.pt"))
    expect("wrapped_module_checkpoint.pt", as_double(model), 3)
    torch.save({"optimizer": optimizer.state_dict(), "epoch": 1}, path("no_policy_checkpoint.pt"))


def mlp(sizes, hidden, out=nn.Identity):
    layers = []
    for j in range(len(sizes) - 1):
        layers += [nn.Linear(sizes[j], sizes[j + 1]), hidden() if j < len(sizes) - 2 else out()]
    return nn.Sequential(*layers)


class StochaPolicy(nn.Module):
    """GOPS StochaPolicy's parameter names (gops/apprfunc/mlp.py) for the three std_type."""

    def __init__(self, obs_dim, act_dim, hidden, std_type, high):
        super().__init__()
        self.std_type = std_type
        sizes = [obs_dim] + hidden + [act_dim]
        if std_type == "mlp_shared":
            self.policy = mlp([obs_dim] + hidden + [2 * act_dim], nn.ELU)
        else:
            self.mean = mlp(sizes, nn.ELU)
            self.log_std = mlp(sizes, nn.ELU) if std_type == "mlp_separated" else nn.Parameter(
                -0.5 * torch.ones(1, act_dim))
        self.register_buffer("act_high_lim", torch.tensor(high, dtype=torch.float32))
        self.register_buffer("act_low_lim", -torch.tensor(high, dtype=torch.float32) + 0.5)

    def mean_action(self, obs):
        if self.std_type == "mlp_shared":
            return torch.chunk(self.policy(obs), 2, dim=-1)[0]
        return self.mean(obs)


def tanh_gauss_mode(policy, obs):
    """TanhGaussDistribution.mode() (gops/utils/act_distribution_type.py)."""
    hi, lo = policy.act_high_lim, policy.act_low_lim
    return (hi - lo) / 2 * torch.tanh(policy.mean_action(obs)) + (hi + lo) / 2


def gops_stochastic_run(folder, std_type, distribution, seed):
    torch.manual_seed(seed)
    run = path(folder)
    os.makedirs(os.path.join(run, "apprfunc"))
    policy = StochaPolicy(4, 2, [16, 16], std_type, [1.0, 2.0]).eval()
    q = mlp([6, 16, 1], nn.ELU)
    state = collections.OrderedDict()
    for k, v in policy.state_dict().items():
        state["policy." + k] = v
    for k, v in q.state_dict().items():
        state["q1.q." + k] = v
    torch.save(state, os.path.join(run, "apprfunc", "apprfunc_100.pkl"))
    config = {"algorithm": "DSAC", "env_id": "scratch", "obsv_dim": 4, "action_dim": 2,
              "action_type": "continu", "action_high_limit": [1.0, 2.0],
              "action_low_limit": [-0.5, -1.5], "policy_func_type": "MLP",
              "policy_func_name": "StochaPolicy", "policy_act_distribution": distribution,
              "policy_hidden_sizes": [16, 16], "policy_hidden_activation": "elu",
              "policy_output_activation": "linear", "policy_min_log_std": -20,
              "policy_max_log_std": 0.5}
    if std_type != "mlp_shared":  # GOPS's default std_type is mlp_shared
        config["policy_std_type"] = std_type
    with open(os.path.join(run, "config.json"), "w") as f:
        json.dump(config, f, indent=4)
    double = as_double(policy)
    mode = (lambda o: tanh_gauss_mode(double, o)) if distribution == "TanhGaussDistribution" \
        else double.mean_action
    expect(folder, mode, 4)
    return policy


def stochastic_fixtures():
    gops_stochastic_run("gops_dsac_mlp_shared", "mlp_shared", "TanhGaussDistribution", 41)
    gops_stochastic_run("gops_sac_mlp_separated", "mlp_separated", "GaussDistribution", 42)
    policy = gops_stochastic_run("gops_sac_parameter", "parameter", "TanhGaussDistribution", 43)
    # The same policy alone, as a plain state dict: mean.{2j} + log_std, no config.
    plain = collections.OrderedDict((k, v) for k, v in policy.state_dict().items()
                                    if not k.startswith("act_"))
    torch.save(plain, path("mean_log_std_state_dict.pt"))
    expect("mean_log_std_state_dict.pt", as_double(policy).mean_action, 4)
    torch.manual_seed(44)
    wide = mlp([3, 8, 4], nn.Tanh).eval()  # 2 * action_dim outputs: mean, log-std
    torch.save(wide.state_dict(), path("mlp_mean_and_log_std_outputs.pt"))
    expect("mlp_mean_and_log_std_outputs.pt", lambda o: as_double(wide)(o)[:, :2], 3)


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)
    sequential_fixtures()
    flipnet_fixtures()
    gops_module_fixture()
    wrapped_fixtures()
    stochastic_fixtures()
    with open(path("expected.json"), "w") as f:
        json.dump(EXPECTED, f, indent=1, sort_keys=True)
        f.write("\n")
    total = sum(os.path.getsize(os.path.join(d, n)) for d, _, ns in os.walk(OUT) for n in ns)
    print(f"wrote {OUT} ({total} bytes)")


if __name__ == "__main__":
    main()
