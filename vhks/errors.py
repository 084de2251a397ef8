"""Exception types raised by the library.

Every error that a caller can cause (a bad mesh, a bad setting) derives from
[`VhksError`][vhks.errors.VhksError], so a front end can catch one type and report its message.
"""


class VhksError(Exception):
    """Base class of the errors a caller can cause."""


class MeshError(VhksError, ValueError):
    """The input mesh cannot be used: unreadable, empty, degenerate or too large."""


class ConfigError(VhksError, ValueError):
    """A setting is out of its valid range or settings contradict each other."""
