# cython: boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False, language_level=3
"""The log DVS model's per-frame work in compiled code (`dvs.EventCamera`, model "log").

With the floating-point operations of the numpy formulation in `tests/test_event_kernels.py`,
whose events it reproduces bit for bit: numpy's per-call overhead on 4096 pixels and ~600
events was most of lane following's sensor time. One pass over the pixels finds each one's
level and threshold count and keeps the few that fire; a second pass over those alone writes
their events. The noisy camera's low-pass levels go to `level_events` directly, and its
refractory period is `refractory_keep`, a sequential pass in time order.
"""

import numpy as np

from cython cimport floating
from libc.math cimport fabs, log


def log_events(frame, double[::1] ref, double[::1] prev, double[::1] prev_gray, double log_eps,
               const double[::1] c_on, const double[::1] c_off, Py_ssize_t width, double t0_s, double t1_s):
    """Events of `frame` (flat gray levels, float32 or float64) against the per-pixel log
    reference `ref`, the previous frame's levels `prev` and its gray levels `prev_gray`, all
    three updated in place: (x, y, polarity, t_s) arrays.

    L = ln(I + log_eps); a pixel whose gray level did not change keeps its L without a new log
    (~95% of lane following's pixels per frame). The crossings are `level_events`'.
    """
    cdef Frame f
    _begin(&f, frame.shape[0], prev_gray.shape[0], ref, prev, c_on, c_off)
    # the frame's type chosen here, not by a fused def's dispatcher (a few us per call)
    if frame.dtype.char == "f":  # float32
        _levels[float](frame, prev_gray, log_eps, &f)
    else:
        _levels[double](frame, prev_gray, log_eps, &f)
    return _events(&f, width, t0_s, t1_s)


def level_events(const double[::1] level, double[::1] ref, double[::1] prev, const double[::1] c_on,
                 const double[::1] c_off, Py_ssize_t width, double t0_s, double t1_s):
    """Events of the flat log levels `level` against the reference `ref` and the previous
    frame's levels `prev`, both updated in place: (x, y, polarity, t_s) arrays.

    A pixel whose L moved n = floor(|L - ref| / c) thresholds emits n events, c its ON
    threshold `c_on` where L rose, its OFF threshold `c_off` where it fell; the j-th where L
    crosses ref + sign*j*c, its time interpolated linearly between the levels of the two
    frames; then ref += sign*n*c and prev = L.
    """
    cdef Frame f
    cdef Py_ssize_t i
    _begin(&f, level.shape[0], level.shape[0], ref, prev, c_on, c_off)
    for i in range(level.shape[0]):
        _mark(&f, i, level[i])
    return _events(&f, width, t0_s, t1_s)


cdef struct Frame:
    # one frame's pass: the sensor's per-pixel arrays, and the pixels that fire (`_mark`)
    double* ref
    double* prev
    const double* c_on
    const double* c_off
    long long* fired  # their indices, in pixel order
    double* was  # their previous levels (prev holds the new ones)
    Py_ssize_t n_fired, total  # pixels that fire, events


# each frame's scratch for the firing pixels, grown on demand (the kernels hold no other state)
_fired = np.empty(0, np.int64)
_was = np.empty(0)


cdef _begin(Frame* f, Py_ssize_t n_pix, Py_ssize_t n_gray, double[::1] ref, double[::1] prev, const double[::1] c_on,
            const double[::1] c_off):
    """`f` for a frame of `n_pix` pixels (`n_gray` the previous gray levels' count), no pixel
    marked yet; a sensor reset with a frame of another size is refused."""
    global _fired, _was
    if not n_pix == n_gray == ref.shape[0] == prev.shape[0] == c_on.shape[0] == c_off.shape[0] or n_pix == 0:
        raise ValueError(f"a frame of {n_pix} pixels against a reference of {ref.shape[0]}: the sensor was reset "
                         "with a frame of another size")
    if _fired.shape[0] < n_pix:
        _fired, _was = np.empty(n_pix, np.int64), np.empty(n_pix)
    cdef long long[::1] fired = _fired
    cdef double[::1] was = _was
    f.ref, f.prev, f.c_on, f.c_off = &ref[0], &prev[0], &c_on[0], &c_off[0]
    f.fired, f.was, f.n_fired, f.total = &fired[0], &was[0], 0, 0


cdef inline void _mark(Frame* f, Py_ssize_t i, double level) noexcept nogil:
    """Pixel i's new level: n = floor(|L - ref|/c) counted, the pixel kept if n > 0, prev = L.
    |L - ref| < c means n = 0 without the division: the quotient of two doubles a < c rounds
    below 1."""
    cdef double delta = level - f.ref[i]
    cdef double mag = fabs(delta), c = f.c_on[i] if delta > 0 else f.c_off[i]
    if not mag < c:
        f.total += <long long>(mag / c)  # floor: the argument is >= 0
        f.fired[f.n_fired], f.was[f.n_fired] = i, f.prev[i]
        f.n_fired += 1
    f.prev[i] = level


cdef _levels(const floating[::1] frame, double[::1] prev_gray, double log_eps, Frame* f):
    """Each pixel's L (the previous one where its gray level is unchanged) to `_mark`;
    `prev_gray` updated."""
    cdef Py_ssize_t n_pix = frame.shape[0], i
    cdef double gray
    for i in range(n_pix):
        gray = frame[i]
        _mark(f, i, f.prev[i] if gray == prev_gray[i] else log(gray + log_eps))
        prev_gray[i] = gray


# no events: the same four empty arrays every time, read-only (the callers only read them)
_NONE = (np.empty(0, np.int64), np.empty(0, np.int64), np.empty(0, np.int8), np.empty(0))
for _a in _NONE:
    _a.flags.writeable = False


cdef tuple _events(Frame* f, Py_ssize_t width, double t0_s, double t1_s):
    """The events of the pixels `_mark` kept, pixel by pixel; their ref += sign*n*c."""
    cdef Py_ssize_t m, i, k = 0
    cdef double level, delta, sign, ref0, span, frac, c, span_t = t1_s - t0_s
    cdef long long n, j, xi, yi
    if f.total == 0:
        return _NONE
    xs, ys = np.empty(f.total, np.int64), np.empty(f.total, np.int64)
    polarity, times = np.empty(f.total, np.int8), np.empty(f.total)
    cdef long long[::1] x = xs, y = ys
    cdef signed char[::1] p = polarity
    cdef double[::1] t = times
    for m in range(f.n_fired):
        i = f.fired[m]
        level, ref0 = f.prev[i], f.ref[i]
        delta = level - ref0
        if delta > 0:
            sign, c = 1.0, f.c_on[i]
        else:
            sign, c = -1.0, f.c_off[i]
        n = <long long>(fabs(delta) / c)
        f.ref[i] = ref0 + sign * <double>n * c
        span = level - f.was[m] if level != f.was[m] else 1.0
        xi, yi = i % width, i // width
        for j in range(1, n + 1):
            frac = (ref0 + sign * <double>j * c - f.was[m]) / span
            frac = 0.0 if frac < 0.0 else (1.0 if frac > 1.0 else frac)
            x[k], y[k], p[k], t[k] = xi, yi, <signed char>sign, t0_s + frac * span_t
            k += 1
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
