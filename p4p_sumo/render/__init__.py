"""Pictures and videos of closed-loop runs (``p4p-sumo render``, docs/render.md).

Modules, in the order data flows through them:

- ``recording``: ``RunRecording``, what is drawn: a run made live or read back from ``run --out``;
- ``live``: making the runs (one per predictor, same scenario and seed);
- ``map_layer``: the static map, and the signal markers coloured per step;
- ``scene``: one panel (agents, ego, plan, conflicts, labels), updated in place per step;
- ``frames``: the figure (panels side by side, legend) and its pixel frames;
- ``video``: PNG, GIF and MP4 files;
- ``output``: ``render_to_file``, recordings to a file in one call;
- ``style``: every colour and size.
"""
