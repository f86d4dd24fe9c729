"""The P4P planner (``p4p_planner``), its constants (``config``), path construction and speed profiles."""
