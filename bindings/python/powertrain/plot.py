"""Plots of the analyses with matplotlib (Debian's python3-matplotlib), for
what users would rather look at than read. Every function draws on an axes
(a new figure if none is given) and returns it; ``save(ax, path)`` writes the
figure. The command-line tool writes the same charts as SVG without Python
(``--svg``).

    import powertrain.plot as pp
    ax = pp.traction(speeds_kmh, forces_by_gear, resistance)
    pp.save(ax, "traction.png")
"""
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as _plt
except ImportError:  # pragma: no cover - depends on the interpreter
    _plt = None

HAVE_MATPLOTLIB = _plt is not None

MODE_NAMES = ["standstill", "engine only", "motor only", "hybrid", "charging", "regenerative braking",
              "friction braking"]
# paper 002 Fig. 9: red engine only, green motor only, magenta hybrid, yellow charging, blue regeneration
MODE_COLOURS = ["white", "tab:red", "tab:green", "magenta", "gold", "tab:blue", "tab:gray"]


def _axes(ax, title, xlabel, ylabel):
    if _plt is None:
        raise ImportError("powertrain.plot needs matplotlib (Debian: apt-get install python3-matplotlib)")
    if ax is None:
        _, ax = _plt.subplots(figsize=(8, 4.8))
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    return ax


def save(ax, path, dpi=120):
    """Write the figure of ``ax`` to ``path`` (format from the extension) and close it."""
    fig = ax.figure
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    _plt.close(fig)


def _is_axis_per_gear(speeds, n_gears):
    """speeds is one axis per gear (as Powertrain.curve gives: each gear up to its own speed limit)."""
    try:
        return len(speeds) == n_gears and all(hasattr(a, "__len__") for a in speeds)
    except TypeError:
        return False


def traction(speeds_kmh, forces_by_gear, resistance_n, ax=None, title="Driving force and resistance",
             resistance_speeds_kmh=None):
    """Paper 000's driving force-resistance balance chart: one curve per gear
    and the road load. ``speeds_kmh`` is one speed axis for every gear, or one
    axis per gear (``speeds_kmh[g][i]`` km/h for ``forces_by_gear[g][i]`` N,
    as ``Powertrain.curve`` returns them); the road load is drawn over
    ``resistance_speeds_kmh`` (default: the shared axis, or the longest
    gear's). A curve whose length differs from its axis is refused."""
    ax = _axes(ax, title, "speed (km/h)", "force (N)")
    per_gear = _is_axis_per_gear(speeds_kmh, len(forces_by_gear)) and not all(
        isinstance(x, (int, float)) for x in speeds_kmh)
    axes = list(speeds_kmh) if per_gear else [speeds_kmh] * len(forces_by_gear)
    for g, (x, forces) in enumerate(zip(axes, forces_by_gear)):
        if len(x) != len(forces):
            raise ValueError("gear %d: %d forces for %d speeds" % (g + 1, len(forces), len(x)))
        ax.plot(x, forces, label="gear %d" % (g + 1))
    if resistance_speeds_kmh is None:
        resistance_speeds_kmh = max(axes, key=lambda a: max(a)) if per_gear else speeds_kmh
    if len(resistance_speeds_kmh) != len(resistance_n):
        raise ValueError("resistance: %d forces for %d speeds" % (len(resistance_n), len(resistance_speeds_kmh)))
    ax.plot(resistance_speeds_kmh, resistance_n, "k--", label="resistance")
    ax.legend()
    return ax


def traction_of(powertrain, mode, points=101, ax=None, title=None):
    """The traction chart of a Powertrain in a drive mode, straight from its
    curves: each gear's full-load force over that gear's own speed range and
    the road load up to the top gear's limit (the library's numbers: the
    same as ``powertrain perf --svg``)."""
    gears = powertrain.info()["gears"]
    curves = [powertrain.curve(mode, "tractive_force", gear=g, points=points) for g in range(1, gears + 1)]
    road = powertrain.curve(mode, "road_load", gear=gears, points=points)
    kmh = lambda xs: [3.6 * x for x in xs]
    return traction([kmh(c.speed_m_s) for c in curves], [list(c.value) for c in curves], list(road.value), ax=ax,
                    title=title or "Driving force and resistance, %s mode" % mode,
                    resistance_speeds_kmh=kmh(road.speed_m_s))


def curve(x, ys, labels, xlabel, ylabel, title, ax=None):
    """Any family of curves (acceleration or gradeability against speed)."""
    ax = _axes(ax, title, xlabel, ylabel)
    for y, label in zip(ys, labels):
        ax.plot(x, y, label=label)
    if labels:
        ax.legend()
    return ax


def cycle(time_s, speed_kmh, soc=None, modes=None, ax=None, title="Drive cycle"):
    """Speed over a cycle with the operating modes as coloured bands and the
    SOC on its own axis (paper 002 Fig. 9-10). The legend, below the plot,
    names only the modes that occur (a BEV's lists no engine modes)."""
    ax = _axes(ax, title, "time (s)", "speed (km/h)")
    handles = []
    if modes is not None:
        from matplotlib.patches import Patch
        seen, start = set(), 0
        for i in range(1, len(modes) + 1):
            if i == len(modes) or modes[i] != modes[start]:
                m = int(modes[start])
                if 0 < m < len(MODE_COLOURS):
                    ax.axvspan(time_s[start], time_s[min(i, len(time_s) - 1)], color=MODE_COLOURS[m], alpha=0.3, lw=0)
                    seen.add(m)
                start = i
        handles = [Patch(color=MODE_COLOURS[m], alpha=0.3, label=MODE_NAMES[m]) for m in sorted(seen)]
    (line,) = ax.plot(time_s, speed_kmh, "k", lw=1, label="speed")
    handles.insert(0, line)
    if soc is not None:
        ax2 = ax.twinx()
        (s,) = ax2.plot(time_s[:len(soc)], soc, "tab:purple", lw=1.2, label="SOC (right axis)")
        ax2.set_ylabel("SOC")
        handles.insert(1, s)
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=min(len(handles), 5),
              fontsize=8, frameon=False)
    return ax


def operating_points(engine, speeds, torques, ax=None, title="Engine operating points over its BSFC map"):
    """Operating points (rad/s, N m) over the engine's BSFC contours and
    full-load curve (paper 002 Fig. 8). ``engine`` is a powertrain.Engine."""
    ax = _axes(ax, title, "speed (rpm)", "torque (N m)")
    limits = engine.speed_limits()
    lo, hi = limits["min_running"], limits["max"] * (1 - 1e-9)
    ws = [lo + (hi - lo) * i / 60 for i in range(61)]
    tmax = [float(t) for t in engine.max_torque(ws)]
    top = max(tmax)
    ts = [top * (j + 0.5) / 40 for j in range(40)]
    grid = []
    for t in ts:
        row = []
        for w, tm in zip(ws, tmax):
            try:
                row.append(engine.bsfc(w, t) if t <= tm else float("nan"))
            except Exception:
                row.append(float("nan"))
        grid.append(row)
    rpm = [w * 30 / 3.141592653589793 for w in ws]
    finite = [b for row in grid for b in row if b == b and b > 0]
    bmin = min(finite) if finite else 200.0
    levels = [bmin * f for f in (1.02, 1.05, 1.1, 1.15, 1.2, 1.3, 1.45, 1.65, 2.0, 2.5, 3.0)]
    cs = ax.contour(rpm, ts, grid, levels=levels, cmap="viridis")
    ax.clabel(cs, fontsize=7, fmt="%.0f")
    ax.plot(rpm, tmax, "k", lw=1.5, label="full load")
    ax.plot([w * 30 / 3.141592653589793 for w in speeds], torques, ".", color="tab:red", ms=3, alpha=0.5,
            label="operating points")
    ax.legend()
    return ax


def fuel_vs_hf(hf, fuel, optimum=None, ax=None, title="Fuel against hybridization factor"):
    """Fuel against the hybridization factor (paper 002 Fig. 7)."""
    ax = _axes(ax, title, "hybridization factor", "fuel")
    ax.plot(hf, fuel, "o-")
    if optimum is not None:
        ax.axvline(optimum, color="tab:red", ls="--", label="optimum %.2f" % optimum)
        ax.legend()
    return ax


def sensitivity(names, change_pct_per_10pct, ax=None, title="Fuel change per 10 % parameter change"):
    """Bars of the averaged fuel change per 10 % change of each parameter (paper 002 Fig. 14)."""
    ax = _axes(ax, title, "fuel change (%)", "")
    ax.barh(range(len(names)), change_pct_per_10pct, color="tab:blue")
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(names)
    return ax
