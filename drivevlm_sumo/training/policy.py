"""The policy's features extractor (§4.4): a 6-layer CNN on the BEV and MLPs on the ego
state and the waypoints, concatenated (defaults of the public VLM-RL reference code)."""

from __future__ import annotations

import gymnasium as gym
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn

CONV_CHANNELS = (8, 16, 32, 64, 128, 256)
CONV_KERNELS = (5, 5, 5, 3, 3, 3)
CONV_STRIDES = (2, 2, 2, 2, 2, 1)


class DriveFeatures(BaseFeaturesExtractor):
    """BEV CNN (conv 8-16-32-64-128-256, kernels 5,5,5,3,3,3, strides 2,2,2,2,2,1, then a
    linear layer of ``bev_dim``) + an MLP per vector observation, concatenated.

    :param observation_space: the env's Dict space (``bev`` required; ``ego_state`` and
        ``waypoints`` used when present; any extra image key such as ``camera`` is ignored)
    :param bev_dim: width of the linear layer after the CNN
    :param vector_dim: width of each vector MLP
    """

    def __init__(
        self, observation_space: gym.spaces.Dict, bev_dim: int = 256, vector_dim: int = 64
    ):
        if "bev" not in observation_space.spaces:
            raise ValueError("DriveFeatures needs the 'bev' observation")
        shape = tuple(observation_space["bev"].shape or ())
        # SB3 transposes image observations to channel-first before they reach the policy
        c, h, w = shape if shape[0] in (1, 3, 4) else (shape[2], shape[0], shape[1])
        layers: list[nn.Module] = []
        in_ch = c
        for out_ch, k, s in zip(CONV_CHANNELS, CONV_KERNELS, CONV_STRIDES, strict=True):
            layers += [nn.Conv2d(in_ch, out_ch, k, s), nn.ReLU()]
            in_ch = out_ch
        cnn = nn.Sequential(*layers, nn.Flatten())
        with torch.no_grad():
            n_flat = cnn(torch.zeros(1, c, h, w)).shape[1]
        vectors = [k for k in ("ego_state", "waypoints") if k in observation_space.spaces]
        super().__init__(observation_space, bev_dim + vector_dim * len(vectors))
        self.cnn = nn.Sequential(cnn, nn.Linear(n_flat, bev_dim), nn.ReLU())
        self.vector_keys = vectors
        self.mlps = nn.ModuleDict(
            {
                k: nn.Sequential(
                    nn.Flatten(),
                    nn.Linear(int(torch.tensor(observation_space[k].shape).prod()), vector_dim),
                    nn.ReLU(),
                    nn.Linear(vector_dim, vector_dim),
                    nn.ReLU(),
                )
                for k in vectors
            }
        )

    def forward(self, observations: dict[str, torch.Tensor]) -> torch.Tensor:
        # SB3 hands images over channel-first and scaled to [0, 1]
        parts = [self.cnn(observations["bev"].float())]
        parts += [self.mlps[k](observations[k].float()) for k in self.vector_keys]
        return torch.cat(parts, dim=1)
