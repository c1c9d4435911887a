"""The ``Mission`` pydantic model of one registry: the core sections plus one optional section
per registered plugin (what a mission validates against, and what ``uavdsl schema`` prints).

Built once per registry and kept while the registry lives (a weak cache: the many short-lived
registries of tests and notebooks do not pile up)."""

from __future__ import annotations

from typing import Any, Optional
from weakref import WeakKeyDictionary

from pydantic import Field, create_model

from uavdsl.contract.plugin import CORE, PluginError
from uavdsl.contract.registry import Registry
from uavdsl.mission.model import CoreMission

_MODELS: WeakKeyDictionary[Registry, type[CoreMission]] = WeakKeyDictionary()


def mission_model(registry: Registry) -> type[CoreMission]:
    """The ``Mission`` model: the core sections plus one optional section per plugin."""
    model = _MODELS.get(registry)
    if model is None:
        model = _MODELS[registry] = _build(registry)
    return model


def _build(registry: Registry) -> type[CoreMission]:
    fields: dict[str, Any] = {}
    for plugin in registry:
        if plugin.name == CORE or plugin.Config is None:
            continue
        if plugin.name in CoreMission.model_fields:
            raise PluginError(f"plugin {plugin.name!r} would shadow the core section of that name")
        fields[plugin.name] = (
            Optional[plugin.Config],  # noqa: UP045 - create_model needs a runtime type
            _section_field(plugin),
        )
    model: type[CoreMission] = create_model(  # type: ignore[call-overload]
        "Mission", __base__=CoreMission, __doc__=CoreMission.__doc__, **fields
    )
    return model


def _section_field(plugin: Any) -> Any:
    doc = (plugin.summary or (plugin.Config.__doc__ or "")).strip()
    return Field(default=None, description=f"Plugin `{plugin.name}`: {doc}")
