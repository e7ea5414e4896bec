# cython: boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False, language_level=3
"""Events -> spike counts per (network step, input neuron) in compiled code (`base.Encoder.encode`).

Integer work, so it equals the numpy formulation exactly; it replaces ~8 numpy calls per
control step whose overhead was an encoder's whole cost. `event_steps` gives the step of each
event by the same formula, for code that must bin as the encoder does (the event recorder).
"""

import numpy as np


cdef inline long long _step(double t, double t0_s, double dt_s, long long last) nogil:
    """The step of time t in the interval from t0_s: floor((t - t0_s)/dt_s) (times are >=
    t0_s), an event at the interval's end in the last step."""
    cdef long long step = <long long>((t - t0_s) / dt_s + 1e-9)
    return step if step < last else last


def event_steps(const double[::1] t_s, double t0_s, double dt_s, Py_ssize_t steps):
    """The network step (0 .. steps-1) that `bin_events` puts each event time into."""
    out = np.empty(t_s.shape[0], np.int64)
    cdef long long[::1] step = out
    cdef Py_ssize_t i
    for i in range(t_s.shape[0]):
        step[i] = _step(t_s[i], t0_s, dt_s, steps - 1)
    return out


def bin_events(int[:, ::1] counts, const long long[::1] x, const long long[::1] y, const double[::1] t_s,
               double t0_s, double dt_s, const int[:, ::1] neurons_of_pixel, Py_ssize_t width):
    """Overwrite `counts` (steps, neurons): each event adds 1 to every neuron of its pixel
    (`neurons_of_pixel[y*width + x]`) at the step its time falls into, [t0_s + k*dt_s,
    t0_s + (k+1)*dt_s); an event at the interval's end (a frame time) goes to the last step."""
    cdef Py_ssize_t i, m, last = counts.shape[0] - 1, per_pixel = neurons_of_pixel.shape[1]
    cdef long long step, pixel, n_pixels = neurons_of_pixel.shape[0]
    if not x.shape[0] == y.shape[0] == t_s.shape[0]:
        raise ValueError(f"events: x, y and t_s differ in length ({x.shape[0]}, {y.shape[0]}, {t_s.shape[0]})")
    counts[:, :] = 0
    for i in range(x.shape[0]):
        step = _step(t_s[i], t0_s, dt_s, last)
        pixel = y[i] * width + x[i]
        if x[i] < 0 or x[i] >= width or pixel < 0 or pixel >= n_pixels:
            raise IndexError(f"event {i} at pixel (x={x[i]}, y={y[i]}) is outside the {width}-wide sensor")
        for m in range(per_pixel):
            counts[step, neurons_of_pixel[pixel, m]] += 1
