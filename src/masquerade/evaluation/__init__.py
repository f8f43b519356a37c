"""Evaluation: behaviour metrics from event logs and the analysis of a real user study.

`statsmodels`, `pandas` and `matplotlib` are the `evaluation` extra; they are imported only by the
functions that need them, so `masquerade metrics` and `masquerade --help` run without them.
"""
