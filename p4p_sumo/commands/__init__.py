"""Subcommands of ``p4p-sumo``; each module has ``register(subparsers)``."""
