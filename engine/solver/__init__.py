"""Time-domain solver: problem description, force assembly, batched RK4, results, decay.

``simulate(problem, settings, progress=..., cancel=...) -> TimeDomainResult``; see
:mod:`engine.solver.simulate` for the equations and :mod:`engine.solver.problem` for the inputs.
The coupled 6-DOF model (Cummins' equation with radiation memory):
``simulate_coupled(CoupledProblem, CoupledSettings) -> CoupledResult``
(:mod:`engine.solver.coupled`), its connections as force elements
(:mod:`engine.solver.elements`, :func:`engine.solver.lf_elements.elements_from_problem`).
"""

from engine.solver.coupled import CoupledProblem, CoupledResult, CoupledSettings, simulate_coupled
from engine.solver.decay import DecayRun, run_decay
from engine.solver.elements import ChannelSpec, ElementBase, ForceElement, VesselState
from engine.solver.integrate import SimulationCancelled, rk4
from engine.solver.problem import (
    CurrentModel,
    ExternalForce,
    FlowLoadModel,
    GustModel,
    LinearSpring,
    LineDampingModel,
    MooringModel,
    SimulationSettings,
    TimeDomainProblem,
    WaveModel,
    WindModel,
    YawRateStrips,
)
from engine.solver.result import Channel, TimeDomainResult
from engine.solver.setup import leite_flow_model
from engine.solver.simulate import line_damping_for, simulate

__all__ = [
    "Channel",
    "ChannelSpec",
    "CoupledProblem",
    "CoupledResult",
    "CoupledSettings",
    "ElementBase",
    "ForceElement",
    "VesselState",
    "simulate_coupled",
    "CurrentModel",
    "DecayRun",
    "ExternalForce",
    "FlowLoadModel",
    "GustModel",
    "LineDampingModel",
    "LinearSpring",
    "MooringModel",
    "SimulationCancelled",
    "SimulationSettings",
    "TimeDomainProblem",
    "TimeDomainResult",
    "WaveModel",
    "WindModel",
    "YawRateStrips",
    "leite_flow_model",
    "line_damping_for",
    "rk4",
    "run_decay",
    "simulate",
]
