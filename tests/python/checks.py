"""Assertions on the reports that scenarios send back from their child process."""

from __future__ import annotations

ERROR = 3


def matching(log: list[dict], *needles: str, status: int | None = None) -> list[dict]:
    """Records whose printed text contains every needle (case-insensitive)."""
    out = []
    for r in log:
        text = (r["text"] or "").lower()
        if status is not None and r["status"] != status:
            continue
        if all(n.lower() in text for n in needles):
            out.append(r)
    return out


def show(log: list[dict]) -> str:
    return "\n".join(f"  [{r['status']}|{r['category']}] {r['text']}" for r in log) or "  (nothing logged)"


def assert_log_sane(log: list[dict], env: int | None, instance: str | None = None) -> None:
    """Every logger call handed back our componentEnvironment, and every message was a
    format string that printf can print without varargs."""
    for r in log:
        assert r["env"] == env, f"logger called with env {r['env']}, expected {env}: {r['text']}"
        assert not r["bad_format"], f"message has an unescaped % conversion: {r['raw']!r}"
        if instance is not None:
            assert r["instance"] == instance, f"instanceName {r['instance']!r} != {instance!r}"


def assert_logged(log: list[dict], *needles: str, status: int | None = None) -> dict:
    hits = matching(log, *needles, status=status)
    assert hits, f"no message (status {status}) containing {needles!r}; log was:\n{show(log)}"
    return hits[0]


def assert_refused(r: dict, *needles: str, key: str = "status") -> None:
    """The call returned fmi2Error and logged, as an error, a message with every needle."""
    assert r[key] == ERROR, f"{key} = {r[key]}, expected fmi2Error (3); log:\n{show(r['log'])}"
    assert_logged(r["log"], *needles, status=ERROR)
    assert_log_sane(r["log"], r.get("env"))
