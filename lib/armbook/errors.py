"""armbook's own exceptions: every one says which argument is wrong and why.

They subclass the built-in exception a caller would expect (ValueError, TypeError, KeyError),
so that ``except ValueError`` keeps working, and share :class:`ArmbookError`, so that a test (or
a reader) can tell an error armbook raised on purpose from a crash deep inside numpy or MuJoCo.
"""

from __future__ import annotations


class ArmbookError(Exception):
    """Base class of the errors armbook raises for bad input."""


class InputValueError(ArmbookError, ValueError):
    """An argument of the right type with a wrong value: a wrong shape, NaN, out of range, ..."""


class InputTypeError(ArmbookError, TypeError):
    """An argument of the wrong type: a string where numbers were expected, None, complex, ..."""


class UnknownNameError(ArmbookError, KeyError):
    """A model, body, joint, site or keyframe name that does not exist. The message lists the options."""

    def __str__(self) -> str:  # KeyError would print the message with quotes around it
        return str(self.args[0])


class JointRangeError(InputValueError):
    """A joint value outside the joint's range."""


class ControlRangeError(InputValueError):
    """A value outside the range of the slider that would show it."""
