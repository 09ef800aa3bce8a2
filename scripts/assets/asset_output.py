"""Writing a generated asset, or checking that the committed one is what the generator makes.

Shared by the asset generators in this folder (they run as scripts, so this folder is on
sys.path).
"""

from __future__ import annotations

import difflib
import sys
from pathlib import Path


def write_or_check(output: Path, text: str, check: bool, generator: str) -> int:
    """With check, compares `output` with `text` (printing a short diff when they differ) and
    returns 0 when equal, 1 otherwise; without, writes `text` to `output`. Messages go to
    stderr; `generator` names the script to rerun."""
    if check:
        current = output.read_text() if output.is_file() else ""
        if current == text:
            print(f"{output}: up to date", file=sys.stderr)
            return 0
        diff = list(difflib.unified_diff(current.splitlines(), text.splitlines(),
                                         str(output), "regenerated", lineterm="", n=0))
        print("\n".join(diff[:40]), file=sys.stderr)
        print(f"{output}: out of date ({len(diff)} diff lines); rerun {generator}",
              file=sys.stderr)
        return 1
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(text)
    print(f"wrote {output}", file=sys.stderr)
    return 0
