"""The interactive demos of each chapter: widgets, views and plots wired together.

One module per chapter. Each builder returns an :class:`armbook.interactive.Demo`, so a notebook
cell only builds it, records its kernel-free fallback, and shows it.
"""
