"""The ``moorlab`` command: the composition root, which may import every layer.

``main`` (:mod:`moorlab.cli.main`) parses the command line and dispatches: ``serve``, ``worker``
and ``demo`` (:mod:`moorlab.cli.serve`: the service's processes), ``run`` and ``check`` (in
process), ``submit`` (:mod:`moorlab.cli.client`: a running service over HTTP), ``validate``
(:mod:`moorlab.validate`); :mod:`moorlab.cli.format` and :mod:`moorlab.cli.headlines` print the
results.
"""

from moorlab.cli.main import build_parser, database_url, main

__all__ = ["build_parser", "database_url", "main"]
