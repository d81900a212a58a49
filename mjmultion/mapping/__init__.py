"""Semantic mapping: RGB-D frames, labels and poses -> SemExp's (4 + 16) x M x M allocentric map."""

from mjmultion.mapping.segmenter import GroundTruthSegmenter, Segmenter
from mjmultion.mapping.semantic_map import (
    CURRENT,
    EXPLORED,
    FIRST_CATEGORY,
    LOCATION_RADIUS,
    NUM_CHANNELS,
    OBSTACLES,
    PAST,
    MapConfig,
    SemanticMap,
    category_channel,
)

__all__ = ["CURRENT", "EXPLORED", "FIRST_CATEGORY", "LOCATION_RADIUS", "NUM_CHANNELS", "OBSTACLES", "PAST",
           "GroundTruthSegmenter", "MapConfig", "Segmenter", "SemanticMap", "category_channel"]
