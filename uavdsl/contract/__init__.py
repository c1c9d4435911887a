"""The plugin contract: what a plugin is (:mod:`.plugin`), what its hooks see (the build's
:mod:`.build` and the verification's :mod:`.replay` contexts), how plugins are found
(:mod:`.registry`) and what they resolve to for one mission (:mod:`.resolved`).

Above the data it exchanges (:mod:`uavdsl.mission`, :mod:`uavdsl.results`), below everything
that runs plugins; no Pyomo. The stable facade for plugin authors is :mod:`uavdsl.plugin`.
"""
