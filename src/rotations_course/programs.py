"""Formulas written as straight-line programs, whose steps are counted.

A :class:`Program` stores every step in fresh symbols.  SymPy simplifies
as it builds (``2*(x + y)`` becomes ``2*x + 2*y``, ``a*b + b*a`` becomes
``2*a*b``), so counting one big expression can count a different
computation from the one written; a step on fresh symbols cannot be merged
with the next.  The builders, all named ``*_program`` (and
:func:`conversion_programs`, a dict of them), run the library's own
formulas (:mod:`rotations._kernels`, :class:`rotations.Quaternion`) on
symbols, passing ``Program.let`` to record their steps: what notebooks 08
and 09 count is the code that computes.
"""

from __future__ import annotations

from dataclasses import dataclass

from rotations._kernels import quaternion_to_matrix, rotate_vector
from rotations.quaternion import Quaternion

from .i18n import N_, _
from .opcount import OpCount, _expressions, count_ops
from .written_out import _gram_schmidt_columns

__all__ = [
    "Step",
    "Program",
    "quaternion_composition_program",
    "matrix_composition_program",
    "matrix_vector_program",
    "rotation_two_products_program",
    "rotation_sandwich_program",
    "rotation_cross_form_program",
    "quaternion_to_matrix_program",
    "quaternion_normalization_program",
    "gram_schmidt_program",
    "rotation_vector_unpacking_program",
    "quaternion_to_euler_program",
    "quaternion_to_axis_angle_program",
    "quaternion_to_rotation_vector_program",
    "conversion_programs",
]


@dataclass(frozen=True)
class Step:
    """One line of a :class:`Program`: ``symbols = exprs``, and what it costs."""

    name: str
    symbols: tuple
    exprs: tuple
    cost: OpCount


class Program:
    """A formula written as steps, each stored in fresh symbols.

    Each step is counted on its own with ``count_ops(..., shared=True)``, so
    a value used twice within a step is computed once, and SymPy cannot
    merge (or distribute) one step into the next.

    Parameters
    ----------
    title : str
        Shown translated (see :mod:`rotations_course.i18n`) when the course's
        programs mark it with ``N_``.
    inputs : sequence of SymPy symbols
        The input variables (for :meth:`evaluate`).
    doubling : ``"mul"`` or ``"add"``
        Passed to :func:`count_ops`.

    Examples
    --------
    >>> import sympy
    >>> x, y = sympy.symbols("x y")
    >>> p = Program("2 (x + y)", [x, y])
    >>> s = p.let("s", x + y)
    >>> r = p.let("r", 2 * s)
    >>> print(p.cost)
    1 mul + 1 add
    >>> p.evaluate({x: 1.0, y: 2.5})
    [7.0]
    """

    def __init__(self, title, inputs=(), doubling="mul"):
        self._title = title
        self.inputs = tuple(inputs)
        self.doubling = doubling
        self.steps = []

    @property
    def title(self):
        """The title, in the current language."""
        return _(self._title)

    def let(self, name, exprs):
        """Record the step ``name = exprs`` and return its fresh symbol(s).

        ``exprs`` may be one expression (one symbol is returned) or a
        sequence, a SymPy Matrix or a Quaternion (a tuple is returned).
        """
        import sympy

        single = not isinstance(exprs, (list, tuple, sympy.MatrixBase, Quaternion))
        items = tuple(_expressions(exprs))
        if single:
            syms = (sympy.Dummy(name),)
        else:
            syms = tuple(sympy.Dummy(f"{name}{i}") for i in range(len(items)))
        cost = count_ops(items, shared=True, doubling=self.doubling)
        self.steps.append(Step(name, syms, items, cost))
        return syms[0] if single else syms

    @property
    def cost(self):
        """The total :class:`OpCount` of all steps."""
        return sum((s.cost for s in self.steps), OpCount())

    @property
    def outputs(self):
        """The symbols of the last step."""
        return self.steps[-1].symbols if self.steps else ()

    def evaluate(self, values):
        """Run the program on numbers; return the values of the last step.

        ``values`` maps every input symbol to a number.
        """
        import sympy

        env = dict(values)
        missing = [s for s in self.inputs if s not in env]
        if missing:
            raise ValueError(f"no value given for {', '.join(map(str, missing))}")
        result = []
        for step in self.steps:
            result = [float(sympy.sympify(e).xreplace(env).evalf()) for e in step.exprs]
            env.update(zip(step.symbols, (sympy.Float(r) for r in result), strict=True))
        return result

    def table(self):
        """One line per step: its name, its size and what it costs."""
        lines = [_("{title}:").format(title=self.title)]
        total = _("total")
        width = max([len(total)] + [len(s.name) for s in self.steps])
        sizes = [(_("{n} values") if len(s.exprs) > 1 else _("{n} value ")).format(
            n=f"{len(s.exprs):2d}") for s in self.steps]
        size_width = max([9] + [len(size) for size in sizes])
        for s, size in zip(self.steps, sizes, strict=True):
            lines.append(f"  {s.name:<{width}}  {size:<{size_width}}  {s.cost}")
        lines.append(f"  {total:<{width}}  {'':{size_width}s}  {self.cost}")
        return "\n".join(lines)

    def __repr__(self):
        return f"<Program {self.title!r}: {self.cost}>"


def _symbols(names):
    import sympy

    return sympy.symbols(names, real=True)


def quaternion_composition_program(doubling="mul"):
    """The Hamilton product ``p q`` of two quaternions of distinct symbols."""
    p, q = _symbols("p0:4"), _symbols("q0:4")
    prog = Program(N_("quaternion composition p q"), p + q, doubling)
    prog.let("r", Quaternion(*p) * Quaternion(*q))
    return prog


def matrix_composition_program(doubling="mul"):
    """The product ``A B`` of two 3x3 matrices of distinct symbols.

    A general rotation matrix has nine non-zero entries, so nine symbols
    each is the honest model (products of ``rot_x``, ``rot_y``, ``rot_z``
    with their zeros are special cases).
    """
    import sympy

    a, b = _symbols("a0:9"), _symbols("b0:9")
    prog = Program(N_("matrix composition A B"), a + b, doubling)
    prog.let("C", sympy.Matrix(3, 3, a) * sympy.Matrix(3, 3, b))
    return prog


def matrix_vector_program(doubling="mul"):
    """The product ``R v`` of a 3x3 matrix and a vector."""
    import sympy

    r, v = _symbols("r0:9"), _symbols("v0:3")
    prog = Program(N_("matrix times vector R v"), r + v, doubling)
    prog.let("Rv", sympy.Matrix(3, 3, r) * sympy.Matrix(v))
    return prog


def rotation_two_products_program(doubling="mul"):
    """``q (s + v) q*`` as two general Hamilton products (nothing exploited)."""
    q, u = _symbols("w x y z"), _symbols("s v0:3")
    Q = Quaternion(*q)
    prog = Program(N_("q v q* as two full products"), q + u, doubling)
    t = prog.let("t", Q * Quaternion(*u))
    prog.let("r", Quaternion(*t) * Q.conjugate())
    return prog


def rotation_sandwich_program(doubling="mul"):
    """``q (0 + v) q*`` with the zero scalar of ``0 + v`` used, vector part only."""
    q, v = _symbols("w x y z"), _symbols("v0:3")
    Q = Quaternion(*q)
    prog = Program(N_("q (0 + v) q*, zeros used"), q + v, doubling)
    t = prog.let("t", Q * Quaternion.pure(v))
    prog.let("r", list((Quaternion(*t) * Q.conjugate()).vector))
    return prog


def rotation_cross_form_program(doubling="mul"):
    """The best form of ``q v q*``: ``v + w t + u x t``, ``t = 2 u x v``.

    The steps of :func:`rotations._kernels.rotate_vector`, the code of
    :meth:`Quaternion.rotate`, recorded on symbols.
    """
    q, v = _symbols("w x y z"), _symbols("v0:3")
    prog = Program(N_("q v q* as v + w t + u x t"), q + v, doubling)
    rotate_vector(q, v, let=prog.let)
    return prog


def quaternion_to_matrix_program(doubling="mul"):
    """The matrix of a unit quaternion, as the library computes it: 13 mul + 13 add.

    The steps of :func:`rotations._kernels.quaternion_to_matrix` (the code
    of :meth:`Quaternion.to_matrix`), recorded on symbols: ``2x, 2y, 2z``;
    the ten products ``ww, ..., xy2 = x (2y), ...``; the four sums the
    diagonal shares; the nine entries by additions only.  (SymPy would
    distribute the 2 of ``2 (x y - w z)`` into each term, hence the steps.)
    """
    q = _symbols("w x y z")
    prog = Program(N_("quaternion to matrix"), q, doubling)
    quaternion_to_matrix(q, let=prog.let)
    return prog


def quaternion_normalization_program(doubling="mul"):
    """``q / |q|`` from :meth:`Quaternion.normalized`."""
    q = _symbols("w x y z")
    prog = Program(N_("quaternion normalisation q / |q|"), q, doubling)
    prog.let("n", Quaternion(*q).normalized())
    return prog


def gram_schmidt_program(doubling="mul"):
    """The steps of :func:`gram_schmidt` on a matrix of symbols."""
    m = _symbols("m0:9")
    prog = Program(N_("matrix re-orthonormalisation (Gram-Schmidt)"), m, doubling)
    c0 = [m[3 * i + 0] for i in range(3)]
    c1 = [m[3 * i + 1] for i in range(3)]
    _gram_schmidt_columns(c0, c1, prog.let)
    return prog


def rotation_vector_unpacking_program(doubling="mul"):
    """From a rotation vector ``r = angle * axis`` to the quaternion, in its best form.

    The footnote of the slide "Coût mémoire": three numbers suffice, but
    before use the angle ``theta = |r|`` must be recovered (a square root),
    and the quaternion ``(cos(theta/2), (sin(theta/2) / theta) r)`` needs a
    sine, a cosine and one division on top; the axis ``r / theta`` itself
    is never needed (three divisions saved).  At ``r = 0`` the factor
    ``sin(theta/2) / theta`` has the limit 1/2 (a program would switch to
    its series there): the map from ``r`` to ``q`` is smooth, the division
    is an artefact of the formula.
    """
    import sympy

    r = _symbols("r0:3")
    prog = Program(N_("rotation vector to quaternion"), r, doubling)
    theta = prog.let("angle", sympy.sqrt(sum(c * c for c in r)))
    half = prog.let("half", theta / 2)
    c, s = prog.let("cos, sin", [sympy.cos(half), sympy.sin(half)])
    k = prog.let("k", s / theta)
    prog.let("q", [c, *(k * ri for ri in r)])
    return prog


def quaternion_to_euler_program(doubling="mul"):
    """From a unit quaternion to its ZYX angles (yaw, pitch, roll), textbook formulas.

    ``yaw = atan2(2(w z + x y), 1 - 2(y^2 + z^2))``,
    ``pitch = asin(2(w y - x z))``,
    ``roll = atan2(2(w x + y z), 1 - 2(x^2 + y^2))``, away from the lock
    (:func:`rotations.quaternion_to_euler` computes the same angles by the
    general method of Bernardes and Viollet, and handles the lock).
    """
    import sympy

    w, x, y, z = q = _symbols("w x y z")
    prog = Program(N_("quaternion to ZYX angles"), q, doubling)
    s = prog.let("sums", [w * z + x * y, w * y - x * z, w * x + y * z,
                          y * y + z * z, x * x + y * y])
    d = prog.let("twice", [2 * e for e in s])
    prog.let("angles", [sympy.atan2(d[0], 1 - d[3]), sympy.asin(d[1]),
                        sympy.atan2(d[2], 1 - d[4])])
    return prog


def _half_angle_steps(prog, q):
    import sympy

    w, *u = q
    s = prog.let("|u|", sympy.sqrt(sum(c * c for c in u)))
    angle = prog.let("angle", 2 * sympy.atan2(s, w))
    return u, s, angle


def quaternion_to_axis_angle_program(doubling="mul"):
    """From a unit quaternion ``w + u`` to its axis ``u / |u|`` and angle ``2 atan2(|u|, w)``."""
    q = _symbols("w x y z")
    prog = Program(N_("quaternion to axis and angle"), q, doubling)
    u, s, angle = _half_angle_steps(prog, q)
    k = prog.let("k", 1 / s)
    prog.let("axis, angle", [*(k * c for c in u), angle])
    return prog


def quaternion_to_rotation_vector_program(doubling="mul"):
    """From a unit quaternion ``w + u`` to ``r = angle * u / |u|``, angle ``2 atan2(|u|, w)``."""
    q = _symbols("w x y z")
    prog = Program(N_("quaternion to rotation vector"), q, doubling)
    u, s, angle = _half_angle_steps(prog, q)
    k = prog.let("k", angle / s)
    prog.let("r", [k * c for c in u])
    return prog


def _single_step(title, inputs, value, doubling):
    prog = Program(title, inputs, doubling)
    prog.let("out", value)
    return prog


def conversion_programs(doubling="mul"):
    """The conversions to and from a quaternion (or a matrix) that notebook 09 counts.

    Returns
    -------
    dict ``name -> Program``, with the names ``"Euler -> q"``,
    ``"Euler -> R"``, ``"axis-angle -> q"``, ``"rot. vector -> q"``,
    ``"q -> Euler"``, ``"q -> axis-angle"``, ``"q -> rot. vector"`` (Euler
    angles are ZYX).  The conversions from Euler angles and from axis-angle
    are the module's own (:func:`rotations.euler_to_quaternion`,
    :func:`rotations.euler_to_matrix`, :meth:`Quaternion.from_axis_angle`),
    counted in one step with shared subexpressions.
    """
    from rotations.euler import euler_to_matrix, euler_to_quaternion

    angles = _symbols("psi theta phi")
    *axis, alpha = _symbols("n0:3 alpha")
    return {
        "Euler -> q": _single_step(N_("ZYX angles to quaternion"), angles,
                                   euler_to_quaternion(angles, "ZYX"), doubling),
        "Euler -> R": _single_step(N_("ZYX angles to matrix"), angles,
                                   euler_to_matrix(angles, "ZYX"), doubling),
        "axis-angle -> q": _single_step(
            N_("axis and angle to quaternion"), (*axis, alpha),
            Quaternion.from_axis_angle(axis, alpha, normalize=False), doubling),
        "rot. vector -> q": rotation_vector_unpacking_program(doubling),
        "q -> Euler": quaternion_to_euler_program(doubling),
        "q -> axis-angle": quaternion_to_axis_angle_program(doubling),
        "q -> rot. vector": quaternion_to_rotation_vector_program(doubling),
    }
