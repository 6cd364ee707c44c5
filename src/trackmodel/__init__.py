"""trackmodel: the 7-DOF half-vehicle ride model of a tracked vehicle (Elhami et al.).

Modules, named after what they hold:

The model

- :mod:`trackmodel.params`    - validated parameter sets and their loaders
- :mod:`trackmodel.model`     - the equations of motion and state-space matrices
- :mod:`trackmodel.constants` - named constants defined once (gravity, the article's limits)

Inputs

- :mod:`trackmodel.inputs`    - road inputs: step, initial condition, Belgian-block hill, terrain
- :mod:`trackmodel.roughness` - ISO 8608 random road profiles, PSD estimates

The solver

- :mod:`trackmodel.timeresp`  - the one response type of both models (:class:`Response`: named
  outputs, exact extrema, the contact model's switches), what every model builds on
- :mod:`trackmodel.solver`    - :func:`simulate`, the one entry point of both models, and the
  linear model's exact, batched time response (any state-space system:
  :func:`trackmodel.solver.simulate_ss`)
- :mod:`trackmodel._kernel`   - the solver's time loop, compiled with numba (its only
  implementation; tested against solve_ivp, lsim and closed forms)
- :mod:`trackmodel._contact_kernel` - the contact model's time loop compiled with numba (its
  only implementation; tested against an event-located solve_ivp)
- :mod:`trackmodel._numba` - the kernels' two numba decorators (one on-disk cache rule)
- :mod:`trackmodel.sweep`, :mod:`trackmodel.parallel` - speed sweeps of either model in bounded
  memory (:func:`trackmodel.sweep.sweep`), run in process or on a dask cluster

Metrics and the study pipeline

- :mod:`trackmodel.metrics`   - peaks, settling time, critical speed
- :mod:`trackmodel.pipeline`  - one study case in, response and metrics out
- :mod:`trackmodel.reporting` - comparison words computed from numbers
- :mod:`trackmodel.cli`       - the ``trackmodel`` command line
- :mod:`trackmodel.search`    - the one speed search (critical, validity and ride-limited
  speeds): a sweep, then false position to one tolerance; the censored result
- :mod:`trackmodel._tools`    - private helpers shared by the modules: the field validator of the
  one-line bad-input messages, the first crossing of sampled values, piecewise-linear
  evaluation, atomic file writes

Beyond the article

- :mod:`trackmodel.validity`    - wheel lift-off and bump-stop contact, and from which speed
- :mod:`trackmodel.contact`     - the model with unilateral track contact and bump stops
- :mod:`trackmodel.comfort`     - ISO 2631-1 weightings, VDV, absorbed power, NRMM limits
- :mod:`trackmodel.frequency`   - modes, transmissibility, spectral ride metrics
- :mod:`trackmodel.design`      - critical-speed and ride-limited-speed maps over k and D
- :mod:`trackmodel.priors`      - the documented distributions of the unpublished parameters
- :mod:`trackmodel.propagation` - the uncertainty study's settings, models and chunked evaluation
- :mod:`trackmodel.uncertainty` - Monte Carlo and Sobol indices of the headline numbers

The article's own studies: the subpackage :mod:`trackmodel.article`

- :mod:`trackmodel.article.tables`, :mod:`trackmodel.article.printed` - its tables as printed
  and its printed equations built literally (both re-exported by :mod:`trackmodel.article`)
- :mod:`trackmodel.article.errata` - the errata page's sections, summary and effect wording
- :mod:`trackmodel.article.amcp` - an independent AMCP-706-356-style model (Table 3)
- :mod:`trackmodel.article.identify`, :mod:`trackmodel.article.identify_checks`,
  :mod:`trackmodel.article.identify_intervals` - the unpublished parameters fitted to Table 1,
  their sensitivity and plausibility, their intervals
- :mod:`trackmodel.article.identify_report` - the identification page's sentences and tables
- :mod:`trackmodel.article.settling_study` - settling-time definitions against Table 1
- :mod:`trackmodel.article.numerics` - Tables 1 and 3 rerun with the article's probable numerics

The general modules never import :mod:`trackmodel.article`.

Sign convention: displacements, accelerations and hull forces up positive, pitch nose-up positive,
station positions ``L`` forward positive; SI units throughout.
"""
from .params import VehicleParams, load_params, reference_params, ParameterError
from .model import state_space, static_equilibrium, modal_analysis, OUTPUT_NAMES, STATE_NAMES, INPUT_NAMES
from .inputs import (RoadProfile, StationInputs, hill, step_input, initial_state,
                     reference_terrain, terrain_from_csv, InputError)
from .solver import simulate
from .timeresp import Response, SolverError
from ._tools import TrackmodelError

__version__ = "0.1.0"

__all__ = [
    "VehicleParams", "load_params", "reference_params", "ParameterError",
    "state_space", "static_equilibrium", "modal_analysis",
    "OUTPUT_NAMES", "STATE_NAMES", "INPUT_NAMES",
    "RoadProfile", "StationInputs", "hill", "step_input", "initial_state",
    "reference_terrain", "terrain_from_csv", "InputError",
    "simulate", "Response", "SolverError", "TrackmodelError",
]

