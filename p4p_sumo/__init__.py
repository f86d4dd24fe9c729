"""p4p-sumo: closed-loop co-simulation on SUMO for testing motion predictors for planning."""

__version__ = "0.1.0"
