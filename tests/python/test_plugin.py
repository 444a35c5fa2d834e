"""The pytest plugin rotviz.testing, run by pytest itself on a test file of a user's (pytester):
a matching image passes; a changed one fails, writing the actual, expected and diff images and
naming them; a missing golden fails and says how to make it; --rotviz-update-goldens writes the
goldens; the plugin is found by its entry point, as an installed package's is."""

import pytest

import rotviz
from rotviz.testing import ImageMismatch, assert_image_matches

pytest_plugins = ["pytester"]

USER_TEST = """
import rotviz
from rotviz.testing import assert_image_matches

def test_figure():
    assert_image_matches(rotviz.Scene(size=(160, 120), view=({az}, 25)), "goldens/fig.png",
                         threshold=0.1, max_ratio={ratio})
"""


def user_test(pytester, name, az, ratio):
    """The user's test file, under a name of its own for each variant: a file rewritten within
    the same second at the same size would be imported from its stale bytecode."""
    for old in pytester.path.glob("test_*.py"):
        old.unlink()
    pytester.makepyfile(**{f"test_{name}": USER_TEST.format(az=az, ratio=ratio)})


def test_a_golden_passes_and_a_changed_figure_fails_with_three_images(pytester):
    user_test(pytester, "same_view", -120, 0.0)
    results = pytester.path / "results"
    # No golden yet: it fails, saying how to write one.
    run = pytester.runpytest("--rotviz-results", str(results))
    run.assert_outcomes(failed=1)
    run.stdout.fnmatch_lines(["*no such golden*--rotviz-update-goldens*"])
    run = pytester.runpytest("--rotviz-update-goldens")
    run.assert_outcomes(passed=1)
    golden = pytester.path / "goldens" / "fig.png"
    assert golden.read_bytes() == rotviz.Scene(size=(160, 120)).png()
    run = pytester.runpytest("--rotviz-results", str(results))
    run.assert_outcomes(passed=1)
    # The view turned by 3°: it fails, and the three images are where the message says.
    user_test(pytester, "turned_view", -117, 0.0)
    run = pytester.runpytest("--rotviz-results", str(results))
    run.assert_outcomes(failed=1)
    run.stdout.fnmatch_lines(["*does not match its golden*pixels differ*wrote actual*"])
    folder = results / "test_turned_view.py_test_figure"  # the test's own, named by its id
    written = sorted(p.name for p in folder.glob("*.png"))
    assert written == ["actual-fig.png", "diff-fig.png", "expected-fig.png"]
    assert (folder / "expected-fig.png").read_bytes() == golden.read_bytes()
    # Within a tolerance that allows the change, it passes.
    user_test(pytester, "within_tolerance", -117, 0.5)
    pytester.runpytest().assert_outcomes(passed=1)


def test_the_plugin_is_found_by_its_entry_point(pytester):
    run = pytester.runpytest_subprocess("--help")
    run.stdout.fnmatch_lines(["*--rotviz-update-goldens*"])


def test_outside_pytest_it_is_an_assertion(tmp_path):
    scene = rotviz.Scene(size=(64, 48))
    golden = tmp_path / "g.png"
    golden.write_bytes(scene.png())
    assert_image_matches(scene, golden)
    assert_image_matches(scene.png(), golden)
    assert_image_matches(scene.image(), golden)
    assert_image_matches(golden, golden)
    other = rotviz.Scene(size=(64, 48), theme="dark")
    with pytest.raises(ImageMismatch) as raised:
        assert_image_matches(other, golden)
    assert raised.value.diff is not None and raised.value.diff.exists()
    assert isinstance(raised.value, AssertionError)
    with pytest.raises(ImageMismatch, match="size differs"):
        assert_image_matches(rotviz.Scene(size=(32, 24)), golden)
