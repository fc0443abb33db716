"""``python -m moorlab.cli``: the ``moorlab`` command."""

from moorlab.cli.main import main

raise SystemExit(main())
