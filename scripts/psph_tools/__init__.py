"""Post-processing tools for psph: snapshot reading, exact solutions and profile statistics.

Modules: units (constants and unit systems), snapshot (load_snapshot), yt_loading (yt.load with
the file's units, either layout), param_file (psph parameter files), riemann (exact Riemann
solver, Sod tube), sedov (Sedov-Taylor blast), sod (Sod-tube accuracy measures), profiles
(binned percentiles, L1 norms, shock radius), conservation (conservation.txt), kernels (psph's
SPH kernels and their projections), sph_map (SPH slices and projections onto pixel maps), kh
(Kelvin-Helmholtz growth rate and mode amplitude), mixing (colour-mixing fraction), blob
(surviving cloud fraction of the blob test) and suite (the scripts/suite test runner).
Import with scripts/ on the import path; psph_tools.suite also needs the repository root there
(for the package ics, the IC generators), as scripts/suite sets PYTHONPATH.
"""
