#!/usr/bin/env python3
"""Where a cyclic range's deviation can come from before any solve: how well the retargeted
reference closes as a cycle, and how level the ground under its planted feet is.
    build/bin/poise retarget CLIP --report R.json
    python3 tools/bench/reference_seam.py R.json START_S END_S [--fps 60]
START_S, END_S as given to `poise clean --range START:END --cyclic` (END is the next cycle's
first frame). The cyclic offset between cycles is a yaw and a horizontal translation, so a
height difference between the two ends cannot be carried across the seam: the solve has to
absorb it, and the raw input's hand of god at the seam shows it."""
import json
import math
import sys


def rotate(q, v):
    w, x, y, z = q
    u = (x, y, z)

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])

    c1 = cross(u, v)
    c2 = cross(u, tuple(c1[i] + w * v[i] for i in range(3)))
    return tuple(v[i] + 2 * c2[i] for i in range(3))


def main():
    args = sys.argv[1:]
    fps = 60.0
    if "--fps" in args:
        i = args.index("--fps")
        fps = float(args[i + 1])
        del args[i:i + 2]
    if len(args) != 3:
        sys.exit(__doc__)
    with open(args[0]) as f:
        r = json.load(f)
    a, b = round(float(args[1]) * fps), round(float(args[2]) * fps)
    links = r["rig"]["links"]
    names = [l["name"] for l in links]
    mass = [l["mass_kg"] for l in links]
    frames = r["trajectory"]["frames"]
    dt = r["trajectory"].get("dt", 1.0 / fps)
    if not (0 < a < b < len(frames) - 1):
        sys.exit("the range is outside the clip's %d frames" % len(frames))

    def com(t):
        ps = [l["p"] for l in frames[t]["links"]]
        return [sum(m * p[i] for m, p in zip(mass, ps)) / sum(mass) for i in range(3)]

    ca, cb = com(a), com(b)
    travel = math.hypot(cb[0] - ca[0], cb[2] - ca[2])
    print("range frames %d..%d (%d optimized), travel %.3f m per cycle" % (a, b, b - a, travel))
    print("COM height: first frame %.1f mm, next cycle's first %.1f mm: %+.1f mm per cycle (%.2f deg over the travel)"
          % (1000 * ca[1], 1000 * cb[1], 1000 * (cb[1] - ca[1]),
             math.degrees(math.atan2(cb[1] - ca[1], travel)) if travel > 0 else 0.0))
    rise = {n: 1000 * (frames[b]["links"][i]["p"][1] - frames[a]["links"][i]["p"][1]) for i, n in enumerate(names)}
    print("link heights, next cycle's first minus first (mm): " +
          ", ".join("%s %+.0f" % (n, rise[n]) for n in ("pelvis", "head", "foot_l", "foot_r")))
    # The vertical COM acceleration at the last optimized frame once the cycle is closed (the
    # frame after it is the first moved by the offset, which keeps its height).
    acc = (ca[1] - 2 * com(b - 1)[1] + com(b - 2)[1]) / dt ** 2
    inside = max(abs((com(t + 1)[1] - 2 * com(t)[1] + com(t - 1)[1]) / dt ** 2 + 9.81) for t in range(a + 1, b))
    print("vertical force needed at the seam: %.1f bw beyond gravity (inside the range at most %.1f bw)"
          % (abs(acc + 9.81) / 9.81, inside / 9.81))

    # The ground under the planted feet: per foot and frame its lowest corner; planted when it
    # moved less than 8 mm horizontally since the frame before; a plane fitted by least squares.
    corners = {}
    for c in r["rig"]["contacts"]:
        corners.setdefault(c["link"], []).append(c["body_point"])
    pts = []
    for foot, body_points in corners.items():
        li = names.index(foot)
        prev = None
        for t in range(len(frames)):
            p, q = frames[t]["links"][li]["p"], frames[t]["links"][li]["q"]
            low = min((tuple(p[i] + rotate(q, bp)[i] for i in range(3)) for bp in body_points), key=lambda x: x[1])
            if prev is not None and math.hypot(low[0] - prev[0], low[2] - prev[2]) < 0.008:
                pts.append(low)
            prev = low
    if len(pts) < 10:
        print("ground: too few planted samples (%d) to fit a plane" % len(pts))
        return
    # Least squares y = gx x + gz z + c (3x3 normal equations).
    s = [[0.0] * 4 for _ in range(3)]
    for x, y, z in pts:
        row = (x, z, 1.0)
        for i in range(3):
            for j in range(3):
                s[i][j] += row[i] * row[j]
            s[i][3] += row[i] * y
    for i in range(3):  # Gauss-Jordan
        piv = s[i][i]
        s[i] = [v / piv for v in s[i]]
        for k in range(3):
            if k != i:
                f = s[k][i]
                s[k] = [vk - f * vi for vk, vi in zip(s[k], s[i])]
    gx, gz = s[0][3], s[1][3]
    xs, zs = [p[0] for p in pts], [p[2] for p in pts]
    print("ground under the planted feet (%d samples over x %.2f..%.2f m, z %.2f..%.2f m): rises %.2f deg along x, "
          "%.2f deg along z" % (len(pts), min(xs), max(xs), min(zs), max(zs),
                                math.degrees(math.atan(gx)), math.degrees(math.atan(gz))))


if __name__ == "__main__":
    main()
