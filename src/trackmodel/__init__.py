"""trackmodel: the 7-DOF half-vehicle ride model of a tracked vehicle (Elhami et al.).

Modules, named after what they hold:

- :mod:`trackmodel.params`  - validated parameter sets and their loaders
- :mod:`trackmodel.model`   - the equations of motion and state-space matrices
- :mod:`trackmodel.inputs`  - road inputs: step, initial condition, Belgian-block hill, terrain
- :mod:`trackmodel.solver`  - the exact, batched time response
- :mod:`trackmodel.metrics` - peaks, settling time, critical speed
- :mod:`trackmodel.cli`     - the ``trackmodel`` command line

Sign convention: displacements, accelerations and hull forces up positive, pitch nose-up positive,
station positions ``L`` forward positive; SI units throughout.
"""
from .params import VehicleParams, load_params, reference_params, ParameterError
from .model import state_space, static_equilibrium, modal_analysis, OUTPUT_NAMES, STATE_NAMES, INPUT_NAMES
from .inputs import (RoadProfile, StationInputs, hill, step_input, initial_state,
                     reference_terrain, terrain_from_csv, InputError)
from .solver import simulate, Response, SolverError

__version__ = "0.1.0"

__all__ = [
    "VehicleParams", "load_params", "reference_params", "ParameterError",
    "state_space", "static_equilibrium", "modal_analysis",
    "OUTPUT_NAMES", "STATE_NAMES", "INPUT_NAMES",
    "RoadProfile", "StationInputs", "hill", "step_input", "initial_state",
    "reference_terrain", "terrain_from_csv", "InputError",
    "simulate", "Response", "SolverError",
]
