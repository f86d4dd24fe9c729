"""Agent policies by command-line name."""

from __future__ import annotations

from converters.errors import InputError
from p4p_sumo.agents.base import AgentPolicy, AgentPolicyContext, AgentTargets
from p4p_sumo.agents.log_replay import LogReplayPolicy
from p4p_sumo.agents.sumo_native import SumoNativePolicy

AGENT_POLICIES: dict[str, type[AgentPolicy]] = {
    LogReplayPolicy.name: LogReplayPolicy,
    SumoNativePolicy.name: SumoNativePolicy,
}
DEFAULT_AGENT_POLICY = "log"


def load_agent_policy(name: str) -> AgentPolicy:
    if name not in AGENT_POLICIES:
        raise InputError(f"--agents {name}: unknown agent policy (known: {', '.join(sorted(AGENT_POLICIES))})")
    return AGENT_POLICIES[name]()


__all__ = ["AGENT_POLICIES", "AgentPolicy", "AgentPolicyContext", "AgentTargets", "load_agent_policy"]
