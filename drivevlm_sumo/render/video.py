"""Episode videos: MP4 through OpenCV's writer, GIF through Pillow."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

from drivevlm_sumo.atomic import replacing
from drivevlm_sumo.errors import ConfigError

VIDEO_SUFFIXES = (".mp4", ".gif")


def check_video_path(path: Path) -> None:
    if path.suffix.lower() not in VIDEO_SUFFIXES:
        raise ConfigError(
            f"video file {str(path)!r} must end in one of {', '.join(VIDEO_SUFFIXES)}"
        )


def write_video(frames: Iterable[np.ndarray], path: Path, fps: float = 10.0) -> int:
    """Write RGB frames (all the same size) to ``path``; returns the number written.

    The file appears complete or not at all (written to a sibling, then renamed).
    """
    path = Path(path)
    check_video_path(path)
    with replacing(path) as tmp:
        count = _write_frames(frames, path, tmp, fps)
    return count


def _write_frames(frames, path: Path, tmp: Path, fps: float) -> int:
    count = 0
    if path.suffix.lower() == ".mp4":
        writer = None
        for frame in frames:
            if writer is None:
                h, w = frame.shape[:2]
                writer = cv2.VideoWriter(str(tmp), cv2.VideoWriter.fourcc(*"mp4v"), fps, (w, h))
                if not writer.isOpened():
                    raise RuntimeError(f"OpenCV cannot write MP4 to {tmp}")
            writer.write(np.ascontiguousarray(frame[:, :, ::-1]))
            count += 1
        if writer is not None:
            writer.release()
    else:
        images = [Image.fromarray(frame) for frame in frames]
        count = len(images)
        if images:
            images[0].save(
                tmp, save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0
            )
    if count == 0:
        raise ValueError("no frames to write")
    return count
