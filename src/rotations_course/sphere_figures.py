"""Figures of notebook 10, *Seeing the sphere*: S³ through its projection.

Built on :mod:`rotations_course.plotting` (the same 3-D axes, frames and
colours as every notebook: x red, y green, z blue); the mathematics is in
:mod:`rotations_course.sphere`.  Each function draws one figure of the
notebook and returns the figure (the APNG helper returns bytes).
"""

from __future__ import annotations

import io

import numpy as np

from rotations import Quaternion, slerp

from . import sphere
from .i18n import _
from .plotting import (
    AXIS_COLORS,
    METHOD_COLORS,
    draw_frame,
    new_3d_axes,
    sphere_path,
    unit_sphere,
)

__all__ = [
    "clip_far",
    "visible_shadow",
    "total_turn",
    "draw_projected",
    "landmarks_figure",
    "slerp_ways_figure",
    "double_cover_figure",
    "double_cover_strip",
    "ribbon",
    "belt_figure",
    "belt_animation",
    "hopf_figure",
]

#: Colour of the long way round (the short way is slerp's colour).
LONG_WAY_COLOR = "tab:orange"


def _pyplot():
    import matplotlib.pyplot as plt

    return plt


def clip_far(points, limit):
    """A copy of ``points`` (N, 3) with the points beyond ``limit`` set to NaN.

    Matplotlib breaks a line at NaN, so a projected circle that runs off to
    infinity is drawn as the part inside the box.
    """
    p = np.array(points, dtype=float)
    far = np.any(np.abs(p) > limit, axis=-1)
    p[far] = np.nan
    return p


def visible_shadow(quaternions, limit):
    """The projections of unit quaternions (N, 4) that fall inside the box.

    Points beyond ``limit``, and ``-1`` itself, become NaN (where a drawn
    line breaks).
    """
    a = np.asarray(quaternions, dtype=float)
    p = np.full(a.shape[:-1] + (3,), np.nan)
    finite = a[..., 0] > -1 + 1e-9
    p[finite] = sphere.project(a[finite])
    return clip_far(p, limit)


def draw_projected(ax, quaternions, limit, **kwargs):
    """Project a path of unit quaternions (N, 4) and draw it inside the box.

    Returns
    -------
    Line3D
    """
    kwargs.setdefault("marker_ends", False)
    return sphere_path(ax, visible_shadow(quaternions, limit), **kwargs)


def _mark(ax, point, text, color="k", marker="o", offset=(0.08, 0.08, 0.08)):
    ax.plot(*point, marker, color=color, markersize=7)
    ax.text(*(np.asarray(point) + offset), text, color=color)


def landmarks_figure(n_circles=3, seed=7, limit=2.0):
    """The landmarks of the projection and a few random great circles.

    The identity at the origin, the half turns on the unit sphere, the
    subgroups ``e^{it}, e^{jt}, e^{kt}`` on the axes (x red, y green,
    z blue), and ``n_circles`` random great circles, which project to
    circles.
    """
    plt = _pyplot()
    fig = plt.figure(figsize=(5.4, 5.4), layout="constrained")
    ax = new_3d_axes(fig=fig, limit=limit, elev=22, azim=35,
                     title=_("S³ projected from −1 onto the pure quaternions"))
    unit_sphere(ax, alpha=0.15)
    t = np.linspace(-np.pi + 0.05, np.pi - 0.05, 401)
    for n, name in enumerate("ijk"):
        path = sphere.one_parameter_subgroup(np.eye(3)[n], t).as_array()
        draw_projected(ax, path, limit, color=AXIS_COLORS[n], linewidth=2,
                       label=_("e^({unit} t): a line along {axis}").format(
                           unit=name, axis="xyz"[n]))
    rng = np.random.default_rng(seed)
    s = np.linspace(0, 2 * np.pi, 721)
    for n in range(n_circles):
        q, r = rng.normal(size=(2, 4))
        circle = sphere.great_circle(q / np.linalg.norm(q), r, s)
        draw_projected(ax, circle, limit, color="0.35", linewidth=1.2,
                       linestyle="--",
                       label=_("random great circles") if n == 0 else None)
    _mark(ax, (0, 0, 0), _("1 (identity)"))
    ax.plot([], [], color="0.55", linewidth=0.8, label=_("unit sphere: half turns"))
    ax.legend(loc="upper left", fontsize="x-small")
    return fig


def slerp_ways_figure(q, r, limit=2.0, n=201):
    """The short and the long way from ``q`` to ``r`` (``q·r < 0``), projected.

    The short way is slerp (which replaces ``r`` by ``-r``), the long way
    ``slerp(q, r, t, shortest=False)``; both are arcs of the one great
    circle through ``q`` and ``r`` (drawn dotted).
    """
    plt = _pyplot()
    t = np.linspace(0, 1, n)
    short = np.rad2deg(2 * np.arccos(min(abs(q.dot(r)), 1.0)))
    fig = plt.figure(figsize=(5.4, 5.4), layout="constrained")
    ax = new_3d_axes(fig=fig, limit=limit, elev=25, azim=-60,
                     title=_("q·r = {dot} < 0: two ways round").format(dot=f"{q.dot(r):.2f}"))
    unit_sphere(ax, alpha=0.12)
    circle = sphere.great_circle(q, r, np.linspace(0, 2 * np.pi, 721))
    draw_projected(ax, circle, limit, color="0.6", linewidth=1, linestyle=":",
                   label=_("the great circle through q and r"))
    draw_projected(ax, slerp(q, r, t).as_array(), limit,
                   color=METHOD_COLORS["slerp"], linewidth=3,
                   label=_("slerp: the short way, to −r ({angle}° turn)").format(
                       angle=f"{short:.0f}"))
    draw_projected(ax, slerp(q, r, t, shortest=False).as_array(), limit,
                   color=LONG_WAY_COLOR, linewidth=3,
                   label=_("no sign flip: the long way, to r ({angle}°)").format(
                       angle=f"{360 - short:.0f}"))
    _mark(ax, sphere.project(q), "q")
    _mark(ax, sphere.project(r), "r", color=LONG_WAY_COLOR)
    _mark(ax, sphere.project(-r), "−r", color="tab:cyan")
    _mark(ax, (0, 0, 0), "1", color="0.4", marker=".")
    ax.legend(loc="upper left", fontsize="x-small")
    return fig


def _double_cover_circle(ax, angle, limit):
    """The plane of 1 and N: the quaternion on its circle and its shadow."""
    half = np.deg2rad(angle) / 2
    s = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(s), np.sin(s), color="0.7", linewidth=1)
    trail = np.linspace(0, half, 200)
    ax.plot(np.cos(trail), np.sin(trail), color=METHOD_COLORS["slerp"],
            linewidth=3, label=_("q from 0° to θ"))
    ax.axvline(0, color=AXIS_COLORS[2], linewidth=2,
               label=_("the pure quaternions (the N axis)"))
    w, y = np.cos(half), np.sin(half)
    # The line from -1 through q, up to the N axis (or the edge of the box).
    reach = 1 / (1 + w) if w > -1 + 1e-9 else np.inf
    stop = min(max(1.0, reach), limit / abs(y) if abs(y) > 1e-12 else np.inf)
    if np.isfinite(stop):
        ax.plot([-1, -1 + stop * (1 + w)], [0, stop * y], color="0.3",
                linestyle="--", linewidth=1, label=_("the line from −1"))
    if np.isfinite(reach) and abs(y * reach) <= limit:
        ax.plot(0, y * reach, "s", color=AXIS_COLORS[2], markersize=8,
                label=_("its shadow, tan(θ/4) = {value}").format(value=f"{y * reach:.2f}"))
    else:
        ax.annotate(_("shadow at ∞"), (0, limit * 0.9), xytext=(0.1, limit * 0.85))
    ax.plot(-1, 0, "o", color="0.3", markersize=6)
    ax.annotate("−1", (-1, 0), xytext=(-1.45, -0.3))
    ax.plot(w, y, "o", color="k", markersize=8, label="q = cos(θ/2) + sin(θ/2) N")
    ax.set(xlim=(-1.6, 1.6), ylim=(-limit, limit), aspect="equal",
           xlabel=_("w (the real part)"), ylabel=_("component along N"),
           title=f"θ = {angle:.0f}°: q = {w:+.2f} {y:+.2f} N")
    ax.legend(loc="lower right", fontsize="x-small")


def double_cover_figure(angle, axis=(0.0, 0.0, 1.0), limit=2.2):
    """Turning by ``angle`` degrees about ``axis``: the quaternion and the frame.

    Left: the plane of ``1`` and ``N`` in R⁴, where ``e^{N θ/2}`` runs on
    the unit circle, with the line from ``-1`` that makes its shadow.
    Right: the frame turned by ``angle``.
    """
    plt = _pyplot()
    fig = plt.figure(figsize=(10, 4.6), layout="constrained")
    left = fig.add_subplot(121)
    _double_cover_circle(left, angle, limit)
    right = new_3d_axes(fig=fig, position=122, limit=1.2,
                        title=_("the frame turned by {angle}° about N").format(
                            angle=f"{angle:.0f}"))
    q = Quaternion.from_axis_angle(axis, np.deg2rad(angle))
    draw_frame(right, np.eye(3), alpha=0.25, linestyle=":")
    draw_frame(right, q, label="'")
    n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    right.plot(*np.stack([-1.1 * n, 1.1 * n]).T, color="k", linewidth=1,
               label=_("the axis N"))
    right.legend(loc="upper left", fontsize="x-small")
    return fig


def double_cover_strip(angles=(0, 180, 360, 540, 720), axis=(0.0, 0.0, 1.0)):
    """A still strip: the frame and ``w`` of the quaternion at several angles."""
    plt = _pyplot()
    fig = plt.figure(figsize=(2.2 * len(angles), 2.9), layout="constrained")
    for n, angle in enumerate(angles):
        ax = new_3d_axes(fig=fig, position=(1, len(angles), n + 1), limit=1.1)
        q = Quaternion.from_axis_angle(axis, np.deg2rad(angle))
        draw_frame(ax, q)
        ax.set_title(f"{angle}°: q = {Quaternion(*np.round(q.as_array(), 9) + 0.0)}")
        ax.set(xticklabels=[], yticklabels=[], zticklabels=[])
    return fig


BELT_WIDTH, BELT_HEIGHT = 0.35, 1.5


def _belt_axes(fig, position):
    """A tall 3-D box for a belt: x, y in [-0.5, 0.5], z in [0, 1.5], equal aspect."""
    ax = new_3d_axes(fig=fig, position=position, limit=0.5, elev=12)
    ax.set_zlim(0, BELT_HEIGHT)
    ax.set_box_aspect((1, 1, BELT_HEIGHT))
    ax.set(xticklabels=[], yticklabels=[], zticks=[0, BELT_HEIGHT])
    return ax


def ribbon(quaternions, width=BELT_WIDTH, height=BELT_HEIGHT):
    """A belt whose frame at height ``z`` is turned by ``q(z)``.

    The belt runs up the z axis from 0 to ``height``; at each height its
    cross-section is the turned x axis, ``± width q.rotate(x)``.

    Returns
    -------
    X, Y, Z : ndarray (2, N)
        The two edges, ready for ``plot_surface``.
    """
    q = np.asarray(quaternions, dtype=float)
    tips = width * Quaternion.from_array(q).rotate([1.0, 0.0, 0.0])
    z = np.linspace(0, height, len(q))
    edge = np.stack([tips, -tips])
    return edge[..., 0], edge[..., 1], edge[..., 2] + z


def _draw_belt(ax, s, n=81):
    loop = sphere.belt_loop(s, np.linspace(0, 1, n))
    X, Y, Z = ribbon(loop)
    ax.plot_surface(X, Y, Z, color="tab:cyan", alpha=0.55, linewidth=0,
                    shade=True)
    ax.plot(X[0], Y[0], Z[0], color=AXIS_COLORS[0], linewidth=1.5)
    ax.plot(X[1], Y[1], Z[1], color="0.3", linewidth=1)
    return total_turn(loop)


def total_turn(loop):
    """The total angle (degrees) a loop of rotations turns through, step by step.

    Each step from ``q`` to ``q'`` turns by ``2 arccos|q·q'|``.
    """
    q = np.asarray(loop, dtype=float)
    dots = np.abs(np.sum(q[1:] * q[:-1], axis=-1))
    return float(np.rad2deg(2 * np.arccos(np.clip(dots, -1, 1)).sum()))


def belt_figure(stages=(1.0, 0.75, 0.5, 0.25, 0.0), limit=2.0):
    """The 720° loop shrunk to nothing: belts (top) and paths in S³ (bottom).

    Each belt is a loop of rotations drawn bottom to top (both ends
    unturned); below, the same loops projected: circles through the
    identity that shrink to it.
    """
    plt = _pyplot()
    k = len(stages)
    fig = plt.figure(figsize=(2.3 * k, 6.0), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=(1.1, 1))
    colors = plt.get_cmap("viridis")(np.linspace(0, 0.9, k))
    t = np.linspace(0, 1, 721)
    for n, s in enumerate(stages):
        ax = _belt_axes(top, (1, k, n + 1))
        angle = _draw_belt(ax, s)
        ax.set_title(_("s = {s}\nturns {angle}° in all").format(s=f"{s:.2f}", angle=f"{angle:.0f}"),
                     color=colors[n])
    ax = bottom.add_subplot(1, 1, 1)
    for n, s in enumerate(stages):
        p = visible_shadow(sphere.belt_loop(s, t), limit)
        ax.plot(p[:, 0], p[:, 2], color=colors[n], label=f"s = {s:.2f}")
    ax.plot(0, 0, "o", color="k", label=_("1, the identity"))
    ax.set(xlim=(-limit, limit), ylim=(-limit, limit), aspect="equal",
           xlabel="x", ylabel="z",
           title=_("the same loops in S³, projected (in the plane y = 0)"))
    ax.legend(loc="center left", fontsize="x-small", bbox_to_anchor=(1.02, 0.5))
    return fig


def belt_animation(n_frames=16, size=3.0, dpi=80, duration=120):
    """An animated PNG (APNG) of the belt trick: bytes, playable without a kernel.

    The belt goes from the 720° loop (``s = 1``) to no turn at all and back.
    Each frame is drawn by matplotlib, reduced to 64 colours and stored by
    Pillow as one APNG.

    Returns
    -------
    bytes
        A PNG file (display with ``IPython.display.Image(data=..., format="png")``).
    """
    from PIL import Image

    plt = _pyplot()
    half = np.linspace(1, 0, n_frames // 2)
    stages = np.concatenate([half, half[::-1][1:-1]])
    frames = []
    for s in stages:
        fig = plt.figure(figsize=(size, size * 1.25), dpi=dpi)
        ax = _belt_axes(fig, 111)
        angle = _draw_belt(ax, float(s))
        ax.set_title(_("s = {s}: {angle}° in all").format(s=f"{s:.2f}", angle=f"{angle:3.0f}"))
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=dpi)
        plt.close(fig)
        buf.seek(0)
        frames.append(Image.open(buf).convert("RGB").quantize(colors=64))
    out = io.BytesIO()
    frames[0].save(out, format="PNG", save_all=True, append_images=frames[1:],
                   duration=duration, loop=0)
    return out.getvalue()


def hopf_figure(polar_angle=3 * np.pi / 4, n_fibres=8, a=(0.0, 0.0, 1.0),
                limit=2.0):
    """Hopf fibres over a circle of directions: linked circles on a torus.

    Left: the directions ``b`` on the unit sphere (a circle at
    ``polar_angle`` from ``a``, and ``±a``).  Right: the fibres over them,
    each the great circle of quaternions turning ``a`` to that ``b``,
    projected (the fibre over ``a`` passes through ``-1``: the z axis).
    """
    plt = _pyplot()
    fig = plt.figure(figsize=(10, 5), layout="constrained")
    left = new_3d_axes(fig=fig, position=121, limit=1.2,
                       title=_("directions b = q a q* (a = z)"))
    right = new_3d_axes(fig=fig, position=122, limit=limit,
                        title=_("their fibres in S³, projected"))
    unit_sphere(left, alpha=0.12)
    colors = plt.get_cmap("plasma")(np.linspace(0, 0.85, n_fibres))
    t = np.linspace(0, 2 * np.pi, 721)
    for n, phi in enumerate(np.linspace(0, 2 * np.pi, n_fibres, endpoint=False)):
        b = np.array([np.sin(polar_angle) * np.cos(phi),
                      np.sin(polar_angle) * np.sin(phi), np.cos(polar_angle)])
        left.plot(*b, "o", color=colors[n], markersize=7)
        draw_projected(right, sphere.fibre(a, b, t).as_array(), limit,
                       color=colors[n], linewidth=1.8)
    a = np.asarray(a, dtype=float)
    for b, color, name in ((a, AXIS_COLORS[2], "b = a"), (-a, "k", "b = −a")):
        left.plot(*b, "s", color=color, markersize=7, label=name)
        draw_projected(right, sphere.fibre(a, b, t).as_array(), limit,
                       color=color, linewidth=2.5,
                       label=_("fibre over {direction}").format(direction=name))
    left.legend(loc="upper left", fontsize="x-small")
    right.legend(loc="upper left", fontsize="x-small")
    return fig
