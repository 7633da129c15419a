"""Reading and writing the package's files safely: one bounded reader, one output check, one writer.

Every text, JSON or YAML file bisail reads (robot descriptions, objective files, checkpoint configs,
lexicons) goes through ``read_text`` / ``read_data``: its size is bounded before it is read, it must
be UTF-8, its nesting is bounded by a linear scan before any recursive parser sees it (a
100,000-deep file is a one-line error, not a ``RecursionError``), YAML aliases cannot expand it past
a node budget, and only then is it parsed; the caller validates the schema. The URDF and MJCF files
a robot description names go through ``read_xml`` (the same bounds, no entity declarations), and
the meshes they name through ``check_size`` / ``read_bytes``, before MuJoCo sees any of them.

Every file bisail writes goes through ``write_atomic`` (a temporary file in the same folder, renamed
over the target, removed on failure), after ``check_output`` has checked the path before any long
work. ``write_json`` writes strict JSON: a non-finite number becomes ``null``, never a bare ``NaN``.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal

from bisail.core.errors import BisailError, ConfigError

MAX_TEXT_BYTES = 1 << 20  # 1 MiB: a robot description, an objective or a checkpoint config is a few kB
MAX_MODEL_BYTES = 16 << 20  # a URDF or MJCF file: the largest built-in one is 22 kB
MAX_MESH_BYTES = 64 << 20  # a mesh (STL, OBJ, ...): the largest built-in one is 2.2 MB
MAX_XML_DEPTH = 128  # element nesting of a URDF or MJCF file (a body per link); MuJoCo's parser recurses
CACHE_BYTES = 64 << 20  # a benchmark's per-unit results, read back on resume
MAX_DEPTH = 32  # nesting levels; the deepest built-in file has 5
MAX_YAML_NODES = 1_000_000  # scalars and collections after expanding aliases ("billion laughs")
TMP_MARK = ".tmp-"  # in the name of every temporary file ``write_atomic`` makes

# A start tag: its name and attributes, quoted values may hold '>' (each alternative starts differently: linear).
_XML_START_TAG = re.compile(r"""<[^"'>]*(?:(?:"[^"]*"|'[^']*')[^"'>]*)*>""")
_JSON_TOKENS = re.compile(r'"(?:[^"\\]|\\.)*"?|[\[\]{}]')
# YAML flow brackets outside quoted scalars and comments (a coarse bound before the event scan).
_YAML_TOKENS = re.compile(r"\"(?:[^\"\\]|\\.)*\"?|'(?:[^']|'')*'?|#[^\n]*|[\[\]{}]")


def read_text(
    path: str | Path, what: str = "file", max_bytes: int = MAX_TEXT_BYTES, error: type[BisailError] = ConfigError
) -> str:
    """The UTF-8 text of ``path``, at most ``max_bytes``; one-line ``error`` naming ``what`` otherwise."""
    data = read_bytes(path, what, max_bytes, error)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{path}: {what} is not UTF-8 text (byte 0x{data[exc.start]:02x} at offset {exc.start})") from None


def read_bytes(
    path: str | Path, what: str = "file", max_bytes: int = MAX_TEXT_BYTES, error: type[BisailError] = ConfigError
) -> bytes:
    """The bytes of ``path``, at most ``max_bytes`` (never more is read); one-line ``error`` otherwise."""
    path = Path(path)
    try:
        with path.open("rb") as handle:
            data = handle.read(max_bytes + 1)
    except FileNotFoundError:
        raise error(f"{path}: {what} not found") from None
    except IsADirectoryError:
        raise error(f"{path}: is a folder, expected a {what}") from None
    except OSError as exc:
        raise error(f"{path}: cannot read the {what} ({exc.strerror or exc})") from None
    if len(data) > max_bytes:
        raise error(f"{path}: {what} larger than the {_size(max_bytes)} accepted")
    return data


def check_size(
    path: str | Path, what: str = "file", max_bytes: int = MAX_MESH_BYTES, error: type[BisailError] = ConfigError
) -> Path:
    """Check, without reading it, that ``path`` is a file of at most ``max_bytes`` (for a file another
    library reads by name, such as a mesh MuJoCo loads). Returns the path."""
    path = Path(path)
    try:
        size = path.stat().st_size
    except FileNotFoundError:
        raise error(f"{path}: {what} not found") from None
    except OSError as exc:
        raise error(f"{path}: cannot read the {what} ({exc.strerror or exc})") from None
    if not path.is_file():
        raise error(f"{path}: is not a file, expected a {what}")
    if size > max_bytes:
        raise error(f"{path}: {what} larger than the {_size(max_bytes)} accepted ({size:,} bytes)")
    return path


def xml_depth(text: str) -> int:
    """Deepest element nesting of XML ``text`` (a linear scan of its tags, no recursion): comments,
    CDATA, processing instructions and declarations do not count, nor ``>`` inside quoted attributes.
    An unterminated construct ends the scan (the parser then reports it)."""
    depth = best = 0
    i = text.find("<")
    while i >= 0:
        if text.startswith("</", i):
            depth -= 1
            end = text.find(">", i)
        elif text.startswith("<!--", i):
            end = text.find("-->", i + 4) + 2
        elif text.startswith("<![CDATA[", i):
            end = text.find("]]>", i + 9) + 2
        elif text.startswith("<?", i):
            end = text.find("?>", i + 2) + 1
        elif text.startswith("<!", i):
            end = text.find(">", i)
        else:
            match = _XML_START_TAG.match(text, i)
            if match is None:
                break
            end = match.end() - 1
            if text[end - 1] != "/":  # not self-closing
                depth += 1
                best = max(best, depth)
        if end < 2:  # find() found no end
            break
        i = text.find("<", end + 1)
    return best


def read_xml(
    path: str | Path,
    what: str = "model file",
    max_bytes: int | None = None,
    max_depth: int | None = None,
    error: type[BisailError] = ConfigError,
) -> Any:
    """The root ``xml.etree.ElementTree.Element`` of a URDF or MJCF file, read through every bound
    (size, UTF-8, nesting by a linear scan, no entity declarations) before the parser sees it."""
    import xml.etree.ElementTree as ET

    max_bytes = MAX_MODEL_BYTES if max_bytes is None else max_bytes
    max_depth = MAX_XML_DEPTH if max_depth is None else max_depth
    text = read_text(path, what, max_bytes, error)
    if "<!ENTITY" in text:  # entity expansion ("billion laughs"); no robot model declares entities
        raise error(f"{path}: {what} declares XML entities, which are not accepted")
    if xml_depth(text) > max_depth:
        raise error(f"{path}: {what} nested deeper than {max_depth} elements")
    try:
        return ET.fromstring(text)
    except ET.ParseError as exc:
        raise error(f"{path}: not valid XML ({exc})") from None


def json_depth(text: str) -> int:
    """Deepest ``[``/``{`` nesting of JSON ``text`` outside strings (linear, no recursion)."""
    depth = best = 0
    for token in _JSON_TOKENS.finditer(text):
        ch = token.group()
        if ch in "[{":
            depth += 1
            best = max(best, depth)
        elif ch in "]}":
            depth -= 1
    return best


def _refuse_constant(name: str) -> Any:
    raise ValueError(f"{name} is not a number")


def loads_json(
    text: str,
    source: str,
    max_depth: int = MAX_DEPTH,
    error: type[BisailError] = ConfigError,
    allow_nan: bool = False,
) -> Any:
    """Parse JSON ``text`` (named ``source`` in errors) after bounding its depth; NaN and Infinity are
    refused unless ``allow_nan``."""
    if json_depth(text) > max_depth:
        raise error(f"{source}: nested deeper than {max_depth} levels")
    try:
        return json.loads(text, parse_constant=None if allow_nan else _refuse_constant)
    except json.JSONDecodeError as exc:
        raise error(f"{source}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
    except ValueError as exc:  # a refused constant
        raise error(f"{source}: not valid JSON ({exc})") from None


def loads_yaml(
    text: str,
    source: str,
    max_depth: int = MAX_DEPTH,
    error: type[BisailError] = ConfigError,
    max_nodes: int = MAX_YAML_NODES,
) -> Any:
    """Parse YAML ``text`` safely after bounding its nesting (flow brackets and block indentation)
    and its size once aliases are expanded, both without recursion."""
    import yaml

    depth = best = 0
    for token in _YAML_TOKENS.finditer(text):  # PyYAML's scanner is quadratic in flow depth: bound it first
        ch = token.group()
        if ch in "[{":
            depth += 1
            best = max(best, depth)
            if best > max_depth:
                raise error(f"{source}: nested deeper than {max_depth} levels")
        elif ch in "]}":
            depth = max(depth - 1, 0)
    try:
        _check_yaml_events(yaml.parse(text, Loader=yaml.SafeLoader), source, max_depth, max_nodes, error)
        return yaml.load(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as exc:
        raise error(f"{source}: not valid YAML ({str(exc).splitlines()[0]})") from None
    except RecursionError:  # belt and braces: the event scan above bounds the composer's recursion
        raise error(f"{source}: nested deeper than {max_depth} levels") from None


def _check_yaml_events(events: Any, source: str, max_depth: int, max_nodes: int, error: type[BisailError]) -> None:
    import yaml

    sizes: dict[str, int] = {}  # anchor -> expanded node count
    open_: list[tuple[str | None, int]] = []
    nodes = 0
    for event in events:  # PyYAML's parser is a state machine: no recursion here
        if isinstance(event, yaml.CollectionStartEvent):
            open_.append((event.anchor, nodes))
            nodes += 1
            if len(open_) > max_depth:
                raise error(f"{source}: nested deeper than {max_depth} levels")
        elif isinstance(event, yaml.CollectionEndEvent):
            anchor, start = open_.pop()
            if anchor is not None:
                sizes[anchor] = nodes - start
        elif isinstance(event, yaml.ScalarEvent):
            nodes += 1
            if event.anchor is not None:
                sizes[event.anchor] = 1
        elif isinstance(event, yaml.AliasEvent):
            nodes += sizes.get(event.anchor, 1)
        if nodes > max_nodes:
            raise error(f"{source}: more than {max_nodes:,} values once its aliases are expanded")


def read_data(
    path: str | Path,
    what: str = "file",
    fmt: Literal["json", "yaml", "auto"] = "auto",
    max_bytes: int = MAX_TEXT_BYTES,
    max_depth: int = MAX_DEPTH,
    error: type[BisailError] = ConfigError,
    allow_nan: bool = False,
) -> Any:
    """Read a JSON or YAML file (``auto``: JSON for ``.json``, else YAML) through every bound above
    (``allow_nan``: JSON NaN and Infinity are read, for files older writers made)."""
    path = Path(path)
    text = read_text(path, what, max_bytes, error)
    if fmt == "json" or (fmt == "auto" and path.suffix.lower() == ".json"):
        return loads_json(text, str(path), max_depth, error, allow_nan)
    return loads_yaml(text, str(path), max_depth, error)


def _size(n: int) -> str:
    return f"{n / (1 << 20):g} MiB" if n >= 1 << 20 else f"{n / 1024:g} KiB" if n >= 1024 else f"{n} bytes"


# -- writing -----------------------------------------------------------------------------------------


def check_output(path: str | Path, option: str = "--out", kind: Literal["file", "folder"] = "file") -> Path:
    """Check, before any long work, that ``path`` can be written as a ``kind``: not a folder where a
    file is expected (or the reverse), no parent that is a file, and a writable folder to create it
    in. Returns the path; raises a one-line ``ConfigError`` naming ``option`` otherwise."""
    trailing_sep = str(path).endswith(("/", os.sep))
    path = Path(path).expanduser()
    if kind == "file" and (path.is_dir() or trailing_sep):
        raise ConfigError(f"{option} {path}: is a folder, expected a file path")
    if kind == "folder" and path.exists() and not path.is_dir():
        raise ConfigError(f"{option} {path}: is a file, expected a folder")
    ancestor = path.parent if kind == "file" or not path.exists() else path
    while not ancestor.exists():
        if ancestor.is_symlink():
            raise ConfigError(f"{option} {path}: {ancestor} is a broken link")
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise ConfigError(f"{option} {path}: {ancestor} is a file, not a folder")
    if not _writable(ancestor) or (kind == "file" and path.exists() and not os.access(path, os.W_OK)):
        raise ConfigError(f"{option} {path}: {ancestor} is not writable")
    return path


def _writable(folder: Path) -> bool:
    """Whether a file can be created in ``folder`` (tried: permission bits do not bind root, and a
    read-only filesystem shows only on a write)."""
    try:
        fd, name = tempfile.mkstemp(prefix=TMP_MARK + "probe-", dir=folder)
    except OSError:
        return False
    os.close(fd)
    os.unlink(name)
    return True


def write_atomic(path: str | Path, content: str | bytes | Callable[[Path], Any], option: str = "output") -> Path:
    """Write ``content`` (text, bytes, or a function writing to the path it is given) to a temporary
    file beside ``path`` with the same suffix, then rename it over ``path``; on any failure the
    temporary file is removed and ``path`` is untouched. Returns ``path``."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(prefix=f".{path.stem}{TMP_MARK}", suffix=path.suffix, dir=path.parent)
    except OSError as exc:
        raise ConfigError(f"{option} {path}: cannot write here ({exc.strerror or exc})") from None
    tmp = Path(name)
    try:
        if callable(content):
            os.close(fd)
            content(tmp)
        else:
            with os.fdopen(fd, "wb") as handle:
                handle.write(content.encode() if isinstance(content, str) else content)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except OSError as exc:
        _remove(tmp)
        raise ConfigError(f"{option} {path}: cannot write it ({exc.strerror or exc})") from None
    except BaseException:
        _remove(tmp)
        raise
    return path


def remove_temporaries(folder: str | Path) -> list[Path]:
    """Remove the temporary files ``write_atomic`` left in ``folder`` when its process was killed
    mid-write (a kill cannot be caught); only for a folder that one process writes, such as a training
    run's. Returns what was removed."""
    folder = Path(folder)
    stale = [p for p in folder.glob(f"*{TMP_MARK}*") if p.is_file()] if folder.is_dir() else []
    for tmp in stale:
        _remove(tmp)
    return stale


def _remove(tmp: Path) -> None:
    with contextlib.suppress(OSError):
        tmp.unlink()


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def finite_or_null(data: Any) -> Any:
    """``data`` with every non-finite float replaced by ``None`` (strict JSON has no NaN)."""
    if isinstance(data, float):
        return data if math.isfinite(data) else None
    if isinstance(data, dict):
        return {k: finite_or_null(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [finite_or_null(v) for v in data]
    if hasattr(data, "item") and hasattr(data, "dtype") and getattr(data, "ndim", 1) == 0:  # a numpy scalar
        return finite_or_null(data.item())
    return data


def write_json(path: str | Path, data: Any, option: str = "--json", indent: int | None = 2) -> Path:
    """Write ``data`` as strict JSON (non-finite numbers as ``null``), atomically."""
    text = json.dumps(finite_or_null(data), indent=indent, allow_nan=False)
    return write_atomic(path, text, option)
