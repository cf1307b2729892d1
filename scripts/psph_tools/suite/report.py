"""metrics.json of one test and the index page over every test of an output folder."""

import html
import json
import math
from pathlib import Path

METRICS = "metrics.json"


def json_safe(value):
    """value with NaN and infinities as None (JSON has no NaN) and numpy scalars as floats."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if hasattr(value, "item"):  # numpy scalar
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_metrics(test_dir, metrics):
    """Write test_dir/metrics.json (NaN as null)."""
    path = Path(test_dir) / METRICS
    path.write_text(json.dumps(json_safe(metrics), indent=2) + "\n")
    return path


def _scalar_rows(runs):
    """(run, name, value) for every scalar metric of every run (series are left to the PNGs)."""
    for run, values in runs.items():
        for name, value in values.items():
            if isinstance(value, (int, float, str)) or value is None:
                yield run, name, value


def _format(value):
    return f"{value:.5g}" if isinstance(value, float) else html.escape(str(value))


def test_section(test_dir):
    """The HTML of one test: title, run table, scalar metrics and its figures."""
    m = json.loads((test_dir / METRICS).read_text())
    out = [f"<h2>{html.escape(m.get('title', test_dir.name))}</h2>",
           f"<p>size <b>{html.escape(m.get('size', '?'))}</b>, folder <code>{test_dir.name}/</code>, "
           f"<a href='{test_dir.name}/{METRICS}'>{METRICS}</a></p>", "<table>",
           "<tr><th>run</th><th>status</th><th>wall [s]</th><th>error</th></tr>"]
    for label, run in m.get("status", {}).items():
        out.append(f"<tr><td>{html.escape(label)}</td><td>{'ok' if run['ok'] else 'FAILED'}</td>"
                   f"<td>{run['wall_seconds']:.1f}</td><td>{html.escape(run.get('error', ''))}</td></tr>")
    out += ["</table>", "<table>", "<tr><th>run</th><th>metric</th><th>value</th></tr>"]
    out += [f"<tr><td>{html.escape(r)}</td><td>{html.escape(n)}</td><td>{_format(v)}</td></tr>"
            for r, n, v in _scalar_rows(m.get("runs", {}))]
    out.append("</table>")
    out += [f"<div><img src='{test_dir.name}/{html.escape(f)}' alt='{html.escape(f)}'></div>"
            for f in m.get("figures", [])]
    return "\n".join(out)


STYLE = ("body{font-family:sans-serif;margin:2em;max-width:1400px} table{border-collapse:collapse;"
         "margin:0.5em 0} td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}"
         " img{max-width:100%;margin:0.5em 0}")


def write_index(out_dir):
    """out_dir/index.html with a section per test folder that has a metrics.json."""
    out_dir = Path(out_dir)
    tests = sorted(p.parent for p in out_dir.glob(f"*/{METRICS}"))
    body = "\n".join(test_section(t) for t in tests) or "<p>no tests yet</p>"
    page = (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>psph test suite</title>"
            f"<style>{STYLE}</style></head><body>\n<h1>psph test suite</h1>\n{body}\n</body></html>\n")
    path = out_dir / "index.html"
    path.write_text(page)
    return path
