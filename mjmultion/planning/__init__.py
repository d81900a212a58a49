"""Local navigation policy: SemExp's fast-marching planner from a long-term goal to a discrete action."""

from mjmultion.planning.fmm import FMMPlanner, PlannerConfig, PlanResult, disk, march

__all__ = ["FMMPlanner", "PlannerConfig", "PlanResult", "disk", "march"]
