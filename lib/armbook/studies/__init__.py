"""Chapter studies: what a chapter measures with the concept modules, one module per chapter.

A concept module (``armbook.jacobian``, ``armbook.singularity``, ...) holds the concept's
math; the sweeps, statistics over many targets and chapter-specific poses that a chapter
prints live here, named after the chapter (``ch07_singularities``).
"""
