"""The one YAML reader and data-file resolver of drake-susp.

:func:`read_yaml` is a safe reader for untrusted data files: libyaml's
``CSafeLoader`` (about 10x faster than the pure-Python loader; falls back to
``SafeLoader`` where PyYAML lacks libyaml) behind these guards, each failing
with one :class:`SuspensionDataError` naming the file:

* the file must be at most :data:`MAX_BYTES` (5 MB) and UTF-8 text (a
  gzip, UTF-16 or binary file is named as such);
* anchors and aliases are refused (no alias bombs; our files never need
  them), and so is nesting deeper than :data:`MAX_DEPTH`;
* a key given twice in one mapping is refused, naming both lines.

:func:`resolve_data_file` maps a shipped name (``data/suspensions`` or
``data/vehicles``) or a path to a file; :func:`read_with_extends` follows the
one inheritance key, ``extends`` (``base``, the key of older vehicle files,
is accepted as an alias).
"""

import os
import re
import stat
from importlib import resources
from pathlib import Path

import yaml

from drake_susp.core.errors import SuspensionDataError

__all__ = ["MAX_BYTES", "MAX_DEPTH", "DATA_KINDS", "INHERIT_KEY", "INHERIT_ALIASES",
           "read_yaml", "parse_yaml_text", "resolve_data_file", "shipped_names",
           "read_with_extends"]

#: Largest data file accepted [bytes].
MAX_BYTES = 5 * 1024 * 1024
#: Deepest nesting of mappings and lists accepted.
MAX_DEPTH = 32
#: Data kinds -> folder of the shipped files under drake_susp/data.
DATA_KINDS = ("suspensions", "vehicles", "rear_axle")
#: The inheritance key, and its accepted aliases.
INHERIT_KEY = "extends"
INHERIT_ALIASES = ("base",)
#: Longest chain of files extending each other.
MAX_EXTENDS = 8

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_Loader):
    """Safe loader that refuses duplicate keys."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            if isinstance(key_node, yaml.ScalarNode):
                key = self.construct_object(key_node)
                try:
                    first = seen.setdefault(key, key_node)
                except TypeError:
                    continue
                if first is not key_node:
                    raise _Duplicate(key, first.start_mark.line + 1,
                                     key_node.start_mark.line + 1)
        return super().construct_mapping(node, deep=deep)


class _Duplicate(Exception):
    def __init__(self, key, first, second):
        super().__init__(key, first, second)
        self.key, self.first, self.second = key, first, second


def _decode(data, source):
    """UTF-8 text of ``data`` (bytes), or a SuspensionDataError saying what
    the file is instead."""
    if data[:2] == b"\x1f\x8b":
        raise SuspensionDataError(source, "file", "is gzip-compressed; expected a YAML "
                                  "text file (UTF-8)")
    if data[:2] in (b"\xff\xfe", b"\xfe\xff") or data[:4] in (b"\xff\xfe\x00\x00",
                                                              b"\x00\x00\xfe\xff"):
        raise SuspensionDataError(source, "file", "is UTF-16/UTF-32 text; save it as UTF-8")
    if data[:3] == b"\xef\xbb\xbf":
        data = data[3:]
    if b"\x00" in data:
        raise SuspensionDataError(source, "file", "is a binary file (contains NUL bytes); "
                                  "expected a YAML text file (UTF-8)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise SuspensionDataError(source, f"line {line}", f"not UTF-8 text (byte "
                                  f"0x{data[exc.start]:02x} at offset {exc.start})") from None


def _yaml_error(exc, source):
    mark = getattr(exc, "problem_mark", None)
    where = f"line {mark.line + 1}" if mark is not None else "document"
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    return SuspensionDataError(source, where, f"malformed YAML: {problem}")


def _check_events(text, source, max_depth):
    """One pass over the parse events (libyaml's parser keeps its own stack,
    so any depth is safe here): refuse anchors, aliases and deep nesting
    before anything is composed."""
    loader = _Loader(text)
    try:
        depth = 0
        while loader.check_event():
            event = loader.get_event()
            line = event.start_mark.line + 1 if event.start_mark is not None else "?"
            if isinstance(event, yaml.AliasEvent):
                raise SuspensionDataError(source, f"line {line}", "YAML aliases (*name) "
                                          "are not accepted in data files; write the value out")
            if getattr(event, "anchor", None) is not None:
                raise SuspensionDataError(source, f"line {line}", "YAML anchors (&name) "
                                          "are not accepted in data files")
            if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
                if depth > max_depth:
                    raise SuspensionDataError(source, f"line {line}", f"nested deeper than "
                                              f"{max_depth} levels")
            elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1
    except yaml.YAMLError as exc:
        raise _yaml_error(exc, source) from None
    finally:
        loader.dispose()


class _Fallback(Exception):
    """The fast path met something it leaves to the full route."""


_TAG = "tag:yaml.org,2002:"
_RESOLVERS = yaml.resolver.Resolver.yaml_implicit_resolvers
_BOOLS = yaml.constructor.SafeConstructor.bool_values
_DEFAULT_TAGS = (None, "!", _TAG + "map", _TAG + "seq")


#: Plain scalars SafeLoader reads as booleans or null, and their values; the
#: only implicit resolutions of a scalar starting with an ASCII letter.
_WORDS = {**{w: b for word, b in _BOOLS.items()
             for w in (word, word.capitalize(), word.upper())},
          "null": None, "Null": None, "NULL": None}
_NUMBER_START = frozenset("0123456789+-.")
#: Subsets of SafeLoader's float and int patterns (no '_', ':', base
#: prefixes or .inf/.nan), read with float() and int(); the rest goes to
#: _plain.
_DECIMAL_FLOAT = re.compile(r"[-+]?[0-9]+\.[0-9]*(?:[eE][-+][0-9]+)?\Z").match
_DECIMAL_INT = re.compile(r"[-+]?(?:0|[1-9][0-9]*)\Z").match


#: Implicit tags whose SafeLoader constructors the fast path may call.
_SCALAR_TAGS = frozenset(_TAG + t for t in ("float", "int", "bool", "null", "timestamp"))


def _plain(value, constructor):
    """Value of a plain scalar as SafeLoader resolves and constructs it (its
    implicit-resolver table and constructors); other tags (merge, value, ...)
    are left to the full route."""
    for tag, regexp in _RESOLVERS.get(value[:1], ()):
        if regexp.match(value):
            if tag not in _SCALAR_TAGS:
                raise _Fallback
            return constructor.yaml_constructors[tag](constructor, yaml.ScalarNode(tag, value))
    return value


_NO_KEY = object()


def _fast_parse(text, max_depth):
    """One pass over libyaml's events, building the document directly: the
    common case of a clean data file.  Raises _Fallback on anything else
    (anchors, aliases, tags, merge keys, complex or duplicate keys, deep
    nesting, malformed YAML, several documents), which the full route then
    handles with its exact messages."""
    loader = _Loader(text)
    get_event = loader.get_event
    scalar, mapping, sequence = yaml.ScalarEvent, yaml.MappingStartEvent, yaml.SequenceStartEvent
    ends = (yaml.MappingEndEvent, yaml.SequenceEndEvent)
    skip = (yaml.StreamStartEvent, yaml.DocumentEndEvent)
    no_key, number_start, words, resolvers = _NO_KEY, _NUMBER_START, _WORDS, _RESOLVERS
    decimal_float, decimal_int = _DECIMAL_FLOAT, _DECIMAL_INT
    try:
        stack = []          # [container, pending key or no_key]
        root = None
        documents = 0
        while True:
            event = get_event()
            kind = type(event)
            if kind is scalar:
                if event.anchor is not None:
                    raise _Fallback
                value = event.value
                if event.tag is None and event.implicit[0]:
                    first = value[:1]
                    if first in number_start:
                        if decimal_float(value):
                            value = float(value)
                        elif decimal_int(value):
                            value = int(value)
                        else:
                            value = _plain(value, loader)
                    elif first.isalpha() and first.isascii():
                        value = words.get(value, value)
                    elif first in resolvers:
                        value = _plain(value, loader)
                elif event.tag is not None and event.tag != "!":
                    raise _Fallback
            elif kind is mapping or kind is sequence:
                if event.anchor is not None or event.tag not in _DEFAULT_TAGS \
                        or len(stack) >= max_depth:
                    raise _Fallback
                stack.append([{} if kind is mapping else [], no_key])
                continue
            elif kind in ends:
                value = stack.pop()[0]
            elif kind in skip:
                continue
            elif kind is yaml.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise _Fallback
                continue
            elif kind is yaml.StreamEndEvent:
                return root
            else:
                raise _Fallback
            if not stack:
                root = value
                continue
            top = stack[-1]
            container = top[0]
            if type(container) is list:
                container.append(value)
            elif top[1] is no_key:
                if kind is not scalar or value == "<<" or value in container:
                    raise _Fallback
                top[1] = value
            else:
                container[top[1]] = value
                top[1] = no_key
    except _Fallback:
        raise
    except Exception:
        raise _Fallback from None
    finally:
        loader.dispose()


def parse_yaml_text(text, source, max_depth=MAX_DEPTH):
    """Parse YAML ``text`` with the guards of :func:`read_yaml`; ``source``
    names it in messages.  Returns the document (None if empty)."""
    try:
        return _fast_parse(text, max_depth)
    except _Fallback:
        pass
    _check_events(text, source, max_depth)
    loader = _StrictLoader(text)
    try:
        return loader.get_single_data()
    except _Duplicate as dup:
        raise SuspensionDataError(source, str(dup.key), f"given twice (lines {dup.first} "
                                  f"and {dup.second}); remove one") from None
    except yaml.YAMLError as exc:
        raise _yaml_error(exc, source) from None
    finally:
        loader.dispose()


def read_yaml(path, max_bytes=MAX_BYTES, max_depth=MAX_DEPTH):
    """Read the data file ``path``: a mapping at top level, or one
    SuspensionDataError naming the file (and the line where known)."""
    path = Path(path)
    try:
        regular = stat.S_ISREG(os.stat(path).st_mode)
    except OSError:
        regular = True      # missing or unreadable: open() below names the reason
    if not regular:
        raise SuspensionDataError(path, "file", "not a regular file (a directory, device or "
                                  "pipe); give a YAML data file")
    try:
        with open(path, "rb") as f:
            data = f.read(max_bytes + 1)
    except OSError as exc:
        raise SuspensionDataError(path, "file", f"cannot read: {exc.strerror}") from None
    if len(data) > max_bytes:
        raise SuspensionDataError(path, "file", f"larger than {max_bytes // (1024 * 1024)} MB; "
                                  "data files are small text files")
    raw = parse_yaml_text(_decode(data, path), path, max_depth)
    if not isinstance(raw, dict):
        raise SuspensionDataError(path, "document", "expected a mapping at top level")
    return raw


def _data_root(kind):
    if kind not in DATA_KINDS:
        raise ValueError(f"unknown data kind {kind!r}")
    return resources.files("drake_susp") / "data" / kind


def shipped_names(kind, hidden_suffix=None):
    """Names of the shipped files of ``kind`` ('suspensions' or 'vehicles'),
    without '.yaml'; names ending in ``hidden_suffix`` are left out."""
    names = (p.name[:-5] for p in _data_root(kind).iterdir() if p.name.endswith(".yaml"))
    return sorted(n for n in names if not (hidden_suffix and n.endswith(hidden_suffix)))


def resolve_data_file(name_or_path, kind, relative_to=None, listed=None):
    """Path of a data file: ``name_or_path`` is a path (anything ending in
    .yaml/.yml or an existing file), or a shipped name of ``kind``.  With
    ``relative_to`` (a file), a path is first looked for beside it.
    ``listed``: the shipped names quoted in the message (default all)."""
    text = str(name_or_path)
    path = Path(text)
    if relative_to is not None and not path.is_absolute():
        for candidate in (Path(relative_to).parent / text,
                          Path(relative_to).parent / f"{text}.yaml"):
            if candidate.is_file():
                return candidate
    if path.suffix in (".yaml", ".yml") or path.exists():
        if not path.exists():
            raise SuspensionDataError(path, "file", "no such file")
        return path
    candidate = _data_root(kind) / f"{text}.yaml"
    if text and "/" not in text and candidate.is_file():
        return Path(str(candidate))
    names = listed if listed is not None else shipped_names(kind)
    raise SuspensionDataError(text, "model", "not a file and not a shipped model; "
                              f"shipped: {', '.join(names)}")


def inherit_target(raw, path):
    """The value of the inheritance key of ``raw`` (None if absent), and
    the key used; a null value counts as absent.  Both ``extends`` and an
    alias is an error."""
    keys = [k for k in (INHERIT_KEY,) + INHERIT_ALIASES if raw.get(k) is not None]
    if not keys:
        return None, None
    if len(keys) > 1:
        raise SuspensionDataError(path, keys[1], f"give '{INHERIT_KEY}' only (the alias "
                                  f"'{keys[1]}' means the same)")
    target = raw[keys[0]]
    if not isinstance(target, str) or not target:
        from drake_susp.core.schema import describe_value
        raise SuspensionDataError(path, keys[0], "expected the name or file of the base "
                                  f"model, got {describe_value(target)}")
    return target, keys[0]


def read_with_extends(path, kind):
    """Read ``path`` and the chain of files it extends.  Returns a list of
    (path, raw mapping), the root base first and ``path`` last.  A base is
    looked for beside the file that names it, then among the shipped
    files of ``kind``; cycles and chains longer than MAX_EXTENDS are
    refused."""
    chain = []
    path = Path(path)
    while True:
        raw = read_yaml(path)
        chain.append((path, raw))
        target, used = inherit_target(raw, path)
        if target is None:
            return chain[::-1]
        try:
            base = Path(resolve_data_file(target, kind, relative_to=path))
        except SuspensionDataError as exc:
            raise SuspensionDataError(path, used, f"base {target!r}: {exc.reason}") from None
        # paths are resolved only here, for files that extend another
        if base.resolve() in {p.resolve() for p, _ in chain}:
            raise SuspensionDataError(path, INHERIT_KEY, f"{base.name} extends itself (a cycle)")
        if len(chain) >= MAX_EXTENDS:
            raise SuspensionDataError(path, INHERIT_KEY, f"more than {MAX_EXTENDS} files "
                                      "extend each other")
        path = base
