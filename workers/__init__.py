"""The worker processes: claim a job from the store, run it in a child process, store the outcome.

``workers.runner`` is the worker loop (``python -m workers`` / ``moorlab worker``) and
``workers.child`` the job child process that runs the analysis. Jobs, results and the queue
protocol live in :mod:`store`. This package imports ``store``, ``moorlab`` and (in the child)
the engine through the analyses, never the web layer.
"""
