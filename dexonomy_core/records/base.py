"""The machinery every record shares: validated arrays, JSON round-trip, equality, JSON schema.

A record is a frozen dataclass whose fields are declared with :func:`array`, :func:`record`,
:func:`records` or plain JSON types (``str``, ``int``, ``float``, ``bool``, ``None``, and
``dict`` / ``tuple`` of those). Array fields are converted to ``numpy`` arrays of the declared
dtype, checked against the declared shape (``-1`` matches any length, a string names a length
that must agree between fields, e.g. ``"n"``) and made read-only, so a record never changes after
it is built.

``to_dict()`` gives plain JSON types (arrays become nested lists, ``float('nan')`` stays a float;
``json.dumps(..., allow_nan=True)`` is the JSON the project writes), ``from_dict()`` rebuilds an
equal record, and ``json_schema()`` describes ``to_dict()``'s output for schema'd sinks (MCAP).
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar, TypeVar, get_type_hints

import numpy as np

from dexonomy_core.errors import DexonomyError

R = TypeVar("R", bound="Record")

_ARRAY = "dexonomy_array"
_RECORD = "dexonomy_record"
_RECORDS = "dexonomy_records"


class RecordError(DexonomyError):
    """A record was built from values of the wrong shape, dtype or type."""


def array(
    dtype: Any, shape: tuple[int | str, ...], *, default: Any = dataclasses.MISSING, doc: str = ""
) -> Any:
    """Declare a numpy array field.

    Args:
        dtype: numpy dtype the value is converted to (``np.float64``, ``np.int64``, ``np.bool_``).
        shape: expected shape; ``-1`` is any length, a string is a named length that must agree
            across the record's fields (``("n", 7)``).
        default: a default value (converted like any other value); none by default.
        doc: one line with units and frame, shown in the JSON schema.
    """
    meta = {_ARRAY: (np.dtype(dtype), tuple(shape)), "doc": doc}
    if default is dataclasses.MISSING:
        return dataclasses.field(metadata=meta)
    return dataclasses.field(default_factory=lambda: np.asarray(default, dtype=dtype), metadata=meta)


def record(cls: type[Record], *, optional: bool = False, doc: str = "") -> Any:
    """Declare a field holding one nested record (``None`` allowed when ``optional``)."""
    meta = {_RECORD: (cls, optional), "doc": doc}
    if optional:
        return dataclasses.field(default=None, metadata=meta)
    return dataclasses.field(metadata=meta)


def records(cls: type[Record], *, doc: str = "") -> Any:
    """Declare a field holding a tuple of nested records (empty by default)."""
    return dataclasses.field(default=(), metadata={_RECORDS: cls, "doc": doc})


def _freeze(value: np.ndarray) -> np.ndarray:
    value = np.array(value, copy=True)
    value.setflags(write=False)
    return value


def _to_json(value: Any) -> Any:
    if isinstance(value, Record):
        return value.to_dict()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Mapping):
        return {str(k): _to_json(v) for k, v in value.items()}
    if isinstance(value, (tuple, list)):
        return [_to_json(v) for v in value]
    return value


def _from_json_tuple(value: Any) -> Any:
    """Lists (JSON's only sequence) back to tuples, recursively."""
    if isinstance(value, list):
        return tuple(_from_json_tuple(v) for v in value)
    if isinstance(value, dict):
        return {k: _from_json_tuple(v) for k, v in value.items()}
    return value


def _values_equal(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a_arr, b_arr = np.asarray(a), np.asarray(b)
        return (
            a_arr.shape == b_arr.shape
            and a_arr.dtype == b_arr.dtype
            and bool(np.array_equal(a_arr, b_arr, equal_nan=a_arr.dtype.kind == "f"))
        )
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    if isinstance(a, Mapping) and isinstance(b, Mapping):
        return a.keys() == b.keys() and all(_values_equal(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return len(a) == len(b) and all(_values_equal(x, y) for x, y in zip(a, b, strict=True))
    return bool(a == b)


@dataclasses.dataclass(frozen=True, eq=False)
class Record:
    """Base of every record: validation on construction, JSON round-trip, value equality.

    Subclasses are ``@dataclasses.dataclass(frozen=True, eq=False)`` and declare arrays with
    :func:`array`. Equality compares arrays by value (NaN equals NaN), dtype and shape.
    """

    schema_name: ClassVar[str] = ""
    """Name of the record's schema in sinks (``dexonomy.GraspTemplate``); the class name by default."""

    def __post_init__(self) -> None:
        named: dict[str, tuple[int, str]] = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if _ARRAY in f.metadata:
                dtype, shape = f.metadata[_ARRAY]
                try:
                    arr = np.asarray(value, dtype=dtype)
                except (TypeError, ValueError) as exc:
                    raise RecordError(
                        f"{type(self).__name__}.{f.name} cannot be read as {dtype} ({exc})",
                        f"pass an array of shape {shape}",
                    ) from None
                if arr.ndim != len(shape):
                    raise RecordError(
                        f"{type(self).__name__}.{f.name} has shape {arr.shape}, expected {shape}",
                        "reshape the array",
                    )
                for axis, (got, want) in enumerate(zip(arr.shape, shape, strict=True)):
                    if isinstance(want, str):
                        seen = named.setdefault(want, (got, f.name))
                        if seen[0] != got:
                            raise RecordError(
                                f"{type(self).__name__}.{f.name} axis {axis} has length {got} but "
                                f"{seen[1]} gives {want} = {seen[0]}",
                                "make the arrays agree in length",
                            )
                    elif want != -1 and got != want:
                        raise RecordError(
                            f"{type(self).__name__}.{f.name} has shape {arr.shape}, expected {shape}",
                            "reshape the array",
                        )
                object.__setattr__(self, f.name, _freeze(arr))
            elif _RECORDS in f.metadata:
                cls = f.metadata[_RECORDS]
                items = tuple(cls.from_dict(v) if isinstance(v, Mapping) else v for v in value)
                for item in items:
                    if not isinstance(item, cls):
                        raise RecordError(
                            f"{type(self).__name__}.{f.name} holds a {type(item).__name__}",
                            f"pass {cls.__name__} records",
                        )
                object.__setattr__(self, f.name, items)
            elif _RECORD in f.metadata:
                cls, optional = f.metadata[_RECORD]
                if isinstance(value, Mapping):
                    value = cls.from_dict(value)
                    object.__setattr__(self, f.name, value)
                if value is None and not optional:
                    raise RecordError(f"{type(self).__name__}.{f.name} is required", f"pass a {cls.__name__}")
                if value is not None and not isinstance(value, cls):
                    raise RecordError(
                        f"{type(self).__name__}.{f.name} is a {type(value).__name__}",
                        f"pass a {cls.__name__}",
                    )
            elif isinstance(value, list):
                object.__setattr__(self, f.name, _from_json_tuple(value))
            elif isinstance(value, Mapping) and not isinstance(value, dict):
                object.__setattr__(self, f.name, dict(value))

    # ------------------------------------------------------------------ serialisation

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON types (dict / list / str / int / float / bool / None), field by field."""
        return {f.name: _to_json(getattr(self, f.name)) for f in dataclasses.fields(self)}

    def to_json(self, **kwargs: Any) -> str:
        """``json.dumps(self.to_dict())``; NaN is written as ``NaN`` (Python's JSON dialect)."""
        return json.dumps(self.to_dict(), **kwargs)

    @classmethod
    def from_dict(cls: type[R], data: Mapping[str, Any]) -> R:
        """Rebuild a record from :meth:`to_dict` output; unknown keys are an error."""
        if not isinstance(data, Mapping):
            raise RecordError(f"{cls.__name__} expects a mapping, got {type(data).__name__}", "pass a dict")
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise RecordError(
                f"{cls.__name__} has no field(s) {', '.join(unknown)}",
                f"valid fields: {', '.join(sorted(names))}",
            )
        kwargs: dict[str, Any] = {}
        for f in dataclasses.fields(cls):
            if f.name not in data:
                continue
            value = data[f.name]
            if _ARRAY in f.metadata:
                dtype = f.metadata[_ARRAY][0]
                shape = f.metadata[_ARRAY][1]
                arr = np.asarray(value, dtype=dtype)
                if arr.size == 0 and arr.ndim != len(shape):  # an empty list loses its trailing axes
                    arr = arr.reshape(tuple(0 if isinstance(s, str) or s == -1 else s for s in shape))
                kwargs[f.name] = arr
            elif _RECORDS in f.metadata:
                kwargs[f.name] = tuple(f.metadata[_RECORDS].from_dict(v) for v in value)
            elif _RECORD in f.metadata:
                kwargs[f.name] = None if value is None else f.metadata[_RECORD][0].from_dict(value)
            else:
                kwargs[f.name] = _from_json_tuple(value)
        try:
            return cls(**kwargs)
        except TypeError as exc:
            raise RecordError(f"{cls.__name__} cannot be built: {exc}", "pass every required field") from None

    @classmethod
    def from_json(cls: type[R], text: str | bytes) -> R:
        return cls.from_dict(json.loads(text))

    def replace(self: R, **changes: Any) -> R:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    # ------------------------------------------------------------------ equality

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return all(
            _values_equal(getattr(self, f.name), getattr(other, f.name)) for f in dataclasses.fields(self)
        )

    __hash__ = None  # type: ignore[assignment]

    # ------------------------------------------------------------------ schema

    @classmethod
    def record_schema_name(cls) -> str:
        return cls.schema_name or f"dexonomy.{cls.__name__}"

    @classmethod
    def json_schema(cls) -> dict[str, Any]:
        """JSON Schema (draft 2020-12) of :meth:`to_dict`'s output."""
        schema = _object_schema(cls)
        schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
        schema["title"] = cls.record_schema_name()
        return schema


# ---------------------------------------------------------------------- JSON schema helpers

_PLAIN: dict[Any, dict[str, Any]] = {
    str: {"type": "string"},
    int: {"type": "integer"},
    float: {"type": ["number", "null"]},
    bool: {"type": "boolean"},
}


def _array_schema(dtype: np.dtype, shape: Sequence[int | str]) -> dict[str, Any]:
    leaf: dict[str, Any]
    if dtype.kind == "b":
        leaf = {"type": "boolean"}
    elif dtype.kind in "iu":
        leaf = {"type": "integer"}
    else:
        leaf = {"type": ["number", "null"]}  # NaN / inf are written as null by strict-JSON sinks
    for n in reversed(shape):
        node: dict[str, Any] = {"type": "array", "items": leaf}
        if isinstance(n, int) and n >= 0:
            node["minItems"] = node["maxItems"] = n
        leaf = node
    return leaf


def _hint_schema(hint: Any) -> dict[str, Any]:
    import types
    import typing

    if hint in _PLAIN:
        return dict(_PLAIN[hint])
    if hint is type(None):
        return {"type": "null"}
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        return {"anyOf": [_hint_schema(a) for a in args]}
    if origin in (tuple, list, Sequence):
        items = args[0] if args else Any
        return {"type": "array", "items": _hint_schema(items)}
    if origin in (dict, Mapping):
        value = args[1] if len(args) == 2 else Any
        return {"type": "object", "additionalProperties": _hint_schema(value)}
    if isinstance(hint, type) and issubclass(hint, Record):
        return _object_schema(hint)
    return {}


def _object_schema(cls: type[Record]) -> dict[str, Any]:
    hints = get_type_hints(cls)
    props: dict[str, Any] = {}
    required = []
    for f in dataclasses.fields(cls):
        if _ARRAY in f.metadata:
            prop = _array_schema(*f.metadata[_ARRAY])
        elif _RECORDS in f.metadata:
            prop = {"type": "array", "items": _object_schema(f.metadata[_RECORDS])}
        elif _RECORD in f.metadata:
            sub, optional = f.metadata[_RECORD]
            prop = _object_schema(sub)
            if optional:
                prop = {"anyOf": [prop, {"type": "null"}]}
        else:
            prop = _hint_schema(hints.get(f.name, Any))
        if f.metadata.get("doc"):
            prop["description"] = f.metadata["doc"]
        props[f.name] = prop
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            required.append(f.name)
    return {"type": "object", "properties": props, "required": required, "additionalProperties": False}


def field_docs(cls: type) -> dict[str, str]:
    """Field name -> its documentation, read from the ``Attributes:`` section of the class
    docstring (one paragraph each, RST markup reduced to plain backticks), so that tables of
    record fields (the dataset's columns, docs/dataset.md) are derived, not restated."""
    out: dict[str, str] = {}
    for base in reversed(cls.__mro__):  # a base class documents the fields it declares
        out.update(_own_field_docs(vars(base).get("__doc__")))
    return out


def _own_field_docs(doc: str | None) -> dict[str, str]:
    import inspect
    import re

    lines = inspect.cleandoc(doc or "").splitlines()
    out: dict[str, str] = {}
    try:
        start = next(i for i, line in enumerate(lines) if line.strip() == "Attributes:")
    except StopIteration:
        return out
    indent: int | None = None
    current: str | None = None
    for line in lines[start + 1 :]:
        if not line.strip():
            current = None
            continue
        depth = len(line) - len(line.lstrip())
        if indent is None:
            indent = depth
        if depth < indent:
            break
        entry = re.match(r"(\w+): (.*)", line.strip()) if depth == indent else None
        if entry:
            current = entry.group(1)
            out[current] = entry.group(2)
        elif current is not None:
            out[current] += " " + line.strip()
    role = re.compile(r":\w+:`~?([^`]+)`")
    return {k: role.sub(r"`\1`", v).replace("``", "`") for k, v in out.items()}
