"""The transcription of the paper: one module per section, claims as data.

Modules are read in name order; each defines ``CLAIMS``.
"""
