"""Files of the figure scripts: manifest.json, opening a CSV, the output prefix and the
atomic PNG+PDF writer.

Both scripts read the same manifest fields, report unreadable files the same way and write
their figures so that a reader never sees half of a PNG/PDF pair.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from .errors import PlotError
from .layout import FIGURE_STYLE

MANIFEST_FILE = "manifest.json"


def read_json(path: Path) -> dict:
    """A JSON file's object as a dict; an empty dict when the file is absent or holds no
    object. An unreadable file is a PlotError."""
    if not path.is_file():
        return {}
    try:
        with path.open(encoding="utf-8") as handle:
            value = json.load(handle)
    except (OSError, ValueError) as error:
        raise PlotError(f"{path}: cannot read JSON: {error}") from error
    return value if isinstance(value, dict) else {}


def read_manifest(folder: Path) -> dict:
    """The folder's manifest.json as a dict; an empty dict when the file is absent."""
    return read_json(folder / MANIFEST_FILE)


def manifest_title(manifest: dict) -> str | None:
    """A column title from the manifest, e.g. "manipulation_3 · arm_torso · rays, occlusion on".

    Every field is optional; None when the manifest names nothing.
    """
    parts = []
    scene = manifest.get("scene")
    if isinstance(scene, str) and scene:
        # A scene file path ("scenes/manipulation_3.yaml") is shown by its stem.
        is_file = scene.lower().endswith((".yaml", ".yml"))
        parts.append(Path(scene).stem if is_file else scene)
    if manifest.get("group"):
        parts.append(str(manifest["group"]))
    # privmap sweep records the label settings under inputs.labels.
    inputs = manifest.get("inputs")
    labels = inputs.get("labels") if isinstance(inputs, dict) else manifest.get("labels")
    if isinstance(labels, dict) and labels.get("model"):
        model = str(labels["model"])
        occlusion = labels.get("occlusion")
        if model == "rays" and occlusion is not None:
            if isinstance(occlusion, str):
                on = occlusion.strip().lower() in ("on", "true", "1", "yes")
            else:
                on = bool(occlusion)
            model += ", occlusion " + ("on" if on else "off")
        parts.append(model)
    return " · ".join(parts) if parts else None


def open_csv(path: Path, **options) -> pd.DataFrame:
    """pandas.read_csv(path, **options), with a missing or unreadable file as a PlotError."""
    if not path.is_file():
        raise PlotError(f"missing file: {path}")
    try:
        return pd.read_csv(path, **options)
    except (OSError, ValueError, pd.errors.ParserError) as error:
        raise PlotError(f"{path}: cannot read CSV: {error}") from error


def require_rows(frame: pd.DataFrame, columns, path: Path) -> None:
    """A PlotError unless every one of `columns` is in `frame` and it has a row."""
    missing = [column for column in columns if column not in frame.columns]
    if missing:
        raise PlotError(f"{path}: missing column(s): {', '.join(missing)}")
    if frame.empty:
        raise PlotError(f"{path}: no rows")


def numeric_columns(frame: pd.DataFrame, columns, path: Path) -> None:
    """Converts each of `columns` present in `frame` to numbers in place; an empty cell is NaN,
    any other text is a PlotError naming the file's line and the column."""
    for column in columns:
        if column not in frame.columns:
            continue
        numbers = pd.to_numeric(frame[column], errors="coerce")
        bad = numbers.isna() & frame[column].notna()
        if bad.any():
            row = int(np.flatnonzero(bad.to_numpy())[0])
            raise PlotError(f"{path}:{row + 2}: column {column}: "
                            f"'{frame[column].iloc[row]}' is not a number")
        frame[column] = numbers


def output_prefix(text: str) -> Path:
    """OUT_PREFIX as a path; a trailing .png or .pdf is dropped (both files are written)."""
    prefix = Path(text)
    if prefix.suffix.lower() in (".png", ".pdf"):
        prefix = prefix.with_suffix("")
    if not prefix.name:
        raise PlotError(f"-o {text}: not a file prefix")
    return prefix


def default_file_mode() -> int:
    """The mode an ordinary new file gets under the current umask (mkstemp creates 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def save_figure(fig, prefix: Path) -> list[Path]:
    """Write PREFIX.png and PREFIX.pdf atomically: both go to temporary files in the target
    folder first and are renamed only once both are complete."""
    folder = prefix.parent
    targets = [prefix.with_name(prefix.name + ext) for ext in (".png", ".pdf")]
    temporaries: list[Path] = []
    mode = default_file_mode()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        for target in targets:
            handle, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
            temporaries.append(Path(name))
            os.chmod(name, mode)
            with os.fdopen(handle, "wb") as stream:
                fig.savefig(stream, format=target.suffix[1:], dpi=200, bbox_inches="tight",
                            metadata=None)
                stream.flush()
                os.fsync(stream.fileno())
        for temporary, target in zip(temporaries, targets):
            os.replace(temporary, target)
    except OSError as error:
        raise PlotError(f"cannot write {prefix}.png/.pdf: {error}") from error
    finally:
        for temporary in temporaries:
            if temporary.exists():
                temporary.unlink()
    return targets


def write_figure(build, prefix: Path) -> None:
    """Build a figure (build() returns it) under the shared style and save it to PREFIX.png
    and PREFIX.pdf; the figure is closed whatever happens."""
    with plt.rc_context(FIGURE_STYLE):
        fig = build()
        try:
            save_figure(fig, prefix)
        finally:
            plt.close(fig)
