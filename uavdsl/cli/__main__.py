"""``python -m uavdsl.cli``: the console script without an installed ``uavdsl`` on PATH."""

from uavdsl.cli import main

main()
