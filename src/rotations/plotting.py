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

from .euler import parse_sequence
from .matrices import rot_axis

__all__ = [
    "AXIS_COLORS",
    "METHOD_COLORS",
    "new_3d_axes",
    "draw_frame",
    "unit_sphere",
    "sphere_path",
    "gimbal_rings",
    "draw_gimbal",
    "draw_skeleton",
    "new_complex_axes",
    "draw_complex",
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
}


def _pyplot():
    import matplotlib.pyplot as plt

    return plt


def new_3d_axes(ax=None, *, title=None, limit=1.2, figsize=(5, 5), elev=20, azim=35,
                fig=None, position=111):
    """A 3-D axes with equal aspect, labelled x, y, z, limits ``[-limit, limit]``.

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
    from .quaternion import Quaternion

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


def unit_sphere(ax, alpha=0.12, color="0.6", resolution=24):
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


def gimbal_rings(angles, seq="ZYX", radii=(1.0, 0.82, 0.64), n_points=97):
    """The geometry of a three-ring gimbal set to Euler ``angles``.

    Ring ``n`` turns with the first ``n`` rotations of the (intrinsic)
    sequence.  It is fixed to the axle of its own rotation and carries the
    axle of the next one, so it lies in the plane of those two axes.  An
    extrinsic sequence ``"abc"`` is the gimbal of intrinsic ``"CBA"`` with the
    angles reversed.

    Returns
    -------
    dict
        ``"rings"``: array (3, n_points, 3), the circles from outer to inner;
        ``"normals"``: array (3, 3), unit normal of each ring's plane;
        ``"axles"``: array (3, 3), the unit axle of each ring's rotation;
        ``"axes"``: the axis index (0, 1, 2) each ring turns about.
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
        carried = axes[n + 1] if n < 2 else 3 - axes[2] - axes[1]
        if carried == own:  # cannot happen for valid sequences; kept for safety
            carried = (own + 1) % 3
        u, v = frame @ eye[own], frame @ eye[carried]
        rings.append(radii[n] * (np.outer(np.cos(s), u) + np.outer(np.sin(s), v)))
        normals.append(np.cross(u, v))
        axles.append(u)
    return {
        "rings": np.array(rings),
        "normals": np.array(normals),
        "axles": np.array(axles),
        "axes": tuple(axes),
    }


def draw_gimbal(ax, angles, seq="ZYX", radii=(1.0, 0.82, 0.64), linewidth=3.0):
    """Draw the three nested rings of a gimbal set to Euler ``angles``.

    Each ring is coloured by the axis it turns about (x red, y green, z
    blue) and drawn with its axle.  At a gimbal lock (pitch +-90 degrees for
    Tait-Bryan sequences) the outer and middle rings are coplanar.

    Returns
    -------
    dict
        ``"rings"``: the three ring lines; ``"axles"``: the three axle
        lines; ``"geometry"``: the output of :func:`gimbal_rings`.
    """
    geo = gimbal_rings(angles, seq, radii=radii)
    ring_lines, axle_lines = [], []
    names = ("outer", "middle", "inner")
    for n in range(3):
        color = AXIS_COLORS[geo["axes"][n]]
        p = geo["rings"][n]
        (line,) = ax.plot(p[:, 0], p[:, 1], p[:, 2], color=color, linewidth=linewidth,
                          label=f"{names[n]} ring (about {'xyz'[geo['axes'][n]]})")
        ring_lines.append(line)
        a = geo["axles"][n] * radii[n] * 1.15
        (axle,) = ax.plot([-a[0], a[0]], [-a[1], a[1]], [-a[2], a[2]], color=color,
                          linewidth=1.2, linestyle="--")
        axle_lines.append(axle)
    return {"rings": ring_lines, "axles": axle_lines, "geometry": geo}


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


def new_complex_axes(ax=None, *, limit=1.6, title=None, unit_circle=True, figsize=(4.5, 4.5)):
    """A 2-D axes for the complex plane: Re and Im labelled, equal aspect.

    Returns
    -------
    Axes
    """
    if ax is None:
        _, ax = _pyplot().subplots(figsize=figsize)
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
