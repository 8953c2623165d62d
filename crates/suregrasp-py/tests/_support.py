"""Helpers of the tests: the repository's example parts, and the command-line tool to compare with.

The CLI binary is ``$SUREGRASP_BIN`` when set (``.ci/run`` sets it to the release build it has
just tested), else ``$CARGO_TARGET_DIR/release/suregrasp`` or ``<repo>/target/release/suregrasp``
if present, else it is built with ``cargo build --release -p suregrasp-cli``. Tests that
compare with the CLI fail, not skip, when it cannot be had and ``$SUREGRASP_BIN`` is set.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any, Dict, List, Tuple

import pytest

import suregrasp

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[2]
PARTS_DIR = REPO / "parts"
PART_FILES = sorted(PARTS_DIR.glob("*.json"))
PART_NAMES = [p.stem for p in PART_FILES]

#: Brost's Figure 3 setting (the CLI demo's): friction in [0.15, 0.35], +-5 deg gripper,
#: +-50 deg part orientation, +-5 deg motion direction.
FIGURE3 = dict(mu=(0.15, 0.35), phi=5.0, ori=50.0, delta=5.0)
FIGURE3_FLAGS = ["--mu-min", "0.15", "--mu-max", "0.35", "--u-phi", "5", "--u-ori", "50", "--u-delta", "5"]


def polygon_centroid(v: List[List[float]]) -> Tuple[float, float]:
    """The area centroid of a COF polygon: the nominal COF a part file's ``{"polygon": ...}``
    gives the part (the CLI's ``partfile::polygon_centroid``, the same float operations)."""
    m = len(v)
    cx = cy = a2 = 0.0
    for i in range(m):
        p, q = v[i], v[(i + 1) % m]
        w = p[0] * q[1] - q[0] * p[1]
        cx += (p[0] + q[0]) * w
        cy += (p[1] + q[1]) * w
        a2 += w
    if abs(a2) > 0 and math.isfinite(cx / a2) and math.isfinite(cy / a2):
        return (cx / (3.0 * a2), cy / (3.0 * a2))
    return (sum(p[0] for p in v) / m, sum(p[1] for p in v) / m)


def split_cof(cof: Any) -> Tuple[Any, Any]:
    """A part file's ``cof`` as the Python API takes it: the part's COF (a region's nominal
    point: a disk's centre, a polygon's centroid) and the spec's region (the dict as is)."""
    if not isinstance(cof, dict):
        return cof, None
    poly = cof.get("polygon")
    if isinstance(poly, list) and len(poly) >= 3:
        try:
            return polygon_centroid(poly), cof
        except (TypeError, IndexError, KeyError):
            return None, cof  # the spec names the bad point (the CLI: before the part)
    c = cof.get("center")
    ok = isinstance(c, list) and len(c) == 2 and all(type(x) in (int, float) for x in c)
    return (c if ok else None), cof  # a bad centre: the spec names it (the CLI: before the part)


def load(path: Path) -> Tuple[suregrasp.Part, suregrasp.Spec]:
    """A part file read with Python's json and given to the Python API field by field."""
    d = json.loads(Path(path).read_text())
    cof, region = split_cof(d.get("cof"))
    part = suregrasp.Part(d["vertices"], cof, mu=d["mu"], name=d.get("name", Path(path).stem))
    u = d.get("uncertainty") or {}
    spec = suregrasp.Spec(
        phi=u.get("phi"),
        ori=u.get("ori"),
        delta=u.get("delta"),
        avoid_edges=d.get("avoid_edges") or (),
        cof=region,
    )
    return part, spec


def find_cli() -> Path:
    given = os.environ.get("SUREGRASP_BIN")
    if given:
        p = Path(given)
        if not p.is_file():
            pytest.fail(f"SUREGRASP_BIN={given} does not exist")
        return p
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    if not target.is_absolute():
        target = REPO / target
    p = target / "release" / "suregrasp"
    if not p.is_file():
        cargo = shutil.which("cargo")
        if cargo is None:
            pytest.skip("no suregrasp binary and no cargo to build it")
        subprocess.run([cargo, "build", "--release", "-p", "suregrasp-cli"], cwd=REPO, check=True)
    return p


class Cli:
    """Runs the CLI; ``run`` returns (exit code, stdout, stderr)."""

    def __init__(self, exe: Path) -> None:
        self.exe = exe

    def run(self, *args: Any, check: bool = True) -> Tuple[int, str, str]:
        r = subprocess.run([str(self.exe), *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"suregrasp {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
        return r.returncode, r.stdout, r.stderr

    def error(self, *args: Any) -> str:
        """The one-line message of a refused command (exit code 2), without ``error: ``."""
        code, _, err = self.run(*args, check=False)
        assert code == 2, f"expected exit code 2, got {code}: {err}"
        lines = [l for l in err.splitlines() if l.startswith("error: ")]
        assert len(lines) == 1, err
        return lines[0][len("error: "):]


def write_part(dir: Path, name: str, doc: Dict[str, Any]) -> Path:
    p = dir / f"{name}.json"
    p.write_text(json.dumps(doc))
    return p


def flags(spec: Dict[str, Any]) -> List[str]:
    """The CLI flags of Spec keyword arguments."""
    out: List[str] = []
    mu = spec.get("mu")
    if isinstance(mu, tuple):
        out += ["--mu-min", str(mu[0]), "--mu-max", str(mu[1])]
    elif mu is not None:
        out += ["--mu", str(mu)]
    for k, flag in (("phi", "--u-phi"), ("ori", "--u-ori"), ("delta", "--u-delta")):
        if spec.get(k):
            out += [flag, str(spec[k])]
    for e in spec.get("avoid_edges", ()):
        out += ["--avoid-edge", str(e)]
    cof = spec.get("cof")
    if cof is not None:  # a radius about the part's COF
        out += ["--cof-radius", str(cof)]
    return out
