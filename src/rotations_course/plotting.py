"""Matplotlib helpers shared by every notebook: one figure style for the course.

Colours: the axes x, y, z are always red, green, blue (:data:`AXIS_COLORS`);
each interpolation method has its own colour (:data:`METHOD_COLORS`), Euler
interpolation in the slides' yellow.  3-D axes always have equal aspect and
labelled axes.

Every helper returns the artists (or data) it made, so that tests can check
what was drawn without looking at pixels.
"""

from __future__ import annotations

import numpy as np

from rotations.euler import parse_sequence
from rotations.matrices import rot_axis

from .i18n import N_, _

__all__ = [
    "AXIS_COLORS",
    "METHOD_COLORS",
    "REPRESENTATION_COLORS",
    "plot_operation_counts",
    "plot_drift",
    "new_3d_axes",
    "draw_frame",
    "draw_turn_arc",
    "plot_turns",
    "plot_frames",
    "draw_axis_turn",
    "plot_axis_turns",
    "unit_sphere",
    "sphere_path",
    "plot_paths_on_sphere",
    "plot_sphere_paths",
    "plot_curves",
    "plot_double_cover",
    "plot_pitch_path",
    "LONG_WAY",
    "plot_wz_plane",
    "plot_long_and_short_way",
    "plot_angle_and_speed",
    "plot_angular_velocity",
    "plot_speed_and_acceleration",
    "gimbal_rings",
    "draw_gimbal",
    "ZYX_RING_NAMES",
    "draw_gimbal_axles",
    "plot_gimbals",
    "plot_orientation",
    "draw_skeleton",
    "SKELETON_VIEW",
    "small_axes",
    "plot_pose_stills",
    "new_complex_axes",
    "draw_complex",
    "plot_complex_plane",
    "plot_turned_shapes",
    "plot_product_arcs",
    "plot_circle_interpolation",
    "plot_unit_cycle",
    "animate_skeletons",
    "animated_png",
]

#: Colours of the x, y and z axes.
AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")

#: One colour per interpolation method, the same in every figure.
METHOD_COLORS = {
    "euler": "gold",
    "lerp": "tab:gray",
    "matrix": "tab:brown",
    "orthonormalized": "tab:pink",
    "nlerp": "tab:purple",
    "slerp": "tab:cyan",
    "squad": "tab:olive",
    "piecewise": "tab:orange",
    "spline": "tab:green",
}


def _pyplot():
    import matplotlib.pyplot as plt

    return plt


def _round_tick(limit):
    """The largest of 1, 2, 5 times a power of ten not above ``limit``."""
    step = 10.0 ** np.floor(np.log10(limit))
    return float(next(m * step for m in (5, 2, 1) if m * step <= limit * (1 + 1e-12)))


# ----------------------------------------------------------------------
# Notebook 08: operation counts and drift (2-D figures)
# ----------------------------------------------------------------------
#: Colours of the two representations that notebook 08 compares.
REPRESENTATION_COLORS = {"quaternion": "tab:purple", "matrix": "tab:brown"}


def plot_operation_counts(counts, direct, convert, apply, n_max=8):
    """Bar chart of counted operations per task, and N vectors turned by one rotation.

    Parameters
    ----------
    counts : dict
        ``{task: (quaternion operations, matrix operations)}``, one pair of bars each.
    direct, convert, apply : int
        Operations of ``q v q*`` per vector, of converting ``q`` to a matrix once,
        and of ``R v`` per vector.
    n_max : int, optional
        The right panel shows ``N = 1 ... n_max`` vectors.

    Returns
    -------
    matplotlib.figure.Figure
        Left panel: the counts, with their values; right panel: both ways of
        turning ``N`` vectors.
    """
    plt = _pyplot()
    q_color, r_color = REPRESENTATION_COLORS["quaternion"], REPRESENTATION_COLORS["matrix"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
    pos = np.arange(len(counts))
    for shift, side, color, label in ((-0.2, 0, q_color, _("quaternion")),
                                      (0.2, 1, r_color, _("matrix"))):
        values = [pair[side] for pair in counts.values()]
        ax1.bar(pos + shift, values, 0.4, color=color, label=label)
        for x, v in zip(pos + shift, values, strict=True):
            ax1.text(x, v + 0.5, v, ha="center", va="bottom")
    ax1.set_xticks(pos, list(counts))
    ax1.set_ylim(0, 1.35 * max(max(pair) for pair in counts.values()))
    ax1.set_ylabel(_("operations (counted)"))
    ax1.set_title(_("One operation on one rotation"))
    ax1.legend(loc="upper left", ncol=2)
    ns = np.arange(1, n_max + 1)
    ax2.plot(ns, direct * ns, "o-", color=q_color, label=_("q v q* each"))
    ax2.plot(ns, convert + apply * ns, "s-", color=r_color, label=_("convert once, then R v"))
    ax2.set_xlabel(_("number of vectors N turned by one rotation"))
    ax2.set_ylabel(_("operations (counted)"))
    ax2.set_title(_("Many vectors: convert once"))
    ax2.legend()
    fig.tight_layout()
    return fig


def plot_drift(runs):
    """The constraint errors of long products, against the number of products, log-log.

    Parameters
    ----------
    runs : dict
        ``{dtype: run}``, each run with ``steps``, ``quaternion_error`` and
        ``matrix_error`` arrays (what ``rotations_course.drift.composition_drift``
        returns).  Solid lines for ``float32``, dashed for the others.

    Returns
    -------
    matplotlib.figure.Figure
        With a dotted guide ``eps * sqrt(n)`` per dtype (``eps`` its machine
        epsilon).  Errors of exactly 0 (a norm still exactly 1) have no place
        on a log scale: they are left out, not drawn as a drop.
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for dt, run in runs.items():
        name, style = np.dtype(dt).name, "-" if np.dtype(dt) == np.float32 else "--"
        for errors, key, label in (
            (run.quaternion_error, "quaternion", _(r"quaternion $|\,\|q\| - 1\,|$")),
            (run.matrix_error, "matrix", _(r"matrix $\|R^TR - I\|$")),
        ):
            shown = np.where(np.asarray(errors) > 0, errors, np.nan)
            ax.loglog(run.steps, shown, style, color=REPRESENTATION_COLORS[key],
                      label=f"{label}, {name}")
        guide = r"$\varepsilon\sqrt{n}$" if np.dtype(dt) == np.float32 else None
        ax.loglog(run.steps, np.finfo(dt).eps * np.sqrt(run.steps), ":", color="0.5",
                  label=guide)
    ax.set_xlabel(_("number of compositions n"))
    ax.set_ylabel(_("error (median over the chains)"))
    ax.set_title(_("Drift of long products, never renormalised"))
    ax.legend(fontsize="x-small", loc="center right")
    return fig


def new_3d_axes(ax=None, *, title=None, limit=1.2, figsize=(5, 5), elev=20, azim=35,
                fig=None, position=111):
    """A 3-D axes with equal aspect, labelled x, y, z, limits ``[-limit, limit]``.

    Each axis has three ticks, ``-t, 0, t`` with ``t`` a round number (1 for
    limits from 1 to 2), so that small panels stay readable.

    Parameters
    ----------
    ax : Axes3D, optional
        Re-style an existing 3-D axes instead of making a figure.
    title : str, optional
    limit : float
        Half-width of the cube shown.
    figsize : tuple
        Size of a new figure.
    elev, azim : float
        View angles in degrees.
    fig : Figure, optional
        Add the axes to this figure at ``position`` (e.g. ``122``).

    Returns
    -------
    Axes3D
    """
    if ax is None:
        if fig is None:
            fig = _pyplot().figure(figsize=figsize)
        if isinstance(position, tuple):
            ax = fig.add_subplot(*position, projection="3d")
        else:
            ax = fig.add_subplot(position, projection="3d")
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-limit, limit)
    ticks = [-_round_tick(limit), 0.0, _round_tick(limit)]  # three, not crowded
    for setter in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        setter(ticks)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.view_init(elev=elev, azim=azim)
    if title is not None:
        ax.set_title(title)
    return ax


def draw_frame(ax, R=None, origin=(0.0, 0.0, 0.0), label=None, scale=1.0,
               alpha=1.0, linewidth=2.0, linestyle="-"):
    """Draw the three axes of a frame turned by ``R``: x red, y green, z blue.

    Parameters
    ----------
    ax : Axes3D
    R : array_like (3, 3) or Quaternion, optional
        The rotation (identity by default): column ``n`` is the turned axis ``n``.
    origin : array_like (3,)
    label : str, optional
        Axis names at the tips, e.g. ``label="'"`` writes ``x'``, ``y'``, ``z'``.
    scale, alpha, linewidth, linestyle
        Arrow length and line style.

    Returns
    -------
    list
        Three arrow artists (one per axis), then the text labels if any.
    """
    from rotations.quaternion import Quaternion

    if R is None:
        R = np.eye(3)
    elif isinstance(R, Quaternion):
        R = R.to_matrix()
    R = np.asarray(R, dtype=float)
    o = np.asarray(origin, dtype=float)
    artists = []
    for n, color in enumerate(AXIS_COLORS):
        d = R[:, n] * scale
        artists.append(
            ax.quiver(*o, *d, color=color, alpha=alpha, linewidth=linewidth,
                      linestyle=linestyle, arrow_length_ratio=0.12)
        )
    if label is not None:
        for n, name in enumerate("xyz"):
            tip = o + R[:, n] * scale * 1.12
            artists.append(ax.text(*tip, f"{name}{label}", color=AXIS_COLORS[n]))
    return artists


def _turn_of(before, after):
    """Axis (unit) and angle of the world turn taking frame ``before`` to ``after``."""
    from rotations import Quaternion

    turn = np.asarray(after, dtype=float) @ np.asarray(before, dtype=float).T
    axis, angle = Quaternion.from_matrix(turn).to_axis_angle()
    return np.asarray(axis, dtype=float), float(angle)


def draw_turn_arc(ax, before, after, radius=0.6, color="black"):
    """Draw the turning axis and an arc arrow for the turn ``before -> after``.

    The axis is a thin line through the origin; the arc sweeps, at ``radius``,
    the axis of ``before`` most perpendicular to the turning axis, from where
    it was to where it goes, and ends in an arrow head: it shows the sense of
    the (positive or negative) turn.

    Parameters
    ----------
    ax : Axes3D
    before, after : array_like (3, 3)
        The frame before and after the turn.
    radius : float
        Radius of the arc.
    color : colour

    Returns
    -------
    dict
        ``"axis"``: the unit turning axis; ``"angle"``: the turn in radians;
        ``"arc"``: the arc's points (M, 3); ``"artists"``: what was drawn.
    """
    from rotations import rodrigues

    before = np.asarray(before, dtype=float)
    axis, angle = _turn_of(before, after)
    k = int(np.argmin(np.abs(before.T @ axis)))   # the most perpendicular axis
    s = np.linspace(0.0, angle, 40)
    arc = np.array([rodrigues(axis, a) @ before[:, k] for a in s]) * radius
    artists = ax.plot(*np.array([-1.15 * axis, 1.15 * axis]).T, color=color,
                      linewidth=0.9, linestyle=":")
    artists += ax.plot(*arc[:-3].T, color=color, linewidth=1.6)
    artists.append(ax.quiver(*arc[-4], *(arc[-1] - arc[-4]), color=color,
                             arrow_length_ratio=1.0, linewidth=1.6))
    return {"axis": axis, "angle": angle, "arc": arc, "artists": artists}


def plot_turns(frames, titles, title, *, elev=25, azim=-120, arcs=True):
    """One 3-D panel per turn: the frame before (dashed) and after (solid).

    Panel ``n`` shows ``frames[n]`` with primes (``x'``, ``x''`` ...), the
    frame before it dashed and, with ``arcs``, the turning axis and an arc
    arrow (see :func:`draw_turn_arc`).

    Parameters
    ----------
    frames : sequence of array_like (3, 3)
        The start frame, then the frame after each turn.
    titles : sequence of str
        One title per panel.
    title : str
        The figure's title.
    elev, azim : float
        The view of every panel.
    arcs : bool
        Draw the turning axis and the arc of each turn.

    Returns
    -------
    Figure
    """
    if len(frames) != len(titles):
        raise ValueError(f"{len(frames)} frames but {len(titles)} titles")
    plt = _pyplot()
    fig = plt.figure(figsize=(3.2 * len(frames), 3.8))
    for n, (R, name) in enumerate(zip(frames, titles, strict=True)):
        ax = new_3d_axes(fig=fig, position=(1, len(frames), n + 1), title=name,
                         elev=elev, azim=azim, limit=1.0)
        if n:
            draw_frame(ax, frames[n - 1], alpha=0.45, linestyle="--")
            if arcs:
                draw_turn_arc(ax, frames[n - 1], R)
        draw_frame(ax, R, label="'" * n)
    fig.suptitle(_("{title}\n(dashed: before the turn; black: its axis and sense)").format(
        title=title))
    return fig


def plot_frames(frames, titles, title, *, scale=0.75, elev=22, azim=-58):
    """One 3-D panel per rotation: the start frame dashed, the turned one solid.

    The turned axes are drawn ``scale`` long, so that start axes lying under
    them stay visible.

    Parameters
    ----------
    frames : sequence of array_like (3, 3)
    titles : sequence of str
        One title per panel.
    title : str
        The figure's title.
    scale : float
        Length of the turned axes.
    elev, azim : float
        The view.

    Returns
    -------
    Figure
    """
    if len(frames) != len(titles):
        raise ValueError(f"{len(frames)} frames but {len(titles)} titles")
    fig = _pyplot().figure(figsize=(4.5 * len(frames), 4.2))
    for n, (R, name) in enumerate(zip(frames, titles, strict=True)):
        ax = new_3d_axes(fig=fig, position=(1, len(frames), n + 1), title=name,
                         elev=elev, azim=azim, limit=1.0)
        draw_frame(ax, alpha=0.3, linestyle="--")
        draw_frame(ax, R, label="'", scale=scale)
    fig.suptitle(_("{title} (dashed: start)").format(title=title))
    return fig


def draw_axis_turn(ax, axis, angle, *, arcs=40):
    """Draw a frame turned by ``angle`` about the unit ``axis``, with its path.

    The axis is a black line; the rest frame is dashed, the turned frame
    solid, and each axis tip leaves a dotted circle as it turns.

    Parameters
    ----------
    ax : Axes3D
    axis : array_like (3,)
        A unit vector.
    angle : float
        The turn, in radians.
    arcs : int
        Points on each tip's circle.

    Returns
    -------
    Quaternion
        The quaternion of the turn.
    """
    from rotations import Quaternion

    axis = np.asarray(axis, dtype=float)
    q = Quaternion.from_axis_angle(axis, angle)
    tips = Quaternion.from_axis_angle(axis, np.linspace(0, angle, arcs)).to_matrix()
    ax.plot(*np.c_[-1.3 * axis, 1.3 * axis], color="k", linewidth=1.5)
    draw_frame(ax, alpha=0.5, linestyle="--")
    draw_frame(ax, q, label="'")
    for n, color in enumerate(AXIS_COLORS):
        ax.plot(*tips[:, :, n].T, ":", color=color, linewidth=1.5)
    return q


def plot_axis_turns(axis, degrees, *, axis_name=None, azim=-20):
    """One panel per angle: the frame turned about ``axis`` (see :func:`draw_axis_turn`).

    Parameters
    ----------
    axis : array_like (3,)
        A unit vector.
    degrees : sequence of float
        The angles, in degrees; a multiple of 360 is marked "back on the
        rest frame".
    axis_name : str, optional
        How the titles write the axis (default: its rounded components).
    azim : float
        The view's azimuth.

    Returns
    -------
    Figure
    """
    fig = _pyplot().figure(figsize=(4.2 * len(degrees), 4.5))
    for n, angle in enumerate(degrees):
        name = axis_name or f"({', '.join(f'{c:.2f}' for c in axis)})"
        title = _("{angle}° about {axis}").format(angle=f"{angle:g}", axis=name)
        if angle % 360 == 0 and angle:
            title += "\n" + _("(back on the rest frame)")
        ax = new_3d_axes(fig=fig, position=(1, len(degrees), n + 1), azim=azim,
                         limit=1.0, title=title)
        draw_axis_turn(ax, axis, np.deg2rad(angle))
    return fig


def unit_sphere(ax, alpha=0.2, color="0.55", resolution=24):
    """A light wireframe unit sphere; returns the artist."""
    u = np.linspace(0, 2 * np.pi, 2 * resolution)
    v = np.linspace(0, np.pi, resolution)
    x = np.outer(np.cos(u), np.sin(v))
    y = np.outer(np.sin(u), np.sin(v))
    z = np.outer(np.ones_like(u), np.cos(v))
    return ax.plot_wireframe(x, y, z, color=color, alpha=alpha, linewidth=0.5,
                             rstride=2, cstride=2)


def sphere_path(ax, points, label=None, color=None, method=None, marker_ends=True,
                **kwargs):
    """Draw a path of 3-D points (e.g. a body point as an orientation changes).

    Parameters
    ----------
    ax : Axes3D
    points : array_like (N, 3)
    label : str, optional
        Legend entry.
    color : colour, optional
        Defaults to :data:`METHOD_COLORS` ``[method]`` when ``method`` is given.
    method : str, optional
        A key of :data:`METHOD_COLORS`.
    marker_ends : bool
        Mark the start (circle) and the end (square).

    Returns
    -------
    Line3D
        The path's line (the end markers are separate artists).
    """
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {p.shape}")
    if color is None and method is not None:
        color = METHOD_COLORS[method]
    kwargs.setdefault("linewidth", 2.5)
    (line,) = ax.plot(p[:, 0], p[:, 1], p[:, 2], color=color, label=label, **kwargs)
    if marker_ends:
        ax.plot(*p[0], "o", color=line.get_color(), markersize=5)
        ax.plot(*p[-1], "s", color=line.get_color(), markersize=5)
    return line


def plot_paths_on_sphere(paths, *, circle=None, title=None, elev=30, azim=120):
    """Paths of a body point on the unit sphere, with an optional great circle.

    Parameters
    ----------
    paths : sequence of (points, method, label)
        Each path: an (N, 3) array, a key of :data:`METHOD_COLORS` and a
        legend entry; starts are marked by circles, ends by squares.
    circle : array_like (M, 3), optional
        A whole great circle, drawn dotted in the slerp colour.
    title : str, optional
    elev, azim : float
        The view.

    Returns
    -------
    Figure
    """
    fig = _pyplot().figure(figsize=(5.6, 6.4))
    ax = new_3d_axes(fig=fig, title=title, elev=elev, azim=azim, limit=1.0)
    unit_sphere(ax)
    if circle is not None:
        ax.plot(*np.asarray(circle, dtype=float).T, color=METHOD_COLORS["slerp"],
                linestyle=":", linewidth=1, label=_("the whole great circle"))
    for points, method, label in paths:
        sphere_path(ax, points, method=method, label=label)
    for marker, where in (("o", _("start")), ("s", _("end"))):
        ax.plot([], [], marker, color="0.3", label=where)
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=2,
               fontsize="small")
    return fig


def plot_curves(t, panels, title, *, xlabel="t", legend_loc="best"):
    """Side-by-side 2-D panels of curves against ``t``, one legend.

    Parameters
    ----------
    t : array_like (N,)
    panels : sequence of dict
        One per panel: ``"title"``, ``"ylabel"`` and ``"curves"``, a list of
        ``(values, color, label)``; a colour may be a key of
        :data:`METHOD_COLORS`.
    title : str
        The figure's title.
    xlabel : str
    legend_loc : str
        Where the legend goes, in the first panel.

    Returns
    -------
    Figure
    """
    t = np.asarray(t, dtype=float)
    fig, axes = _pyplot().subplots(1, len(panels), figsize=(5 * len(panels), 3.4),
                                   layout="constrained", squeeze=False)
    for ax, panel in zip(axes[0], panels, strict=True):
        for values, color, label in panel["curves"]:
            values = np.asarray(values, dtype=float)
            if values.shape != t.shape:
                raise ValueError(f"curve {label!r} has shape {values.shape}, "
                                 f"t has {t.shape}")
            ax.plot(t, values, color=METHOD_COLORS.get(color, color), label=label)
        ax.set(title=panel["title"], xlabel=xlabel, ylabel=panel["ylabel"])
    axes[0][0].legend(loc=legend_loc)
    fig.suptitle(title)
    return fig


def plot_double_cover(marked_deg=40.0, step_deg=5.0):
    """Quaternions cos(Phi) + sin(Phi) k on their circle, and where they send x.

    Left: the circle of quaternions, coloured by Phi; the pair q, -q at
    Phi = ``marked_deg`` and 180 degrees more.  Right: x turned by each of
    them goes twice round its circle (big dots: Phi below 180 degrees,
    small dots: the second half turn); q and -q send x to the same point.

    Returns
    -------
    Figure
    """
    from rotations import rot_z

    plt = _pyplot()
    phis = np.deg2rad(np.arange(0.0, 360.0, step_deg))
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.6), layout="constrained")
    for ax in (left, right):
        ax.set_aspect("equal")
        ax.set_xlim(-1.35, 1.35)
        ax.set_ylim(-1.35, 1.35)
    colours = dict(c=np.rad2deg(phis), vmin=0, vmax=360)
    sc = left.scatter(np.cos(phis), np.sin(phis), s=18, **colours)
    turned = np.array([rot_z(2 * p) @ [1.0, 0.0, 0.0] for p in phis])
    first = phis < np.pi
    for part, size, name in ((first, 60, "0 ≤ Φ < 180°"), (~first, 12, "180° ≤ Φ < 360°")):
        right.scatter(turned[part, 0], turned[part, 1], s=size, c=np.rad2deg(phis[part]),
                      vmin=0, vmax=360, label=name)
    p0 = np.deg2rad(marked_deg)
    for sign, mark, name in ((1, "o", "q"), (-1, "s", "−q")):
        left.plot(sign * np.cos(p0), sign * np.sin(p0), mark, color="k", markersize=10,
                  fillstyle="none", label=name)
    v0 = rot_z(2 * p0) @ [1.0, 0.0, 0.0]
    for mark, size, name in (("o", 10, _("x turned by q")), ("s", 14, _("x turned by −q"))):
        right.plot(v0[0], v0[1], mark, color="k", markersize=size, fillstyle="none",
                   label=name)
    left.set(title=_("quaternions cos Φ + sin Φ k"), xlabel="w", ylabel="z")
    right.set(title=_("where they send x"), xlabel="x", ylabel="y")
    left.legend(loc="lower left")
    right.legend(loc="lower left", fontsize="small")
    fig.colorbar(sc, ax=[left, right], label=_("Φ (degrees)"), shrink=0.8)
    return fig


def plot_pitch_path(t, components, euler_deg, t_lock=0.5):
    """Quaternion components and Euler angles along a path, side by side.

    Parameters
    ----------
    t : array_like (N,)
    components : array_like (N, 4)
        w, x, y, z along the path (w black, x y z red green blue).
    euler_deg : array_like (N, 3)
        "ZYX" yaw, pitch, roll in degrees (coloured by their axes z, y, x).
    t_lock : float
        Where the pitch is 90 degrees (a dotted line).

    Returns
    -------
    Figure
    """
    t = np.asarray(t, dtype=float)
    components, euler_deg = np.asarray(components), np.asarray(euler_deg)
    if components.shape != (len(t), 4) or euler_deg.shape != (len(t), 3):
        raise ValueError(f"components must be ({len(t)}, 4) and euler_deg ({len(t)}, 3); "
                         f"got {components.shape} and {euler_deg.shape}")
    fig, (left, right) = _pyplot().subplots(1, 2, figsize=(10, 4), layout="constrained")
    for n, name in enumerate("wxyz"):
        left.plot(t, components[:, n], color="k" if n == 0 else AXIS_COLORS[n - 1],
                  label=name)
    for n, name in enumerate([_("yaw (z)"), _("pitch (y)"), _("roll (x)")]):
        right.plot(t, euler_deg[:, n], color=AXIS_COLORS[2 - n], label=name)
    for ax in (left, right):
        ax.axvline(t_lock, color="0.5", linestyle=":")
        ax.set_xlabel(_("t (pitch from 45° to 135°)"))
        ax.legend(loc="best")
    left.set(title=_("quaternion components: smooth"), ylabel=_("component"))
    right.set(title=_("to_euler, ZYX: yaw and roll jump at pitch 90°"),
              ylabel=_("angle (degrees)"))
    return fig


# -- figures of notebook 06 (interpolation) ----------------------------------
_MARKERS = {"lerp": "o", "nlerp": "s", "slerp": "^"}
#: The long way of a slerp: not a method, black and dashed.
LONG_WAY = {"color": "k", "linestyle": "--"}
_END_MARKER = {"markersize": 11, "markerfacecolor": "white", "markeredgecolor": "k",
               "markeredgewidth": 1.5, "linestyle": "none"}


def plot_wz_plane(paths, rays=None, title=None, ax=None):
    """Quaternions of the plane of 1 and k drawn as points ``(w, z)``.

    Parameters
    ----------
    paths : dict ``method -> Quaternion`` (a batch)
        Keys of :data:`METHOD_COLORS`; each path is drawn with markers.
    rays : Quaternion, optional
        Points joined to the origin by thin rays (what normalising does).
    title : str, optional
    ax : Axes, optional

    Returns
    -------
    Axes
    """
    plt = _pyplot()
    if ax is None:
        _fig, ax = plt.subplots(figsize=(5.6, 5.2))
    arc = np.deg2rad(np.linspace(-10, 100, 200))
    ax.plot(np.cos(arc), np.sin(arc), color="0.7", linewidth=1, label=_("unit circle"))
    for name, p in paths.items():
        ax.plot(p.w, p.z, _MARKERS.get(name, "o") + "-", color=METHOD_COLORS[name],
                label=name, markersize=6, linewidth=1.5)
    if rays is not None:
        for w, z in zip(np.ravel(rays.w), np.ravel(rays.z), strict=True):
            ax.plot([0, w], [0, z], color=METHOD_COLORS["nlerp"], linewidth=0.5)
    ax.set(xlabel=_("w (the 1 component)"), ylabel=_("z (the k component)"), title=title,
           aspect="equal")
    ax.legend(loc="lower left")
    return ax


def plot_long_and_short_way(long_way, short_way, points, body_paths, labels):
    """The two arcs of a slerp, in the plane of 1 and k and on the sphere of a body axis.

    Parameters
    ----------
    long_way, short_way : Quaternion
        Batches of quaternions in the plane of 1 and k.
    points : dict ``name -> Quaternion``
        Points to mark and name in the plane (``q``, ``r``, ``-r``).
    body_paths : (array (N, 3), array (N, 3))
        The body axis along the long and the short way.
    labels : (str, str)
        Legend entries of the two 3-D paths.

    Returns
    -------
    (Axes, Axes3D)
    """
    plt = _pyplot()
    fig = plt.figure(figsize=(11, 4.8))
    left = fig.add_subplot(1, 2, 1)
    s = np.linspace(0, 2 * np.pi, 200)
    left.plot(np.cos(s), np.sin(s), color="0.8", linewidth=1)
    left.plot(long_way.w, long_way.z, linewidth=2.5, label=_("long way (to r)"), **LONG_WAY)
    left.plot(short_way.w, short_way.z, color=METHOD_COLORS["slerp"], linewidth=3,
              label=_("short way (to -r)"))
    for name, p in points.items():
        left.plot(p.w, p.z, "ko")
        left.annotate(name, (p.w, p.z), xytext=(6, 6), textcoords="offset points")
    left.set(xlabel="w", ylabel="z", aspect="equal", title=_("in 4-D: the plane of 1 and k"))
    left.legend(loc="center")
    ax = new_3d_axes(fig=fig, position=(1, 2, 2), limit=1.1, elev=35,
                     title=_("in 3-D: the body's x axis"))
    unit_sphere(ax)
    sphere_path(ax, body_paths[0], label=labels[0], **LONG_WAY)
    sphere_path(ax, body_paths[1], method="slerp", label=labels[1])
    ax.legend(loc="upper left")
    return left, ax


def plot_angle_and_speed(t, angle, speed, labels):
    """Rotation angle from the start and angular speed of several interpolations.

    Parameters
    ----------
    t : array (T,)
    angle : dict ``method -> array (T,)``, degrees
    speed : dict ``method -> array (T - 1,)``, degrees per unit of t (between samples)
    labels : dict ``method -> legend entry``

    Returns
    -------
    (Axes, Axes)
    """
    plt = _pyplot()
    _fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.3), layout="constrained")
    mid = (t[1:] + t[:-1]) / 2
    for k in angle:
        style = {"color": METHOD_COLORS[k], "label": labels[k]}
        left.plot(t, angle[k], **style)
        right.plot(mid, speed[k], **style)
    left.set(xlabel="t", ylabel=_("angle from the start (degrees)"),
             title=_("rotation angle from the start"))
    right.set(xlabel="t", ylabel=_("angular speed (degrees per unit t)"),
              title=_("angular speed"))
    left.legend(loc="upper left")
    return left, right


def _draw_sphere_paths(ax, paths, ticks, labels, current=None, halo=("nlerp",)):
    unit_sphere(ax, alpha=0.18)
    for k, pts in paths.items():
        extra = {"linewidth": 6, "alpha": 0.45} if k in halo else {}
        sphere_path(ax, pts, method=k, label=labels.get(k, k), marker_ends=False, **extra)
        if ticks is not None and k in ticks:
            ax.plot(*np.asarray(ticks[k]).T, "o", color=METHOD_COLORS[k], markersize=3.5)
    # every path starts and ends at the same points: mark them once
    first = next(iter(paths.values()))
    ax.plot(*first[0], marker="o", label=_("start"), **_END_MARKER)
    ax.plot(*first[-1], marker="s", label=_("end"), **_END_MARKER)
    for k, p in (current or {}).items():
        ax.plot(*p, "o", color=METHOD_COLORS[k], markersize=11, markeredgecolor="k")


def plot_sphere_paths(paths, views, labels=None, ticks=None, current=None, frame=None,
                      keys=None, title=None, figsize=None, halo=("nlerp",)):
    """One body point's paths on the unit sphere, from one or more views.

    Parameters
    ----------
    paths : dict ``method -> array (N, 3)``
        Keys of :data:`METHOD_COLORS`; all start and end at the same points.
    views : list of ``(azim, elev, title)``
        One 3-D panel per view.
    labels : dict ``method -> legend entry``, optional
    ticks : dict ``method -> array (M, 3)``, optional
        Small dots (e.g. at t = 0, 0.1, ..., 1).
    current : dict ``method -> array (3,)``, optional
        Big dots: where each method is at one moment.
    frame : Quaternion, optional
        A body frame drawn at the centre.
    keys : array (K, 3), optional
        Key points, drawn as black crosses.
    title : str, optional
    figsize : (float, float), optional
    halo : tuple of str
        Methods drawn wide and transparent (a path hidden under another).

    Returns
    -------
    list of Axes3D
    """
    plt = _pyplot()
    labels = labels or {}
    fig = plt.figure(figsize=figsize or (5.6 * len(views), 5.6))
    axes = []
    for n, (azim, elev, view_title) in enumerate(views):
        ax = new_3d_axes(fig=fig, position=(1, len(views), n + 1), limit=1.0, azim=azim,
                         elev=elev, title=view_title)
        _draw_sphere_paths(ax, paths, ticks, labels, current, halo)
        if keys is not None:
            ax.plot(*np.asarray(keys).T, "kx", markersize=9, markeredgewidth=2,
                    linestyle="none", label=_("keys") if n == 0 else None)
        if frame is not None:
            draw_frame(ax, frame, scale=0.6, linewidth=1.5)
        axes.append(ax)
    handles, legend_labels = axes[-1].get_legend_handles_labels()
    if len(views) > 1:
        fig.legend(handles, legend_labels, loc="lower center", ncol=7)
    else:
        axes[0].legend(loc="upper left")
    if title:
        fig.suptitle(title)
    return axes


def plot_angular_velocity(t, omega, key_times):
    """Components and norm of the angular velocity of each method, one panel each.

    Parameters
    ----------
    t : array (T,)
        Sample times; ``omega[k]`` is given between them, at ``(t[1:] + t[:-1]) / 2``.
    omega : dict ``method -> array (T - 1, 3)``
    key_times : array_like
        Drawn as dotted vertical lines.

    Returns
    -------
    array of Axes
    """
    plt = _pyplot()
    _fig, axes = plt.subplots(1, len(omega), figsize=(5.5 * len(omega), 4.2), sharey=True,
                           layout="constrained", squeeze=False)
    mid = (t[1:] + t[:-1]) / 2
    keys = ", ".join(f"{k:g}" for k in key_times)
    for ax, (k, w) in zip(axes[0], omega.items(), strict=True):
        for n, name in enumerate("xyz"):
            ax.plot(mid, w[:, n], color=AXIS_COLORS[n], label=f"ω{name}")
        ax.plot(mid, np.linalg.norm(w, axis=1), color="k", label="|ω|")
        for key_time in key_times:
            ax.axvline(key_time, color="0.6", linestyle=":")
        ax.set(xlabel=_("t (keys at {keys})").format(keys=keys),
               title=_("{method}: angular velocity").format(method=k))
    axes[0, 0].set_ylabel(_("rad per unit t"))
    axes[0, 0].legend(loc="upper right")
    return axes[0]


def plot_speed_and_acceleration(t, omega, key_times, labels=None):
    """Angular speed ``|ω|`` and angular acceleration ``|dω/dt|`` of several methods.

    Parameters
    ----------
    t : array (T,)
        Evenly spaced sample times; ``omega[k]`` is given between them.
    omega : dict ``method -> array (T - 1, 3)``
        World angular velocities (e.g. ``2 log(q_{n+1} q_n*) / dt``).
    key_times : array_like
        Drawn as dotted vertical lines.
    labels : dict ``method -> legend entry``, optional

    Returns
    -------
    (Axes, Axes)
        The acceleration axis is scaled to the 99.5th percentile of the
        curves: a step of the velocity (a one-sample spike of ``dω/dt``)
        leaves the scale.
    """
    plt = _pyplot()
    labels = labels or {}
    _fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.3), layout="constrained")
    mid = (t[1:] + t[:-1]) / 2
    top = 0.0
    for k, w in omega.items():
        style = {"color": METHOD_COLORS[k], "label": labels.get(k, k)}
        left.plot(mid, np.linalg.norm(w, axis=1), **style)
        accel = np.linalg.norm(np.diff(w, axis=0) / np.diff(mid)[:, None], axis=1)
        right.plot((mid[1:] + mid[:-1]) / 2, accel, **style)
        # a step of ω is a one-sample spike of dω/dt: leave it off the scale
        top = max(top, float(np.percentile(accel, 99.5)))
    right.set_ylim(0, 1.15 * top)
    keys = ", ".join(f"{k:g}" for k in key_times)
    for ax in (left, right):
        for key_time in key_times:
            ax.axvline(key_time, color="0.6", linestyle=":")
        ax.set_xlabel(_("t (keys at {keys})").format(keys=keys))
    left.set(ylabel=_("rad per unit t"), title=_("angular speed |ω|"))
    right.set(ylabel=_("rad per unit t²"), title=_("angular acceleration |dω/dt|"))
    left.legend(loc="upper right")
    return left, right


def gimbal_rings(angles, seq="ZYX", radii=(1.0, 0.82, 0.64), n_points=97, tol=1e-9):
    """The geometry of a three-ring gimbal set to Euler ``angles``.

    Ring ``n`` (0 the outer one) turns with the first ``n + 1`` rotations of
    the (intrinsic) sequence.  It is fixed to the axle of its own rotation and carries the
    axle of the next one, so it lies in the plane of those two axes.  An
    extrinsic sequence ``"abc"`` is the gimbal of intrinsic ``"CBA"`` with the
    angles reversed.

    Parameters
    ----------
    angles : array_like (3,)
        Euler angles in radians, in the order of ``seq``.
    seq : str
        One of :data:`rotations.euler.SEQUENCES`.
    radii : three floats
        Radii of the outer, middle and inner rings.
    n_points : int
        Points per circle (the first and the last coincide).
    tol : float
        Tolerance of the lock test below.

    Returns
    -------
    dict
        ``"rings"``: array (3, n_points, 3), the circles from outer to inner;
        ``"normals"``: array (3, 3), unit normal of each ring's plane;
        ``"axles"``: array (3, 3), the unit axle of each ring's rotation;
        ``"axes"``: the axis index (0, 1, 2) each ring turns about;
        ``"radii"``: the three radii;
        ``"frame"``: the (3, 3) rotation of the body carried by the inner ring;
        ``"locked"``: True when the outer and middle rings are coplanar
        (their normals parallel within ``tol``): the gimbal lock.
    """
    axes, intrinsic = parse_sequence(seq)
    angles = [float(a) for a in np.asarray(angles, dtype=float).reshape(3)]
    if not intrinsic:
        axes, angles = axes[::-1], angles[::-1]
    eye = np.eye(3)
    frame = np.eye(3)
    rings, normals, axles = [], [], []
    s = np.linspace(0, 2 * np.pi, n_points)
    for n in range(3):
        frame = frame @ rot_axis(axes[n], angles[n])
        own = axes[n]
        # The outer and middle rings carry the next axle; the inner ring,
        # which carries the body, is drawn in the plane of its own axle and
        # of the axis not used by the last two rotations.
        carried = axes[n + 1] if n < 2 else 3 - axes[2] - axes[1]
        u, v = frame @ eye[own], frame @ eye[carried]
        rings.append(radii[n] * (np.outer(np.cos(s), u) + np.outer(np.sin(s), v)))
        normals.append(np.cross(u, v))
        axles.append(u)
    normals = np.array(normals)
    return {
        "rings": np.array(rings),
        "normals": normals,
        "axles": np.array(axles),
        "axes": tuple(axes),
        "radii": tuple(float(r) for r in radii),
        "frame": frame,
        "locked": bool(np.linalg.norm(np.cross(normals[0], normals[1])) < tol),
    }


#: Direction of the light that shades the gimbal's rings (world frame).
_LIGHT = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
#: Legend names of the rings, outer to inner (``{axis}``: the axle's letter).
_RING_NAMES = (N_("outer ring (about {axis})"), N_("middle ring (about {axis})"),
               N_("inner ring (about {axis})"))


def _shaded(color, shade):
    """``color`` darkened for ``shade`` in [0, 1] (1: fully lit)."""
    from matplotlib.colors import to_rgb

    base = np.array(to_rgb(color))
    return np.clip(base * (0.5 + 0.5 * shade) + 0.12 * (1 - shade), 0, 1)


def draw_gimbal(ax, angles, seq="ZYX", radii=(1.0, 0.82, 0.64), linewidth=3.0, *,
                width=0.06, axles=True, pins=True, body=False, alpha=1.0):
    """Draw the three nested rings of a gimbal set to Euler ``angles``.

    Each ring turns about one axis of the sequence and is coloured by it
    (x red, y green, z blue).  The outer ring turns about a fixed axle; each
    ring carries, on two pins, the axle of the next one, and the inner ring
    carries the body.  At a gimbal lock (pitch +-90 degrees for Tait-Bryan
    sequences, 0 or 180 degrees for proper Euler ones) the outer and middle
    rings are coplanar and the inner axle lies along the outer one.

    Parameters
    ----------
    ax : Axes3D
    angles : array_like (3,)
        Euler angles in radians, in the order of ``seq``.
    seq : str
        One of :data:`rotations.euler.SEQUENCES`.
    radii : three floats
        Radii of the outer, middle and inner rings.
    linewidth : float
        Width of the rings when they are drawn as lines (``width=0``).
    width : float
        Half-width of each ring's band, as a fraction of its radius; 0 draws
        plain circles instead of shaded bands.
    axles : bool
        Draw each ring's rotation axis as a dotted line through the centre.
    pins : bool
        Draw the pins joining each ring to its parent (dark grey).
    body : bool
        Draw the body frame carried by the inner ring (see :func:`draw_frame`).
    alpha : float
        Opacity of the rings.

    Returns
    -------
    dict
        ``"rings"``: three Line3D, one per ring, outer first, coloured by
        axis and labelled for a legend (with ``width > 0`` they hold no data:
        they only make the legend entries, the bands being drawn by
        ``"bands"``); ``"bands"``: the Poly3DCollection of the bands (one
        collection, so that matplotlib sorts the three rings' pieces by depth
        together), or None; ``"band_ring"``: the ring index of each polygon
        of ``"bands"``; ``"band_polygons"``: their vertices, an array
        (P, 4, 3), and ``"band_colors"`` their RGBA colours (P, 4), in the
        order of ``"band_ring"`` (matplotlib reorders its own copy by depth);
        ``"axles"``: the axle lines (empty if ``axles`` is
        False); ``"pins"``: the pin lines; ``"body"``: the body frame's
        artists; ``"geometry"``: the output of :func:`gimbal_rings`.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    geo = gimbal_rings(angles, seq, radii=radii, n_points=73 if width > 0 else 97)
    colors = [AXIS_COLORS[a] for a in geo["axes"]]
    labels = [_(_RING_NAMES[n]).format(axis="xyz"[geo["axes"][n]]) for n in range(3)]
    ring_lines, bands, band_ring = [], None, np.zeros(0, dtype=int)
    polys, faces = np.zeros((0, 4, 3)), np.zeros((0, 4))
    if width > 0:
        polys, faces, owner = [], [], []
        for n in range(3):
            p = geo["rings"][n]
            h = geo["normals"][n] * width * radii[n]
            for k in range(len(p) - 1):
                polys.append([p[k] + h, p[k + 1] + h, p[k + 1] - h, p[k] - h])
                radial = (p[k] + p[k + 1]) / np.linalg.norm(p[k] + p[k + 1])
                faces.append(_shaded(colors[n], abs(radial @ _LIGHT)))
                owner.append(n)
        faces = np.column_stack([np.array(faces), np.full(len(faces), alpha)])
        bands = Poly3DCollection(polys, facecolors=faces, edgecolors=faces,
                                 linewidths=0.4)
        ax.add_collection3d(bands)
        band_ring = np.array(owner)
        polys = np.array(polys)
        for n in range(3):
            (line,) = ax.plot([], [], [], color=colors[n], linewidth=6, label=labels[n])
            ring_lines.append(line)
    else:
        for n in range(3):
            p = geo["rings"][n]
            (line,) = ax.plot(p[:, 0], p[:, 1], p[:, 2], color=colors[n],
                              linewidth=linewidth, alpha=alpha, label=labels[n])
            ring_lines.append(line)
    axle_lines, pin_lines = [], []
    for n in range(3):
        a = geo["axles"][n]
        if axles:
            e = a * radii[n]
            (axle,) = ax.plot([-e[0], e[0]], [-e[1], e[1]], [-e[2], e[2]],
                              color=colors[n], linewidth=1.3, linestyle=":")
            axle_lines.append(axle)
        if pins:
            outer = radii[n - 1] if n else radii[0] * 1.22
            for sign in (1.0, -1.0):
                seg = sign * np.outer([radii[n], outer], a)
                (pin,) = ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color="0.25",
                                 linewidth=3.0, solid_capstyle="round")
                pin_lines.append(pin)
    body_artists = []
    if body:
        body_artists = draw_frame(ax, geo["frame"], scale=0.7 * radii[2])
    return {
        "rings": ring_lines,
        "bands": bands,
        "band_ring": band_ring,
        "band_polygons": polys,
        "band_colors": faces,
        "axles": axle_lines,
        "pins": pin_lines,
        "body": body_artists,
        "geometry": geo,
    }


#: Legend names of the three rings of a "ZYX" gimbal (the axle of each ring).
#: Marked only: show them with ``_(name)``.
ZYX_RING_NAMES = (N_("outer ring (about z)"), N_("middle ring (about y')"),
                  N_("inner ring (about x'')"))


def _zyx_ring_names():
    return tuple(_(name) for name in ZYX_RING_NAMES)


def draw_gimbal_axles(ax, geometry):
    """Draw a gimbal's three axles, the outer one wide and pale, the inner thin.

    So drawn, an inner axle lying along an outer one (the lock) shows inside
    it.  ``geometry`` is the output of :func:`gimbal_rings`.

    Returns
    -------
    list of Line3D
        One line per axle, outer first.
    """
    lines = []
    for n, (width, alpha) in enumerate([(7, 0.35), (3, 0.8), (1.8, 1.0)]):
        end = geometry["axles"][n] * geometry["radii"][n]
        (line,) = ax.plot(*np.array([-end, end]).T, linewidth=width, alpha=alpha,
                          color=AXIS_COLORS[geometry["axes"][n]])
        lines.append(line)
    return lines


def _degrees(a):
    """``-25`` -> ``"−25°"``, with a true minus sign."""
    return f"{a:.0f}°".replace("-", "−")


def plot_gimbals(settings, titles, title, *, body=False, elev=22, azim=-58):
    """One panel per "ZYX" gimbal setting, with a legend naming the rings.

    Parameters
    ----------
    settings : array_like (P, 3)
        Yaw, pitch, roll in **degrees**, one row per panel.
    titles : sequence of str
        One title per panel.
    title : str
        The figure's title.
    body : bool
        Draw the body frame carried by the inner ring.
    elev, azim : float
        The view.

    Returns
    -------
    Figure
    """
    settings = np.atleast_2d(np.asarray(settings, dtype=float))
    if settings.shape[1] != 3 or len(titles) != len(settings):
        raise ValueError(f"settings must be (P, 3) with P titles; got {settings.shape} "
                         f"and {len(titles)} titles")
    fig = _pyplot().figure(figsize=(4 * len(settings), 4.4))
    for n, angles in enumerate(np.deg2rad(settings)):
        ax = new_3d_axes(fig=fig, position=(1, len(settings), n + 1), title=titles[n],
                         elev=elev, azim=azim, limit=1.0)
        out = draw_gimbal(ax, angles, "ZYX", axles=False, body=body)
        draw_gimbal_axles(ax, out["geometry"])
    fig.legend(out["rings"] + out["pins"][:1], _zyx_ring_names() + (_("pins (grey)"),),
               loc="lower center", ncol=4 if len(settings) > 2 else 2)
    fig.suptitle(title)
    return fig


def plot_orientation(yaw_deg, pitch_deg, roll_deg, *, elev=22, azim=-58):
    """The frame turned by "ZYX" angles (degrees) and the gimbal that turns it.

    Left: the start frame dashed, the turned one solid; right: the gimbal set
    to the angles, carrying the body frame.  Used by a slider widget.

    Returns
    -------
    Figure
    """
    from rotations import euler_to_matrix

    angles = np.deg2rad([yaw_deg, pitch_deg, roll_deg])
    fig = _pyplot().figure(figsize=(10, 4.6))
    ax = new_3d_axes(fig=fig, position=121, elev=elev, azim=azim, limit=1.0,
                     title=_("the turned frame (dashed: start)"))
    draw_frame(ax, alpha=0.3, linestyle="--")
    draw_frame(ax, euler_to_matrix(angles, "ZYX"), label="'" * 3)
    ax = new_3d_axes(fig=fig, position=122, elev=elev, azim=azim, limit=1.0,
                     title=_("the gimbal, carrying the frame"))
    out = draw_gimbal(ax, angles, "ZYX", axles=False, body=True)
    draw_gimbal_axles(ax, out["geometry"])
    fig.legend(out["rings"], _zyx_ring_names(), loc="lower center", ncol=3)
    fig.suptitle(_("yaw {yaw}, pitch {pitch}, roll {roll}").format(
        yaw=_degrees(yaw_deg), pitch=_degrees(pitch_deg), roll=_degrees(roll_deg)))
    return fig


def draw_skeleton(ax, positions, parents, color="tab:blue", label=None, linewidth=3.0,
                  joint_size=4.0):
    """Draw an articulated figure: one segment from each joint to its parent.

    Parameters
    ----------
    ax : Axes3D
    positions : array_like (J, 3)
        Joint positions.
    parents : sequence of int
        Parent index of each joint, -1 for the root.
    color, label, linewidth, joint_size
        Style; ``label`` goes on the first segment only (one legend entry).

    Returns
    -------
    list of Line3D
        One line per bone, then the joint markers.
    """
    p = np.asarray(positions, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or len(parents) != len(p):
        raise ValueError(
            f"positions must be (J, 3) with one parent per joint; got {p.shape} "
            f"and {len(parents)} parents"
        )
    lines = []
    for j, parent in enumerate(parents):
        if parent < 0:
            continue
        seg = p[[parent, j]]
        (line,) = ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color=color,
                          linewidth=linewidth, label=label if not lines else None)
        lines.append(line)
    (joints,) = ax.plot(p[:, 0], p[:, 1], p[:, 2], "o", color=color,
                        markersize=joint_size)
    lines.append(joints)
    return lines


#: The 3-D view of the articulated figure in notebook 07 (front, a little from its left).
SKELETON_VIEW = {"limit": 1.2, "elev": 12, "azim": -72}


def small_axes(ax, title=None):
    """A compact 3-D view of the figure: axes labelled, no ticks or grid, fast to draw.

    Parameters
    ----------
    ax : Axes3D
        The axes to style (view :data:`SKELETON_VIEW`, equal aspect).
    title : str, optional

    Returns
    -------
    Axes3D
        ``ax``, styled.
    """
    new_3d_axes(ax, title=title, **SKELETON_VIEW)
    ax.set(xticks=[], yticks=[], zticks=[])
    ax.grid(False)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.labelpad = -10
    ax.set_box_aspect((1, 1, 1), zoom=1.08)
    ax.set_facecolor("none")  # neighbours' labels stay visible
    return ax


def plot_pose_stills(positions, parents, times, stills, *, labels, colors, trail=None,
                     title=None, figsize=(10, 4.6)):
    """Stills of moving figures: one row per motion, one column per instant.

    Parameters
    ----------
    positions : dict of str to array_like (K, J, 3)
        One motion per row (in the dict's order): joint positions at K instants.
    parents : sequence of int
        Parent index of each joint, -1 for the root.
    times : array_like (K,)
        The instant of each sample.
    stills : sequence of float
        The instants shown; each panel shows the sample nearest to it.
    labels, colors : dict of str to str
        Each motion's row label (written down the left edge; placed for two rows)
        and colour.
    trail : int, optional
        A joint whose path so far is drawn (a thin dark line).
    title : str, optional
        The figure's title.
    figsize : (float, float)
        Figure size in inches.

    Returns
    -------
    Figure
        Its axes are the panels, row by row, titled ``t = 0.25`` etc.

    Raises
    ------
    ValueError
        If a motion does not have one sample per time, or lacks a label or colour.
    """
    t = np.asarray(times, dtype=float)
    motions = {m: np.asarray(x, dtype=float) for m, x in positions.items()}
    bad = [m for m, x in motions.items()
           if len(x) != len(t) or m not in labels or m not in colors]
    if bad:
        raise ValueError(
            f"each motion needs {len(t)} samples (one per time), a label and a colour; "
            f"not so for {bad}"
        )
    fig = _pyplot().figure(figsize=figsize)
    for row, (m, x) in enumerate(motions.items()):
        for col, s in enumerate(stills):
            k = int(np.argmin(np.abs(t - s)))
            ax = small_axes(fig.add_subplot(len(motions), len(stills),
                                            len(stills) * row + col + 1,
                                            projection="3d"), f"t = {s:.2f}")
            draw_skeleton(ax, x[k], parents, color=colors[m])
            if trail is not None:
                ax.plot(*x[: k + 1, trail].T, color="0.2", linewidth=1)
        fig.text(0.01, 0.7 - 0.45 * row, labels[m], rotation=90,
                 va="center", fontsize=10, color="0.2")
    if title is not None:
        fig.suptitle(title)
    fig.subplots_adjust(left=0.04, right=0.99, wspace=0.0, hspace=0.22,
                        top=0.88, bottom=0.04)
    return fig


def animate_skeletons(positions, parents, *, titles, colors, trail=None, frames=None,
                      captions=None, make_axes=None, figsize=(7.2, 3.9), interval=80):
    """Articulated figures moving side by side, as an animated PNG (see :func:`animated_png`).

    Parameters
    ----------
    positions : sequence of array_like (K, J, 3)
        One motion per panel: joint positions at K instants.
    parents : sequence of int
        Parent index of each joint, -1 for the root.
    titles, colors : sequence of str
        One title and one colour per panel.
    trail : int, optional
        A joint whose path so far is drawn (a thin dark line).
    frames : sequence of int, optional
        The instants shown, in order (default: all K).
    captions : sequence of str, optional
        A caption per instant (indexed like ``positions``), under the panels.
    make_axes : callable, optional
        ``make_axes(ax, title)`` styles each 3-D panel (default :func:`new_3d_axes`).
    figsize : (float, float)
        Figure size in inches.
    interval : float
        Milliseconds per frame.

    Returns
    -------
    bytes
        The APNG file.

    Raises
    ------
    ValueError
        If the motions differ in length, or the titles and colours in number.
    """
    plt = _pyplot()
    motions = [np.asarray(x, dtype=float) for x in positions]
    if len({len(x) for x in motions}) != 1 or not len(motions) == len(titles) == len(colors):
        raise ValueError(
            f"one title and colour per motion, motions of one length; got lengths "
            f"{[len(x) for x in motions]}, {len(titles)} titles, {len(colors)} colours"
        )
    fig = plt.figure(figsize=figsize)
    bones = [(j, p) for j, p in enumerate(parents) if p >= 0]
    panels = []
    for n, (x, title, color) in enumerate(zip(motions, titles, colors, strict=True)):
        ax = fig.add_subplot(1, len(motions), n + 1, projection="3d")
        ax = make_axes(ax, title) if make_axes else new_3d_axes(ax, title=title)
        lines = draw_skeleton(ax, x[0], parents, color=color)
        path = None
        if trail is not None:
            (path,) = ax.plot(*x[:1, trail].T, color="0.2", linewidth=1)
        panels.append((x, lines, path))
    caption = fig.text(0.5, 0.03, "", ha="center")

    def update(k):
        for x, lines, path in panels:
            for line, (j, p) in zip(lines[:-1], bones, strict=True):
                line.set_data_3d(*x[k][[p, j]].T)
            lines[-1].set_data_3d(*x[k].T)
            if path is not None:
                path.set_data_3d(*x[: k + 1, trail].T)
        if captions is not None:
            caption.set_text(captions[k])

    moving = [a for _x, lines, path in panels for a in [*lines, path] if a is not None]
    try:
        return animated_png(fig, update, range(len(motions[0])) if frames is None else frames,
                            artists=[*moving, caption], interval=interval)
    finally:
        plt.close(fig)


def new_complex_axes(ax=None, *, limit=1.6, title=None, unit_circle=True, figsize=(4.5, 4.5)):
    """A 2-D axes for the complex plane: Re and Im labelled, equal aspect.

    Returns
    -------
    Axes
    """
    if ax is None:
        _fig, ax = _pyplot().subplots(figsize=figsize)
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal")
    ax.axhline(0, color="0.5", linewidth=0.8)
    ax.axvline(0, color="0.5", linewidth=0.8)
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    if unit_circle:
        s = np.linspace(0, 2 * np.pi, 200)
        ax.plot(np.cos(s), np.sin(s), color="0.75", linewidth=0.8, linestyle=":")
    if title is not None:
        ax.set_title(title)
    return ax


def draw_complex(ax, z, closed=True, label=None, **kwargs):
    """Draw complex numbers ``z`` as a polygon (closed) or a polyline in the plane.

    Returns
    -------
    Line2D
    """
    z = np.asarray(z, dtype=complex).ravel()
    if closed and z.size > 1:
        z = np.append(z, z[0])
    (line,) = ax.plot(z.real, z.imag, label=label, **kwargs)
    return line


def _origin(ax):
    ax.plot([0], [0], "ko", markersize=4)
    ax.annotate("O", (0, 0), xytext=(-14, -14), textcoords="offset points")


def plot_complex_plane(z, *, limit=None, title=None):
    """A labelled Argand diagram of ``z``: x, y, r = |z|, theta = arg z, and z-bar.

    Parameters
    ----------
    z : complex
        A non-zero number.
    limit : float, optional
        Half-width of the plane shown (default: 1.3 |z|).
    title : str, optional
        Default: "The complex plane", in the current language.

    Returns
    -------
    Figure
    """
    z = complex(z)
    if z == 0:
        raise ValueError("z = 0 has no argument: give a non-zero number")
    r, theta = abs(z), np.angle(z)
    limit = 1.3 * r if limit is None else limit
    if title is None:
        title = _("The complex plane")
    ax = new_complex_axes(limit=limit, title=title, unit_circle=False,
                          figsize=(5, 5))
    _origin(ax)
    for w, name, color in ((z, "z = x + iy", "C0"), (z.conjugate(), r"$\bar z = x - iy$", "C1")):
        ax.annotate("", xy=(w.real, w.imag), xytext=(0, 0),
                    arrowprops=dict(arrowstyle="->", color=color, linewidth=2))
        ax.plot([w.real], [w.imag], "o", color=color, label=name)
    ax.plot([z.real, z.real], [0, z.imag], ":", color="0.4")
    ax.plot([0, z.real], [z.imag, z.imag], ":", color="0.4")
    ax.plot([z.real, z.real], [z.imag, -z.imag], "--", color="C1", linewidth=0.8,
            label=_("mirror in the real axis"))
    ax.text(z.real, -0.08 * limit * np.sign(z.imag or 1), "x", ha="center",
            va="center", fontsize="large")
    ax.text(-0.08 * limit * np.sign(z.real or 1), z.imag, "y", ha="center",
            va="center", fontsize="large")
    ax.text(0.55 * z.real - 0.07 * limit * np.sin(theta),
            0.55 * z.imag + 0.07 * limit * np.cos(theta), "r = |z|",
            rotation=np.rad2deg(theta) if abs(theta) < np.pi / 2 else 0,
            ha="center", va="center", color="C0")
    s = np.linspace(0, theta, 40)
    ax.plot(0.3 * r * np.cos(s), 0.3 * r * np.sin(s), color="C2")
    ax.text(0.38 * r * np.cos(theta / 2), 0.38 * r * np.sin(theta / 2),
            r"$\theta = \arg z$", color="C2", va="center")
    ax.legend(loc="lower left", fontsize="small")
    return ax.figure


def plot_turned_shapes(shape, degrees, *, title=None, colors=None):
    """A shape (complex points) and its images ``e^{i theta} shape`` in the plane.

    Parameters
    ----------
    shape : array_like of complex
        The polygon's corners.
    degrees : sequence of float
        The angles theta, in degrees (0 draws the shape itself).
    title : str, optional
    colors : sequence of colours, optional
        One per angle (default: grey for 0, then C0, C1, ...).

    Returns
    -------
    Figure
    """
    shape = np.asarray(shape, dtype=complex)
    if colors is None:
        colors, k = [], 0
        for deg in degrees:
            colors.append("0.55" if deg == 0 else f"C{k}")
            k += deg != 0
    ax = new_complex_axes(title=title)
    for deg, color in zip(degrees, colors, strict=True):
        draw_complex(ax, np.exp(1j * np.deg2rad(deg)) * shape, color=color,
                     label=rf"$\theta = {deg:g}°$")
    _origin(ax)
    ax.legend(loc="lower right")
    return ax.figure


def plot_product_arcs(z1, z2, *, limit=2.2):
    """z1, z2 and z1 z2 as arrows, with an arc for each argument.

    The arc of arg z2 is laid on from arg z1 and ends at arg z1 z2: the
    arguments add.

    Returns
    -------
    Figure
    """
    z1, z2 = complex(z1), complex(z2)
    z12 = z1 * z2

    def arc(start, end, radius):
        s = np.linspace(np.angle(start), np.angle(end), 50)
        return radius * np.exp(1j * s)

    ax = new_complex_axes(limit=limit, title=_("moduli multiply, arguments add"))
    for zz, name, color in ((z1, "$z_1$", "C0"), (z2, "$z_2$", "C1"),
                            (z12, "$z_1 z_2$", "C3")):
        draw_complex(ax, [0, zz], closed=False, color=color, label=name,
                     marker="o", markevery=[1])
        ax.text(zz.real + 0.08, zz.imag + 0.08, name, color=color)
    for points, color, name in ((arc(1, z1, 0.45), "C0", r"$\arg z_1$"),
                                (arc(z1, z12, 0.75), "C1", _(r"$\arg z_2$, from $\arg z_1$")),
                                (arc(1, z12, 0.3), "C3", r"$\arg z_1 z_2$")):
        ax.plot(points.real, points.imag, "--", color=color, label=name)
    ax.legend(loc="lower left", ncols=2)
    return ax.figure


def plot_circle_interpolation(z0, z1, n=9):
    """Three ways from z0 to z1 on the unit circle, at n evenly spaced t.

    lerp ``(1 - t) z0 + t z1`` runs along the chord; normalised lerp puts
    those points back on the circle, unevenly spaced; the power form
    ``z0 (z1 / z0)^t`` spaces them evenly along the arc (a preview of
    slerp).

    Returns
    -------
    Figure
    """
    z0, z1 = complex(z0), complex(z1)
    t = np.linspace(0.0, 1.0, n)
    lerp = (1 - t) * z0 + t * z1
    ax = new_complex_axes(limit=1.3, title=_("From $z_0$ to $z_1$ at evenly spaced t"),
                          figsize=(5, 5))
    _origin(ax)
    for points, method, label, marker in (
            (lerp, "lerp", _("lerp: along the chord"), "o"),
            (lerp / np.abs(lerp), "nlerp", _("lerp, normalised: uneven"), "s"),
            (z0 * (z1 / z0) ** t, "slerp", _(r"$z_0 (z_1/z_0)^t$: even"), "^")):
        ax.plot(points.real, points.imag, marker, linestyle="none",
                color=METHOD_COLORS[method], label=label, markersize=6)
    for p in lerp / np.abs(lerp):
        ax.plot([0, p.real], [0, p.imag], color=METHOD_COLORS["nlerp"],
                linewidth=0.5, alpha=0.5)
    for w, name in ((z0, "$z_0$"), (z1, "$z_1$")):
        ax.annotate(name, (w.real, w.imag), xytext=(6, 6), textcoords="offset points")
    ax.legend(loc="lower left", fontsize="small")
    return ax.figure


def plot_unit_cycle():
    """The cycle i -> j -> k -> i of the quaternion units, as a diagram.

    Along an arrow the product of two units is the third (ij = k, jk = i,
    ki = j); against it, the third with a minus sign (ji = -k, ...), as for
    the cross products of e_x, e_y, e_z.

    Returns
    -------
    Figure
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(4.6, 4.6))
    angles = np.deg2rad([90.0, -30.0, 210.0])   # i at the top, clockwise
    points = np.column_stack([np.cos(angles), np.sin(angles)])
    for n, (name, axis) in enumerate(zip("ijk", "xyz", strict=True)):
        ax.plot(*points[n], "o", markersize=34, color=AXIS_COLORS[n], alpha=0.25)
        ax.text(*points[n], f"${name}$", ha="center", va="center", fontsize=20,
                color=AXIS_COLORS[n])
        ax.text(*(1.38 * points[n]), f"($e_{axis}$)", ha="center", va="center",
                color=AXIS_COLORS[n])
    for n in range(3):
        start, end = points[n], points[(n + 1) % 3]
        ax.annotate("", xy=start + 0.78 * (end - start), xytext=start + 0.22 * (end - start),
                    arrowprops=dict(arrowstyle="-|>", color="black", linewidth=1.6,
                                    mutation_scale=18))
    ax.text(0, -0.95, _("along an arrow: $ij = k,\\ jk = i,\\ ki = j$"), ha="center",
            va="center")
    ax.text(0, -1.25, _("against it: $ji = -k,\\ kj = -i,\\ ik = -j$"), ha="center",
            va="center", color="0.35")
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.4, 1.5)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(_("The cycle of the units (like $e_x \\times e_y = e_z$)"))
    return fig


def animated_png(fig, update, frames, *, artists=(), interval=80, hold=1000, dpi=None,
                 colors=96):
    """Render an animation as an animated PNG (APNG): plays without JavaScript.

    Each frame is drawn with Agg after ``update(frame)``, reduced to one
    palette shared by all frames (no flicker, small files) and written by
    Pillow as an APNG, which browsers animate wherever a PNG shows: JupyterLab
    (trusted or not), the decks, a forge's static notebook view.  Display it
    with ``IPython.display.Image(data=png, format="png", retina=True)``.

    Parameters
    ----------
    fig : Figure
        The figure to animate; ``update`` changes its artists.
    update : callable
        ``update(frame)``, called once per frame before drawing it.
    frames : iterable
        The values passed to ``update``, in order.
    artists : sequence of Artist, optional
        The artists that ``update`` changes.  If given, the rest of the
        figure is drawn once and each frame only redraws these (blitting,
        several times faster for 3-D axes); otherwise every frame is drawn
        in full.
    interval : float
        Milliseconds per frame.
    hold : float
        Milliseconds the last frame stays before the animation loops.
    dpi : float, optional
        Pixels per inch of the frames; default twice the figure's (retina:
        display it with ``retina=True``, at half its pixel size).
    colors : int
        Size of the shared palette (2 to 256).

    Returns
    -------
    bytes
        The APNG file.

    Raises
    ------
    ValueError
        If there are fewer than two frames, or ``colors`` is not in 2..256.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> (line,) = ax.plot([0, 1], [0, 0])
    >>> png = animated_png(fig, lambda k: line.set_ydata([0, k]), range(3))
    >>> png[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
    True
    """
    import io

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    frames = list(frames)
    if len(frames) < 2:
        raise ValueError(f"an animation needs at least two frames, got {len(frames)}")
    if not 2 <= colors <= 256:
        raise ValueError(f"colors must be from 2 to 256, got {colors}")
    dpi = 2 * fig.dpi if dpi is None else dpi
    canvas, shown_dpi = FigureCanvasAgg(fig), fig.dpi
    fig.set_dpi(dpi)
    for artist in artists:
        artist.set_animated(True)  # left out of the full draw: the background
    images = []
    try:
        canvas.draw()
        background = canvas.copy_from_bbox(fig.bbox)
        for frame in frames:
            update(frame)
            if artists:
                canvas.restore_region(background)
                for artist in artists:
                    fig.draw_artist(artist)
            else:
                canvas.draw()
            rgb = Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3])
            if not images:
                palette = rgb.quantize(colors, method=Image.Quantize.MEDIANCUT)
            images.append(rgb.quantize(palette=palette, dither=Image.Dither.NONE))
    finally:  # the figure as it was
        fig.set_dpi(shown_dpi)
        for artist in artists:
            artist.set_animated(False)
    durations = [interval] * (len(images) - 1) + [interval + hold]
    out = io.BytesIO()
    images[0].save(out, format="PNG", save_all=True, append_images=images[1:],
                   duration=durations, loop=0)
    return out.getvalue()


#: Text stand-ins for the font-awesome icons of matplotlib's animation player.
_PLAYER_ICONS = {
    # symbols found in common fonts (DejaVu): the media-control block
    # (U+23ED...) often is not, and shows as empty boxes
    "fast-backward": "⇤", "step-backward": "◁", "play": "▶", "pause": "❚❚",
    "step-forward": "▷", "fast-forward": "⇥", "minus": "−", "plus": "+",
}


def offline_jshtml(anim, **kwargs):
    """``anim.to_jshtml(**kwargs)`` without its one network fetch.

    Matplotlib's JavaScript player links font-awesome from a CDN for its
    button icons; offline the buttons would be blank.  The link is removed
    and each icon replaced by a Unicode symbol, so the notebook output loads
    nothing from the network.

    Returns
    -------
    str
        The player's HTML.
    """
    import re

    html = anim.to_jshtml(**kwargs)
    html = re.sub(r"<link[^>]*font-awesome[^>]*>", "", html, flags=re.S)

    def icon(m):
        if m.group(1) == "play" and m.group(2):  # play backwards
            return "◀"
        return _PLAYER_ICONS.get(m.group(1), "·")

    return re.sub(r'<i class="fa fa-([a-z-]+)( fa-flip-horizontal)?"></i>', icon, html)
