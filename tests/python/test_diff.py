"""rotviz.diff reports what `rotviz diff --json` reports, on files and on arrays, with every
setting; pixelmatch's own cases (tests/data/pixelmatch, their expected counts) hold; wrong
settings are ValueErrors and unreadable files RenderErrors."""

import json
from pathlib import Path

import numpy as np
import pytest

import rotviz

PIXELMATCH = Path(__file__).resolve().parents[1] / "data" / "pixelmatch"


def two_figures(folder):
    rotviz.Scene(size=(160, 120)).save(folder / "a.png")
    rotviz.Scene(size=(160, 120), view=(-118, 25)).save(folder / "b.png")
    return folder / "a.png", folder / "b.png"


@pytest.mark.parametrize("settings, flags", [
    ({}, []),
    ({"threshold": 0.0}, ["--threshold", "0"]),
    ({"include_aa": True, "ssim": True}, ["--include-aa", "--ssim"]),
    ({"max_diff_pixels": 100000}, ["--max-diff-pixels", "100000"]),
    ({"max_diff_ratio": 0.01, "blend": "white"}, ["--max-diff-ratio", "0.01", "--blend", "white"]),
    ({"ignore": [(0, 0, 80, 120)]}, ["--ignore", "0,0,80,120"]),
])
def test_files_are_compared_as_the_program_compares_them(settings, flags, program):
    a, b = two_figures(program.folder)
    want = json.loads(program.run("diff", "--json", *flags, str(a), str(b), check=False).stdout)
    assert rotviz.diff(a, b, **settings) == want


def test_arrays_and_scenes_compare_as_their_files(tmp_path):
    a, b = two_figures(tmp_path)
    by_path = rotviz.diff(a, b)
    arrays = rotviz.diff(rotviz._rotviz.decode_png(a.read_bytes()),
                         rotviz._rotviz.decode_png(b.read_bytes()))
    for key in ("equal", "diff_pixels", "diff_ratio", "max_delta", "mae", "rmse", "psnr"):
        assert arrays[key] == by_path[key]
    assert arrays["fingerprints"] == {"a": None, "b": None}
    assert rotviz.diff(rotviz.Scene(size=(160, 120)), a)["diff_pixels"] == 0
    rgb = np.zeros((4, 5, 3), np.uint8)
    grey = np.zeros((4, 5), np.uint8)
    assert rotviz.diff(rgb, grey)["equal"]


# pixelmatch 7.2.0's own cases (its test/test.js; fixtures and ISC licence in
# tests/data/pixelmatch) that set nothing but the threshold: a, b, threshold, mismatches.
PIXELMATCH_CASES = [
    ("1a", "1b", 0.05, 143), ("1a", "1b", 0.1, 106), ("3a", "3b", 0.05, 212),
    ("4a", "4b", 0.05, 36049), ("5a", "5b", 0.05, 6), ("6a", "6b", 0.05, 51),
    ("6a", "6a", 0.0, 0), ("8a", "5b", 0.05, 32896),
]


@pytest.mark.parametrize("a, b, threshold, mismatches", PIXELMATCH_CASES)
def test_pixelmatchs_cases_count_as_pixelmatch_counts(a, b, threshold, mismatches):
    report = rotviz.diff(PIXELMATCH / f"{a}.png", PIXELMATCH / f"{b}.png", threshold=threshold)
    assert report["diff_pixels"] == mismatches


def test_the_diff_image_is_written(tmp_path):
    a, b = two_figures(tmp_path)
    rotviz.diff(a, b, diff_out=tmp_path / "d.png")
    image = rotviz._rotviz.decode_png((tmp_path / "d.png").read_bytes())
    assert image.shape == (120, 160, 4)
    red = np.all(image[:, :, :3] == (255, 0, 0), axis=2)
    assert red.sum() == rotviz.diff(a, b)["diff_pixels"]


@pytest.mark.parametrize("settings, says", [
    ({"threshold": 2}, "threshold: "),
    ({"max_diff_pixels": -1}, "max_diff_pixels: "),
    ({"max_diff_ratio": 1.5}, "max_diff_ratio: "),
    ({"blend": "black"}, "blend: "),
    ({"ignore": [(0, 0, -1, 4)]}, "ignore: "),
])
def test_wrong_settings_are_value_errors(settings, says, tmp_path):
    a, b = two_figures(tmp_path)
    with pytest.raises(ValueError, match=says):
        rotviz.diff(a, b, **settings)


def test_bad_images_are_errors(tmp_path):
    a, _ = two_figures(tmp_path)
    with pytest.raises(rotviz.RenderError) as raised:
        rotviz.diff(a, tmp_path / "missing.png")
    assert raised.value.file == str(tmp_path / "missing.png")
    with pytest.raises(ValueError, match="uint8"):
        rotviz.diff(a, np.zeros((120, 160, 4), np.float32))
    with pytest.raises(ValueError, match="shape"):
        rotviz.diff(a, np.zeros((120, 160, 2), np.uint8))
