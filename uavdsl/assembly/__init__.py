"""Assembling one Pyomo model from the active plugins: the shared build context (envelopes,
reach boxes, slots), the phases, and the model statistics."""
