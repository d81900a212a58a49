"""Offscreen rendering: GL backend choice and RGB / depth / label frames."""
