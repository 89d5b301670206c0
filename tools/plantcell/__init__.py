"""PLANTCELL Python tools: tissue builder, parameter files, shape metrics, plots.

Pure Python + numpy; nothing to compile. Put ``tools/`` on ``PYTHONPATH`` (``build/env.sh``
does) and ``import plantcell``.
"""
