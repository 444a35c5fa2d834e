"""rotviz.solve gives the numbers of `rotviz solve --json`, key for key and bit for bit, on the
reference cases (tests/data/cases.json) and on seeded random inputs of every form; the reference
cases' own expected values (50-digit arithmetic) hold too; wrong input raises SceneError."""

import json
import math
import random

import numpy as np
import pytest

import rotviz

CASES = json.loads((__import__("pathlib").Path(__file__).resolve().parents[1] / "data" /
                    "cases.json").read_text())["cases"]


def text(values):
    return ",".join(repr(float(v)) for v in values)


def spec_of(case_input):
    """The case as solve()'s keywords and as the program's flags."""
    if "matrix" in case_input:
        return {"matrix": case_input["matrix"]}, ["--matrix", text(case_input["matrix"])]
    if "from" in case_input:
        return ({"v_i": case_input["from"], "v_f": case_input["to"]},
                ["--from", text(case_input["from"]), "--to", text(case_input["to"])])
    if "compose" in case_input:
        specs = [f"axis={text(f['axis'])};angle={f['angle_rad']!r}rad;sigma={f['sigma']}"
                 for f in case_input["compose"]]
        flags = []
        for spec in specs:
            flags += ["--rotation", spec]
        return {"rotations": specs}, flags
    keywords = {"axis": case_input["axis"], "angle": f"{case_input['angle_rad']!r}rad",
                "sigma": case_input["sigma"]}
    return keywords, ["--axis", text(case_input["axis"]), "--angle",
                      f"{case_input['angle_rad']!r}rad", "--sigma", str(case_input["sigma"])]


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_reference_case_as_the_program_solves_it(case, program):
    keywords, flags = spec_of(case["input"])
    expected = case["expected"]
    if expected.get("error"):
        with pytest.raises(rotviz.SceneError):
            rotviz.solve(**keywords)
        assert program.run("solve", "--json", *flags, check=False).returncode == 2
        return
    got = rotviz.solve(**keywords)
    assert got.as_dict() == program.json("solve", "--json", *flags)
    # And the reference's own values, within its tolerances.
    tol = case["tol"]
    if expected["matrix"] is not None:
        matrix = np.array(expected["matrix"]).reshape(3, 3)
        assert np.max(np.abs(got.matrix - matrix)) <= tol["matrix"]
    if "maps_from_to" in case.get("checks", []):
        # Scaled before their norms are taken: the tiny cases' squares underflow.
        v_i, v_f = (np.array(case["input"][k]) for k in ("from", "to"))
        big_i, big_f = np.max(np.abs(v_i)), np.max(np.abs(v_f))
        unit_i, unit_f = (v / np.linalg.norm(v) for v in (v_i / big_i, v_f / big_f))
        assert np.max(np.abs(got.matrix @ unit_i - unit_f)) <= tol["map"]
        ratio = (big_f * np.linalg.norm(v_f / big_f)) / (big_i * np.linalg.norm(v_i / big_i))
        assert got.lam == pytest.approx(ratio, rel=1e-14)
    assert got.sigma == expected["sigma"]
    assert got.det == pytest.approx(expected["det"], abs=1e-12)


def random_unit(rng):
    while True:
        v = np.array([rng.gauss(0, 1) for _ in range(3)])
        if np.linalg.norm(v) > 1e-3:
            return v / np.linalg.norm(v)


def test_random_inputs_of_every_form_match_the_program(program):
    rng = random.Random(20261224)
    for trial in range(40):
        form = trial % 5
        # Angles across the range: tiny, ordinary, near and at a half-turn.
        angle = rng.choice([1e-9, 1e-4, rng.uniform(0, 180), 180 - 1e-7, 180.0])
        axis = random_unit(rng)
        if form == 0:
            keywords = {"axis": axis, "angle": angle, "improper": trial % 2 == 1}
            flags = ["--axis", text(axis), "--angle", repr(angle)] + (
                ["--improper"] if trial % 2 == 1 else [])
        elif form == 1:
            v_i, v_f = random_unit(rng) * rng.uniform(0.5, 2), random_unit(rng)
            keywords = {"v_i": v_i, "v_f": v_f}
            flags = ["--from", text(v_i), "--to", text(v_f)]
        elif form == 2:
            q = np.array([rng.gauss(0, 1) for _ in range(4)])
            keywords = {"quaternion": q}
            flags = ["--quat", text(q)]
        elif form == 3:
            angles = [rng.uniform(-180, 180) for _ in range(3)]
            sequence = rng.choice(["ZYX", "XYZ", "zyz", "xyx"])
            keywords = {"euler": (sequence, angles), "euler_out": "ZYX"}
            flags = ["--euler", f"{sequence}:{text(angles)}", "--euler-out", "ZYX"]
        else:
            specs = [f"axis={text(random_unit(rng))};angle={rng.uniform(-360, 360)!r}"
                     for _ in range(rng.randint(2, 4))]
            keywords = {"rotations": specs}
            flags = [arg for spec in specs for arg in ("--rotation", spec)]
        got = rotviz.solve(**keywords)
        assert got.as_dict() == program.json("solve", "--json", *flags), (trial, keywords)


def test_the_default_is_tsengs_example():
    r = rotviz.solve()
    assert r.sigma == 1
    assert r.angle_deg == pytest.approx(125.26438968275465, abs=1e-12)
    assert np.allclose(r.axis, [math.sqrt(0.5), math.sqrt(0.5), 0])
    assert r.n is r.axis and r.theta == r.angle_rad and r.lam == 1.0
    assert r.matrix.shape == (3, 3) and r.matrix.dtype == np.float64


def test_an_improper_rotation_has_sigma_minus_one_and_no_quaternion():
    r = rotviz.solve(axis=(0, 0, 1), angle=90, improper=True)
    assert r.sigma == -1 and r.quaternion is None
    assert np.allclose(r.matrix, [[0, -1, 0], [1, 0, 0], [0, 0, -1]], atol=1e-15)
    # T(σ,n,θ) = σI + sinθ N + (σ − cosθ) M with N = [n]× and M = n nᵀ − I = N² = n nᵀ − I
    # (docs/math.md), computed here independently.
    n = np.array([0, 0, 1.0])
    N = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    M = N @ N
    assert np.allclose(r.matrix, -np.eye(3) + N + (-1 - 0) * M, atol=1e-15)


def test_lambda_is_the_length_ratio():
    r = rotviz.solve(v_i=(1, 0, 0), v_f=(0, 3, 0))
    assert r.lam == pytest.approx(3.0)
    assert r.angle_deg == pytest.approx(90.0)


def test_a_composition_has_its_steps():
    r = rotviz.solve(rotations=[{"axis": (1, 0, 0), "angle": 90}, "axis=0,0,1;angle=90"])
    assert len(r.steps) == 2
    assert np.allclose(r.matrix, r.steps[1].matrix @ r.steps[0].matrix, atol=1e-15)


@pytest.mark.parametrize("keywords, says", [
    ({"axis": (0, 0, 0), "angle": 30}, "axis: "),
    ({"axis": (0, 0, 1)}, "angle"),
    ({"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 2]]}, "matrix: "),
    ({"quaternion": (0, 0, 0, 0)}, "quaternion: "),
    ({"v_i": (1, 0, 0), "v_f": (0, 0, 0)}, "v_f: "),
    ({"axis": (0, 0, 1), "angle": "thirty"}, "angle: "),
    ({"rotations": ["axis=0,0,1"]}, "rotations 1 "),
    ({"axis": (0, 0, 1), "angle": 30, "rotations": ["axis=0,0,1;angle=3"]}, "rotations"),
    ({"matrix": np.eye(3), "tol": -1}, "tol: "),
    ({"axis": (0, 0, 1), "angle": 30, "euler_out": "ABC"}, "euler_out: "),
])
def test_wrong_input_raises_scene_error_naming_the_keyword(keywords, says):
    with pytest.raises(rotviz.SceneError) as raised:
        rotviz.solve(**keywords)
    assert says in str(raised.value), str(raised.value)
    assert isinstance(raised.value, ValueError)


@pytest.mark.parametrize("keywords", [
    {"axis": (0, 0), "angle": 30},
    {"axis": "0,0,1", "angle": True},
    {"matrix": [1, 2, 3]},
])
def test_values_of_the_wrong_shape_or_type_are_python_errors(keywords):
    with pytest.raises((ValueError, TypeError)):
        rotviz.solve(**keywords)
