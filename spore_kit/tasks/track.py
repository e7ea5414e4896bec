"""Road geometry of the lane-following task: a closed chain of straights and arcs.

A track is config data: segments ["straight", length_m] or ["arc", radius_m, angle_deg]
(positive angle: left turn), chained from the origin heading +x; the chain must close on its
start pose. `project` gives the ground truth of a point: arc length s along the centre line,
signed lateral offset l (left positive) and the centre line's heading there. `texture`
rasterises a top-down image with two lanes, white edge lines and a dashed centre line.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator

import numpy as np

from spore_kit.errors import Violation
from spore_kit.schema import Schema, positive

__all__ = ["Track", "TrackGeometry"]

# the paper's track is not published: two left U-turns joined by straights and a chicane
DEFAULT_SEGMENTS = (
    ("straight", 6.0),
    ("arc", 3.0, 180.0),
    ("straight", 2.0),
    ("arc", 3.0, 30.0),
    ("arc", 3.0, -30.0),  # with the arc before: the left-right chicane
    ("straight", 1.0),
    ("arc", (6.0 - 6.0 * (1 - math.cos(math.radians(30.0)))) / 2, 180.0),  # closes the loop
)


@dataclasses.dataclass(frozen=True)
class Track(Schema):
    """Track layout and road markings (lengths in m)."""

    segments: list = dataclasses.field(default_factory=lambda: [list(s) for s in DEFAULT_SEGMENTS])  # centre line: ["straight", length] or ["arc", radius, degrees (positive: left)]
    lane_width_m: float = 0.5  # each of the two lanes
    line_width_m: float = 0.04  # edge and centre lines
    dash_m: float = 0.3  # centre-line dash and gap length
    texel_m: float = 0.015  # texture resolution
    margin_m: float = 3.0  # grass around the road in the texture

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "lane_width_m", "line_width_m", "dash_m", "texel_m", "margin_m")
        try:
            geometry = TrackGeometry(self)
        except ValueError as err:
            yield Violation("segments", self.segments, str(err))
            return
        gap = geometry.closure_error()
        if gap > 1e-3:
            yield Violation("segments", self.segments, f"must close on the start pose (misses by {gap:.3g} m/rad)")


class TrackGeometry:
    """The parametric centre line of a `Track`."""

    def __init__(self, track: Track):
        self.track = track
        self.segments: list[dict] = []
        x = y = heading = s = 0.0
        for i, seg in enumerate(track.segments):
            kind = seg[0] if seg else None
            if kind == "straight" and len(seg) == 2 and seg[1] > 0:
                length = float(seg[1])
                self.segments.append(dict(kind=kind, s0=s, length=length, x0=x, y0=y, h0=heading))
                x, y = x + length * math.cos(heading), y + length * math.sin(heading)
            elif kind == "arc" and len(seg) == 3 and seg[1] > 0 and seg[2] != 0:
                radius, angle = float(seg[1]), math.radians(float(seg[2]))
                side = math.copysign(1.0, angle)  # +1: centre to the left
                cx, cy = x - side * radius * math.sin(heading), y + side * radius * math.cos(heading)
                length = radius * abs(angle)
                self.segments.append(dict(kind=kind, s0=s, length=length, cx=cx, cy=cy, r=radius,
                                          side=side, phi0=math.atan2(y - cy, x - cx), h0=heading, turn=angle))  # fmt: skip
                heading += angle
                phi = math.atan2(y - cy, x - cx) + angle
                x, y = cx + radius * math.cos(phi), cy + radius * math.sin(phi)
            else:
                raise ValueError(f"segment {i} = {seg!r} is not ['straight', length>0] or ['arc', radius>0, angle_deg!=0]")
            s += length
        self.length = s
        self.end = (x, y, heading)
        self._arrays()

    def closure_error(self) -> float:
        x, y, heading = self.end
        turns = heading / (2 * math.pi)
        return max(math.hypot(x, y), abs(turns - round(turns)) * 2 * math.pi)

    def _arrays(self) -> None:
        """Segment parameters as arrays, so `project` broadcasts points against segments."""
        st = [g for g in self.segments if g["kind"] == "straight"]
        ar = [g for g in self.segments if g["kind"] == "arc"]
        col = lambda segs, key: np.array([g[key] for g in segs], float)[None, :]  # noqa: E731
        self._st = {k: col(st, k) for k in ("x0", "y0", "h0", "length", "s0")}
        self._st["ux"], self._st["uy"] = np.cos(self._st["h0"]), np.sin(self._st["h0"])
        self._ar = {k: col(ar, k) for k in ("cx", "cy", "r", "side", "phi0", "h0", "s0")}
        self._ar["span"] = np.abs(col(ar, "turn"))
        # the same as plain floats, per segment in track order, for `project_point`
        self._scalars = [(True, (g["x0"], g["y0"], math.cos(g["h0"]), math.sin(g["h0"]), g["length"], g["s0"], g["h0"]))
                         if g["kind"] == "straight" else
                         (False, (g["cx"], g["cy"], g["r"], g["side"], g["phi0"], abs(g["turn"]), g["s0"], g["h0"]))
                         for g in self.segments]  # fmt: skip
        # per segment a circle that holds it (centre, radius): a segment whose circle lies
        # farther from a point than a known distance cannot be the point's nearest
        self._circles = [(g["x0"] + g["length"] / 2 * math.cos(g["h0"]), g["y0"] + g["length"] / 2 * math.sin(g["h0"]),
                          g["length"] / 2) if g["kind"] == "straight" else
                         (g["cx"] + g["r"] * math.cos(g["phi0"] + g["side"] * abs(g["turn"]) / 2),
                          g["cy"] + g["r"] * math.sin(g["phi0"] + g["side"] * abs(g["turn"]) / 2),
                          2 * g["r"] * math.sin(abs(g["turn"]) / 4))  # the arc's midpoint to its ends
                         for g in self.segments]  # fmt: skip
        self._nearest = 0  # the segment nearest to the last projected point

    def project(self, px, py) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For points (px, py): arc length s, signed lateral offset l (left +), heading (rad)."""
        px, py = np.asarray(px, float), np.asarray(py, float)
        shape = px.shape
        x, y = px.reshape(-1, 1), py.reshape(-1, 1)
        st, ar = self._st, self._ar
        along = np.clip((x - st["x0"]) * st["ux"] + (y - st["y0"]) * st["uy"], 0, st["length"])
        qx, qy = st["x0"] + along * st["ux"], st["y0"] + along * st["uy"]
        d_st = np.hypot(x - qx, y - qy)
        l_st = -(x - qx) * st["uy"] + (y - qy) * st["ux"]
        s_st, h_st = st["s0"] + along, np.broadcast_to(st["h0"], d_st.shape)
        # arcs: the swept angle from the arc's start, clamped to the nearer end outside it
        rel = np.mod(ar["side"] * (np.arctan2(y - ar["cy"], x - ar["cx"]) - ar["phi0"]), 2 * np.pi)
        rel = np.where(rel <= ar["span"], rel, np.where(rel - ar["span"] < 2 * np.pi - rel, ar["span"], 0.0))
        phi = ar["phi0"] + ar["side"] * rel
        d_ar = np.hypot(x - ar["cx"] - ar["r"] * np.cos(phi), y - ar["cy"] - ar["r"] * np.sin(phi))
        l_ar = ar["side"] * (ar["r"] - np.hypot(x - ar["cx"], y - ar["cy"]))  # left of a left turn: inwards
        s_ar, h_ar = ar["s0"] + rel * ar["r"], ar["h0"] + ar["side"] * rel
        rows = np.arange(x.shape[0])
        best = np.concatenate([d_st, d_ar], axis=1).argmin(axis=1)
        return tuple(np.concatenate([a, b], axis=1)[rows, best].reshape(shape)
                     for a, b in ((s_st, s_ar), (l_st, l_ar), (h_st, h_ar)))  # fmt: skip

    def project_point(self, x: float, y: float) -> tuple[float, float, float]:
        """`project` of one point with scalar math: the car's pose, every control step, where
        numpy's per-call overhead on a single point would cost ~20x more. The segment nearest
        to the last point bounds the distance first; a segment whose bounding circle lies
        beyond that bound is skipped, so the result is the full scan's, bit for bit."""
        hint = self._nearest
        known = self._candidate(hint, x, y)
        limit = known[0] * (1 + 1e-9) + 1e-9  # margin for rounding: skips only segments surely farther
        best, nearest = (math.inf, 0.0, 0.0, 0.0), hint
        for i, (bx, by, radius) in enumerate(self._circles):  # in track order: the first of equally near segments wins
            if i == hint:
                candidate = known
            else:
                dx, dy, reach = x - bx, y - by, limit + radius
                if dx * dx + dy * dy > reach * reach:
                    continue
                candidate = self._candidate(i, x, y)
            if candidate[0] < best[0]:
                best, nearest = candidate, i
        self._nearest = nearest
        return best[1:]

    def _candidate(self, i: int, x: float, y: float) -> tuple[float, float, float, float]:
        """(distance, s, lateral offset, heading) of point (x, y) on segment i."""
        straight, g = self._scalars[i]
        if straight:
            x0, y0, ux, uy, length, s0, h0 = g
            along = min(max((x - x0) * ux + (y - y0) * uy, 0.0), length)
            dx, dy = x - x0 - along * ux, y - y0 - along * uy
            return math.hypot(dx, dy), s0 + along, -dx * uy + dy * ux, h0
        cx, cy, r, side, phi0, span, s0, h0 = g
        rel = (side * (math.atan2(y - cy, x - cx) - phi0)) % (2 * math.pi)
        if rel > span:
            rel = span if rel - span < 2 * math.pi - rel else 0.0
        phi = phi0 + side * rel
        distance = math.hypot(x - cx - r * math.cos(phi), y - cy - r * math.sin(phi))
        return distance, s0 + rel * r, side * (r - math.hypot(x - cx, y - cy)), h0 + side * rel

    def centre(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Centre-line point (x, y) and heading at arc lengths s (wrapped to the lap)."""
        s = np.mod(np.asarray(s, float), self.length)
        x, y, h = np.zeros(s.shape), np.zeros(s.shape), np.zeros(s.shape)
        for seg in self.segments:
            on = (s >= seg["s0"]) & (s <= seg["s0"] + seg["length"])
            d = s[on] - seg["s0"]
            if seg["kind"] == "straight":
                x[on] = seg["x0"] + d * math.cos(seg["h0"])
                y[on] = seg["y0"] + d * math.sin(seg["h0"])
                h[on] = seg["h0"]
            else:
                phi = seg["phi0"] + seg["side"] * d / seg["r"]
                x[on], y[on] = seg["cx"] + seg["r"] * np.cos(phi), seg["cy"] + seg["r"] * np.sin(phi)
                h[on] = seg["h0"] + seg["side"] * d / seg["r"]
        return x, y, h

    def bounds(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the road including the margin."""
        x, y, _ = self.centre(np.linspace(0, self.length, 2000))
        pad = 2 * self.track.lane_width_m + self.track.margin_m
        return x.min() - pad, x.max() + pad, y.min() - pad, y.max() + pad

    def texture(self) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """Top-down RGB image (uint8, row 0 at y_max) of the road and its extent."""
        t = self.track
        x0, x1, y0, y1 = self.bounds()
        nx, ny = int(math.ceil((x1 - x0) / t.texel_m)), int(math.ceil((y1 - y0) / t.texel_m))
        xs = x0 + (np.arange(nx) + 0.5) * t.texel_m
        ys = y1 - (np.arange(ny) + 0.5) * t.texel_m
        image = np.empty((ny, nx, 3), np.uint8)
        image[:] = (60, 110, 60)  # grass
        half = t.lane_width_m
        for row in range(0, ny, 64):  # in bands, to bound memory
            gx, gy = np.meshgrid(xs, ys[row : row + 64])
            s, l, _ = self.project(gx, gy)
            band = image[row : row + 64]
            a = np.abs(l)
            band[a <= half] = (55, 55, 55)  # asphalt
            band[(a <= half) & (a >= half - t.line_width_m)] = (235, 235, 235)  # edge lines
            dashed = (a <= t.line_width_m / 2) & (np.mod(s, 2 * t.dash_m) < t.dash_m)
            band[dashed] = (235, 235, 235)
        return image, (x0, x1, y0, y1)
