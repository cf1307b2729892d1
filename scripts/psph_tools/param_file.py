"""psph parameter files (GADGET style, one `Key value` per line, `%` comments): read and write."""

from pathlib import Path


def read_param_file(path):
    """Key -> value text of a psph parameter file (comments and blank lines dropped)."""
    params = {}
    for line in Path(path).read_text().splitlines():
        words = line.split("%")[0].split()
        if words:
            params[words[0]] = " ".join(words[1:])
    return params


def physics_parameters(path):
    """read_param_file without the file locations (InitCondFile, OutputDir), which a run sets."""
    return {k: v for k, v in read_param_file(path).items() if k not in ("InitCondFile", "OutputDir")}


def write_param_file(path, params):
    """A psph parameter file with one Key value per line."""
    width = max(len(k) for k in params)
    Path(path).write_text("".join(f"{k:<{width}}  {v}\n" for k, v in params.items()))
