"""Pictures of a solution: the matplotlib figure (:mod:`.figure`, also the helpers plugins draw
their layers with) and the interactive HTML page (:mod:`.html`)."""
