"""The SUMO side of a run: what the loop reads from a converted network (``network_inputs``),
the lane graph every component queries (``lane_graph``), and the libsumo world that moves the
agents and reads their states back (``world``)."""
