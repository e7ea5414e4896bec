# cython: boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False, language_level=3
"""The log DVS model's per-frame work in compiled code (`dvs.EventCamera`, model "log").

One pass over the pixels, in the order and with the floating-point operations of the numpy
formulation in `tests/test_event_kernels.py`, whose events it reproduces bit for bit: numpy's per-call
overhead on 4096 pixels and ~600 events was most of lane following's sensor time. The noisy
camera's low-pass levels go to `level_events` directly, and its refractory period is
`refractory_keep`, a sequential pass in time order.
"""

import numpy as np

from cython cimport floating
from libc.math cimport fabs, log


def log_events(const floating[::1] frame, double[::1] ref, double[::1] prev, double[::1] prev_gray,
               double log_eps, const double[::1] c_on, const double[::1] c_off, Py_ssize_t width,
               double t0_s, double t1_s):
    """Events of `frame` (flat gray levels, float32 or float64) against the per-pixel log
    reference `ref`, the previous frame's levels `prev` and its gray levels `prev_gray`, all
    three updated in place: (x, y, polarity, t_s) arrays.

    L = ln(I + log_eps); a pixel whose gray level did not change keeps its L without a new log
    (~95% of lane following's pixels per frame). The crossings are `level_events`'.
    """
    cdef Py_ssize_t n_pix = frame.shape[0], i
    cdef double[::1] level = np.empty(n_pix)
    cdef double gray
    if prev_gray.shape[0] != n_pix:
        raise ValueError(f"a frame of {n_pix} pixels against a reference of {prev_gray.shape[0]}: the sensor was reset "
                         "with a frame of another size")
    for i in range(n_pix):
        gray = frame[i]
        level[i] = prev[i] if gray == prev_gray[i] else log(gray + log_eps)
        prev_gray[i] = gray
    return level_events(level, ref, prev, c_on, c_off, width, t0_s, t1_s)


def level_events(const double[::1] level, double[::1] ref, double[::1] prev, const double[::1] c_on,
                 const double[::1] c_off, Py_ssize_t width, double t0_s, double t1_s):
    """Events of the flat log levels `level` against the reference `ref` and the previous
    frame's levels `prev`, both updated in place: (x, y, polarity, t_s) arrays.

    A pixel whose L moved n = floor(|L - ref| / c) thresholds emits n events, c its ON
    threshold `c_on` where L rose, its OFF threshold `c_off` where it fell; the j-th where L
    crosses ref + sign*j*c, its time interpolated linearly between the levels of the two
    frames; then ref += sign*n*c and prev = L.
    """
    cdef Py_ssize_t n_pix = level.shape[0], i, k = 0, total = 0
    cdef long long[::1] count = np.empty(n_pix, np.int64)
    cdef double delta, sign, ref0, span, frac, c, span_t = t1_s - t0_s
    cdef long long n, j
    if not ref.shape[0] == prev.shape[0] == c_on.shape[0] == c_off.shape[0] == n_pix:
        raise ValueError(f"a frame of {n_pix} pixels against a reference of {ref.shape[0]}: the sensor was reset "
                         "with a frame of another size")
    for i in range(n_pix):
        delta = level[i] - ref[i]
        n = <long long>(fabs(delta) / (c_on[i] if delta > 0 else c_off[i]))  # floor: the argument is >= 0
        count[i] = n
        total += n
    xs, ys = np.empty(total, np.int64), np.empty(total, np.int64)
    polarity, times = np.empty(total, np.int8), np.empty(total)
    cdef long long[::1] x = xs, y = ys
    cdef signed char[::1] p = polarity
    cdef double[::1] t = times
    for i in range(n_pix):
        n = count[i]
        if n == 0:
            continue
        delta = level[i] - ref[i]
        if delta > 0:
            sign, c = 1.0, c_on[i]
        else:
            sign, c = -1.0, c_off[i]
        ref0 = ref[i]
        ref[i] = ref0 + sign * <double>n * c
        span = level[i] - prev[i] if level[i] != prev[i] else 1.0
        for j in range(1, n + 1):
            frac = (ref0 + sign * <double>j * c - prev[i]) / span
            frac = 0.0 if frac < 0.0 else (1.0 if frac > 1.0 else frac)
            x[k], y[k], p[k], t[k] = i % width, i // width, <signed char>sign, t0_s + frac * span_t
            k += 1
    prev[:] = level
    return xs, ys, polarity, times


def refractory_keep(const long long[::1] pixel, const double[::1] t_s, const long long[::1] order,
                    double[::1] last_s, double refractory_s):
    """Which events a pixel emits outside its refractory period: visited in time `order`, an
    event at t is kept if t - (its pixel's last kept event, `last_s`, updated) >= refractory_s."""
    cdef Py_ssize_t m = order.shape[0], k, e
    keep = np.zeros(m, np.bool_)
    cdef unsigned char[::1] kept = keep.view(np.uint8)
    for k in range(m):
        e = order[k]
        if t_s[e] - last_s[pixel[e]] >= refractory_s:
            kept[e] = 1
            last_s[pixel[e]] = t_s[e]
    return keep
