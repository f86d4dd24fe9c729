"""Agent policies by command-line name."""

from __future__ import annotations

from p4p_sumo.errors import InputError
from p4p_sumo.agents.base import AgentInput, AgentPolicy, AgentPolicyContext, AgentTargets
from p4p_sumo.agents.log_replay import LogReplayPolicy
from p4p_sumo.agents.reactive import ReactivePolicy
from p4p_sumo.agents.sumo_native import SumoNativePolicy

AGENT_POLICIES: dict[str, type[AgentPolicy]] = {
    LogReplayPolicy.name: LogReplayPolicy,
    SumoNativePolicy.name: SumoNativePolicy,
    ReactivePolicy.name: ReactivePolicy,
}


def load_agent_policy(name: str, **options) -> AgentPolicy:
    """A policy by name; ``options`` (``diverse``, ``relation_threshold``, ``relation_weights``)
    go to the policies that take them (the reactive one)."""
    if name not in AGENT_POLICIES:
        raise InputError(f"--agents {name}: unknown agent policy (known: {', '.join(sorted(AGENT_POLICIES))})")
    cls = AGENT_POLICIES[name]
    if cls is ReactivePolicy:
        return cls(**options)
    if options:
        flag = "--" + next(iter(options)).replace("_", "-")
        raise InputError(f"{flag} applies to --agents reactive, not --agents {name}")
    return cls()


__all__ = ["AGENT_POLICIES", "AgentInput", "AgentPolicy", "AgentPolicyContext", "AgentTargets", "load_agent_policy"]
