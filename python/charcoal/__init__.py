"""charcoal: G-buffers to charcoal drawings on Vulkan, from Python (docs/python.md).

    import charcoal
    r = charcoal.Renderer()
    picture = r.composite("shot.exr")          # (height, width, 4) uint8, sRGB: the PNG's pixels
    charcoal.write_png("shot.png", picture)

A Renderer owns one Vulkan device and keeps the pass's pipelines warm: make one and call it many times.
Calls release the GIL while they decode, draw and compare. Errors are charcoal.Error (a RuntimeError)
carrying the library's message; bad values, arrays and options are charcoal.UsageError (also a
ValueError); no usable Vulkan device is charcoal.NoDeviceError (also an OSError).
"""

import os
import warnings
from typing import Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _charcoal
from ._charcoal import Camera, Error, NoDeviceError, UsageError, read_png
from ._params import Params, parameters, presets, python_message

__version__ = _charcoal.__version__
__all__ = [
    "Renderer",
    "Camera",
    "Params",
    "presets",
    "parameters",
    "diff",
    "DiffResult",
    "read_png",
    "write_png",
    "Error",
    "UsageError",
    "NoDeviceError",
    "InputWarning",
    "__version__",
]

PathLike = Union[str, os.PathLike]


class InputWarning(UserWarning):
    """What `charcoal composite` warns of: NaN pixels made background, a grain anchored on an assumed lens,
    IDs that name no object..."""


def _given(params: Optional[Params]) -> dict:
    if params is None:
        return {}
    if not isinstance(params, Params):
        raise TypeError(f"params: expected a charcoal.Params, got {type(params).__name__}")
    return params.given()


def _call(function, *args):
    try:
        return function(*args)
    except UsageError as e:
        raise UsageError(python_message(str(e))) from None


def _picture(result) -> np.ndarray:
    picture, _description, told = result
    for text in told:
        warnings.warn(text, InputWarning, stacklevel=3)
    return picture


def write_png(path: PathLike, image: np.ndarray) -> None:
    """Writes a (height, width, 4) uint8 sRGB picture as the command line writes its PNGs (same bytes),
    atomically: a failed write leaves no file and any earlier one untouched."""
    _charcoal.write_png(os.fspath(path), np.ascontiguousarray(image))


class Renderer:
    """One Vulkan device and the charcoal pass kept ready across calls.

    device: a `charcoal devices` index; None: $CHARCOAL_DEVICE, else the first GPU, else the CPU driver.
    validation: the Khronos validation layers with synchronization validation; any message they report
    fails the call that caused it (charcoal.Error). For tests.
    """

    def __init__(self, device: Optional[int] = None, validation: bool = False):
        self._live = _charcoal._Renderer(device, validation)

    @property
    def _renderer(self):
        if self._live is None:
            raise Error("this charcoal.Renderer is closed (close() or the end of its with block)")
        return self._live

    @property
    def device_name(self) -> str:
        """The device drawing: 'llvmpipe (LLVM 15.0.6, 256 bits)'."""
        return self._renderer.device_name

    @property
    def driver(self) -> str:
        return self._renderer.driver

    def close(self) -> None:
        """Destroys the device now rather than when the Renderer is collected; later calls raise
        charcoal.Error."""
        self._live = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def run(self, *args: Union[str, os.PathLike]) -> int:
        """`charcoal ARGS...` in this process: the command line's flags, files and messages (printed on the
        process's stdout and stderr) and its exit status, `composite` drawing on this Renderer's device
        instead of starting a process and a device. How the Dask farm driver's workers run their chunks:

            status = renderer.run("composite", "shot.####.exr", "-o", "out/####.png", "--frames", "1-10")
        """
        import sys

        sys.stdout.flush()
        sys.stderr.flush()
        return self._renderer.run([os.fspath(a) for a in args])

    def composite(
        self,
        gbuffer: Union[PathLike, Mapping[str, np.ndarray]],
        params: Optional[Params] = None,
        *,
        dtype: str = "uint8",
        paper: str = "drawn",
        profile: Optional[str] = None,
        layer: Optional[str] = None,
        part: Optional[str] = None,
        channels: Sequence[str] = (),
        normal_space: Optional[str] = None,
        camera: Optional[Sequence[float]] = None,
        intensity: Optional[str] = None,
        colorspace: Optional[str] = None,
        ocio_config: Optional[PathLike] = None,
        fov: Optional[float] = None,
        ground_ids: Sequence[str] = (),
        subject_ids: Sequence[str] = (),
        world_to_camera: Optional[np.ndarray] = None,
        world_to_ndc: Optional[np.ndarray] = None,
    ) -> np.ndarray:
        """`charcoal composite` of one G-buffer: an EXR file, or arrays by role.

        gbuffer: an EXR's path (Blender, Nuke, Arnold, ours: docs/gbuffer.md), or a mapping of roles to
            arrays of one height and width: normal (H, W, 3), uv (H, W, 2), position (H, W, 3),
            intensity (H, W), beauty (H, W, 3 or 4: a fourth channel is the coverage), coverage (H, W),
            depth (H, W), albedo (H, W, 3), object_id (H, W). float32 or float16; uint8 or uint16 for the
            colour-like roles (v / max) and the normal (a normal map's v / max * 2 - 1); uint32 for IDs.
            They are read by the decoder files go through, so they mean what the file's channels mean.
        dtype: "uint8", sRGB bytes as the PNG holds them, or "float32", linear RGBA as the EXR holds it.
        paper: "drawn", or "none" for the ink alone with alpha (straight for uint8, premultiplied for
            float32, as the PNG and the EXR carry it).
        The other keywords are composite's flags of the same names (`charcoal composite --help`);
        world_to_camera and world_to_ndc give arrays the camera attributes a file carries (4x4, OpenEXR's
        row-vector convention).

        Returns (height, width, 4). What the command line would warn of comes as charcoal.InputWarning.
        """
        read = _charcoal._InputOptions()
        for key, value in (("profile", profile), ("layer", layer), ("part", part), ("normal_space", normal_space),
                           ("intensity", intensity), ("colorspace", colorspace), ("fov", fov),
                           ("ocio_config", None if ocio_config is None else os.fspath(ocio_config)),
                           ("camera", None if camera is None else ",".join(repr(float(v)) for v in camera)),
                           ("channels", list(map(str, channels)) or None),
                           ("ground_ids", list(map(str, ground_ids)) or None),
                           ("subject_ids", list(map(str, subject_ids)) or None)):
            if value is not None:
                setattr(read, key, value)
        given = _given(params)
        if isinstance(gbuffer, Mapping):
            roles = {str(role): np.ascontiguousarray(array) for role, array in gbuffer.items()}
            cameras = [None if m is None else np.asarray(m, dtype=np.float32) for m in (world_to_camera, world_to_ndc)]
            result = _call(self._renderer.composite_arrays, roles, *cameras, read, given, "", paper, dtype)
        else:
            if world_to_camera is not None or world_to_ndc is not None:
                raise UsageError("world_to_camera and world_to_ndc are for arrays; a file carries its own camera")
            result = _call(self._renderer.composite_file, os.fspath(gbuffer), read, given, "", paper, dtype)
        return _picture(result)

    def render(
        self,
        model: PathLike,
        params: Optional[Params] = None,
        *,
        camera: Optional["Camera"] = None,
        size: Tuple[int, int] = (1024, 768),
        up: str = "y",
        samples: int = 4,
        dynamic_paper: bool = False,
        paper: str = "drawn",
        dtype: str = "uint8",
    ) -> np.ndarray:
        """`charcoal render`: a model (OBJ, PLY, STL, glTF, FBX...) drawn from an orbit camera.

        camera: a charcoal.Camera (yaw, pitch, distance in bounding radii with 0 fitting the model, fov,
        roll: render's flags of the same names); None: Camera(), the command line's defaults. size is
        (width, height); up, samples, dynamic_paper and paper are render's flags. The model's mesh is kept
        while the next call draws the same file. Returns (height, width, 4)."""
        result = _call(self._renderer.render, os.fspath(model), _given(params), "", tuple(size), camera or Camera(),
                       up, samples, dynamic_paper, paper, dtype)
        return _picture(result)

    def gbuffer(
        self,
        model: PathLike,
        *,
        light: Optional[Tuple[float, float, float]] = None,
        camera: Optional["Camera"] = None,
        size: Tuple[int, int] = (1024, 768),
        up: str = "y",
        samples: int = 4,
    ) -> dict:
        """`charcoal gbuffer`: the model's G-buffer as float32 arrays by role (normal, coverage,
        intensity: Lambert with `light`, uv, depth), what its EXR holds; composite() takes them back."""
        given = {} if light is None else {"light": tuple(light)}
        return _call(self._renderer.gbuffer, os.fspath(model), given, "", tuple(size), camera or Camera(), up,
                     samples)


class DiffResult:
    """What `charcoal diff` found: verdict ("PASS", "WARNING", "FAILURE"), the metrics, the heat map."""

    def __init__(self, fields: dict):
        self.verdict: str = fields["verdict"]
        self.mean_error: float = fields["mean_error"]
        self.rms_error: float = fields["rms_error"]
        self.psnr: float = fields["psnr"]
        self.max_error: float = fields["max_error"]
        self.max_at: Tuple[int, int] = tuple(fields["max_at"])
        self.pixels: int = fields["pixels"]
        self.failing_pixels: int = fields["failing_pixels"]
        self.warning_pixels: int = fields["warning_pixels"]
        self.flip_mean: Optional[float] = fields.get("flip_mean")
        self.heat_map: np.ndarray = fields["heat_map"]  # (height, width, 4) uint8, as diff --heat-map draws it
        self.text: str = fields["text"]  # the report `charcoal diff` prints
        self.json: str = fields["json"]  # and the one --json prints

    @property
    def passed(self) -> bool:
        return self.verdict != "FAILURE"

    def __repr__(self):
        return (f"DiffResult(verdict={self.verdict!r}, mean_error={self.mean_error:.6g}, "
                f"failing_pixels={self.failing_pixels})")


def diff(
    actual: Union[PathLike, np.ndarray],
    golden: Union[PathLike, np.ndarray],
    *,
    fail: Optional[float] = None,
    fail_percent: float = 0.0,
    warn: Optional[float] = None,
    warn_percent: float = 0.0,
    fail_mean: Optional[float] = None,
    hard_fail: Optional[float] = None,
    hard_warn: Optional[float] = None,
    metric: str = "numeric",
    channels: Sequence[str] = (),
) -> DiffResult:
    """`charcoal diff`: an image against its golden, each a PNG or EXR path or an array (uint8/uint16:
    as a PNG's samples; float: as an EXR's), with diff's thresholds of the same names (idiff's)."""
    options = {"fail_percent": fail_percent, "warn_percent": warn_percent, "metric": metric}
    for key, value in (("fail", fail), ("warn", warn), ("fail_mean", fail_mean), ("hard_fail", hard_fail),
                       ("hard_warn", hard_warn)):
        if value is not None:
            options[key] = value
    if channels:
        options["channels"] = list(channels)
    sources = [a if isinstance(a, np.ndarray) else os.fspath(a) for a in (actual, golden)]
    return DiffResult(_call(_charcoal._diff, *sources, options))
