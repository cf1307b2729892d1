"""Figures shared by the suite's problems: time series of one measure per run, and rows of
SPH maps (one row per run, one column per time)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def time_series(series, xlabel, ylabel, path, title, logy=False, reference=None):
    """Plot label -> (x, y) curves; reference = (x, y, label) draws a dashed black line."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
    for label, (x, y) in series.items():
        ax.plot(x, y, "o-", ms=3, lw=1.2, label=label)
    if reference is not None:
        ax.plot(reference[0], reference[1], "k--", lw=1.0, label=reference[2])
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title, yscale="log" if logy else "linear")
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def map_grid(rows, path, title, label, extent, cmap="viridis", limits=None):
    """rows: run label -> list of (time text, 2D array over extent (u0, u1, v0, v1)); one row of
    panels per run with a shared colour scale (limits, else the 1-99% range of all maps)."""
    values = np.concatenate([m[np.isfinite(m)].ravel() for maps in rows.values() for _, m in maps])
    vmin, vmax = limits if limits is not None else np.percentile(values, [1.0, 99.0])
    n_rows, n_cols = len(rows), max(len(maps) for maps in rows.values())
    aspect = (extent[3] - extent[2]) / (extent[1] - extent[0])
    fig, axes = plt.subplots(n_rows, n_cols, squeeze=False, constrained_layout=True,
                             figsize=(2.8 * n_cols + 1.0, 2.8 * n_rows * min(aspect, 3.0)))
    image = None
    for r, (run, maps) in enumerate(rows.items()):
        for c in range(n_cols):
            ax = axes[r, c]
            ax.set_xticks([]), ax.set_yticks([])
            if c >= len(maps):
                ax.axis("off")
                continue
            when, data = maps[c]
            image = ax.imshow(data.T, origin="lower", extent=extent, cmap=cmap, vmin=vmin, vmax=vmax)
            ax.set_title(f"{run}, {when}", fontsize=8)
    fig.colorbar(image, ax=axes, shrink=0.8, label=label)
    fig.suptitle(title)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def nearest_snapshots(times, wanted):
    """Indices of the snapshot times nearest to each wanted time (duplicates removed, in order)."""
    times = np.asarray(times)
    picked = []
    for t in wanted:
        k = int(np.argmin(np.abs(times - t)))
        if k not in picked:
            picked.append(k)
    return picked
