"""Semantic mapping: RGB-D frames, labels and poses -> SemExp's (4 + 16) x M x M allocentric map."""

from mjmultion.mapping.segmenter import SEMANTICS, Segmenter, SegmenterError, load_segmenter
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
           "MapConfig", "SEMANTICS", "Segmenter", "SegmenterError", "SemanticMap", "category_channel",
           "load_segmenter"]
