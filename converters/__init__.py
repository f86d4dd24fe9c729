"""WOMD reading and WOMD -> SUMO conversion. Installed as ``p4p_sumo.converters`` (the folder
stays at the top of the repository, but the wheel claims no generic top-level name).

- ``tfrecord``: TFRecord framing (CRCs, gzip, resynchronisation); ``womd_reader``: Scenario
  protos -> ``p4p_sumo.scenario.Scenario``; ``scenario_index`` / ``dataset``: finding a
  scenario id among files;
- ``lane_graph``, ``sumo_network``, ``routes``, ``fidelity``, ``convert``: the conversion
  (docs/converter.md).
"""
