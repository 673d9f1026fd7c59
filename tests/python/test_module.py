"""What the Python module promises (docs/python.md): the command line's pictures byte for byte, arrays
read as files are, golden tests that fail, bad input refused by name, memory that holds flat."""

import dataclasses
import json
import threading

import numpy as np
import pytest

import charcoal
from charcoal.testing import assert_matches_golden
from conftest import BLENDER_FIXTURE, SPHERE


def test_the_version_is_the_command_lines(cli):
    assert cli("--version").strip() == f"charcoal {charcoal.__version__}"


def test_composite_of_the_blender_fixture_is_the_clis_png_byte_for_byte(charcoal_renderer, cli, tmp_path):
    cli("composite", BLENDER_FIXTURE, "-o", tmp_path / "cli.png", "--quiet")
    picture = charcoal_renderer.composite(BLENDER_FIXTURE)
    assert picture.shape == (120, 160, 4) and picture.dtype == np.uint8
    charcoal.write_png(tmp_path / "python.png", picture)
    assert (tmp_path / "python.png").read_bytes() == (tmp_path / "cli.png").read_bytes()


def test_parameters_and_presets_reach_the_pass_as_the_clis_flags_do(charcoal_renderer, cli, tmp_path):
    cli("composite", BLENDER_FIXTURE, "-o", tmp_path / "cli.png", "--quiet", "--preset", "sepia-conte",
        "--ratio", "0.4", "--grain", "classic", "--light", "0,1,1")
    params = dataclasses.replace(charcoal.Params.from_preset("sepia-conte"), ratio=0.4, grain="classic",
                                 light=(0, 1, 1))
    picture = charcoal_renderer.composite(BLENDER_FIXTURE, params)
    assert np.array_equal(picture, charcoal.read_png(tmp_path / "cli.png"))


def test_render_is_the_clis_png_byte_for_byte(charcoal_renderer, cli, tmp_path):
    cli("render", SPHERE, "-o", tmp_path / "cli.png", "--size", "96x64", "--yaw", "40", "--quiet")
    picture = charcoal_renderer.render(SPHERE, camera=charcoal.Camera(yaw=40), size=(96, 64))
    charcoal.write_png(tmp_path / "python.png", picture)
    assert (tmp_path / "python.png").read_bytes() == (tmp_path / "cli.png").read_bytes()


@pytest.mark.parametrize("dtype, exr_type", [(np.float32, "float"), (np.float16, "half")])
def test_arrays_give_the_picture_their_exr_gives(charcoal_renderer, cli, tmp_path, dtype, exr_type):
    light = (-1.0, 0.6, 0.6)
    cli("gbuffer", SPHERE, "-o", tmp_path / "g.exr", "--size", "80x60", "--exr-type", exr_type, "--quiet")
    from_file = charcoal_renderer.composite(tmp_path / "g.exr")
    arrays = charcoal_renderer.gbuffer(SPHERE, size=(80, 60), light=light)
    assert set(arrays) >= {"normal", "coverage", "intensity", "uv"}
    # The file's light is its charcoal.light attribute; arrays carry none, so the same light is given.
    from_arrays = charcoal_renderer.composite({k: v.astype(dtype) for k, v in arrays.items()},
                                              charcoal.Params(light=light))
    assert np.array_equal(from_arrays, from_file)
    # And a picture of the scene, not blank paper: the sphere is drawn.
    assert from_arrays[..., :3].min() < 100


def test_integer_arrays_read_as_a_pngs_samples(charcoal_renderer):
    arrays = charcoal_renderer.gbuffer(SPHERE, size=(64, 48))
    as_float = {k: arrays[k] for k in ("normal", "coverage", "uv")}
    as_float["intensity"] = np.round(arrays["intensity"].clip(0, 1) * 255) / 255
    as_bytes = {k: v for k, v in as_float.items()}
    as_bytes["intensity"] = np.round(arrays["intensity"].clip(0, 1) * 255).astype(np.uint8)
    assert np.array_equal(charcoal_renderer.composite(as_bytes),
                          charcoal_renderer.composite({k: v.astype(np.float32) for k, v in as_float.items()}))


def test_a_golden_test_fails_on_a_one_step_parameter_change(charcoal_renderer, tmp_path, monkeypatch):
    golden = tmp_path / "goldens" / "fixture.png"
    monkeypatch.setenv("CHARCOAL_UPDATE_GOLDENS", "1")
    assert_matches_golden(charcoal_renderer.composite(BLENDER_FIXTURE), golden)
    monkeypatch.delenv("CHARCOAL_UPDATE_GOLDENS")
    assert_matches_golden(charcoal_renderer.composite(BLENDER_FIXTURE), golden)  # the same picture passes
    steps = {row["name"]: row["step"] for row in charcoal.parameters() if "step" in row}
    for field in ("ratio", "alpha", "stroke_angle", "line_weight"):
        changed = charcoal.Params(**{field: getattr(charcoal.Params(), field) + steps[field]})
        with pytest.raises(AssertionError, match="does not match"):
            assert_matches_golden(charcoal_renderer.composite(BLENDER_FIXTURE, changed), golden)
        assert (tmp_path / "goldens" / "fixture.diff.png").exists(), "the heat map is kept beside the golden"
        assert (tmp_path / "goldens" / "fixture.actual.png").exists()
    assert_matches_golden(charcoal_renderer.composite(BLENDER_FIXTURE), golden)
    assert not (tmp_path / "goldens" / "fixture.diff.png").exists(), "a pass removes the failure's files"


def test_the_plugins_fixture_is_the_same_check(assert_matches_golden, tmp_path):
    with pytest.raises(AssertionError, match="does not exist"):
        assert_matches_golden(np.zeros((4, 4, 4), np.uint8), tmp_path / "missing.png")


def sphere_roles(renderer):
    return renderer.gbuffer(SPHERE, size=(32, 24))


@pytest.mark.parametrize("change, message", [
    (lambda g: {**g, "normal": g["normal"][..., :2]},
     r"normal: expected an array of shape \(height, width, 3\), got \(24, 32, 2\)"),
    (lambda g: {**g, "normal": g["normal"].astype(np.float64)},
     r"normal: dtype float64 is not accepted, expected float32 or float16, uint8 or uint16"),
    (lambda g: {**g, "depth": g["normal"][..., 0].astype(np.uint8)},
     r"depth: dtype uint8 is not accepted, expected float32 or float16$"),
    (lambda g: {**g, "coverage": g["coverage"][:12]},
     r"coverage: 32x12 pixels, but normal has 32x24: every role must have the same size"),
    (lambda g: {**g, "normals": g["normal"]}, r"unknown G-buffer role 'normals': expected normal, uv"),
    (lambda g: {**g, "uv": [[0.0, 0.0]]}, r"uv: expected an array of shape \(height, width, 2\), got \(1, 2\)"),
    (lambda g: {**g, "normal": g["normal"][:0]}, r"normal: the array \(0, 32, 3\) holds no pixel"),
    (lambda g: {**g, "beauty": np.ones((24, 32, 4), np.float32)}, r"beauty: its channel A is given twice"),
    (lambda g: {}, r"no G-buffer arrays given"),
])
def test_bad_arrays_are_refused_by_name(charcoal_renderer, change, message):
    with pytest.raises(charcoal.UsageError, match=message):
        charcoal_renderer.composite(change(sphere_roles(charcoal_renderer)))


def test_a_missing_role_is_named(charcoal_renderer):
    roles = sphere_roles(charcoal_renderer)
    with pytest.raises(charcoal.Error, match="roles the charcoal pass needs"):
        charcoal_renderer.composite({"uv": roles["uv"]})


def test_nan_pixels_are_made_background_with_the_clis_warning(charcoal_renderer):
    roles = sphere_roles(charcoal_renderer)
    roles["normal"][10:12, 15, 0] = np.nan
    with pytest.warns(charcoal.InputWarning,
                      match=r"'<arrays>': 2 pixel\(s\) with NaN or infinite values in the channels used were "
                            r"made background"):
        charcoal_renderer.composite(roles)


def test_bad_values_and_files_are_refused_by_name(charcoal_renderer, tmp_path):
    with pytest.raises(charcoal.UsageError, match=r"^ratio = 1.2 is out of range \[0, 1\]$"):
        charcoal.Params(ratio=1.2)
    with pytest.raises(charcoal.UsageError, match=r"grain = 'fine': expected one of coherent, classic"):
        charcoal.Params(grain="fine")
    with pytest.raises(charcoal.Error, match="missing.exr"):
        charcoal_renderer.composite(tmp_path / "missing.exr")
    (tmp_path / "not.exr").write_text("not an EXR")
    with pytest.raises(charcoal.Error, match=r"not.exr' is not an OpenEXR file"):
        charcoal_renderer.composite(tmp_path / "not.exr")
    with pytest.raises(charcoal.UsageError, match="dtype 'uint16': expected uint8"):
        charcoal_renderer.composite(BLENDER_FIXTURE, dtype="uint16")
    with pytest.raises(charcoal.UsageError, match="^profile 'maya': expected auto"):
        charcoal_renderer.composite(BLENDER_FIXTURE, profile="maya")
    with pytest.raises(charcoal.UsageError, match="size"):
        charcoal_renderer.render(SPHERE, size=(0, 10))


def test_a_closed_renderer_says_so():
    with charcoal.Renderer() as renderer:
        pass
    with pytest.raises(charcoal.Error, match="this charcoal.Renderer is closed"):
        renderer.composite(BLENDER_FIXTURE)


def test_a_failed_write_leaves_the_old_file(tmp_path):
    target = tmp_path / "keep.png"
    target.write_bytes(b"old")
    with pytest.raises(charcoal.UsageError):
        charcoal.write_png(target, np.zeros((4, 4, 3), np.uint8))
    assert target.read_bytes() == b"old"


def test_float_output_is_the_linear_exr_values(charcoal_renderer):
    linear = charcoal_renderer.composite(BLENDER_FIXTURE, dtype="float32")
    srgb = charcoal_renderer.composite(BLENDER_FIXTURE)
    assert linear.dtype == np.float32 and linear.shape == srgb.shape
    encoded = np.where(linear[..., :3] <= 0.0031308, linear[..., :3] * 12.92,
                       1.055 * np.power(np.clip(linear[..., :3], 0, 1), 1 / 2.4) - 0.055)
    assert np.abs(encoded * 255 - srgb[..., :3]).max() <= 1.5


def test_diff_gives_the_clis_verdict_and_heat_map(tmp_path, charcoal_renderer, cli):
    a = charcoal_renderer.composite(BLENDER_FIXTURE)
    b = charcoal_renderer.composite(BLENDER_FIXTURE, charcoal.Params(ratio=0.5))
    charcoal.write_png(tmp_path / "b.png", b)
    charcoal.write_png(tmp_path / "a.png", a)
    result = charcoal.diff(a, tmp_path / "b.png", fail_percent=1)
    report = json.loads(cli("diff", tmp_path / "a.png", tmp_path / "b.png", "--fail-percent", "1", "--json",
                            expect=2))
    assert result.verdict == report["verdict"] == "FAILURE"
    assert result.mean_error == pytest.approx(report["mean_error"], rel=1e-8)  # JSON has 12 digits
    assert result.heat_map.shape == (120, 160, 4)
    assert charcoal.diff(a, a).verdict == "PASS"


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_a_hundred_calls_on_one_renderer_hold_memory_flat():
    # A Renderer of its own, without the validation layers: their bookkeeping grows with the submissions
    # they watch (33 MiB over 1,000 calls when measured, in steps), ours does not (0 over the same calls).
    renderer = charcoal.Renderer()
    roles = sphere_roles(renderer)
    for _ in range(10):  # warm: pipelines, pools, the allocator's arenas
        renderer.composite(roles)
        renderer.composite(BLENDER_FIXTURE)
    before = resident_bytes()
    for _ in range(100):
        renderer.composite(roles)
        renderer.composite(BLENDER_FIXTURE)
    grown = resident_bytes() - before
    # A leak of the smallest G-buffer here (49 KB a call) would show as 9 MiB over the 200 calls.
    assert grown < 1 << 20, f"resident memory grew by {grown / 2**20:.1f} MiB over 100 calls"
    renderer.close()


def test_the_gil_is_released_while_the_gpu_draws(charcoal_renderer):
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)

    counter = threading.Thread(target=count)
    counter.start()
    ticks.clear()
    charcoal_renderer.render(SPHERE, size=(640, 480))
    during = len(ticks)
    done.set()
    counter.join()
    # Were the GIL held, the loop would run only in the interpreter's 5 ms switches outside the C++ call
    # (at most some 75,000 appends a switch here); released, it runs all the time the render takes
    # (6.8 million appends when measured).
    assert during > 1_000_000, f"the counting thread ran {during} times during a render"
