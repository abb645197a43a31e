# SPDX-License-Identifier: Apache-2.0
"""Weather and light augmentations of a stereo pair, the paper's groups plus night.

Why these libraries: the paper used imgaug, which is unmaintained and fails
on numpy 2 (`np.sctypes`, `np.bool`). albumentations 2.x is maintained and
has rain, snow, fog and dropout; it draws its random parameters once per
call, so with `additional_targets` the right view gets exactly the left
view's parameters, and `Compose(seed=...)` makes a call deterministic.
imagecorruptions ships the frost textures (its code needs pkg_resources and
names frost files it does not ship, so only its PNG textures are used).
Clouds and night have no counterpart there and are written here: a
low-frequency noise field blended towards grey-white, and a gamma, gain and
sensor-noise model of low light. Every sample records its group, seed,
severity and parameters.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass, field
from pathlib import Path

import albumentations as A
import cv2
import numpy as np

from ..errors import InputError

GROUPS = ("clean", "cloud", "rain", "fog", "snow", "frost", "dropout", "night")


@dataclass(frozen=True)
class Augmented:
    left: np.ndarray
    right: np.ndarray
    params: dict = field(default_factory=dict)


def paired(transform: A.BasicTransform, left: np.ndarray, right: np.ndarray, seed: int) -> tuple[np.ndarray, np.ndarray]:
    compose = A.Compose([transform], additional_targets={"right": "image"}, seed=seed)
    out = compose(image=left, right=right)
    return out["image"], out["right"]


def noise_field(rng: np.random.Generator, shape: tuple[int, int], scale: float) -> np.ndarray:
    """Smooth noise in 0..1: a few octaves of upsampled random grids."""
    h, w = shape
    total = np.zeros(shape, np.float32)
    weight = 0.0
    for octave in range(4):
        cells = max(2, round(max(h, w) / (scale / 2**octave)))
        grid = rng.random((cells, cells)).astype(np.float32)
        total += cv2.resize(grid, (w, h), interpolation=cv2.INTER_CUBIC) / 2**octave
        weight += 1 / 2**octave
    total /= weight
    return np.clip((total - total.min()) / max(1e-6, float(np.ptp(total))), 0, 1)


def clouds(left: np.ndarray, right: np.ndarray, severity: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, dict]:
    coverage = 0.15 + 0.15 * severity
    shade = float(rng.uniform(190, 240))
    field_ = noise_field(rng, left.shape[:2], scale=float(rng.uniform(80, 200)))
    alpha = np.clip((field_ - (1 - coverage)) / coverage, 0, 1)[..., None] * 0.85
    out = [np.clip(im * (1 - alpha) + shade * alpha, 0, 255).astype(np.uint8) for im in (left, right)]
    return out[0], out[1], {"coverage": coverage, "shade": shade}


def frost_folder() -> Path:
    """The textures' folder, found without importing the package (its import needs pkg_resources)."""
    spec = importlib.util.find_spec("imagecorruptions")
    if spec is None or not spec.submodule_search_locations:
        raise InputError("the frost textures are missing; install them with: pip install --no-deps imagecorruptions==1.1.2")
    return Path(next(iter(spec.submodule_search_locations))) / "frost"


def frost(left: np.ndarray, right: np.ndarray, severity: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, dict]:
    image_w, frost_w = [(1, 0.4), (0.8, 0.6), (0.7, 0.7), (0.65, 0.7), (0.6, 0.75)][severity - 1]
    texture_name = f"frost{int(rng.integers(1, 4))}.png"
    texture = cv2.imread(str(frost_folder() / texture_name), cv2.IMREAD_COLOR)[:, :, ::-1]
    h, w = left.shape[:2]
    scale = max(h / texture.shape[0], w / texture.shape[1], 1.0)
    if scale > 1:
        texture = cv2.resize(texture, (int(np.ceil(texture.shape[1] * scale)), int(np.ceil(texture.shape[0] * scale))))
    y = int(rng.integers(0, texture.shape[0] - h + 1))
    x = int(rng.integers(0, texture.shape[1] - w + 1))
    patch = texture[y : y + h, x : x + w].astype(np.float32)
    out = [np.clip(image_w * im + frost_w * patch, 0, 255).astype(np.uint8) for im in (left, right)]
    return out[0], out[1], {"texture": texture_name, "offset": [y, x], "weights": [image_w, frost_w]}


def night(left: np.ndarray, right: np.ndarray, severity: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, dict]:
    gamma = 1.0 + 0.5 * severity
    gain = 1.0 - 0.15 * severity
    sigma = 1.0 + severity
    noise_seed = int(rng.integers(1 << 31))
    out = []
    for im in (left, right):
        # Each camera has its own sensor noise; both see the same light.
        noise = np.random.default_rng(noise_seed + len(out)).normal(0, sigma, im.shape)
        out.append(np.clip(255 * gain * (im / 255.0) ** gamma + noise, 0, 255).astype(np.uint8))
    return out[0], out[1], {"gamma": gamma, "gain": gain, "noise_sigma": sigma}


def augment(left: np.ndarray, right: np.ndarray, group: str, severity: int, seed: int) -> Augmented:
    """One group at severity 1..5; the same seed gives the same pair."""
    if group not in GROUPS:
        raise ValueError(f"unknown augmentation group {group!r}")
    rng = np.random.default_rng(seed)
    s = severity
    params: dict = {"group": group, "severity": s, "seed": seed}
    if group == "clean":
        return Augmented(left.copy(), right.copy(), params)
    if group == "cloud":
        l_out, r_out, extra = clouds(left, right, s, rng)
    elif group == "frost":
        l_out, r_out, extra = frost(left, right, s, rng)
    elif group == "night":
        l_out, r_out, extra = night(left, right, s, rng)
    else:
        if group == "rain":
            extra = {"rain_type": ("drizzle", "default", "heavy", "heavy", "torrential")[s - 1],
                     "brightness_coefficient": round(1.0 - 0.07 * s + float(rng.uniform(-0.03, 0.03)), 4)}
            transform = A.RandomRain(rain_type=extra["rain_type"], brightness_coefficient=extra["brightness_coefficient"],
                                     drop_width=1, blur_value=3, p=1.0)
        elif group == "fog":
            extra = {"fog_coef": round(0.15 + 0.15 * s + float(rng.uniform(-0.05, 0.05)), 4), "alpha_coef": 0.08 + 0.02 * s}
            transform = A.RandomFog(fog_coef_range=(extra["fog_coef"], extra["fog_coef"]), alpha_coef=extra["alpha_coef"], p=1.0)
        elif group == "snow":
            # "bleach" snow has no randomness of its own: the seed moves its threshold a little.
            extra = {"snow_point": round(0.1 + 0.08 * s + float(rng.uniform(-0.03, 0.03)), 4), "brightness_coeff": 1.5 + 0.3 * s}
            transform = A.RandomSnow(snow_point_range=(extra["snow_point"], extra["snow_point"]),
                                     brightness_coeff=extra["brightness_coeff"], method="bleach", p=1.0)
        else:  # dropout: regions set to a constant, as the paper's flocks of birds
            extra = {"holes": 2 + 2 * s, "size": 0.05 + 0.02 * s, "fill": int(rng.integers(0, 60))}
            transform = A.CoarseDropout(num_holes_range=(extra["holes"], extra["holes"]),
                                        hole_height_range=(extra["size"], extra["size"]),
                                        hole_width_range=(extra["size"], extra["size"]), fill=extra["fill"], p=1.0)
        l_out, r_out = paired(transform, left, right, int(rng.integers(1 << 31)))
    params.update(extra)
    return Augmented(l_out, r_out, params)
