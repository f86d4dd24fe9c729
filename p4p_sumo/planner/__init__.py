"""The P4P planner (``p4p_planner``) and its constants (``config``); the paths and speed profiles it
drives are ``p4p_sumo.kinematics``."""
