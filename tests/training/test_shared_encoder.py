"""One BEV encoder for SAC's actor and critic (training/shared_encoder.py): the critic
trains it, the actor reads it detached, the target keeps its own averaged copy."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.shared_encoder import SharedEncoderPolicy
from drivevlm_sumo.training.train import train

pytestmark = pytest.mark.slow  # a training run (pytest -m 'not slow' skips it)

SMALL = {
    "learning_starts": 32,
    "batch_size": 16,
    "buffer_size": 2000,
    "train_freq": 16,
    "gradient_steps": 2,
    "net_arch": [16, 16],
    "encoder": "shared",
}


def _encoder_params(module):
    return {n: p.detach().clone() for n, p in module.features_extractor.named_parameters()}


def test_the_critic_trains_the_shared_encoder_and_the_actor_reads_it(tmp_path):
    cfg = TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="empty",
        total_steps=64,
        checkpoint_every=64,
        max_episode_steps=40,
        profile="cpu",
        algo_kwargs=SMALL,
        annotation_thread=False,
    )
    model = train(cfg, tmp_path, progress=False)
    policy = model.policy
    assert isinstance(policy, SharedEncoderPolicy) and model._n_updates > 0
    encoder = policy.actor.features_extractor
    assert policy.critic.features_extractor is encoder  # one module
    assert policy.critic_target.features_extractor is not encoder  # the target's own copy
    # the actor's optimiser leaves the encoder alone; the critic's trains it
    actor_params = {id(p) for g in policy.actor.optimizer.param_groups for p in g["params"]}
    critic_params = {id(p) for g in policy.critic.optimizer.param_groups for p in g["params"]}
    assert not actor_params & {id(p) for p in encoder.parameters()}
    assert {id(p) for p in encoder.parameters()} <= critic_params
    # with the critic's optimiser stopped, updates move the actor's head, not the encoder
    critic_step = policy.critic.optimizer.step
    policy.critic.optimizer.step = lambda *a, **k: None
    before, head = _encoder_params(policy.actor), policy.actor.mu.weight.detach().clone()
    model.train(gradient_steps=3, batch_size=16)
    after = _encoder_params(policy.actor)
    assert all(torch.equal(before[n], after[n]) for n in before)
    assert not torch.equal(head, policy.actor.mu.weight.detach())
    # with the actor's optimiser stopped instead, the critic's updates move the encoder
    policy.critic.optimizer.step = critic_step
    policy.actor.optimizer.step = lambda *a, **k: None
    model.train(gradient_steps=3, batch_size=16)
    moved = _encoder_params(policy.actor)
    assert any(not torch.equal(after[n], moved[n]) for n in after)
    # the deployment policy is the actor with its encoder
    from safetensors.torch import load_file

    weights = load_file(str(tmp_path / "policy.safetensors"))
    assert any(k.startswith("actor.features_extractor.") for k in weights)
    assert np.isfinite([v.float().sum().item() for v in weights.values()]).all()


def test_an_unknown_encoder_is_refused():
    with pytest.raises(ConfigError, match="unknown sac encoder 'fused'"):
        TrainConfig(algo_kwargs={"encoder": "fused"})
