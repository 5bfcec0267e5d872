"""``gisynth check`` findings as documents: JSON for scripts, SARIF 2.1.0 for code scanning.

Stage: ``SpecCheck`` values -> JSON text. The one-line text and GitHub formats live with the
findings (``gisynth.check.findings``); these are the whole-run documents. Order is the order of
the files given and of the checks, so the same specs give the same bytes.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from gisynth.check import Finding, SpecCheck
from gisynth.check.findings import ERROR, INFO, WARNING

FINDINGS_VERSION = 1
SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
INFORMATION_URI = "https://github.com/gisynth/gisynth/blob/main/docs/check.md"
_SARIF_LEVEL = {ERROR: "error", WARNING: "warning", INFO: "note"}


def _dump(document: dict[str, Any]) -> str:
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def _finding_json(finding: Finding) -> dict[str, Any]:
    where = finding.location
    return {"file": None if where.file is None else str(where.file), "line": where.line, "column": where.column,
            "path": where.path, "level": finding.level, "rule": finding.rule_id, "message": finding.message,
            "hint": finding.hint}


def findings_json(results: Sequence[SpecCheck], shown: Sequence[Finding]) -> str:
    """``check --format json``: every file with whether it was readable, and the shown findings."""
    kept = {id(f) for f in shown}
    return _dump({"version": FINDINGS_VERSION, "files": [
        {"file": str(r.file), "readable": r.readable, "findings": [_finding_json(f) for f in r.findings if id(f) in kept]}
        for r in results]})


def _sarif_result(finding: Finding) -> dict[str, Any]:
    where = finding.location
    text = finding.text
    result: dict[str, Any] = {"ruleId": finding.rule_id, "level": _SARIF_LEVEL[finding.level],
                              "message": {"text": text}}
    if where.file is not None:
        physical: dict[str, Any] = {"artifactLocation": {"uri": where.file.as_posix()}}
        if where.line is not None:
            physical["region"] = {"startLine": where.line} | ({"startColumn": where.column} if where.column else {})
        result["locations"] = [{"physicalLocation": physical}]
    return result


def findings_sarif(shown: Sequence[Finding], version: str) -> str:
    """``check --format sarif``: one SARIF 2.1.0 run of the tool ``gisynth`` (GitHub code scanning
    uploads it with ``github/codeql-action/upload-sarif``)."""
    rules = sorted({f.rule_id for f in shown})
    driver = {"name": "gisynth", "version": version, "informationUri": INFORMATION_URI,
              "rules": [{"id": rule, "shortDescription": {"text": rule.replace("-", " ")}} for rule in rules]}
    return _dump({"$schema": SARIF_SCHEMA, "version": "2.1.0",
                  "runs": [{"tool": {"driver": driver}, "results": [_sarif_result(f) for f in shown]}]})
