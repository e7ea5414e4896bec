# cython: boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False, language_level=3
"""Events -> spike counts per (network step, input neuron) in compiled code (`base.Encoder.encode`).

Integer work, so it equals the numpy formulation exactly; it replaces ~8 numpy calls per
control step whose overhead was an encoder's whole cost.
"""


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
        step = <long long>((t_s[i] - t0_s) / dt_s + 1e-9)  # floor: times are >= t0_s
        if step > last:
            step = last
        pixel = y[i] * width + x[i]
        if x[i] < 0 or x[i] >= width or pixel < 0 or pixel >= n_pixels:
            raise IndexError(f"event {i} at pixel (x={x[i]}, y={y[i]}) is outside the {width}-wide sensor")
        for m in range(per_pixel):
            counts[step, neurons_of_pixel[pixel, m]] += 1
