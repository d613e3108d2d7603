"""The OpenCLIP back end with a randomly initialised small model (no weights downloaded)."""

from __future__ import annotations

import numpy as np
import pytest

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.rewards.semantics.openclip import OpenCLIPSimilarity
from drivevlm_sumo.rewards.vocabulary import L_NEG, L_POS


@pytest.fixture(scope="module")
def clip():
    return OpenCLIPSimilarity("ViT-S-32", pretrained=None, device="cpu")


def test_embeddings_are_unit_norm_and_texts_are_cached(clip):
    images = [np.random.default_rng(k).integers(0, 255, (224, 224, 3), np.uint8) for k in range(3)]
    emb = clip.encode_images(images)
    assert emb.shape[0] == 3
    assert np.allclose(np.linalg.norm(emb, axis=1), 1.0, atol=1e-5)
    t = clip.encode_texts([L_POS, L_NEG])
    assert np.allclose(np.linalg.norm(t, axis=1), 1.0, atol=1e-5)
    assert set(clip._text) >= {L_POS, L_NEG}
    assert np.array_equal(clip.encode_texts([L_POS])[0], t[0])  # from the cache


def test_static_reward_equals_eq2_on_its_embeddings(make_env):
    env = make_env(
        town="town02",
        density="regular",
        reward="drivevlm",
        reward_config={
            "semantics": {
                "similarity": "openclip",
                "openclip_model": "ViT-S-32",
                "openclip_pretrained": None,
                "openclip_device": "cpu",
            }
        },
    )
    env.reset(seed=0)
    obs, _, _, _, info = env.step(np.array([0.0, 0.3]))
    wrapper = env
    while not hasattr(wrapper, "reward_fn"):
        wrapper = wrapper.env
    backend = wrapper.reward_fn.semantics.similarity_backend
    img = backend.encode_images([obs["bev"]])[0]
    text = backend.encode_texts([L_POS, L_NEG])
    expected = 0.5 * float(text[0] @ img) - 0.5 * float(text[1] @ img)  # Eq. 2
    assert info["reward_terms"]["r_static"] == pytest.approx(expected, abs=1e-5)
    assert wrapper.reward_fn.needs_camera  # an image back end makes the env draw its camera
    assert "detections" in info


def test_a_missing_checkpoint_is_named():
    with pytest.raises(ConfigError, match="checkpoint '/nowhere/clip.pt' does not exist"):
        OpenCLIPSimilarity("ViT-S-32", pretrained="/nowhere/clip.pt", device="cpu")
    with pytest.raises(ConfigError, match="unknown open_clip model 'ViT-Z-99'"):
        OpenCLIPSimilarity("ViT-Z-99", pretrained=None, device="cpu")
