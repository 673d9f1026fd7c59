"""Golden-image tests from Python, as `charcoal_add_image_test` runs them from CMake (docs/testing.md).

    from charcoal.testing import assert_matches_golden
    assert_matches_golden(picture, "tests/goldens/bunny.png", fail_percent=0.1)

On a failure (or a warning) the actual picture and the heat map are kept beside the golden as
NAME.actual.png and NAME.diff.png, and the assertion's message is `charcoal diff`'s report naming them;
on a pass they are removed. With CHARCOAL_UPDATE_GOLDENS=1 in the environment the picture is written
over the golden (its directory made) and the test passes: rewriting goldens is a deliberate act.
"""

import os
from pathlib import Path
from typing import Union

import numpy as np

from . import diff, write_png


def _beside(golden: Path, what: str) -> Path:
    return golden.with_name(f"{golden.stem}.{what}.png")


def assert_matches_golden(image: np.ndarray, golden: Union[str, os.PathLike], **thresholds) -> None:
    """Asserts that a (height, width, 4) uint8 picture matches the golden PNG under charcoal.diff's
    thresholds (fail, fail_percent, warn, warn_percent, fail_mean, hard_fail, hard_warn, metric: idiff's
    and `charcoal diff`'s; none given: every pixel the same).

    A missing golden fails, saying how to create it (CHARCOAL_UPDATE_GOLDENS=1)."""
    golden = Path(golden)
    actual_path, heat_path = _beside(golden, "actual"), _beside(golden, "diff")
    if os.environ.get("CHARCOAL_UPDATE_GOLDENS") == "1":
        golden.parent.mkdir(parents=True, exist_ok=True)
        write_png(golden, image)
        return
    if not golden.exists():
        write_png(actual_path, image)
        raise AssertionError(
            f"golden '{golden}' does not exist; the picture is in '{actual_path}'. Check it by eye, then "
            f"rerun with CHARCOAL_UPDATE_GOLDENS=1 to make it the golden"
        )
    result = diff(image, golden, **thresholds)
    if result.verdict == "PASS":
        for leftover in (actual_path, heat_path):
            leftover.unlink(missing_ok=True)
        return
    write_png(actual_path, image)
    write_png(heat_path, result.heat_map)
    if result.verdict == "FAILURE":
        raise AssertionError(
            f"the picture does not match '{golden}': actual '{actual_path}', heat map '{heat_path}'\n"
            + result.text
        )
