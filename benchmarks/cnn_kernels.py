"""Can the BEV CNN's convolutions be made cheaper on a CPU? The CPU profile's CNN
(``DriveFeatures`` at 64 px, batch 64: three quarters of a SAC update) timed forward and
forward + backward under each kernel choice, in turn, in one run:

    python benchmarks/cnn_kernels.py [--threads 1] [--rounds 2] [--n 50]

``onednn``: torch's default (oneDNN convolutions, float32); ``channels_last``: the same in
NHWC layout; ``bf16``: ``torch.autocast`` to bfloat16 (oneDNN's bf16 kernels where the CPU
has them, e.g. AVX512_BF16); ``no_onednn``: ``torch.backends.mkldnn.enabled = False``
(torch's own im2col + GEMM convolutions); ``unfold``: each convolution as ``F.unfold`` and
a matrix product. Prints milliseconds per pass and each choice's ratio to ``onednn`` in the
same round. Not part of the test suite.
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import time

import gymnasium as gym
import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from drivevlm_sumo.networks import DriveFeatures
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.provenance import cpu

BATCH, SIZE = 64, 64


class UnfoldConv(nn.Module):
    """A Conv2d computed as unfold + matrix product (the same weights)."""

    def __init__(self, conv: nn.Conv2d):
        super().__init__()
        self.conv = conv

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        c = self.conv
        n, _, h, w = x.shape
        k, s = c.kernel_size[0], c.stride[0]
        cols = F.unfold(x, k, stride=s)
        bias = c.bias.view(1, -1, 1) if c.bias is not None else 0
        y = c.weight.reshape(c.out_channels, -1) @ cols + bias
        return y.view(n, c.out_channels, (h - k) // s + 1, (w - k) // s + 1)


def profile_cnn() -> nn.Module:
    """The CPU profile's BEV CNN with its linear layer (DriveFeatures.cnn)."""
    space = gym.spaces.Dict(
        {
            "bev": gym.spaces.Box(0, 255, (3, SIZE, SIZE), np.uint8),
            "ego_state": gym.spaces.Box(-1, 1, (3,), np.float32),
        }
    )
    features = TrainConfig(profile="cpu").features.kwargs()
    return DriveFeatures(space, **features).cnn


def unfolded(cnn: nn.Module) -> nn.Module:
    out = copy.deepcopy(cnn)
    for name, m in list(out[0].named_children()):
        if isinstance(m, nn.Conv2d):
            out[0]._modules[name] = UnfoldConv(m)
    return out


def timed(f, n: int) -> float:
    for _ in range(5):
        f()
    t0 = time.perf_counter()
    for _ in range(n):
        f()
    return 1000 * (time.perf_counter() - t0) / n


def choice(name: str, cnn: nn.Module, x: torch.Tensor):
    """(forward, forward + backward) closures for one kernel choice."""
    net, inp, ctx = cnn, x, contextlib.nullcontext
    if name == "channels_last":
        net = copy.deepcopy(cnn).to(memory_format=torch.channels_last)
        inp = x.contiguous(memory_format=torch.channels_last)
    elif name == "bf16":

        def ctx():
            return torch.autocast("cpu", dtype=torch.bfloat16)
    elif name == "unfold":
        net = unfolded(cnn)

    def forward():
        with torch.no_grad(), ctx():
            net(inp)

    def both():
        net.zero_grad()
        with ctx():
            y = net(inp).float().sum()
        y.backward()

    return forward, both


CHOICES = ("onednn", "channels_last", "bf16", "no_onednn", "unfold")


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--n", type=int, default=50, help="passes timed per choice")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    print(
        f"machine: {cpu()}, torch {torch.__version__} "
        f"({torch.backends.cpu.get_cpu_capability()}) on {args.threads} thread(s); "
        f"the CPU profile's BEV CNN, batch {BATCH}, {SIZE} px"
    )
    cnn = profile_cnn()
    x = torch.rand(BATCH, 3, SIZE, SIZE)
    for r in range(args.rounds):
        times = {}
        for name in CHOICES:
            forward, both = choice(name, cnn, x)
            torch.backends.mkldnn.enabled = name != "no_onednn"
            try:
                times[name] = (timed(forward, args.n), timed(both, args.n))
            finally:
                torch.backends.mkldnn.enabled = True
        base = times["onednn"]
        print(f"round {r + 1}:")
        for name, (fw, fb) in times.items():
            print(
                f"  {name:14s} forward {fw:6.2f} ms ({fw / base[0]:4.2f}x), forward + backward "
                f"{fb:6.2f} ms ({fb / base[1]:4.2f}x)"
            )


if __name__ == "__main__":
    main()
