"""The example missions, shipped inside the wheel as ``uavdsl.missions`` (``uavdsl examples``)."""
