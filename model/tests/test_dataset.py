# SPDX-License-Identifier: Apache-2.0
"""The labelled dataset: error metric, disparity files, augmentation, sources, algorithms, rebuild."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
from cli_run import predstereo
from predstereo.dataset.algorithms import Precomputed, Sgbm, make_algorithm
from predstereo.dataset.augment import GROUPS, augment
from predstereo.dataset.disparity_io import read_disparity, write_kitti_png, write_pfm
from predstereo.dataset.metrics import fill_background, three_pixel_error
from predstereo.dataset.sources import SCENES_DIR, bases_for, default_bases, kitti_bases, middlebury_bases
from predstereo.errors import InputError


def reference_error(d: np.ndarray, gt: np.ndarray) -> float:
    """Pixel by pixel, for already dense predictions."""
    wrong = total = 0
    for p, t in zip(d.ravel().tolist(), gt.ravel().tolist(), strict=True):
        if not np.isfinite(t) or t <= 0:
            continue
        total += 1
        wrong += abs(p - t) > 3 and abs(p - t) > 0.05 * t
    return 100.0 * wrong / total


def test_three_pixel_error_matches_a_pixel_loop() -> None:
    rng = np.random.default_rng(0)
    gt = rng.uniform(1, 120, (20, 30)).astype(np.float32)
    gt[rng.random(gt.shape) < 0.3] = np.inf
    d = (gt + rng.normal(0, 4, gt.shape)).astype(np.float32)
    d[~np.isfinite(d)] = 5
    d = np.clip(d, 0, None)  # dense: no filling involved
    assert three_pixel_error(d, gt).error == pytest.approx(reference_error(d, gt))
    # 3 px and 5 %: at gt = 100 an error of 4 is fine, 6 is wrong.
    gt2 = np.full((1, 2), 100.0, np.float32)
    assert three_pixel_error(np.array([[104.0, 106.0]], np.float32), gt2).error == 50.0


def test_fill_background_as_the_kitti_devkit() -> None:
    d = np.array([[-1, 5, -1, -1, 9, -1], [-1, -1, -1, -1, -1, -1], [3, -1, 7, 8, -1, 2]], np.float32)
    filled = fill_background(d)
    assert filled[0].tolist() == [5, 5, 5, 5, 9, 9]      # interior gap: the smaller neighbour; ends: the nearest
    assert filled[2].tolist() == [3, 3, 7, 8, 2, 2]
    assert filled[1].tolist() == [-1] * 6               # an empty interior row stays invalid, as in the devkit
    score = three_pixel_error(d, np.full(d.shape, 5.0, np.float32))
    assert score.density == pytest.approx(100 * 6 / 18)


def test_disparity_files_round_trip(tmp_path: Path) -> None:
    d = np.random.default_rng(1).uniform(0.5, 200, (7, 9)).astype(np.float32)
    write_pfm(tmp_path / "d.pfm", d)
    assert np.array_equal(read_disparity(tmp_path / "d.pfm"), d)
    write_kitti_png(tmp_path / "d.png", d)
    assert np.allclose(read_disparity(tmp_path / "d.png"), d, atol=1 / 256)
    np.save(tmp_path / "d.npy", d)
    assert np.array_equal(read_disparity(tmp_path / "d.npy"), d)
    (tmp_path / "bad.pfm").write_bytes(b"P6\n1 1\n255\n")
    with pytest.raises(InputError, match="PFM"):
        read_disparity(tmp_path / "bad.pfm")


@pytest.mark.parametrize("group", GROUPS)
def test_augmentation_is_deterministic_and_identical_on_both_views(group: str) -> None:
    rng = np.random.default_rng(2)
    image = rng.integers(0, 256, (64, 96, 3), dtype=np.uint8)
    a = augment(image, image, group, 3, 11)
    b = augment(image, image, group, 3, 11)
    assert np.array_equal(a.left, b.left) and np.array_equal(a.right, b.right)
    assert a.params["group"] == group and a.params["seed"] == 11
    if group == "night":  # each camera has its own sensor noise
        assert np.abs(a.left.astype(int) - a.right.astype(int)).mean() < 2.5 * a.params["noise_sigma"]
    else:
        assert np.array_equal(a.left, a.right), "the same parameters on both views"
    if group != "clean":
        assert not np.array_equal(a.left, image)
        assert not np.array_equal(augment(image, image, group, 3, 12).left, a.left), "another seed, another pair"


def write_kitti_folder(root: Path, n: int = 2, bad_size: bool = False) -> Path:
    rng = np.random.default_rng(3)
    for sub in ("image_2", "image_3", "disp_occ_0"):
        (root / "training" / sub).mkdir(parents=True, exist_ok=True)
    for i in range(n):
        name = f"{i:06d}_10.png"
        left = rng.integers(0, 256, (40, 60, 3), dtype=np.uint8)
        cv2.imwrite(str(root / "training" / "image_2" / name), left)
        cv2.imwrite(str(root / "training" / "image_3" / name), np.roll(left, -4, axis=1))
        gt = np.full((40, 61 if bad_size else 60), 4 * 256, np.uint16)
        gt[:5] = 0
        cv2.imwrite(str(root / "training" / "disp_occ_0" / name), gt)
    return root


def test_kitti_and_middlebury_layouts(tmp_path: Path) -> None:
    bases = list(kitti_bases(write_kitti_folder(tmp_path / "kitti")))
    assert len(bases) == 2 and bases[0].truth.shape == (40, 60)
    assert np.isinf(bases[0].truth[:5]).all() and np.allclose(bases[0].truth[5:], 4.0)
    with pytest.raises(InputError, match="disp_occ_0"):
        list(kitti_bases(write_kitti_folder(tmp_path / "bad", bad_size=True)))
    with pytest.raises(InputError, match="not a KITTI"):
        list(kitti_bases(tmp_path))
    scene = tmp_path / "mb" / "Toy-perfect"
    scene.mkdir(parents=True)
    image = np.random.default_rng(4).integers(0, 256, (30, 40, 3), dtype=np.uint8)
    cv2.imwrite(str(scene / "im0.png"), image)
    cv2.imwrite(str(scene / "im1.png"), image)
    write_pfm(scene / "disp0.pfm", np.full((30, 40), 7.5, np.float32))
    (mb,) = list(middlebury_bases(tmp_path / "mb"))
    assert mb.name == "middlebury_Toy-perfect" and float(mb.truth[0, 0]) == 7.5
    with pytest.raises(InputError, match="use default"):
        bases_for("nowhere:/x")


def test_default_source_is_every_shipped_scene_with_its_attribution() -> None:
    import json

    from predstereo.dataset.sources import PIXEL_BUDGET

    bases = default_bases()
    shipped = sorted(p.name.removesuffix("_10.png") for p in (SCENES_DIR / "training" / "image_2").glob("*_10.png"))
    manifest = {s["name"]: s for s in json.loads((SCENES_DIR / "manifest.json").read_text())["scenes"]}
    assert len(shipped) == 68 and sorted(manifest) == shipped
    scenes = [b.scene for b in bases]
    assert scenes == ["motorcycle", *shipped], "one base pair a scene, the motorcycle pair first"
    assert len({b.family for b in bases}) == 38
    for base in bases:
        h, w = base.left.shape[:2]
        assert base.name.startswith(base.scene + "_s") and base.right.shape == base.left.shape and base.truth.shape == (h, w)
        assert base.family == ("motorcycle" if base.scene == "motorcycle" else manifest[base.scene]["scene_family"])
        assert w * h <= PIXEL_BUDGET * 1.01
        known = base.truth[np.isfinite(base.truth)]
        assert known.size > 0.05 * w * h and known.max() < 192, base.name  # inside PSMNet's disparity range
    readme = (SCENES_DIR / "README.md").read_text()
    for words in ("CC BY-NC-SA 3.0", "CC BY-NC-SA 4.0", "Geiger", "Menze", "Schöps", "Scharstein", "Hirschmüller"):
        assert words in readme, words


def test_scaled_ground_truth_follows_the_image() -> None:
    """Halving a scene halves its disparities: a warp of the right view by the scaled truth still matches the left."""
    kitti = next(b for b in default_bases() if b.scene == "kitti2015-000000")
    assert kitti.left.shape[1] < 1242, "the scene is scaled down"
    rows, cols = np.nonzero(np.isfinite(kitti.truth))
    src = np.round(cols - kitti.truth[rows, cols]).astype(int)
    ok = src >= 0
    grey_l, grey_r = (cv2.cvtColor(im, cv2.COLOR_RGB2GRAY).astype(int) for im in (kitti.left, kitti.right))
    warped = np.median(np.abs(grey_l[rows[ok], cols[ok]] - grey_r[rows[ok], src[ok]]))
    unwarped = np.median(np.abs(grey_l[rows[ok], cols[ok]] - grey_r[rows[ok], cols[ok]]))
    assert warped < 0.5 * unwarped, (warped, unwarped)


def test_sgbm_finds_a_known_shift_and_precomputed_maps(tmp_path: Path) -> None:
    rng = np.random.default_rng(5)
    texture = cv2.GaussianBlur(rng.integers(0, 256, (80, 200, 3), dtype=np.uint8), (3, 3), 0)
    shift = 9
    left, right = texture[:, :-shift].copy(), texture[:, shift:].copy()  # left(x) = right(x - shift)
    d = Sgbm().compute(left, right)
    assert np.median(d[10:-10, 140:-10]) == pytest.approx(shift, abs=0.5)
    np.save(tmp_path / "s1.npy", np.full(left.shape[:2], 3.0, np.float32))
    assert float(Precomputed(tmp_path).compute(left, right, "s1")[0, 0]) == 3.0
    with pytest.raises(InputError, match="no disparity for sample"):
        Precomputed(tmp_path).compute(left, right, "s2")
    with pytest.raises(InputError, match="use psmnet"):
        make_algorithm("sgbm", "a")



def test_dataset_cli_errors(tmp_path: Path) -> None:
    for args, words in (
        (["--source", "kitti:" + str(tmp_path)], "not a KITTI"),
        (["--algo-b", "census"], "use sgbm"),
        (["--source", "kitti:" + str(write_kitti_folder(tmp_path / "k", bad_size=True))], "ground truth"),
    ):
        done = predstereo("dataset", "build", "--out", str(tmp_path / "o.csv"), "--algo-a", f"dir:{tmp_path}", *args)
        assert done.returncode == 2 and words in done.stderr and "Traceback" not in done.stderr, done.stderr


def test_dataset_cli_with_precomputed_maps(tmp_path: Path) -> None:
    kitti = write_kitti_folder(tmp_path / "kitti")
    maps = tmp_path / "maps"
    maps.mkdir()
    for i in range(2):
        for group in ("clean",):
            np.save(maps / f"kitti_{i:06d}_10_{group}_s0_0.npy", np.full((40, 60), 4.0, np.float32))
    out = tmp_path / "kitti.csv"
    done = predstereo("dataset", "build", "--source", f"kitti:{kitti}", "--algo-a", f"dir:{maps}", "--seeds", "0",
                      "--out", str(out), "--no-progress", "--cache", str(tmp_path / "cache"))
    assert done.returncode == 0, done.stderr
    rows = out.read_text().splitlines()
    assert len(rows) == 3 and rows[1].split(",")[rows[0].split(",").index("err_a")] == "0.0"
    assert [r.split(",")[rows[0].split(",").index("scene")] for r in rows[1:]] == ["000000", "000001"]
    header = rows[0].split(",")
    assert header[header.index("N") + 1 : header.index("N") + 3] == ["T_L", "T_R"]
    from predstereo.features import pair_features

    for row, base in zip(rows[1:], kitti_bases(kitti), strict=True):
        cells = dict(zip(header, row.split(","), strict=False))
        pair = augment(base.left, base.right, "clean", 1, 0)
        assert (int(cells["T_L"]), int(cells["T_R"])) == pair_features(pair.left, pair.right).texture()
        assert cells["family"] == cells["scene"]


def test_disparity_cache_lives_outside_build(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """`make clean` deletes build/; an hour of CNN maps must survive it."""
    from predstereo.paths import BUILD_DIR, CACHE_ENV, disparity_cache_dir

    monkeypatch.delenv(CACHE_ENV, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert disparity_cache_dir() == tmp_path / "xdg" / "predstereo" / "disparity"
    assert BUILD_DIR not in disparity_cache_dir().parents
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "mine"))
    assert disparity_cache_dir() == tmp_path / "mine"
