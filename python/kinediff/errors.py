"""The exceptions kinediff raises: all derive from :class:`Error`, and each also from the
built-in exception a Python user would catch for it (``ValueError``, ``FileNotFoundError``, ...).
"""


class Error(Exception):
    """Base class of every error raised by kinediff."""


class InputError(Error, ValueError):
    """An argument, array or file content that cannot be used (empty or NaN points, a wrong
    shape or dtype, an unknown category, malformed file)."""


class NotFoundError(Error, FileNotFoundError):
    """A file or folder that is not there (a dataset file, a models folder)."""


class ExistsError(Error, FileExistsError):
    """An output folder that already holds files (kinediff never overwrites what it did not write)."""


class FileError(Error, OSError):
    """A file that could not be read or written (permissions, a full disk)."""


class ModelError(Error, RuntimeError):
    """A model that failed to run."""


__all__ = ["Error", "InputError", "NotFoundError", "ExistsError", "FileError", "ModelError"]
