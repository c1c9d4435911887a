"""The plugin contract and the registry: what a plugin is and how it is found.

At the bottom of the import graph: no Pyomo, no mission loading. The stable facade for plugin
authors is :mod:`uavdsl.plugin`.
"""
