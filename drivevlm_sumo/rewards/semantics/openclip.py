"""Image-text similarity from real OpenCLIP encoders (default ViT-bigG-14 on LAION-2B, §4.1.4).

Any open_clip model name works, with a pretrained tag or a local checkpoint file (weights
are never downloaded by the tests: they use a randomly initialised small model). Text
embeddings are computed once per text and cached; images are encoded in batches; half
precision on a GPU.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.render.bev import bev_rgb


class OpenCLIPSimilarity:
    name = "openclip"
    needs_images = True

    def __init__(
        self,
        model: str = "ViT-bigG-14",
        pretrained: str | None = "laion2b_s39b_b160k",
        device: str = "auto",
    ):
        try:
            import open_clip
            import torch
        except ImportError as exc:  # pragma: no cover - depends on the install
            raise ConfigError(
                f"the openclip back end needs `pip install open_clip_torch` ({exc})"
            ) from None
        if model not in open_clip.list_models():
            raise ConfigError(f"unknown open_clip model {model!r}; see open_clip.list_models()")
        if pretrained and (
            "/" in pretrained or pretrained.endswith((".pt", ".bin", ".safetensors"))
        ):
            if not Path(pretrained).is_file():
                raise ConfigError(f"OpenCLIP checkpoint {pretrained!r} does not exist")
        self.torch = torch
        if device == "auto":
            device = "cuda" if torch.cuda.is_available() else "cpu"
        self.device = device
        self.model, _, self.preprocess = open_clip.create_model_and_transforms(
            model, pretrained=pretrained or None, device=device
        )
        self.model.eval()
        self.half = device.startswith("cuda")
        if self.half:
            self.model.half()
        self.tokenizer = open_clip.get_tokenizer(model)
        self._text: dict[str, np.ndarray] = {}

    def encode_texts(self, texts: Sequence[str]) -> np.ndarray:
        """Unit-norm text embeddings (N, D), cached per text."""
        todo = [t for t in dict.fromkeys(texts) if t not in self._text]
        if todo:
            with self.torch.no_grad():
                tokens = self.tokenizer(todo).to(self.device)
                emb = self.model.encode_text(tokens).float()
                emb = emb / emb.norm(dim=-1, keepdim=True)
            for t, e in zip(todo, emb.cpu().numpy(), strict=True):
                self._text[t] = e
        return np.stack([self._text[t] for t in texts])

    def encode_images(self, images: Sequence[np.ndarray]) -> np.ndarray:
        """Unit-norm image embeddings (N, D) of RGB uint8 images, in one batch."""
        from PIL import Image

        batch = self.torch.stack([self.preprocess(Image.fromarray(img)) for img in images])
        batch = batch.to(self.device)
        if self.half:
            batch = batch.half()
        with self.torch.no_grad():
            emb = self.model.encode_image(batch).float()
            emb = emb / emb.norm(dim=-1, keepdim=True)
        return emb.cpu().numpy()

    def similarity(self, view: str, ctx: Any, texts: list[str]) -> list[float]:
        """Eq. 3: cosine similarity of the view's image to each text."""
        if view == "bev":
            image = bev_rgb(ctx.scene.bev)
        else:
            image = ctx.camera_window[-1] if ctx.camera_window else ctx.scene.camera()
        img = self.encode_images([image])[0]
        return [float(v) for v in self.encode_texts(texts) @ img]

    def text_similarity(self, a: str, b: str) -> float:
        ea, eb = self.encode_texts([a, b])
        return float(ea @ eb)
