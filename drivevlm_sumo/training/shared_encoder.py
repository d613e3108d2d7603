"""One CNN pass shared by SAC's actor and critic (``sac.encoder: shared``), as DrQ does
(Kostrikov et al. 2021): the critic trains the BEV encoder, the actor reads its features
detached, and each update runs the encoder three times forward (the batch, and the next
observations through the online and the target encoder) and once backward, where SB3's
SAC with separate encoders runs it five times forward and twice backward
(docs/training.md#training-throughput).

The update is SB3's SAC update in every other respect: the same losses, entropy tuning,
target, optimiser steps and Polyak averaging, in the same order. The actor's weights,
encoder included, are the deployment policy as before (``deployment.py``)."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.utils import polyak_update
from stable_baselines3.sac.policies import LOG_STD_MAX, LOG_STD_MIN
from torch.nn import functional as F

from drivevlm_sumo.networks import DriveSACPolicy

ENCODERS = ("separate", "shared")


class SharedEncoderPolicy(DriveSACPolicy):
    """DriveSACPolicy whose critic owns the actor's features extractor: the critic's
    optimiser trains it, the actor's optimiser leaves it alone; the target critic keeps
    its own copy, averaged towards it."""

    def _build(self, lr_schedule) -> None:
        self.actor = self.make_actor()
        encoder = self.actor.features_extractor
        self.critic = self.make_critic(features_extractor=encoder)
        own = [
            p for n, p in self.actor.named_parameters() if not n.startswith("features_extractor.")
        ]
        make = self.optimizer_class
        self.actor.optimizer = make(own, lr=lr_schedule(1), **self.optimizer_kwargs)  # type: ignore[call-arg]
        self.critic.optimizer = make(
            self.critic.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs
        )  # type: ignore[call-arg]
        self.critic_target = self.make_critic(features_extractor=None)
        self.critic_target.load_state_dict(self.critic.state_dict())
        self.critic_target.set_training_mode(False)


def _act(actor: Any, features: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
    """The actor's squashed-Gaussian action and log-probability from given features
    (SB3's ``Actor.action_log_prob`` after its features extractor)."""
    latent = actor.latent_pi(features)
    mean = actor.mu(latent)
    if actor.use_sde:
        return actor.action_dist.log_prob_from_params(mean, actor.log_std, latent_sde=latent)
    log_std = th.clamp(actor.log_std(latent), LOG_STD_MIN, LOG_STD_MAX)
    return actor.action_dist.log_prob_from_params(mean, log_std)


def _q(critic: Any, features: th.Tensor, actions: th.Tensor) -> th.Tensor:
    """Every Q head of ``critic`` on given features, side by side (batch, n_critics)."""
    x = th.cat([features, actions], dim=1)
    return th.cat([q(x) for q in critic.q_networks], dim=1)


class SharedEncoderUpdates:
    """Mix-in for SB3's SAC: with a ``SharedEncoderPolicy``, gradient steps that compute
    each encoder pass once and reuse it (module docstring); otherwise SB3's own."""

    def train(self: Any, gradient_steps: int, batch_size: int = 64) -> None:
        if not isinstance(self.policy, SharedEncoderPolicy):
            return super().train(gradient_steps, batch_size)  # type: ignore[misc]
        self.policy.set_training_mode(True)
        actor, critic, target = self.actor, self.critic, self.critic_target
        optimizers = [actor.optimizer, critic.optimizer]
        if self.ent_coef_optimizer is not None:
            optimizers.append(self.ent_coef_optimizer)
        self._update_learning_rate(optimizers)
        ent_coefs, ent_losses, actor_losses, critic_losses = [], [], [], []
        for step in range(gradient_steps):
            data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)
            discounts = data.discounts if data.discounts is not None else self.gamma
            if self.use_sde:
                actor.reset_noise()
            features = critic.extract_features(data.observations, critic.features_extractor)
            with th.no_grad():
                next_features = critic.extract_features(
                    data.next_observations, critic.features_extractor
                )
                next_target = target.extract_features(
                    data.next_observations, target.features_extractor
                )
            actions_pi, log_prob = _act(actor, features.detach())
            log_prob = log_prob.reshape(-1, 1)
            if self.ent_coef_optimizer is not None and self.log_ent_coef is not None:
                ent_coef = th.exp(self.log_ent_coef.detach())
                ent_loss = -(self.log_ent_coef * (log_prob + self.target_entropy).detach()).mean()
                ent_losses.append(ent_loss.item())
                self.ent_coef_optimizer.zero_grad()
                ent_loss.backward()
                self.ent_coef_optimizer.step()
            else:
                ent_coef = self.ent_coef_tensor
            ent_coefs.append(ent_coef.item())
            with th.no_grad():
                next_actions, next_log_prob = _act(actor, next_features)
                next_q = _q(target, next_target, next_actions).min(dim=1, keepdim=True)[0]
                next_q = next_q - ent_coef * next_log_prob.reshape(-1, 1)
                target_q = data.rewards + (1 - data.dones) * discounts * next_q
            current = _q(critic, features, data.actions)
            # SB3's 0.5 * sum of the heads' mean squared errors
            critic_loss = (
                0.5
                * F.mse_loss(current, target_q.expand_as(current), reduction="none")
                .mean(dim=0)
                .sum()
            )
            critic_losses.append(critic_loss.item())
            critic.optimizer.zero_grad()
            critic_loss.backward()
            critic.optimizer.step()
            q_pi = _q(critic, features.detach(), actions_pi).min(dim=1, keepdim=True)[0]
            actor_loss = (ent_coef * log_prob - q_pi).mean()
            actor_losses.append(actor_loss.item())
            actor.optimizer.zero_grad()
            actor_loss.backward()
            actor.optimizer.step()
            if step % self.target_update_interval == 0:
                polyak_update(critic.parameters(), target.parameters(), self.tau)
                polyak_update(self.batch_norm_stats, self.batch_norm_stats_target, 1.0)
        self._n_updates += gradient_steps
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/ent_coef", np.mean(ent_coefs))
        self.logger.record("train/actor_loss", np.mean(actor_losses))
        self.logger.record("train/critic_loss", np.mean(critic_losses))
        if ent_losses:
            self.logger.record("train/ent_coef_loss", np.mean(ent_losses))
