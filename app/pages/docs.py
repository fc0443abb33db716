"""The interactive API documentation at /docs: Swagger UI from the package's own vendored copy.

No CDN: the script, stylesheet and favicon are ``app/static/vendor/swagger-ui/`` (swagger-ui-dist,
pinned in package.json, copied by tools/vendor_js.py), so /docs works offline and on air-gapped
sites. ReDoc is not served (one documentation viewer, one vendored bundle of 1.7 MB); the spec
itself is /openapi.json.
"""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import HTMLResponse

VENDOR_URL = "/static/vendor/swagger-ui"
SWAGGER_JS = f"{VENDOR_URL}/swagger-ui-bundle.js"
SWAGGER_CSS = f"{VENDOR_URL}/swagger-ui.css"
SWAGGER_FAVICON = f"{VENDOR_URL}/favicon-32x32.png"

router = APIRouter(include_in_schema=False)


@router.get("/docs", response_class=HTMLResponse)
def swagger_ui(request: Request) -> HTMLResponse:
    """Swagger UI on the service's own spec; no request leaves the service."""
    app = request.app
    return get_swagger_ui_html(
        openapi_url=app.openapi_url or "/openapi.json",
        title=f"{app.title} API",
        swagger_js_url=SWAGGER_JS,
        swagger_css_url=SWAGGER_CSS,
        swagger_favicon_url=SWAGGER_FAVICON,
        # the spec validator badge would send the spec to an outside service
        swagger_ui_parameters={"validatorUrl": None},
    )
