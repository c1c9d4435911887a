"""Assembling one Pyomo model from the active plugins: the phases, the norm caps and
stay-outside rows plugins share, visit gaps, and the model statistics (the build context
itself is part of the contract, :mod:`uavdsl.contract.build`)."""
