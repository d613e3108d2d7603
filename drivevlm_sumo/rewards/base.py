"""The reward interface and the shared configuration of the semantic rewards."""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.rewards.context import RewardContext, detach
from drivevlm_sumo.rewards.semantics.groundtruth import GroundTruthNoise
from drivevlm_sumo.rewards.shaping import ShapingConfig
from drivevlm_sumo.rewards.vocabulary import CRITICAL_CLASSES, L_NEG, L_POS

SIMILARITY_BACKENDS = ("groundtruth", "openclip")
DETECTOR_BACKENDS = ("groundtruth", "yolo")
DESCRIBER_BACKENDS = ("groundtruth", "openai-lvlm")


@dataclass(frozen=True)
class SemanticConfig:
    """Which back end answers each semantic question, and their settings."""

    similarity: str = "groundtruth"  # image-text similarity: groundtruth | openclip
    detector: str = "groundtruth"  # attentional gate: groundtruth | yolo
    describer: str = "groundtruth"  # dynamic language goal: groundtruth | openai-lvlm
    noise: GroundTruthNoise = field(default_factory=GroundTruthNoise)
    seed: int = 0
    openclip_model: str = "ViT-bigG-14"
    openclip_pretrained: str | None = "laion2b_s39b_b160k"  # a tag or a local checkpoint
    openclip_device: str = "auto"
    lvlm_base_url: str = "http://localhost:8000/v1"
    lvlm_model: str = "Qwen/Qwen3-VL-4B-Instruct"
    lvlm_timeout_s: float = 30.0
    lvlm_retries: int = 2
    lvlm_concurrency: int = 4
    yolo_weights: str | None = None  # a local ultralytics .pt file

    def __post_init__(self) -> None:
        for name, allowed in (
            ("similarity", SIMILARITY_BACKENDS),
            ("detector", DETECTOR_BACKENDS),
            ("describer", DESCRIBER_BACKENDS),
        ):
            if getattr(self, name) not in allowed:
                raise unknown_choice(f"{name} back end", getattr(self, name), allowed)

    @property
    def needs_images(self) -> bool:
        """Whether a back end reads pixels (then the camera is drawn every step)."""
        return (
            self.similarity != "groundtruth"
            or self.detector != "groundtruth"
            or self.describer != "groundtruth"
        )


@dataclass(frozen=True)
class RewardConfig:
    """Every constant of the semantic rewards, with the paper's or reference code's values.

    alpha, beta: Eq. 2 and 6 weights; theta_min/max: Eq. 9 bounds; shaping: Eq. 10;
    penalty: Eq. 11 (0 with ``no_reward_after_collision``, §4.5); window: K + 1 = 4 frames.
    """

    alpha: float = 0.5
    beta: float = 0.5
    l_pos: str = L_POS
    l_neg: str = L_NEG
    critical_classes: tuple[str, ...] = CRITICAL_CLASSES
    window: int = 4
    theta_min: float = -0.1
    theta_max: float = 0.2
    shaping: ShapingConfig = field(default_factory=ShapingConfig)
    penalty: float = -10.0
    no_reward_after_collision: bool = False
    semantics: SemanticConfig = field(default_factory=SemanticConfig)

    def __post_init__(self) -> None:
        if not self.theta_min < self.theta_max:
            raise ConfigError(
                f"RewardConfig: theta_min={self.theta_min} must be below theta_max={self.theta_max}"
            )
        if abs(self.alpha + self.beta - 1.0) > 1e-9 or self.alpha <= 0 or self.beta <= 0:
            raise ConfigError(
                f"RewardConfig: alpha={self.alpha}, beta={self.beta} must be "
                "positive and sum to 1 (Eq. 2)"
            )
        if self.window < 1:
            raise ConfigError(f"RewardConfig.window={self.window} must be >= 1")

    @property
    def collision_penalty(self) -> float:
        return 0.0 if self.no_reward_after_collision else self.penalty


def reward_config(values: dict[str, Any] | RewardConfig | None) -> RewardConfig:
    """A RewardConfig from a (nested) dict, naming unknown keys."""
    if isinstance(values, RewardConfig):
        return values
    values = dict(values or {})
    known = {f.name for f in fields(RewardConfig)}
    bad = sorted(set(values) - known)
    if bad:
        raise ConfigError(f"unknown reward option(s) {bad}; allowed: {sorted(known)}")
    if isinstance(values.get("shaping"), dict):
        values["shaping"] = _build(ShapingConfig, values["shaping"], "shaping")
    if isinstance(values.get("semantics"), dict):
        sem = dict(values["semantics"])
        if isinstance(sem.get("noise"), dict):
            sem["noise"] = _build(GroundTruthNoise, sem["noise"], "noise")
        values["semantics"] = _build(SemanticConfig, sem, "semantics")
    if "critical_classes" in values:
        values["critical_classes"] = tuple(values["critical_classes"])
    return RewardConfig(**values)


def _build(cls, values: dict, where: str):
    known = {f.name for f in fields(cls)}
    bad = sorted(set(values) - known)
    if bad:
        raise ConfigError(f"unknown {where} option(s) {bad}; allowed: {sorted(known)}")
    return cls(**values)


@dataclass
class Pending:
    """One step's reward, captured in the env loop and finished by ``Reward.annotate``.

    An inline reward is complete at capture (``reward`` and ``terms`` set). A deferred one
    carries a detached context (no live simulator in it: it can be pickled to the learner
    and annotated later, in any process) and the state terms computed at capture.
    ``first`` marks the first step of an episode (the annotator resets per-episode state).
    """

    ctx: RewardContext | None = None
    state: dict[str, float] = field(default_factory=dict)
    reward: float | None = None
    terms: dict[str, Any] | None = None
    first: bool = False

    @property
    def done(self) -> bool:
        return self.reward is not None


class Reward:
    """A reward by name, called once per step with the step's context.

    A step's reward is computed in two parts (§3.5.2): ``capture(ctx)`` runs in the env
    loop and keeps what the reward needs (cheap state terms, the detached scene, images);
    ``annotate(pending)`` finishes it (the semantic back ends) and may run later, in the
    reward worker. ``__call__`` does both at once: the synchronous mode, and the same numbers.

    Rewards with no semantic part (``deferred = False``) compute everything in ``compute``
    at capture. ``needs_camera`` asks the env to draw the camera every step (image back ends).
    """

    name = "reward"
    needs_camera = False
    deferred = False  # True: the semantic part runs in annotate (the reward worker)
    needs_detections = False  # capture keeps the ground-truth detections of the step

    def __init__(self, cfg: RewardConfig):
        self.cfg = cfg
        self._semantics: Any = None

    @property
    def semantics(self) -> Any:
        """The semantic back ends (``Semantics``), built on first use: the env side of a
        deferred run captures steps and never loads a model."""
        if self._semantics is None:
            from drivevlm_sumo.rewards.semantics import make_semantics

            self._semantics = make_semantics(self.cfg.semantics)
        return self._semantics

    @semantics.setter
    def semantics(self, value: Any) -> None:
        self._semantics = value

    def reset(self) -> None:
        """A new episode begins."""

    def compute(self, ctx: RewardContext) -> tuple[float, dict[str, Any]]:
        raise NotImplementedError

    def capture(self, ctx: RewardContext, detached: bool = True) -> Pending:
        """The env-loop part: everything for a deferred reward, nothing else to wait for
        in an inline one. ``detached=False`` keeps the live context (synchronous use)."""
        if not self.deferred:
            reward, terms = self.compute(ctx)
            return Pending(reward=reward, terms=terms)
        return Pending(ctx=self._detach(ctx, detached))

    def _detach(self, ctx: RewardContext, detached: bool) -> RewardContext:
        if not detached:
            return ctx
        return detach(ctx, self.needs_detections, self.cfg.semantics.needs_images)

    def annotate(self, pending: Pending) -> tuple[float, dict[str, Any]]:
        """The worker part: the reward of a captured step."""
        if pending.done:
            assert pending.reward is not None and pending.terms is not None
            return pending.reward, pending.terms
        assert pending.ctx is not None
        return self.compute(pending.ctx)

    def annotate_batch(self, pendings: list[Pending]) -> list[tuple[float, dict[str, Any]]]:
        """Several captured steps (the worker's batch); only for ``stateless_annotation``
        rewards, whose annotation does not depend on the order of steps."""
        return [self.annotate(p) for p in pendings]

    # True: annotate keeps no state between steps, so a batch may mix envs and episodes
    stateless_annotation = True

    def __call__(self, ctx: RewardContext) -> tuple[float, dict[str, Any]]:
        return self.annotate(self.capture(ctx, detached=False))
