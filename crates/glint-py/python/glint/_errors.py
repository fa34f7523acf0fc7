"""The exceptions glint raises."""


class SceneError(ValueError):
    """A scene with mistakes. ``str(error)`` is the report the ``glint`` command prints:
    every mistake with file:line:column, the line, a caret and a hint. ``diagnostics`` lists
    them as dicts with ``message``, ``file``, ``line``, ``column`` (1-based; ``None`` for a
    mistake that belongs to no line), ``label`` and ``help``."""

    def __init__(self, report, diagnostics):
        super().__init__(report, diagnostics)
        self.report = report
        self.diagnostics = diagnostics

    def __str__(self):
        return self.report
