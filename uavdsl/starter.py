"""What the wheel brings to a new user: ``uavdsl init`` and ``uavdsl examples``.

The schemas and the example missions ship inside the package (``uavdsl.schemas``,
``uavdsl.missions``). A mission written outside the repository points its yaml-language-server
modeline at the installed schema file, so the editor checks it with no repository around.
"""

from __future__ import annotations

import re
from importlib import resources
from pathlib import Path

from uavdsl.results.files import check_new_file, write_text_atomic

MODELINE = re.compile(r"^# yaml-language-server: \$schema=.*$", re.MULTILINE)
NAME = re.compile(r"^[A-Za-z0-9_.\-]{1,64}$")


class StarterError(ValueError):
    """A name or target that cannot be used (exit 2)."""


def schema_reference() -> str:
    """Where an editor finds the mission schema: the installed file, else its ``$id``."""
    from uavdsl.schema import SCHEMA_BASE

    installed = resources.files("uavdsl.schemas") / "mission.schema.json"
    path = Path(str(installed))
    return path.resolve().as_uri() if path.is_file() else f"{SCHEMA_BASE}/mission.schema.json"


def examples() -> dict[str, str]:
    """Shipped example missions: name → text."""
    folder = resources.files("uavdsl.missions")
    return {
        entry.name.removesuffix(".yaml"): entry.read_text(encoding="utf-8")
        for entry in sorted(folder.iterdir(), key=lambda e: e.name)
        if entry.name.endswith(".yaml")
    }


def summary(text: str) -> str:
    """An example's one-line description (its ``description:``)."""
    found = re.search(r"^description:\s*(.+)$", text, re.MULTILINE)
    return found.group(1).strip() if found else ""


def with_modeline(text: str) -> str:
    """The mission text with its modeline pointing at the installed schema."""
    line = f"# yaml-language-server: $schema={schema_reference()}"
    return MODELINE.sub(line, text, count=1) if MODELINE.search(text) else f"{line}\n{text}"


def copy_example(name: str, folder: Path, force: bool) -> Path:
    """Copy a shipped example into ``folder`` (never over a file without ``force``)."""
    shipped = examples()
    if name not in shipped:
        raise StarterError(f"no example {name!r}; `uavdsl examples` lists them")
    target = folder / f"{name}.yaml"
    check_new_file(target, force)
    folder.mkdir(parents=True, exist_ok=True)
    write_text_atomic(target, with_modeline(shipped[name]))
    return target


def init_text(name: str) -> str:
    """The commented starter mission ``name``."""
    import jinja2

    from uavdsl.version import __version__

    template = resources.files("uavdsl.templates") / "init.yaml.j2"
    env = jinja2.Environment(autoescape=False, keep_trailing_newline=True)
    return env.from_string(template.read_text(encoding="utf-8")).render(
        name=name, schema=schema_reference(), version=__version__
    )


def write_init(name: str, folder: Path, force: bool) -> Path:
    """Write ``NAME.yaml`` in ``folder``."""
    if not NAME.fullmatch(name):
        raise StarterError(
            f"mission name {name!r}: use 1-64 letters, digits, '_', '.' or '-' (it names the file "
            "and the output folder)"
        )
    target = folder / f"{name}.yaml"
    check_new_file(target, force)
    write_text_atomic(target, init_text(name))
    return target
