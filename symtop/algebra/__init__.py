"""Exact machinery: polynomial rings, safe parsing, certificates."""
