"""The psph test suite behind scripts/suite: one module per problem (sod, sedov, kh, blob), each
a Problem (problem.py) that lists its runs for a size and formulations and turns their
snapshots into PNGs and metrics.json; runner.py runs psph with mpirun and a progress bar;
report.py writes the index page.
"""
