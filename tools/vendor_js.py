"""Copy the pinned browser libraries from node_modules into app/static/vendor/.

The pages have no build step: the charting library (uPlot) and the API documentation's Swagger UI
(swagger-ui-dist: its bundle, stylesheet and favicon only, so that /docs needs no CDN) are pinned
in package.json, installed with ``npm ci`` and copied here by this script; the copies are
committed, so neither CI nor a deployment runs npm. ``app/static/vendor/MANIFEST.json`` records
each file's version and SHA-256.

    npm ci && python tools/vendor_js.py          # refresh the vendored copies
    python tools/vendor_js.py --check            # the copies match the manifest and package.json
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VENDOR = ROOT / "app" / "static" / "vendor"
MANIFEST = VENDOR / "MANIFEST.json"

# package -> (source files under node_modules/<package>, destination folder under vendor/)
FILES: dict[str, tuple[tuple[str, ...], str]] = {
    "uplot": (("dist/uPlot.iife.min.js", "dist/uPlot.min.css", "LICENSE"), "uplot"),
    "swagger-ui-dist": (
        (
            "swagger-ui-bundle.js",
            "swagger-ui.css",
            "favicon-32x32.png",
            "LICENSE",
            "NOTICE",
            "swagger-ui-bundle.js.LICENSE.txt",
        ),
        "swagger-ui",
    ),
}


def pinned_versions() -> dict[str, str]:
    deps = json.loads((ROOT / "package.json").read_text(encoding="utf-8"))["dependencies"]
    for name, spec in deps.items():
        if not re.fullmatch(r"\d+\.\d+\.\d+", spec):
            raise SystemExit(f"package.json: pin {name} to an exact version, not {spec!r}")
    return dict(deps)


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def vendor() -> dict[str, dict[str, str]]:
    """Copy the files and write the manifest; returns the manifest."""
    manifest: dict[str, dict[str, str]] = {}
    for package, version in pinned_versions().items():
        src_dir = ROOT / "node_modules" / package
        installed = json.loads((src_dir / "package.json").read_text(encoding="utf-8"))["version"]
        if installed != version:
            raise SystemExit(f"node_modules has {package} {installed}, package.json pins {version}")
        files, dest = FILES[package]
        for rel in files:
            target = VENDOR / dest / Path(rel).name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src_dir / rel, target)
            manifest[target.relative_to(VENDOR).as_posix()] = {
                "package": package,
                "version": version,
                "sha256": sha256(target),
            }
    MANIFEST.write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    return manifest


def check() -> list[str]:
    """Problems with the vendored files (empty when they match the manifest and the pins)."""
    problems = []
    pins = pinned_versions()
    manifest = json.loads(MANIFEST.read_text(encoding="utf-8")) if MANIFEST.exists() else {}
    if not manifest:
        return [f"{MANIFEST.relative_to(ROOT)} is missing: run python tools/vendor_js.py"]
    for rel, entry in manifest.items():
        path = VENDOR / rel
        if pins.get(entry["package"]) != entry["version"]:
            problems.append(
                f"{rel}: vendored {entry['version']}, package.json pins "
                f"{pins.get(entry['package'])}"
            )
        if not path.exists():
            problems.append(f"{rel}: missing")
        elif sha256(path) != entry["sha256"]:
            problems.append(f"{rel}: differs from the vendored copy recorded in the manifest")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="verify, do not copy")
    args = parser.parse_args(argv)
    if args.check:
        problems = check()
        for p in problems:
            print(p, file=sys.stderr)
        return 1 if problems else 0
    for rel, entry in vendor().items():
        print(f"vendored {rel} ({entry['package']} {entry['version']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
