"""The policy's features extractor (§4.4): a 6-layer CNN on the BEV and MLPs on the ego
state and the waypoints, concatenated (defaults of the public VLM-RL reference code)."""

from __future__ import annotations

from collections.abc import Sequence

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.policies import ContinuousCritic
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.sac.policies import MultiInputPolicy
from torch import nn

from drivevlm_sumo.errors import ConfigError

CONV_CHANNELS = (8, 16, 32, 64, 128, 256)
CONV_KERNELS = (5, 5, 5, 3, 3, 3)
CONV_STRIDES = (2, 2, 2, 2, 2, 1)
VECTOR_KEYS = ("ego_state", "waypoints", "standing")  # observations fed to the MLPs


def cnn_output_side(size: int, kernels: Sequence[int], strides: Sequence[int]) -> int:
    """Side of the CNN's last feature map for a ``size`` x ``size`` input (< 1: too small)."""
    for k, s in zip(kernels, strides, strict=True):
        size = (size - k) // s + 1
        if size < 1:
            return 0
    return size


def min_input_size(kernels: Sequence[int], strides: Sequence[int]) -> int:
    """The smallest square input the CNN accepts."""
    size = 1
    for k, s in reversed(list(zip(kernels, strides, strict=True))):
        size = (size - 1) * s + k
    return size


class DriveFeatures(BaseFeaturesExtractor):
    """BEV CNN (6 conv layers, by default channels 8-16-32-64-128-256, kernels
    5,5,5,3,3,3, strides 2,2,2,2,2,1, then a linear layer of ``bev_dim``) + an MLP per
    vector observation, concatenated.

    The vector observations reach their MLPs scaled by their Box bounds (speed in km/h
    over the maximum speed, waypoints in metres over the 60 m limit), so every input lies
    in [-1, 1], or by ``speed_scale_kmh`` and ``waypoint_scale_m`` when given (urban
    speeds and the 30 m of route ahead then span about [0, 1] rather than [0, 0.25] and
    [0, 0.5]); SB3 scales the BEV's bytes to [0, 1].

    :param observation_space: the env's Dict space (``bev`` required; ``ego_state``,
        ``waypoints`` and ``standing`` used when present; any extra image key such as
        ``camera`` is ignored)
    :param bev_dim: width of the linear layer after the CNN
    :param vector_dim: width of each vector MLP; 0 passes the scaled vectors straight to
        the policy and value networks (as the public VLM-RL reference code's extractor
        does: small per-key ReLU MLPs on 3 inputs tend to die, see
        docs/reports/2026-12-cpu-training-profile.md#the-per-key-vector-mlps-died)
    :param conv_channels, conv_kernels, conv_strides: the CNN's layers
    :param speed_scale_kmh: the speed that reaches the networks as 1 (None: the Box bound)
    :param waypoint_scale_m: the waypoint offset that reaches them as 1 (None: the bound)
    :param standing_scale_s: the standing time that reaches them as 1 (None: the bound,
        90 s); used when the env observes ``standing``
    """

    def __init__(
        self,
        observation_space: gym.spaces.Dict,
        bev_dim: int = 256,
        vector_dim: int = 64,
        conv_channels: Sequence[int] = CONV_CHANNELS,
        conv_kernels: Sequence[int] = CONV_KERNELS,
        conv_strides: Sequence[int] = CONV_STRIDES,
        speed_scale_kmh: float | None = None,
        waypoint_scale_m: float | None = None,
        standing_scale_s: float | None = None,
    ):
        if "bev" not in observation_space.spaces:
            raise ValueError("DriveFeatures needs the 'bev' observation")
        shape = tuple(observation_space["bev"].shape or ())
        # SB3 transposes image observations to channel-first before they reach the policy
        # (its test: the smallest dimension first)
        c, h, w = shape if int(np.argmin(shape)) == 0 else (shape[2], shape[0], shape[1])
        check_cnn(h, conv_channels, conv_kernels, conv_strides)
        layers: list[nn.Module] = []
        in_ch = c
        for out_ch, kernel, stride in zip(conv_channels, conv_kernels, conv_strides, strict=True):
            layers += [nn.Conv2d(in_ch, int(out_ch), int(kernel), int(stride)), nn.ReLU()]
            in_ch = int(out_ch)
        cnn = nn.Sequential(*layers, nn.Flatten())
        with torch.no_grad():
            n_flat = cnn(torch.zeros(1, c, h, w)).shape[1]
        vectors = [k for k in VECTOR_KEYS if k in observation_space.spaces]
        boxes: dict[str, gym.spaces.Box] = {}
        for key in vectors:
            box = observation_space.spaces[key]
            if not isinstance(box, gym.spaces.Box):
                raise ValueError(f"DriveFeatures needs {key!r} as a Box, got {box}")
            boxes[key] = box
        sizes = [int(np.prod(box.shape)) for box in boxes.values()]
        width = sum(sizes) if vector_dim == 0 else vector_dim * len(vectors)
        super().__init__(observation_space, bev_dim + width)
        self.cnn = nn.Sequential(cnn, nn.Linear(n_flat, bev_dim), nn.ReLU())
        self.vector_keys = vectors
        for k, space in boxes.items():
            bound = np.maximum(np.abs(space.low), np.abs(space.high)).astype(np.float32)
            scale = np.where(np.isfinite(bound) & (bound > 0), 1.0 / bound, 1.0)
            if k == "ego_state" and speed_scale_kmh is not None:
                scale[-1] = 1.0 / _positive("speed_scale_kmh", speed_scale_kmh)
            if k == "waypoints" and waypoint_scale_m is not None:
                scale[:] = 1.0 / _positive("waypoint_scale_m", waypoint_scale_m)
            if k == "standing" and standing_scale_s is not None:
                scale[:] = 1.0 / _positive("standing_scale_s", standing_scale_s)
            self.register_buffer(f"scale_{k}", torch.as_tensor(scale.reshape(1, -1)))
        self.mlps = nn.ModuleDict(
            {
                k: nn.Identity()
                if vector_dim == 0
                else nn.Sequential(
                    nn.Linear(n, vector_dim),
                    nn.ReLU(),
                    nn.Linear(vector_dim, vector_dim),
                    nn.ReLU(),
                )
                for k, n in zip(vectors, sizes, strict=True)
            }
        )

    def forward(self, observations: dict[str, torch.Tensor]) -> torch.Tensor:
        # SB3 hands images over channel-first and scaled to [0, 1]
        parts = [self.cnn(observations["bev"].float())]
        for k in self.vector_keys:
            x = observations[k].float().flatten(1) * getattr(self, f"scale_{k}")
            parts.append(self.mlps[k](x))
        return torch.cat(parts, dim=1)


def _positive(name: str, value: float) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not value > 0:
        raise ConfigError(f"features: {name}={value!r} must be a positive number")
    return float(value)


def check_cnn(
    size: int, channels: Sequence[int], kernels: Sequence[int], strides: Sequence[int]
) -> None:
    """Refuse a CNN that does not fit a ``size``-pixel BEV, naming the smallest that does."""
    if not (len(channels) == len(kernels) == len(strides) >= 1):
        raise ConfigError(
            f"features: conv_channels, conv_kernels and conv_strides must have the same "
            f"length, got {len(channels)}, {len(kernels)}, {len(strides)}"
        )
    bad = [v for v in (*channels, *kernels, *strides) if not isinstance(v, int) or v < 1]
    if bad:
        raise ConfigError(f"features: CNN layer sizes must be positive integers, got {bad[0]!r}")
    if cnn_output_side(size, kernels, strides) < 1:
        raise ConfigError(
            f"bev.size={size} is too small for the policy's CNN (kernels {list(kernels)}, "
            f"strides {list(strides)}): it needs at least {min_input_size(kernels, strides)} px"
        )


class DriveCritic(ContinuousCritic):
    """SB3's twin Q critic, minus one wasted CNN backward pass per SAC update.

    SAC's actor loss reads Q(s, pi(s)) and needs its gradient with respect to the actor's
    actions only; SB3 still back-propagates it through the critic's own CNN, into
    gradients that the next critic update zeroes unused. Here the critic's features are
    computed without gradient whenever the actions carry one (the actor's, never the
    replay buffer's), so every parameter update is SB3's and the update costs one CNN
    backward pass less (``benchmarks/training.py``)."""

    def forward(self, obs: torch.Tensor, actions: torch.Tensor) -> tuple[torch.Tensor, ...]:
        trains_features = not self.share_features_extractor and not actions.requires_grad
        with torch.set_grad_enabled(trains_features and torch.is_grad_enabled()):
            features = self.extract_features(obs, self.features_extractor)
        q_input = torch.cat([features, actions], dim=1)
        return tuple(q_net(q_input) for q_net in self.q_networks)


class DriveSACPolicy(MultiInputPolicy):
    """SB3's SAC policy for Dict observations with the ``DriveCritic``."""

    def make_critic(self, features_extractor: BaseFeaturesExtractor | None = None) -> DriveCritic:
        critic_kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return DriveCritic(**critic_kwargs).to(self.device)
