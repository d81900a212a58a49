"""Procedural apartments: floor plans, furniture placement, MJCF building, navigable grids."""
