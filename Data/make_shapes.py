#!/usr/bin/env python3
"""Writes the small analytic test surfaces of Data/ (unit cube, cylinder, sphere) as OFF."""
import math, os

here = os.path.dirname(os.path.abspath(__file__))

def write_off(name, points, triangles):
    with open(os.path.join(here, name), "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(triangles)))
        for p in points:
            f.write("%.17g %.17g %.17g\n" % p)
        for t in triangles:
            f.write("3 %d %d %d\n" % t)

class Builder:
    def __init__(self):
        self.points, self.index, self.triangles = [], {}, []
    def point(self, p):
        key = tuple(round(c, 12) for c in p)
        if key not in self.index:
            self.index[key] = len(self.points)
            self.points.append(p)
        return self.index[key]
    def quad(self, a, b, c, d):  # counter-clockwise seen from outside
        a, b, c, d = (self.point(p) for p in (a, b, c, d))
        self.triangles += [(a, b, c), (a, c, d)]

def cube(n=8):
    b = Builder()
    for axis in range(3):
        for side in (-0.5, 0.5):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            def at(i, j):
                p = [0.0] * 3
                p[axis], p[u], p[v] = side, -0.5 + i / n, -0.5 + j / n
                return tuple(p)
            for i in range(n):
                for j in range(n):
                    q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
                    b.quad(*(q if side > 0 else q[::-1]))
    write_off("cube.off", b.points, b.triangles)

def cylinder(segments=48, layers=12, rings=6, r=0.5, h=1.0):
    b = Builder()
    def ring_point(k, radius, z):
        a = 2 * math.pi * k / segments
        return (radius * math.cos(a), radius * math.sin(a), z)
    for l in range(layers):
        z0, z1 = -h / 2 + h * l / layers, -h / 2 + h * (l + 1) / layers
        for k in range(segments):
            b.quad(ring_point(k, r, z0), ring_point(k + 1, r, z0), ring_point(k + 1, r, z1), ring_point(k, r, z1))
    for z, up in ((h / 2, True), (-h / 2, False)):
        centre = b.point((0.0, 0.0, z))
        for ring in range(rings):
            r0, r1 = r * ring / rings, r * (ring + 1) / rings
            for k in range(segments):
                if ring == 0:
                    t = (centre, b.point(ring_point(k, r1, z)), b.point(ring_point(k + 1, r1, z)))
                    b.triangles.append(t if up else t[::-1])
                else:
                    q = [ring_point(k, r0, z), ring_point(k, r1, z), ring_point(k + 1, r1, z), ring_point(k + 1, r0, z)]
                    b.quad(*(q if up else q[::-1]))
    write_off("cylinder.off", b.points, b.triangles)

def sphere(subdivisions=3, r=0.5):
    t = (1 + 5 ** 0.5) / 2
    pts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
           (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
             (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
             (8, 6, 7), (9, 8, 1)]
    pts = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in pts]
    for _ in range(subdivisions):
        cache, new = {}, []
        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(pts[a][k] + pts[b][k]) / 2 for k in range(3)]
                n = math.sqrt(sum(x * x for x in m))
                pts.append(tuple(x / n for x in m))
                cache[key] = len(pts) - 1
            return cache[key]
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    write_off("sphere.off", [tuple(r * x for x in p) for p in pts], faces)

cube(); cylinder(); sphere()


def polyhedron(name, vertices, faces, levels=3):
    """A convex polyhedron's surface: each face fanned from its centroid, each triangle split
    `levels` times (so the tets and sheets near it are resolved)."""
    b = Builder()
    def split(a, c, d, level):
        if level == 0:
            b.triangles.append((b.point(a), b.point(c), b.point(d)))
            return
        ac = tuple((a[k] + c[k]) / 2 for k in range(3))
        cd = tuple((c[k] + d[k]) / 2 for k in range(3))
        da = tuple((d[k] + a[k]) / 2 for k in range(3))
        for t in ((a, ac, da), (ac, c, cd), (da, cd, d), (ac, cd, da)):
            split(*t, level - 1)
    for face in faces:
        corners = [vertices[i] for i in face]
        centre = tuple(sum(p[k] for p in corners) / len(corners) for k in range(3))
        for i in range(len(corners)):
            split(centre, corners[i], corners[(i + 1) % len(corners)], levels)
    write_off(name, b.points, b.triangles)


def prism(n, r=0.5, h=0.7):
    v = [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n), z) for z in (-h / 2, h / 2) for k in range(n)]
    faces = [list(range(n))[::-1], list(range(n, 2 * n))] + [[k, (k + 1) % n, n + (k + 1) % n, n + k] for k in range(n)]
    return v, faces


# The trivial reference polyhedra of paper Fig. 14 (section 8's sanity check, Fig. 21).
s = 0.5
polyhedron("tetrahedron.off", [(s, s, s), (s, -s, -s), (-s, s, -s), (-s, -s, s)],
           [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
polyhedron("triangular-prism.off", *prism(3))
polyhedron("pentagonal-prism.off", *prism(5))
phi = (1 + 5 ** 0.5) / 2
dv = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
dv += [(0, a / phi, b * phi) for a in (-1, 1) for b in (-1, 1)]
dv += [(a / phi, b * phi, 0) for a in (-1, 1) for b in (-1, 1)]
dv += [(a * phi, 0, b / phi) for a in (-1, 1) for b in (-1, 1)]
dv = [tuple(0.4 * c for c in p) for p in dv]
# Faces: the 5 vertices nearest to each of the 12 face directions (icosahedron vertices).
ico = [(0, a * phi, b) for a in (-1, 1) for b in (-1, 1)] + [(a, 0, b * phi) for a in (-1, 1) for b in (-1, 1)] + \
      [(a * phi, b, 0) for a in (-1, 1) for b in (-1, 1)]
dfaces = []
for n in ico:
    dots = sorted(range(20), key=lambda i: -sum(dv[i][k] * n[k] for k in range(3)))[:5]
    c = [sum(dv[i][k] for i in dots) / 5 for k in range(3)]
    u = [dv[dots[0]][k] - c[k] for k in range(3)]
    w = [n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]]
    dots.sort(key=lambda i: math.atan2(sum((dv[i][k] - c[k]) * w[k] for k in range(3)),
                                       sum((dv[i][k] - c[k]) * u[k] for k in range(3))))
    dfaces.append(dots)
polyhedron("dodecahedron.off", dv, dfaces, levels=2)


def halfspace_polyhedron(name, normals, radius=0.5):
    """The convex polyhedron {x : n_i . x <= 1 for all i}, scaled to circumradius `radius`. Its
    faces are the normals and its corners the triangles of the normals' convex hull (polar duality)."""
    import itertools
    def sub(a, b): return [a[k] - b[k] for k in range(3)]
    def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    def dot(a, b): return sum(a[k] * b[k] for k in range(3))
    hull = []
    for t in itertools.combinations(range(len(normals)), 3):
        a, b, c = (normals[i] for i in t)
        side = [dot(cross(sub(b, a), sub(c, a)), sub(p, a)) for i, p in enumerate(normals) if i not in t]
        if all(s < 0 for s in side):
            hull.append(t)
        elif all(s > 0 for s in side):
            hull.append((t[0], t[2], t[1]))
    def corner(t):  # Cramer's rule for n_i . x = 1, i in t
        rows = [normals[i] for i in t]
        det = dot(rows[0], cross(rows[1], rows[2]))
        return [dot([1, 1, 1], [cross(rows[1], rows[2])[k], cross(rows[2], rows[0])[k], cross(rows[0], rows[1])[k]]) / det
                for k in range(3)]
    corners = [corner(t) for t in hull]
    scale = radius / max(math.sqrt(dot(c, c)) for c in corners)
    corners = [tuple(scale * x for x in c) for c in corners]
    faces = []
    for i, n in enumerate(normals):
        ring = [h for h, t in enumerate(hull) if i in t]
        u = sub(corners[ring[0]], [scale * x for x in n])
        w = cross(n, u)
        ring.sort(key=lambda h: math.atan2(dot(corners[h], w), dot(corners[h], u)))
        faces.append(ring)
    polyhedron(name, corners, faces, levels=2)


# The six non-trivial reference polyhedra of Fig. 14 (signatures (f3, f4, f5)) as convex
# polyhedra with planar faces. The face normals were found by sampling points on the sphere,
# keeping those whose hull has the signature's combinatorics, and maximizing (relative to the size) how far the
# faces can move inward before an offset plane cuts a corner or edge region it should not;
# exactly these six and the five trivial ones came out, Liu et al.'s eleven.
NONTRIVIAL = {
    (2, 2, 2): [[0.9989, -0.0462, 0.0126], [0.2199, -0.4694, 0.8552], [-0.075, 0.2079, -0.9753],
                [-0.2198, 0.3354, 0.9161], [-0.4649, -0.8841, 0.0473], [-0.4349, 0.8176, -0.3774]],
    (1, 3, 3): [[-0.9606, 0.2777, 0.0111], [0.0215, -0.4492, -0.8931], [0.3854, 0.2614, -0.8849],
                [0.0063, -0.7547, 0.656], [0.4322, 0.7328, 0.5256], [-0.3898, 0.2013, 0.8986],
                [0.6592, -0.4671, -0.5893]],
    (0, 4, 4): [[0.3965, -0.5832, 0.709], [-0.1274, -0.1309, -0.9832], [0.3731, -0.9256, -0.064],
                [0.004, 0.9212, -0.3892], [-0.7638, -0.5969, 0.2455], [-0.1058, 0.6017, 0.7917],
                [-0.782, 0.5725, -0.2462], [0.9776, 0.1877, -0.095]],
    (2, 0, 6): [[-0.0945, -0.013, -0.9954], [0.6766, -0.7316, 0.083], [0.3272, -0.6268, 0.7071],
                [-0.9388, 0.2967, -0.1748], [-0.4794, -0.6719, 0.5645], [0.23, 0.9142, -0.3337],
                [0.3974, 0.1325, 0.908], [-0.3404, 0.5736, -0.7451]],
    (0, 3, 6): [[0.061, -0.948, -0.3124], [0.9194, -0.2344, 0.3159], [0.4037, 0.8238, -0.398],
                [-0.6711, 0.162, -0.7235], [0.2348, -0.5128, 0.8258], [0.3137, -0.2768, -0.9083],
                [-0.0612, 0.4236, 0.9038], [-0.9173, -0.0452, 0.3956], [-0.7962, 0.6041, 0.034]],
    (0, 2, 8): [[-0.2156, -0.557, 0.8021], [-0.721, 0.328, 0.6104], [0.3872, 0.1029, 0.9162],
                [0.9073, 0.3889, -0.1601], [-0.1029, 0.9947, 0.0057], [-0.6706, -0.7399, -0.0539],
                [0.4611, -0.8447, 0.2718], [0.4145, -0.3766, -0.8285], [0.3085, 0.5476, -0.7778],
                [-0.6512, 0.2066, -0.7303]],
}
for signature, normals in NONTRIVIAL.items():
    halfspace_polyhedron("polyhedron-%d-%d-%d.off" % signature, normals)


def pocket_plate(name="pocket-plate.off", xs=(-0.5, -0.3, 0.3, 0.5), ys=(-0.3, -0.15, 0.15, 0.3),
                 zs=(-0.1, -0.07, 0.1), cell=0.025):
    """A plate 1 x 0.6 x 0.2 with a pocket 0.6 x 0.3 from the top whose floor is 0.03 thick: the
    union of the 3 x 3 x 2 blocks between the breaks but the top middle one. The floor is thinner
    than one tet of the default size (the bounding-box diagonal / 25 = 0.047), as in CGAL's part.off.
    Each interval between breaks is cut into steps of at most `cell`, the same on every face that
    meets it, so that the surface is conforming."""
    breaks = (xs, ys, zs)
    steps = [[[lo + (hi - lo) * k / max(1, math.ceil((hi - lo) / cell - 1e-9)) for k in range(max(1, math.ceil((hi - lo) / cell - 1e-9)) + 1)]
              for lo, hi in zip(axis, axis[1:])] for axis in breaks]
    def solid(block):
        if any(b < 0 or b >= len(breaks[a]) - 1 for a, b in enumerate(block)):
            return False
        return tuple(block) != (1, 1, 1)
    b = Builder()
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for k in range(len(breaks[axis])):
            for i in range(len(breaks[u]) - 1):
                for j in range(len(breaks[v]) - 1):
                    below, above = [0] * 3, [0] * 3
                    below[axis], below[u], below[v] = k - 1, i, j
                    above[axis], above[u], above[v] = k, i, j
                    if solid(below) == solid(above):
                        continue
                    outward = 1 if solid(below) else -1  # along +axis when the solid is below
                    su, sv = steps[u][i], steps[v][j]
                    for a in range(len(su) - 1):
                        for c in range(len(sv) - 1):
                            def at(p, q):
                                point = [0.0] * 3
                                point[axis], point[u], point[v] = breaks[axis][k], p, q
                                return tuple(point)
                            quad = [at(su[a], sv[c]), at(su[a + 1], sv[c]), at(su[a + 1], sv[c + 1]), at(su[a], sv[c + 1])]
                            b.quad(*(quad if outward > 0 else quad[::-1]))
    write_off(name, b.points, b.triangles)


pocket_plate()
