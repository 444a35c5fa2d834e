"""rotviz.Scene draws the program's figures: the same pixels and bytes as `rotviz render` for
the same scene and flags (the default figure, improper, compositions, panels, meshes, dicts and
seeded random scenes), the animation's frames as `rotviz animate` writes them, vector pages,
the manifest; writes atomically; raises SceneError with the file, key and line of what is wrong,
and keeps working after it."""

import json
import random
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import rotviz

SMALL = (240, 180)


def cli_png(program, *flags):
    program.run("render", "-o", "cli.png", *flags)
    return (program.folder / "cli.png").read_bytes()


def decoded(png):
    return rotviz._rotviz.decode_png(png)


def assert_same_figure(scene, program, *flags):
    """The scene's PNG is the program's, byte for byte (and so pixel for pixel)."""
    cli = cli_png(program, *flags)
    ours = scene.png()
    got, want = decoded(ours), decoded(cli)
    assert got.shape == want.shape
    differing = int(np.count_nonzero(np.any(got != want, axis=2)))
    assert differing == 0, f"{differing} pixels differ from rotviz render {' '.join(flags)}"
    assert np.array_equal(scene.image(), want)
    assert ours == cli


def test_the_default_figure_is_the_programs(program):
    assert_same_figure(rotviz.Scene(size=SMALL), program, "--size", "240x180")


def test_a_scene_file_with_overrides_is_the_programs(program, repo):
    scene = repo / "examples" / "scenes" / "improper_dark.json"
    assert_same_figure(rotviz.Scene(scene, size=SMALL, view=(30, 40), ortho=True), program,
                       "--scene", str(scene), "--size", "240x180", "--view", "30,40", "--ortho")


def test_panels_and_titles_are_the_programs(program, repo):
    scene = repo / "examples" / "gallery" / "dubeau_6_3_1.json"
    assert_same_figure(rotviz.Scene(scene, size=(400, 200)), program, "--scene", str(scene),
                       "--size", "400x200")


def test_a_mesh_and_a_composition_are_the_programs(program, repo):
    mesh = repo / "tests" / "data" / "meshes" / "box.obj"
    scene = rotviz.Scene(mesh=mesh, size=SMALL, steps="both", theme="print",
                         rotations=["axis=1,0,0;angle=90", {"axis": (0, 0, 1), "angle": 45}])
    assert_same_figure(scene, program, "--mesh", str(mesh), "--size", "240x180", "--steps",
                       "both", "--theme", "print", "--rotation", "axis=1,0,0;angle=90",
                       "--rotation", "axis=0,0,1;angle=45")


def test_a_dict_is_the_scene_file_it_would_be(program, repo):
    path = repo / "examples" / "scenes" / "tseng.json"
    as_dict = json.loads(path.read_text())
    assert np.array_equal(rotviz.Scene(as_dict, size=SMALL).image(),
                          rotviz.Scene(path, size=SMALL).image())


def test_seeded_random_figures_are_the_programs(program):
    rng = random.Random(1224)
    for _ in range(6):
        axis = [rng.uniform(-1, 1) for _ in range(3)]
        angle = rng.choice([0.01, rng.uniform(1, 179), 180])
        view = (rng.uniform(-180, 180), rng.uniform(-89, 89))
        theme = rng.choice(["document", "dark", "print"])
        improper = rng.random() < 0.4
        scene = rotviz.Scene(axis=axis, angle=angle, improper=improper, view=view, theme=theme,
                             size=SMALL, background="transparent" if improper else None)
        flags = ["--axis", ",".join(repr(float(a)) for a in axis), "--angle", repr(angle),
                 "--view", f"{view[0]!r},{view[1]!r}", "--theme", theme, "--size", "240x180"]
        flags += ["--improper", "--background", "transparent"] if improper else []
        assert_same_figure(scene, program, *flags)


def test_the_frames_are_the_programs(program):
    frames = rotviz.Scene(size=(160, 120), axis=(0, 0, 1), angle=120).frames(5, hold_end=2)
    program.run("animate", "--size", "160x120", "--axis", "0,0,1", "--angle", "120",
                "--frames", "5", "--hold-end", "2", "-o", "f_%02d.png")
    written = sorted(program.folder.glob("f_*.png"))
    assert len(frames) == len(written) == 7
    for k, (ours, path) in enumerate(zip(frames, written)):
        assert np.array_equal(ours, decoded(path.read_bytes())), f"frame {k}"
    assert frames.t(0) == 0.0 and frames.t(4) == 1.0
    assert np.array_equal(frames[-1], decoded(written[-1].read_bytes()))
    with pytest.raises(IndexError):
        frames[7]


def test_vector_pages_and_the_notebook_hooks():
    scene = rotviz.Scene(size=SMALL)
    assert scene.pdf().startswith(b"%PDF-")
    svg = scene.svg()
    assert b"<svg" in svg[:400]
    assert scene._repr_png_().startswith(b"\x89PNG\r\n\x1a\n")
    assert scene._repr_svg_().lstrip().startswith("<")
    assert scene.size == SMALL
    assert "rotviz.Scene of the default figure, 240x180" in repr(scene)


def test_the_manifest_names_the_anchors_at_their_pixels():
    scene = rotviz.Scene(size=SMALL)
    manifest = scene.manifest
    anchors = manifest["anchors"]
    assert {"vi_tip", "vf_tip", "label:theta"} <= set(anchors)
    for anchor in anchors.values():
        if anchor["visible"]:
            x, y = anchor["pixel"]
            assert 0 <= x <= SMALL[0] and 0 <= y <= SMALL[1]


def test_save_writes_what_render_writes(tmp_path, program):
    scene = rotviz.Scene(size=SMALL)
    scene.save(tmp_path / "fig.png", manifest=tmp_path / "fig.json")
    assert (tmp_path / "fig.png").read_bytes() == cli_png(program, "--size", "240x180")
    assert json.loads((tmp_path / "fig.json").read_text())["anchors"]
    scene.save(tmp_path / "fig.pdf", latex=True)
    assert (tmp_path / "fig.pdf").read_bytes().startswith(b"%PDF-")
    assert "\\begin{picture}" in (tmp_path / "fig.pdf_tex").read_text()
    # The web page and the glTF file, byte for byte as render writes them (the page's title is
    # its file's name, so both are named alike).
    (tmp_path / "web").mkdir()
    for name in ("fig.html", "fig.glb"):
        scene.save(tmp_path / "web" / name)
        program.run("render", "--size", "240x180", "-o", name)
        assert (tmp_path / "web" / name).read_bytes() == (tmp_path / name).read_bytes()


def test_save_writes_all_or_nothing(tmp_path):
    scene = rotviz.Scene(size=SMALL)
    (tmp_path / "a-file").write_text("")
    with pytest.raises(rotviz.RenderError):
        scene.save(tmp_path / "fig.png", manifest=tmp_path / "a-file" / "fig.json")
    with pytest.raises(rotviz.SceneError, match=r"^\S*fig\.jpg: is a \.jpg file"):
        scene.save(tmp_path / "fig.jpg")
    # What a web page or glTF file cannot carry beside it: the keyword named, nothing written.
    with pytest.raises(rotviz.SceneError, match=r"^\S*fig\.json: a manifest describes"):
        scene.save(tmp_path / "fig.html", manifest=tmp_path / "fig.json")
    with pytest.raises(rotviz.SceneError, match=r"^latex: .*fig\.glb is not a \.pdf file"):
        scene.save(tmp_path / "fig.glb", latex=True)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file"]


def test_errors_carry_the_file_key_and_line(tmp_path):
    broken = tmp_path / "broken.json"
    broken.write_text('{\n  "rotation": {"axis": [0, 0, 1],\n  "angle": }\n}\n')
    with pytest.raises(rotviz.SceneError) as raised:
        rotviz.Scene(broken)
    assert raised.value.file == str(broken) and raised.value.line == 3
    wrong = tmp_path / "wrong.json"
    wrong.write_text(json.dumps({"camera": {"view": [0, 0]}, "style": {"theme": "blue"}}))
    with pytest.raises(rotviz.SceneError) as raised:
        rotviz.Scene(wrong)
    assert raised.value.file == str(wrong) and raised.value.key == "style.theme"
    assert str(raised.value).startswith(f"{wrong}: style.theme: ")
    with pytest.raises(rotviz.SceneError) as raised:
        rotviz.Scene({"style": {"theme": "blue"}})
    assert raised.value.file == "<dict>" and raised.value.key == "style.theme"
    with pytest.raises(rotviz.SceneError, match=r"^theme: ") as raised:
        rotviz.Scene(theme="blue")
    # A keyword's value is in no file: the keyword is the key.
    assert raised.value.file is None and raised.value.key == "theme"
    with pytest.raises(rotviz.SceneError, match=r"^font_size: ") as raised:
        rotviz.Scene(font_size="-1")
    assert raised.value.key == "font_size"
    with pytest.raises(rotviz.SceneError, match=r"^size: "):
        rotviz.Scene(size="0x10")
    with pytest.raises(TypeError, match="unknown keyword arguments: colour"):
        rotviz.Scene(colour="red")
    with pytest.raises(rotviz.SceneError):
        rotviz.Scene(tmp_path / "missing.json")
    # The process carries on: the next figure draws.
    assert rotviz.Scene(size=(32, 24)).image().shape == (24, 32, 4)


def test_confine_holds_a_scene_to_its_folder(tmp_path, repo):
    mesh = repo / "tests" / "data" / "meshes" / "box.obj"
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({"mesh": {"file": str(mesh)}}))
    with pytest.raises(rotviz.SceneError, match="outside"):
        rotviz.Scene(scene, confine=tmp_path)


def test_the_gil_is_released_while_drawing():
    scene = rotviz.Scene(size=(1600, 1200), samples=16)
    done = threading.Event()
    beats = []

    def beat():
        while not done.is_set():
            beats.append(time.monotonic())
            time.sleep(0.001)

    ticker = threading.Thread(target=beat)
    ticker.start()
    start = time.monotonic()
    scene.image()
    end = time.monotonic()
    done.set()
    ticker.join()
    # Python ran all the while: the other thread beat in the middle half of the drawing too
    # (with the GIL held it could not have).
    quarter = (end - start) / 4
    middle = [t for t in beats if start + quarter <= t <= end - quarter]
    assert len(middle) >= 5, (len(middle), end - start)


def test_threads_and_interleaved_animations_draw_what_they_draw_alone():
    figures = [dict(axis=(0, 0, 1), angle=a, size=(120, 90)) for a in (10, 50, 90, 130)]
    alone = [rotviz.Scene(**f).image() for f in figures]
    drawn = [None] * len(figures)

    def draw(k):
        drawn[k] = rotviz.Scene(**figures[k]).image()

    threads = [threading.Thread(target=draw, args=(k,)) for k in range(len(figures))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(a, b) for a, b in zip(alone, drawn))
    # Two animations and stills drawn in turn: each frame is the frame drawn alone.
    first = rotviz.Scene(size=(120, 90)).frames(4)
    second = rotviz.Scene(size=(120, 90), theme="dark", axis=(1, 0, 0), angle=60).frames(4)
    expected = [list(first), list(second)]
    for k in range(4):
        assert np.array_equal(first[k], expected[0][k])
        rotviz.Scene(size=(64, 48), angle=k + 1, axis=(0, 1, 0)).image()
        assert np.array_equal(second[k], expected[1][k])
