"""charcoal.Params: every parameter of the charcoal pass, made from the library's own table.

The fields, their order, ranges, defaults and one-line docs come from ``charcoal::paramFields()`` and
``charcoal::paramChoices()`` (include/charcoal/params.h): the table the command line's flags, the presets
and the C API are made from, so the four cannot drift. A flag ``--u-scale`` is the field ``u_scale``.
"""

import dataclasses
import re
from typing import Optional, Tuple

from . import _charcoal

# Fields whose default depends on where the picture is drawn, so None says "not chosen": the light (the
# G-buffer file's charcoal.light, else the library's default), and the colours (black on the cream page; with
# grain="classic" the article's black on white; with medium="light" the white-chalk preset's chalk on toned
# paper), as the command line leaves them unset.
_CONTEXTUAL = {"light", "ink-color", "paper-color"}


def python_name(table_name: str) -> str:
    """'u-scale' -> 'u_scale'."""
    return table_name.replace("-", "_")


def table_name(field_name: str) -> str:
    """'u_scale' -> 'u-scale'."""
    return field_name.replace("_", "-")


def python_message(message: str) -> str:
    """The library's message with a flag's name ('--u-scale = 9 ...') as the field's ('u_scale = 9 ...')."""
    return re.sub(r"^--([a-z0-9-]+)", lambda m: python_name(m.group(1)), message)


_TABLE = _charcoal._param_table()


def _field(row):
    name = python_name(row["name"])
    if "values" in row:
        kind, doc = str, f"{row['description']}: one of {', '.join(row['values'])}"
    elif row.get("components", 1) == 3:
        kind = Optional[Tuple[float, float, float]]
        doc = f"{row['description']} (each in [{row['min']:g}, {row['max']:g}])"
    elif row["name"] == "seed":
        kind, doc = int, row["description"]
    else:
        kind, doc = float, f"{row['description']} [{row['min']:g}, {row['max']:g}]"
    default = None if row["name"] in _CONTEXTUAL else row["default"]
    return (name, kind, dataclasses.field(default=default, metadata={"doc": doc, "row": row}))


def _given(self) -> dict:
    """The fields that are not None, keyed by the table's names: what the library resolves."""
    out = {}
    for f in dataclasses.fields(self):
        value = getattr(self, f.name)
        if value is not None:
            out[table_name(f.name)] = tuple(value) if isinstance(value, (list, tuple)) else value
    return out


def _post_init(self):
    try:
        _charcoal._resolve(_given(self), "")
    except _charcoal.UsageError as e:
        raise _charcoal.UsageError(python_message(str(e))) from None


def _from_preset(cls, name_or_file: str) -> "Params":
    """The parameters of a built-in preset (charcoal.presets()) or a preset file (docs/presets.md).

    Fields the preset does not set keep their defaults (light and the colours: None)."""
    values, keys, _description = _charcoal._preset(name_or_file)
    chosen = {}
    for key, value in values.items():
        if key in _CONTEXTUAL and key not in keys:
            continue
        chosen[python_name(key)] = value
    return cls(**chosen)


def _resolved(self) -> dict:
    """Every parameter as the pass will get it, None resolved as the library resolves it (a G-buffer
    without its own light takes the default light), keyed by field name."""
    return {python_name(k): v for k, v in _charcoal._resolve(_given(self), "").items()}


Params = dataclasses.make_dataclass(
    "Params",
    [_field(row) for row in _TABLE],
    namespace={
        "__post_init__": _post_init,
        "from_preset": classmethod(_from_preset),
        "resolved": _resolved,
        "given": _given,
    },
    frozen=True,
)
Params.__module__ = "charcoal"
Params.__doc__ = "\n".join(
    [
        "Every parameter of the charcoal pass, with the article's values as defaults.",
        "",
        "Made from the library's table (include/charcoal/params.h), as the command line's flags are: the",
        "flag --u-scale is the field u_scale. Values are checked when a Params is made, with the library's",
        "messages (charcoal.UsageError). light, ink_color and paper_color default to None: the G-buffer",
        "file's light, and black ink on the cream page (the article's black on white with grain='classic',",
        "white chalk's colours with medium='light').",
        "",
        "Fields:",
    ]
    + [
        f"    {python_name(r['name'])} = {'None' if r['name'] in _CONTEXTUAL else repr(r['default'])}: "
        f"{_field(r)[2].metadata['doc']}"
        for r in _TABLE
    ]
)


def presets():
    """The built-in presets' names, for Params.from_preset."""
    return list(_charcoal._preset_names())


def parameters():
    """The table Params is made from, a dict per field: name (the field's), flag (the command line's),
    description, default, and min, max and step (a change that must visibly change the picture) for
    numbers, values for choices."""
    rows = []
    for row in _TABLE:
        out = dict(row)
        out["flag"] = "--" + row["name"]
        out["name"] = python_name(row["name"])
        if row["name"] in _CONTEXTUAL:
            out["default"] = None
        rows.append(out)
    return rows
