"""Dependencies shared by the routes: settings, a database session and the caller's identity."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends, Request
from sqlalchemy.orm import Session

from moorlab.settings import Settings

#: Upper bounds of the numeric query parameters: within every database's integer range and
#: far beyond any real page, seed index or abscissa, so no value reaches the database or numpy
#: as an overflow.
MAX_OFFSET = 1_000_000_000
MAX_SEED_INDEX = 1_000_000
MAX_ABSCISSA = 1e12


def get_settings(request: Request) -> Settings:
    return request.app.state.settings  # type: ignore[no-any-return]


def get_session(request: Request) -> Iterator[Session]:
    session: Session = request.app.state.session_factory()
    try:
        yield session
    finally:
        session.close()


def get_current_owner(settings: Annotated[Settings, Depends(get_settings)]) -> str:
    """The owner of what a request creates and may see.

    Until API tokens exist everyone is ``settings.default_owner``; a token dependency will replace
    this function without touching the routes.
    """
    return settings.default_owner


SettingsDep = Annotated[Settings, Depends(get_settings)]
SessionDep = Annotated[Session, Depends(get_session)]
CurrentOwner = Annotated[str, Depends(get_current_owner)]
