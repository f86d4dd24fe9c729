"""The closed loop: run options and records (``options``, ``records``), the step loop
(``closed_loop``), the way from a scenario id to written outputs (``runner``), and the bare
libsumo floor the loop is measured against (``replay_floor``)."""
