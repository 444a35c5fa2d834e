"""rotviz.testing: image tests against golden PNGs, and the pytest plugin that runs them.

    from rotviz.testing import assert_image_matches

    def test_quarter_turn():
        fig = rotviz.Scene(axis=(0, 0, 1), angle=90, size=(320, 240))
        assert_image_matches(fig, "goldens/quarter.png", threshold=0.1, max_ratio=0.001)

The image under test is a Scene, PNG bytes, a PNG's path or an array (H, W, 4) of uint8; a
relative golden path is the test file's folder's. It is compared as ``rotviz diff`` compares
(pixelmatch's threshold; ``max_diff_pixels`` and ``max_ratio`` allow that many differing pixels;
neither: none). On a failure the actual, expected and diff images are written to a folder of
the test's own (under ``--rotviz-results``, else pytest's temporary folder) and the message
names them. ``pytest --rotviz-update-goldens`` writes each image under test as its golden
instead. Installed with rotviz, the plugin is found by its entry point (pytest11); a tree
without it loads it with ``-p rotviz.testing``.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from pathlib import Path
from typing import Any, Optional, Union


import rotviz
from rotviz import _rotviz

__all__ = ["assert_image_matches", "ImageMismatch"]


class ImageMismatch(AssertionError):
    """An image that does not match its golden; ``actual``, ``expected`` and ``diff`` are the
    paths of the images written (None where there is none), ``report`` rotviz.diff's report."""

    def __init__(self, message: str, report: Optional[dict[str, Any]] = None,
                 actual: Optional[Path] = None, expected: Optional[Path] = None,
                 diff: Optional[Path] = None) -> None:
        super().__init__(message)
        self.report = report
        self.actual = actual
        self.expected = expected
        self.diff = diff


# What the running pytest session says: the test being run, its folder, where results go, and
# whether goldens are rewritten. Outside pytest: none of it (the working folder, a temporary
# folder, never rewritten).
class _Session:
    item: Any = None
    update: bool = False
    results: Optional[Path] = None


def _png_bytes(actual: Any) -> bytes:
    if isinstance(actual, rotviz.Scene):
        return actual.png()
    if isinstance(actual, (bytes, bytearray)):
        return bytes(actual)
    if isinstance(actual, (str, os.PathLike)):
        return Path(actual).read_bytes()
    return rotviz.to_png(actual)  # an array; anything else is refused there, naming it


def _test_folder() -> Path:
    item = _Session.item
    return Path(str(item.path)).parent if item is not None else Path.cwd()


def _results_folder() -> Path:
    item = _Session.item
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", item.nodeid if item is not None else "image")
    if _Session.results is not None:
        base = _Session.results
    elif item is not None:
        base = item.config._tmp_path_factory.getbasetemp() / "rotviz-results"
    else:
        base = Path(tempfile.gettempdir()) / "rotviz-results"
    folder = base / name.strip("_")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def assert_image_matches(actual: Any, golden: Union[str, os.PathLike],
                         threshold: float = 0.1, max_ratio: Optional[float] = None,
                         max_diff_pixels: Optional[int] = None, **diff_options: Any) -> None:
    """Asserts that `actual` matches the golden PNG `golden` within the tolerance.

    Other keywords go to rotviz.diff (``include_aa``, ``ignore``, ``mask``, ``blend``). Raises
    ImageMismatch (an AssertionError) naming the images written where it does not match, or
    where the golden is missing; with ``--rotviz-update-goldens`` writes the golden instead.
    """
    golden_path = Path(golden)
    if not golden_path.is_absolute():
        golden_path = _test_folder() / golden_path
    png = _png_bytes(actual)
    if _Session.update:
        golden_path.parent.mkdir(parents=True, exist_ok=True)
        temporary = golden_path.with_name(golden_path.name + ".tmp")
        temporary.write_bytes(png)
        os.replace(temporary, golden_path)
        return
    folder = _results_folder()
    actual_path = folder / ("actual-" + golden_path.name)
    if not golden_path.exists():
        actual_path.write_bytes(png)
        raise ImageMismatch(f"{golden_path}: no such golden; the image under test is "
                            f"{actual_path} (pytest --rotviz-update-goldens writes it as the "
                            "golden)", actual=actual_path)
    image = rotviz._rotviz.decode_png(png)
    tolerance = dict(threshold=threshold, max_diff_ratio=max_ratio,
                     max_diff_pixels=max_diff_pixels, **diff_options)
    report = rotviz.diff(golden_path, image, **tolerance)
    if report["equal"]:
        return
    expected_path = folder / ("expected-" + golden_path.name)
    diff_path = folder / ("diff-" + golden_path.name)
    actual_path.write_bytes(png)
    shutil.copyfile(golden_path, expected_path)
    if report.get("size_mismatch"):
        expected_shape = _rotviz.decode_png(golden_path.read_bytes()).shape
        what = (f"the size differs: {expected_shape[1]}x{expected_shape[0]} expected, "
                f"{image.shape[1]}x{image.shape[0]} drawn")
        diff_written: Optional[Path] = None
    else:
        rotviz.diff(golden_path, image, diff_out=diff_path, **tolerance)
        allowed = []
        if max_diff_pixels is not None:
            allowed.append(f"at most {max_diff_pixels}")
        if max_ratio is not None:
            allowed.append(f"a ratio of at most {max_ratio:g}")
        what = (f"{report['diff_pixels']} pixels differ (ratio {report['diff_ratio']:.6g}) at "
                f"threshold {threshold:g}, where {' and '.join(allowed) or 'none'} may")
        diff_written = diff_path
    names = f"actual {actual_path}, expected {expected_path}"
    if diff_written is not None:
        names += f", diff {diff_written}"
    raise ImageMismatch(f"{golden_path}: the image does not match its golden: {what}; "
                        f"wrote {names}", report=report, actual=actual_path,
                        expected=expected_path, diff=diff_written)


# --- the pytest plugin ------------------------------------------------------------------------


def pytest_addoption(parser: Any) -> None:
    group = parser.getgroup("rotviz", "rotviz image tests")
    group.addoption("--rotviz-update-goldens", action="store_true", default=False,
                    help="write each image under test as its golden instead of comparing")
    group.addoption("--rotviz-results", metavar="DIR", default=None,
                    help="where a failed comparison writes its actual, expected and diff images "
                         "(default: under pytest's temporary folder)")


# A session run inside another (pytester's in-process runs) restores the outer one's settings.
_outer: list[tuple[bool, Optional[Path], Any]] = []


def pytest_configure(config: Any) -> None:
    _outer.append((_Session.update, _Session.results, _Session.item))
    _Session.update = bool(config.getoption("--rotviz-update-goldens"))
    results = config.getoption("--rotviz-results")
    _Session.results = Path(results).resolve() if results else None


def pytest_unconfigure(config: Any) -> None:
    if _outer:
        _Session.update, _Session.results, _Session.item = _outer.pop()


def pytest_runtest_setup(item: Any) -> None:
    _Session.item = item


def pytest_runtest_teardown(item: Any) -> None:
    _Session.item = None


def pytest_report_header(config: Any) -> str:
    mode = "updating goldens" if _Session.update else "comparing with goldens"
    return f"rotviz {rotviz.__version__}: {mode}"
