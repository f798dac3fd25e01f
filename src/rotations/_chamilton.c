/*
 * rotations._chamilton: the Hamilton product of quaternion rows in one pass.
 *
 * An optional compiled helper of rotations.batch.multiply.  When it is not
 * built (no C compiler at install time), batch.multiply uses its NumPy path
 * (quaternions as pairs of complex numbers, in blocks).  Both are checked
 * against the textbook Quaternion class in tests/test_batch.py.
 *
 * Conventions: scalar first, a row is (w, x, y, z); Hamilton's rules
 * i^2 = j^2 = k^2 = ijk = -1.  The product p q of p = (w1, v1) and
 * q = (w2, v2) is (w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2).
 *
 * The arrays come through the buffer protocol, so this file needs only
 * Python's headers (not NumPy's).  The wrapper in batch.py hands over
 * C-contiguous float64 arrays with checked shapes; this file checks them
 * again, so that a wrong call raises ValueError instead of reading past a
 * buffer.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <string.h>

/* Get a C-contiguous buffer of float64 numbers. */
static int
get_doubles(PyObject *obj, Py_buffer *view, int writable, const char *name)
{
    int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT;
    if (writable) {
        flags |= PyBUF_WRITABLE;
    }
    if (PyObject_GetBuffer(obj, view, flags) < 0) {
        return -1;
    }
    if (view->itemsize != 8 || view->format == NULL
        || strcmp(view->format, "d") != 0) {
        PyErr_Format(PyExc_ValueError,
                     "%s must hold float64 numbers (format 'd'), got format '%s'",
                     name, view->format ? view->format : "?");
        PyBuffer_Release(view);
        return -1;
    }
    if (view->len % 32 != 0) {
        PyErr_Format(PyExc_ValueError,
                     "%s must hold whole quaternions (4 numbers each), "
                     "got %zd numbers", name, view->len / 8);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

PyDoc_STRVAR(multiply_doc,
"multiply(p, q, out)\n"
"\n"
"Write the Hamilton products p[n] q[n] into out[n], row by row.\n"
"\n"
"p, q and out are C-contiguous float64 buffers of quaternions (w, x, y, z);\n"
"p or q may be a single quaternion (4 numbers), used for every row.  out may\n"
"be p or q itself (each row is read whole before it is written).");

static PyObject *
multiply(PyObject *Py_UNUSED(self), PyObject *args)
{
    PyObject *p_obj, *q_obj, *out_obj;
    Py_buffer p, q, out;
    if (!PyArg_ParseTuple(args, "OOO:multiply", &p_obj, &q_obj, &out_obj)) {
        return NULL;
    }
    if (get_doubles(p_obj, &p, 0, "p") < 0) {
        return NULL;
    }
    if (get_doubles(q_obj, &q, 0, "q") < 0) {
        PyBuffer_Release(&p);
        return NULL;
    }
    if (get_doubles(out_obj, &out, 1, "out") < 0) {
        PyBuffer_Release(&p);
        PyBuffer_Release(&q);
        return NULL;
    }
    Py_ssize_t n = out.len / 32;
    if ((p.len != out.len && p.len != 32) || (q.len != out.len && q.len != 32)) {
        PyErr_Format(PyExc_ValueError,
                     "p and q must have the rows of out (%zd) or be a single "
                     "quaternion, got %zd and %zd rows",
                     n, p.len / 32, q.len / 32);
        PyBuffer_Release(&p);
        PyBuffer_Release(&q);
        PyBuffer_Release(&out);
        return NULL;
    }
    const double *a = (const double *)p.buf;
    const double *b = (const double *)q.buf;
    double *r = (double *)out.buf;
    const Py_ssize_t sa = (p.len == 32) ? 0 : 4;
    const Py_ssize_t sb = (q.len == 32) ? 0 : 4;

    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t i = 0; i < n; i++, a += sa, b += sb, r += 4) {
        const double w1 = a[0], x1 = a[1], y1 = a[2], z1 = a[3];
        const double w2 = b[0], x2 = b[1], y2 = b[2], z2 = b[3];
        r[0] = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2;
        r[1] = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2;
        r[2] = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2;
        r[3] = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2;
    }
    Py_END_ALLOW_THREADS

    PyBuffer_Release(&p);
    PyBuffer_Release(&q);
    PyBuffer_Release(&out);
    Py_RETURN_NONE;
}

PyDoc_STRVAR(module_doc,
"The compiled kernel of rotations.batch.multiply (optional).\n"
"\n"
"Built at install time when a C compiler is present; without it\n"
"rotations.batch.multiply uses its NumPy path (rotations.batch.KERNEL says\n"
"which).  Call batch.multiply, which checks and converts its arguments; this\n"
"module reads C-contiguous float64 buffers only.\n"
"\n"
">>> import numpy as np\n"
">>> from rotations import _chamilton\n"
">>> i, j, out = np.array([0., 1, 0, 0]), np.array([0., 0, 1, 0]), np.empty(4)\n"
">>> _chamilton.multiply(i, j, out)         # i j = k\n"
">>> out\n"
"array([0., 0., 0., 1.])\n");

static PyMethodDef methods[] = {
    {"multiply", multiply, METH_VARARGS, multiply_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT,
    "rotations._chamilton",
    module_doc,
    -1,
    methods,
    NULL,
    NULL,
    NULL,
    NULL,
};

PyMODINIT_FUNC
PyInit__chamilton(void)
{
    return PyModule_Create(&module);
}
