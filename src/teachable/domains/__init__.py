"""Domains: one package per robot, each with its world files, primitive tasks (action models
and dynamics) and words. The core finds a domain by name and imports none of them.

A domain package `teachable.domains.<name>` has a module `domain` that defines `DOMAIN`."""

from __future__ import annotations

import functools
import importlib
import pkgutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from teachable import kept
from teachable.errors import DomainError, ModelError
from teachable.language.lexicon import Lexicon, load_lexicon
from teachable.reasoning.models import ActionModel, model_from_data
from teachable.world.entities import World
from teachable.world.simulator import Simulator


@dataclass(frozen=True)
class Domain:
    name: str
    folder: Path
    models: tuple[ActionModel, ...]
    lexicon: Lexicon
    make_simulator: Callable[[World], Simulator]

    @property
    def primitives(self) -> frozenset[str]:
        return frozenset(m.name for m in self.models)


def load_models(path: Path) -> tuple[ActionModel, ...]:
    try:
        data = kept.toml(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:  # ValueError: tomllib's TOMLDecodeError, or not UTF-8
        raise ModelError(f"{path}: cannot read the action models: {e}") from e
    try:
        return tuple(model_from_data(name, table) for name, table in data.items())
    except ModelError as e:
        raise ModelError(f"{path}: {e}") from e


def make_domain(name: str, folder: Path, make_simulator: Callable[[World], Simulator]) -> Domain:
    """A domain from the models.toml and lexicon.toml in its folder."""
    return Domain(
        name=name,
        folder=folder,
        models=load_models(folder / "models.toml"),
        lexicon=load_lexicon(folder / "lexicon.toml"),
        make_simulator=make_simulator,
    )


def available() -> list[str]:
    """The names of the shipped domains (the folder is listed once: domains do not come and
    go while the agent runs)."""
    return list(_available())


@functools.cache
def _available() -> tuple[str, ...]:
    return tuple(sorted(m.name for m in pkgutil.iter_modules(__path__) if m.ispkg))


def load_domain(name: str) -> Domain:
    if name not in available():
        raise DomainError(f"there is no domain '{name}'; the domains are: {', '.join(available())}")
    module = importlib.import_module(f"teachable.domains.{name}.domain")
    domain = getattr(module, "DOMAIN", None)
    if not isinstance(domain, Domain):
        raise DomainError(f"teachable.domains.{name}.domain does not define DOMAIN")
    return domain
