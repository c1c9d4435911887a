"""The JSON schemas, shipped inside the wheel as ``uavdsl.schemas`` (editor modelines)."""
