"""rotviz: exact numbers and pictures of 3D rotations, from Python.

The same library as the ``rotviz`` program, with its numbers and pixels:

    >>> import rotviz
    >>> r = rotviz.solve(v_i=(1, -1, 1), v_f=(0, 0, -1))
    >>> round(r.angle_deg, 2), r.sigma
    (125.26, 1)
    >>> fig = rotviz.Scene(axis=(0, 0, 1), angle=90, size=(800, 600))
    >>> fig.save("quarter.png")                     # or .pdf, .svg: the format by extension
    >>> pixels = fig.image()                        # numpy array (600, 800, 4) of uint8

A Scene shows itself in Jupyter. ``rotviz.diff`` compares images as ``rotviz diff`` does, and
the pytest plugin ``rotviz.testing`` tests images against goldens. Angles given as numbers are
in degrees, as on the command line ("pi/2" and "0.5rad" are radians). docs/python.md in the
repository tells it all.
"""

from __future__ import annotations

import atexit
import json
import os
from typing import Any, Iterator, Mapping, Optional, Sequence, Union

import numpy as np

from . import _rotviz

__all__ = [
    "Error",
    "SceneError",
    "RenderError",
    "Rotation",
    "Scene",
    "Animation",
    "solve",
    "diff",
    "to_png",
    "gl_info",
    "__version__",
]

__version__: str = _rotviz.version

PathLike = Union[str, "os.PathLike[str]"]


class Error(Exception):
    """An error of rotviz's, its message the line the program would print.

    Where the input that is wrong lies in a file, ``file`` names it, and in it ``key`` the JSON
    path of the value ("objects[2].fit") or ``line`` and ``column`` where it stops being JSON;
    each is None where not known.
    """

    def __init__(
        self,
        message: str,
        file: Optional[str] = None,
        key: Optional[str] = None,
        line: Optional[int] = None,
        column: Optional[int] = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.key = key
        self.line = line
        self.column = column


class SceneError(Error, ValueError):
    """A scene, a rotation or a value given is wrong (the program's exit status 2)."""


class RenderError(Error, RuntimeError):
    """A figure could not be drawn or written: no GL context, a file that cannot be written."""


_rotviz._set_errors(SceneError, RenderError)


# The GL settings from the environment, as the program takes them (docs/python.md).
def _configure_from_environment() -> None:
    get = os.environ.get
    _rotviz.configure_gl(
        get("ROTVIZ_OSMESA_LIBRARY", ""),
        get("ROTVIZ_EGL_LIBRARY", ""),
        get("ROTVIZ_EGL_DEVICE", ""),
        get("ROTVIZ_BACKEND", ""),
    )


_configure_from_environment()
# The GL stack goes while the interpreter still runs, not when C++ statics are destroyed.
atexit.register(_rotviz.release_gl)


def gl_info() -> str:
    """The GL backend and device, GL_RENDERER, GL_VERSION and limits (``--verbose``'s line)."""
    return _rotviz.gl_info()


# --- values as the library's text forms ------------------------------------------------------


def _number(value: Any, name: str) -> str:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name}: expected a number, got {value!r}")
    return repr(float(value)) if not isinstance(value, (int, np.integer)) else str(int(value))


def _numbers(value: Any, count: Optional[int], name: str) -> str:
    """A sequence (or array) of `count` numbers (any number: None) as "X,Y,Z"; text as given."""
    if isinstance(value, str):
        return value
    flat = np.asarray(value, dtype=object).reshape(-1) if not np.isscalar(value) else None
    if flat is None or (count is not None and flat.size != count):
        raise ValueError(f"{name}: expected {count or 'some'} numbers, got {value!r}")
    return ",".join(_number(x, name) for x in flat)


def _angle(value: Any, name: str) -> str:
    return value if isinstance(value, str) else _number(value, name)


# The rotation's keywords: each one's spec key and how its value is written.
_ROTATION_KEYWORDS = {
    "axis": ("axis", lambda v, n: _numbers(v, 3, n)),
    "angle": ("angle", _angle),
    "sigma": ("sigma", _number),
    "v_i": ("from", lambda v, n: _numbers(v, 3, n)),
    "v_f": ("to", lambda v, n: _numbers(v, 3, n)),
    "half_turn_axis": ("half-turn-axis", lambda v, n: _numbers(v, 3, n)),
    "matrix": ("matrix", lambda v, n: _numbers(v, 9, n)),
    "quaternion": ("quat", lambda v, n: _numbers(v, 4, n)),
    "euler": ("euler", lambda v, n: _euler(v, n)),
}


def _euler(value: Any, name: str) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, (tuple, list)) and len(value) == 2 and isinstance(value[0], str):
        return value[0] + ":" + _numbers(value[1], 3, name)
    raise ValueError(f"{name}: expected \"SEQ:A,B,C\" or (SEQ, (A, B, C)), got {value!r}")


def _rotation_fields(given: dict[str, Any]) -> list[tuple[str, str, str]]:
    """Spec fields (key, text, keyword) of the rotation keywords in `given`, removed from it."""
    fields = []
    for name, (key, write) in _ROTATION_KEYWORDS.items():
        value = given.pop(name, None)
        if value is not None:
            fields.append((key, write(value, name), name))
    improper = given.pop("improper", False)
    if improper:
        fields.append(("improper", "", "improper"))
    return fields


def _spec_text(spec: Union[str, Mapping[str, Any]], index: int) -> str:
    """A factor of a composition as the program's --rotation text ("axis=0,0,1;angle=30")."""
    if isinstance(spec, str):
        return spec
    if not isinstance(spec, Mapping):
        raise TypeError(f"rotations[{index}]: expected a spec string or a dict, got {spec!r}")
    given = dict(spec)
    fields = _rotation_fields(given)
    if given:
        raise TypeError(f"rotations[{index}]: unknown keys {sorted(given)}")
    return ";".join(key if key == "improper" else f"{key}={text}" for key, text, _ in fields)


def _rotation_arguments(given: dict[str, Any]) -> dict[str, Any]:
    fields = _rotation_fields(given)
    rotations = given.pop("rotations", None) or []
    tol = given.pop("tol", None)
    return {
        "fields": fields,
        "rotations": [_spec_text(spec, i) for i, spec in enumerate(rotations)],
        "tol": None if tol is None else _number(tol, "tol"),
        "orthonormalize": bool(given.pop("orthonormalize", False)),
    }


# --- solve -----------------------------------------------------------------------------------


class Rotation:
    """An orthogonal transformation of R³ as ``rotviz solve --json`` reports it.

    T = σI + sin θ·N + (σ − cos θ)·M (docs/math.md): ``sigma`` (+1 proper, −1 improper),
    ``axis`` n and ``angle_rad`` / ``angle_deg`` θ, with ``matrix``, ``det``, ``quaternion``
    [w, x, y, z] (None for an improper one), ``scale`` λ = |v_f|/|v_i|, ``orthogonality_error``,
    ``euler`` (with ``euler_out``: a dict of sequence, angles_deg, angles_rad, gimbal_lock) and,
    for a composition, ``steps``, each factor a Rotation. ``as_dict()`` gives the JSON object.
    """

    def __init__(self, report: Mapping[str, Any]) -> None:
        self._report = dict(report)
        self.matrix: np.ndarray = np.array(report["matrix"], dtype=float)
        self.det: float = float(report["det"])
        self.sigma: int = int(report["sigma"])
        axis = report["axis"]
        self.axis: Optional[np.ndarray] = None if axis is None else np.array(axis, dtype=float)
        self.angle_rad: float = float(report["angle_rad"])
        self.angle_deg: float = float(report["angle_deg"])
        q = report["quaternion"]
        self.quaternion: Optional[np.ndarray] = None if q is None else np.array(q, dtype=float)
        self.scale: float = float(report["scale"])
        self.orthogonality_error: float = float(report["orthogonality_error"])
        self.euler: Optional[dict[str, Any]] = report.get("euler")
        self.steps: list[Rotation] = [Rotation(s) for s in report.get("steps", [])]

    # The names of docs/math.md.
    @property
    def n(self) -> Optional[np.ndarray]:
        """The axis n (None for ±I, which has none)."""
        return self.axis

    @property
    def theta(self) -> float:
        """The angle θ in radians."""
        return self.angle_rad

    @property
    def lam(self) -> float:
        """λ, the length ratio |v_f|/|v_i| (1 unless given by v_i and v_f)."""
        return self.scale

    def as_dict(self) -> dict[str, Any]:
        """The report as ``rotviz solve --json`` prints it."""
        return json.loads(json.dumps(self._report))

    def __repr__(self) -> str:
        axis = "none" if self.axis is None else ", ".join(f"{x:.6f}" for x in self.axis)
        return (f"Rotation(sigma={self.sigma:+d}, axis=({axis}), "
                f"angle_deg={self.angle_deg:.6f}, scale={self.scale:g})")


def solve(
    *,
    axis: Any = None,
    angle: Any = None,
    improper: bool = False,
    sigma: Optional[int] = None,
    v_i: Any = None,
    v_f: Any = None,
    half_turn_axis: Any = None,
    matrix: Any = None,
    quaternion: Any = None,
    euler: Any = None,
    rotations: Optional[Sequence[Union[str, Mapping[str, Any]]]] = None,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    euler_out: Optional[str] = None,
) -> Rotation:
    """The decomposition of a rotation, the same numbers as ``rotviz solve --json``.

    Give one form: ``axis`` and ``angle`` (degrees as a number, or text such as "pi/2",
    "0.5rad"; ``improper=True`` for T(−1, n, θ)); ``v_i`` and ``v_f`` (the rotation taking
    v_i's direction to v_f's; ``half_turn_axis`` where they are opposite); ``matrix`` (3×3,
    orthogonal within ``tol``, or its nearest with ``orthonormalize``); ``quaternion`` [w, x, y,
    z]; ``euler`` ("ZYX:30,20,10" or ("ZYX", (30, 20, 10)): upper case intrinsic, lower case
    extrinsic); or ``rotations``, the factors of a composition, first acting first, each a spec
    string ("axis=0,0,1;angle=30") or a dict of these keywords. Nothing: Tseng's example.
    ``euler_out`` adds the Euler angles in that sequence. Raises SceneError for a wrong value.
    """
    given = dict(axis=axis, angle=angle, improper=improper, sigma=sigma, v_i=v_i, v_f=v_f,
                 half_turn_axis=half_turn_axis, matrix=matrix, quaternion=quaternion, euler=euler,
                 rotations=rotations, tol=tol, orthonormalize=orthonormalize)
    arguments = _rotation_arguments(given)
    return Rotation(json.loads(_rotviz.solve(euler_out=euler_out, **arguments)))


# --- scenes ----------------------------------------------------------------------------------

# The program's flags that set a scene's values, as keywords ("--font-size" is font_size); the
# manifest is save()'s to write.
_OVERRIDE_FLAGS = {
    name[2:].replace("-", "_"): (name, value, help)
    for name, value, help in _rotviz.override_flags()
    if name != "--manifest"
}


def _flag_text(name: str, value: Any) -> str:
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    if isinstance(value, bool):
        raise TypeError(f"{name}: expected a value, got {value!r}")
    if np.isscalar(value):
        return _number(value, name)
    return _numbers(value, None, name)


def _scene_flags(given: dict[str, Any]) -> list[tuple[str, str]]:
    flags = []
    size = given.pop("size", None)
    if size is not None:
        text = size if isinstance(size, str) else None
        if text is None:
            if len(size) != 2:
                raise ValueError(f"size: expected (width, height) or \"WxH\", got {size!r}")
            text = f"{_number(size[0], 'size')}x{_number(size[1], 'size')}"
        flags.append(("--size", text))
    crop = given.pop("crop", None)
    if crop is not None:
        flags.append(("--crop", "true" if crop else "false"))
    for keyword in list(given):
        if keyword not in _OVERRIDE_FLAGS:
            continue
        value = given.pop(keyword)
        name, takes, _ = _OVERRIDE_FLAGS[keyword]
        if value is None:
            continue
        if takes is None:  # a switch: given when true
            if value:
                flags.append((name, "true"))
            continue
        flags.append((name, _flag_text(keyword, value)))
    return flags


def _keywords_help() -> str:
    lines = []
    for keyword, (_, takes, text) in _OVERRIDE_FLAGS.items():
        kind = "True" if takes is None else takes
        lines.append(f"    {keyword}={kind}: {text}")
    return "\n".join(lines)


class Scene:
    """A figure of a rotation: a scene file, a dict in its format, or none (the default figure),
    with the program's flags as keywords over it.

    ``Scene("fig.json", theme="dark")`` is ``rotviz render --scene fig.json --theme dark``. The
    rotation's keywords are solve()'s (axis, angle, improper, v_i, v_f, matrix, quaternion,
    euler, rotations, …), and ``size=(W, H)`` (or "WxH"), ``crop=`` and the flags' values below.
    A dict's relative paths are read from the working folder. ``confine=DIR`` holds a scene
    from elsewhere to a folder, and ``raw_tex=True`` lets an author's own TeX through, as the
    program's --confine and --raw-tex. Errors in any of it raise SceneError at once.

    The still is drawn once, on the process's one GL context, and kept: ``png()``, ``image()``
    and ``manifest`` share it; ``pdf()`` and ``svg()`` are drawn as vectors. ``save(path)``
    writes as ``rotviz render -o path`` does (atomically, all files or none).

    Keywords from the program's flags:
    """

    def __init__(self, source: Union[None, PathLike, Mapping[str, Any]] = None, *,
                 confine: Optional[PathLike] = None, raw_tex: bool = False,
                 **overrides: Any) -> None:
        given = dict(overrides)
        rotation = _rotation_arguments(given)
        flags = _scene_flags(given)
        if given:
            unknown = ", ".join(sorted(given))
            raise TypeError(f"Scene: unknown keyword arguments: {unknown} (help(rotviz.Scene) "
                            "lists them)")
        if source is None:
            kind, text = "none", ""
        elif isinstance(source, Mapping):
            kind, text = "text", json.dumps(source)
        elif isinstance(source, (str, os.PathLike)):
            kind, text = "path", os.fspath(source)
        else:
            raise TypeError(f"Scene: expected a path, a dict or None, got {type(source).__name__}")
        self._source = source
        self._scene = _rotviz.Scene(
            kind=kind, text=text, folder=os.getcwd(), flags=flags,
            confine="" if confine is None else os.fspath(confine), raw_tex=raw_tex,
            creation_time=os.environ.get("SOURCE_DATE_EPOCH", ""), **rotation)

    @property
    def size(self) -> tuple[int, int]:
        """The PNG's (width, height) in pixels."""
        return self._scene.size()

    @property
    def warnings(self) -> list[str]:
        """What the program warns of for this figure (labels crowded at its width, a turn the
        figure cannot show), each line without "rotviz: warning: "."""
        return self._scene.warnings()

    @property
    def manifest(self) -> dict[str, Any]:
        """The PNG's manifest (``--manifest``): cameras, anchors in world and pixel space."""
        return json.loads(self._scene.manifest())

    def print_scene(self) -> dict[str, Any]:
        """The scene as resolved, as ``--print-scene`` prints it (loads again to this figure)."""
        return json.loads(self._scene.print_scene())

    def png(self) -> bytes:
        """The figure as PNG bytes, the program's file byte for byte."""
        return self._scene.png()

    def image(self) -> np.ndarray:
        """The figure's pixels: an array (height, width, 4) of uint8, RGBA, straight alpha."""
        return self._scene.image()

    def pdf(self) -> bytes:
        """The figure as a vector PDF (real text, exact hiding), as ``-o fig.pdf``."""
        return self._scene.vector("pdf")

    def svg(self) -> bytes:
        """The figure as an SVG, as ``-o fig.svg``."""
        return self._scene.vector("svg")

    def save(self, path: PathLike, *, manifest: Optional[PathLike] = None,
             overlay: Optional[PathLike] = None, latex: bool = False) -> None:
        """Writes the figure to `path`, a .png, .pdf or .svg, as ``rotviz render -o`` does:
        with ``manifest`` its JSON manifest too, with ``overlay`` (a PNG's) a TikZ picture of its
        labels as TeX, with ``latex`` (a PDF's) PATH_tex; all of them or none."""
        self._scene.save(os.fspath(path), "" if manifest is None else os.fspath(manifest),
                         "" if overlay is None else os.fspath(overlay), latex)

    def frames(self, n: Optional[int] = None, **animation: Any) -> "Animation":
        """The animation of the figure, frame by frame as numpy arrays: ``n`` frames of motion
        (the scene's, else 60), and ``hold_start``, ``hold_end``, ``easing``, ``loop``,
        ``fps`` and ``orbit`` as ``rotviz animate``'s flags. Each frame is the PNG frame that
        ``rotviz animate`` writes, at this scene's size."""
        return Animation(self, frames=n, **animation)

    def _repr_png_(self) -> bytes:
        return self.png()

    def _repr_svg_(self) -> str:
        return self.svg().decode("utf-8")

    def __repr__(self) -> str:
        width, height = self.size
        source = "the default figure" if self._source is None else (
            "a dict" if isinstance(self._source, Mapping) else os.fspath(self._source))
        return f"<rotviz.Scene of {source}, {width}x{height}>"


Scene.__doc__ = (Scene.__doc__ or "") + "\n" + _keywords_help() + "\n"


class Animation:
    """The frames of a Scene's animation (Scene.frames): iterable, and indexable by frame."""

    def __init__(self, scene: Scene, *, frames: Optional[int] = None,
                 hold_start: Optional[int] = None, hold_end: Optional[int] = None,
                 easing: Optional[str] = None, loop: Optional[bool] = None,
                 fps: Optional[float] = None, orbit: Optional[float] = None) -> None:
        self._animation = _rotviz.Animation(scene._scene, frames, hold_start, hold_end, easing,
                                            loop, fps, orbit)

    def __len__(self) -> int:
        return self._animation.count()

    @property
    def fps(self) -> float:
        """Frames per second."""
        return self._animation.fps()

    def t(self, k: int) -> float:
        """The motion's parameter t ∈ [0, 1] at frame k."""
        return self._animation.parameter(k)

    def __getitem__(self, k: int) -> np.ndarray:
        if k < 0:
            k += len(self)
        return self._animation.frame(k)

    def __iter__(self) -> Iterator[np.ndarray]:
        for k in range(len(self)):
            yield self._animation.frame(k)


# --- images ----------------------------------------------------------------------------------

ImageLike = Union[PathLike, np.ndarray]


def to_png(image: np.ndarray) -> bytes:
    """An image's PNG bytes: an array (H, W, 4), (H, W, 3) or (H, W) of uint8 (a frame, a
    strip of frames put together with numpy), as rotviz writes PNGs."""
    return _rotviz.encode_png(_image_input(image, "image"))


def _image_input(value: Any, name: str) -> Union[str, np.ndarray]:
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    if isinstance(value, Scene):
        return value.image()
    array = np.asarray(value)
    if array.dtype != np.uint8:
        raise ValueError(f"{name}: expected an array of uint8, got {array.dtype}")
    if array.ndim == 2:
        array = np.stack([array, array, array, np.full_like(array, 255)], axis=-1)
    elif array.ndim == 3 and array.shape[2] == 3:
        array = np.concatenate([array, np.full(array.shape[:2] + (1,), 255, np.uint8)], axis=2)
    if array.ndim != 3 or array.shape[2] != 4:
        raise ValueError(f"{name}: expected an image (H, W), (H, W, 3) or (H, W, 4), "
                         f"got shape {array.shape}")
    return np.ascontiguousarray(array)


def diff(a: Union[ImageLike, Scene], b: Union[ImageLike, Scene], *, threshold: float = 0.1,
         max_diff_pixels: Optional[int] = None, max_diff_ratio: Optional[float] = None,
         include_aa: bool = False, ssim: bool = False, blend: str = "checkerboard",
         ignore: Sequence[Sequence[int]] = (), mask: Optional[ImageLike] = None,
         diff_out: Optional[PathLike] = None, diff_mask: bool = False) -> dict[str, Any]:
    """Compares two images as ``rotviz diff --json`` does, and gives its report as a dict
    ("equal", "diff_pixels", "diff_ratio", "max_delta", …, the rotviz fingerprints of both).

    Each image is a PNG's path, an array (H, W, 4), (H, W, 3) or (H, W) of uint8, or a Scene.
    ``threshold`` is pixelmatch's (0 exact … 1); "equal" allows ``max_diff_pixels`` and/or
    ``max_diff_ratio`` differing pixels (neither: none). ``ignore`` holds regions (x, y, w, h)
    and ``mask`` an image whose opaque, non-black pixels are left out. ``diff_out`` writes the
    diff image (``diff_mask``: only the differing pixels). Raises ValueError for a wrong setting
    and RenderError for a file that cannot be read.
    """
    regions = [_numbers(region, 4, "ignore") for region in ignore]
    report = _rotviz.diff(
        _image_input(a, "a"), _image_input(b, "b"), threshold=float(threshold),
        max_diff_pixels=max_diff_pixels, max_diff_ratio=max_diff_ratio, include_aa=include_aa,
        ssim=ssim, diff_mask=diff_mask, blend=blend, ignore=regions,
        mask=None if mask is None else _image_input(mask, "mask"),
        diff_out="" if diff_out is None else os.fspath(diff_out))
    return json.loads(report)
