"""Post-processing tools for psph: snapshot reading, exact solutions and profile statistics.

Modules: units (constants and unit systems), snapshot (load_snapshot), riemann (exact Riemann
solver, Sod tube), sedov (Sedov-Taylor blast), profiles (binned percentiles, L1 norms, shock
radius). Import with scripts/ on sys.path.
"""
