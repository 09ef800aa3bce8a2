"""Privacy weights: their kind, the paper's order, colours and tick labels.

Both figures classify and colour weights the same way: agnostic (|w| = 1) grey, preserving
(w > 1) blue, violating (w < -1) vermillion, in the order 1, -1, then w > 1 ascending, then
w < -1 by growing magnitude.
"""

from __future__ import annotations

AGNOSTIC, PRESERVING, VIOLATING = "agnostic", "preserving", "violating"
KINDS = (AGNOSTIC, PRESERVING, VIOLATING)
KIND_COLOURS = {AGNOSTIC: "#8c8c8c", PRESERVING: "#0072b2", VIOLATING: "#d55e00"}
KIND_TEXT_COLOURS = {AGNOSTIC: "#505050", PRESERVING: "#0072b2", VIOLATING: "#d55e00"}
WEIGHT_TOLERANCE = 1e-9


def weight_kind(weight: float) -> str:
    """Classify a privacy weight: agnostic (|w| = 1), preserving (w > 1) or violating (w < -1)."""
    if abs(abs(weight) - 1.0) <= WEIGHT_TOLERANCE:
        return AGNOSTIC
    return PRESERVING if weight > 0 else VIOLATING


def weight_order_key(weight: float) -> tuple[int, float]:
    """Sort key for the paper's order: 1, -1, then w > 1 ascending, then w < -1 descending."""
    kind = weight_kind(weight)
    if kind == AGNOSTIC:
        return (0, -weight)          # 1 before -1
    if kind == PRESERVING:
        return (1, weight)           # 2, 5, 10
    return (2, -weight)              # -2, -5, -10


def ordered_weights(weights) -> list[float]:
    """The distinct weights of a sweep, in the paper's order."""
    return sorted(set(float(w) for w in weights), key=weight_order_key)


def too_small(weights):
    """Boolean mask of the weights with |w| < 1 (not a valid privacy weight)."""
    return weights.abs() < 1.0 - WEIGHT_TOLERANCE


def format_weight(weight: float) -> str:
    """A weight as a short tick label ("1", "-10", "2.5"), with a true minus sign."""
    return f"{weight:g}".replace("-", "−")
