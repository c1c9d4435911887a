"""uavdsl's built-in feature plugins (installed as ``uavdsl_plugins``).

Each subpackage is one plugin, registered in ``pyproject.toml`` under the entry-point group
``uavdsl.plugins`` exactly as a third-party plugin would be.
"""
