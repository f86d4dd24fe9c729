"""Synthetic WOMD scenarios: procedural lane-level maps and SUMO-driven traffic, as real records.

Why: the project needs scenarios it can ship (a fresh install runs with no download) and test
against at will, in exactly WOMD's ``Scenario`` schema so that every command treats them like
real data. Modules, one concept each:

- ``curves``: polylines sampled every 0.5 m, as WOMD samples lanes;
- ``map_parts``: what every map kind is made of (arms, movements, ``SynthMap``) and shared helpers;
- ``maps``: the intersection kinds, drawn lane by lane (``MAP_KINDS``, ``generate_map``);
- ``roundabout``, ``chain``, ``median_uturn``: the ``roundabout``, ``junction_chain`` and
  ``median_uturn`` kinds (several junctions);
- ``signals``: fixed-time signal programmes and SUMO link state <-> WOMD lane state;
- ``network``: the SUMO network of a map, built by the project's converter;
- ``traffic``: vehicles and cyclists from SUMO's traffic and junction models (libsumo);
- ``pedestrians``: kinematic walkers that take gaps in the simulated traffic;
- ``interaction``: the interacting pair (objects_of_interest) and the crossing-conflict measure;
- ``records``: a typed scenario encoded as a WOMD record;
- ``generate``: seed -> records, in parallel, deterministic.
"""

from p4p_sumo.synth.maps import DEFAULT_KINDS, MAP_KINDS

__all__ = ["DEFAULT_KINDS", "MAP_KINDS"]
