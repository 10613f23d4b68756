"""The worlds the domains ship, found by name: `teachable.domains.<domain>/worlds/<name>.toml`.

Each domain package is found with `teachable.domains.available()` and its folder through the
import system, without importing the package or its `domain` module (which reads the action
models and the lexicon): finding a world reads no domain."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from teachable.domains import available
from teachable.errors import WorldFileError
from teachable.world.worldfile.wording import suggest

DEFAULT_WORLD = "office"


def shipped_worlds() -> dict[str, list[Path]]:
    """Shipped world files by name, each name with the files of that name in every domain,
    in the order of the domains' names."""
    found: dict[str, list[Path]] = {}
    for domain in available():
        folder = _package_folder(f"teachable.domains.{domain}")
        if folder is None:
            continue
        for path in sorted((folder / "worlds").glob("*.toml")):
            found.setdefault(path.stem, []).append(path)
    return found


def find_world(name_or_path: str) -> Path:
    """The world file for a path to an existing file, or for the name of a shipped world."""
    path = Path(name_or_path)
    if path.is_file():
        return path
    shipped = shipped_worlds()
    matches = shipped.get(name_or_path, [])
    if len(matches) == 1:
        return matches[0]
    if matches:
        where = ", ".join(str(m) for m in matches)
        raise WorldFileError(
            name_or_path, "", f"several domains ship a world of that name ({where}); give a path"
        )
    names = ", ".join(sorted(shipped)) or "none"
    if path.is_dir():
        problem = "is a directory, not a world file"
    elif path.suffix == ".toml" or len(path.parts) > 1:
        problem = "no such file"
    else:
        problem = "no world file or shipped world of that name" + suggest(name_or_path, shipped)
    raise WorldFileError(name_or_path, "", f"{problem}; shipped worlds: {names}")


def _package_folder(package: str) -> Path | None:
    """The folder of a package, from its import spec: the package itself is not imported."""
    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(next(iter(spec.submodule_search_locations))).resolve()
