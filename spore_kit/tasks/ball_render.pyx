# cython: boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False, language_level=3
"""Reaching's analytic camera frame in compiled code (`reaching.ReachingTask`, renderer "analytic").

One pass over the camera's rays: ~12 numpy calls on 256 rays were 35 us of a control step.
The dot products are summed in order (x, y, z); numpy hands them to BLAS, whose kernel rounds
differently in the last bit of a float64 (tests/test_reaching.py bounds the difference).
"""

from libc.math cimport sqrt


def render_ball(float[::1] frame, const double[:, ::1] rays, double ex, double ey, double ez, double c,
                double ground, double ambient, double diffuse, double lx, double ly, double lz):
    """Overwrite `frame` (one gray level per ray): a ray meets the sphere seen from its centre
    along `(ex, ey, ez)` (the centre-to-eye vector; `c` = |(ex, ey, ez)|^2 - radius^2) when
    disc = b^2 - c > 0, b = ray . (ex, ey, ez); it then shows ambient + diffuse * max(0, n . l),
    n = (ex, ey, ez) - (b + sqrt(disc)) ray the unnormalised normal at the hit point (diffuse
    carries 1/radius); `ground` otherwise."""
    cdef Py_ssize_t i, n = rays.shape[0]
    cdef double b, disc, distance, lit
    if frame.shape[0] != n or rays.shape[1] != 3:
        raise ValueError(f"render_ball: {frame.shape[0]} pixels for {n} rays of {rays.shape[1]} components")
    for i in range(n):
        b = rays[i, 0] * ex + rays[i, 1] * ey + rays[i, 2] * ez
        disc = b * b - c
        if disc > 0:
            distance = b + sqrt(disc)
            lit = (ex - distance * rays[i, 0]) * lx + (ey - distance * rays[i, 1]) * ly + (ez - distance * rays[i, 2]) * lz
            frame[i] = <float>(ambient + diffuse * (lit if lit > 0 else 0.0))
        else:
            frame[i] = <float>ground
