"""Retrieval evaluation: mean average precision and SHREC'10-style transformations."""

from vhks.evaluation.metrics import (
    average_precision,
    average_precisions,
    mean_average_precision,
    nearest_neighbour_accuracy,
)
from vhks.evaluation.transformations import TRANSFORMATIONS, transform

__all__ = [
    "TRANSFORMATIONS",
    "average_precision",
    "average_precisions",
    "mean_average_precision",
    "nearest_neighbour_accuracy",
    "transform",
]
