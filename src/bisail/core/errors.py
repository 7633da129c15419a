"""The package's error types. The CLI prints any of them as one line and exits with code 2."""


class BisailError(Exception):
    """Base of every error a user can act on: bad input, a missing file, a mismatched checkpoint."""


class ConfigError(BisailError):
    """A configuration value or file is missing, malformed or out of range."""


class ShapeError(BisailError):
    """A tensor or array does not have the documented shape or dtype."""


class EmbodimentError(BisailError):
    """A robot description cannot be found, parsed or used (unknown name, broken URDF, bad joint names)."""


class DatasetError(BisailError):
    """A dataset store cannot be created, resumed or read (exists, another embodiment, unwritable)."""


class CheckpointError(BisailError):
    """A checkpoint is missing, corrupt, of another schema, or does not fit what it is loaded into."""


class MissingDependencyError(BisailError):
    """An optional dependency needed for this feature is not installed."""


class ObjectiveError(BisailError):
    """An adaptation Objective is malformed (unknown primitive or name, wrong type, NaN) or does not fit
    the scene it is evaluated in."""


class TaskError(BisailError):
    """An unknown task or variation, or a task scene that cannot be built or executed."""
