"""Small utilities for the Python process itself (not the simulation): ``malloc_tuning``,
``file_lock``."""
