#!/usr/bin/env python3
"""tests/fixed/gen_scene.py - random valid scenes of scanray's subset.

    gen_scene.py SEED [OUT.pov]

One seed, one scene, always the same text (random.Random(seed); no clock,
no hash randomisation). The scenes use the whole subset: spheres, planes and
boxes (translate, uniform scale), point and area lights (adaptive, jitter,
circular, orient, area_illumination, shadowless, fade), reflection, focal
blur, textures, finishes, #declare of numbers, colours, pigments, finishes
and textures, named colours from colors.inc, global settings and
background. One scene in three is drawn at an extreme magnitude (a scene
scale from 0.01 to ~300, sky spheres up to 400 times the scene (radius <= 1000), area-light axes up
to 16383, bright lights,
deep reflection) so the fixed-point range checks are reached; the rest are
ordinary. Every scene is valid for the float build (tests/fixed/random.py
checks it).
"""
import math
import random
import sys

NAMED = ["Red", "Green", "Blue", "White", "Yellow", "Cyan", "Magenta", "Orange",
         "Coral", "Brass", "Copper", "DimGray", "Gold", "Silver", "Wheat", "Black"]
LIMIT = 16383.0   # the parser's |x| limit in fixed point


def num(x):
    """A decimal literal that round-trips (short when it can)."""
    s = "%.6g" % x
    if "e" in s:
        s = "%.8f" % x
    return s


def vec(v):
    return "<%s, %s, %s>" % tuple(num(c) for c in v)


class Gen:
    def __init__(self, seed):
        self.r = random.Random(seed)
        self.lines = []
        self.declared = {"colour": [], "pigment": [], "finish": [], "texture": [], "number": []}

    def u(self, a, b):
        return self.r.uniform(a, b)

    def chance(self, p):
        return self.r.random() < p

    def emit(self, s):
        self.lines.append(s)

    def clampv(self, v):
        return [max(-LIMIT, min(LIMIT, c)) for c in v]

    def colour(self, lo=0.0, hi=1.0, bright=1.0):
        k = self.r.random()
        if k < 0.15 and NAMED:
            return self.r.choice(NAMED)
        if k < 0.25 and self.declared["colour"]:
            return self.r.choice(self.declared["colour"])
        if k < 0.4:
            return "rgb %s" % num(self.u(lo, hi) * bright)
        c = [self.u(lo, hi) * bright for _ in range(3)]
        return "rgb " + vec(c)

    def finish_body(self):
        parts = []
        if self.chance(0.6):
            parts.append("ambient %s" % num(self.u(0, 0.4)))
        if self.chance(0.6):
            parts.append("diffuse %s" % num(self.u(0, 1)))
        if self.chance(0.2):
            parts.append("brilliance %s" % num(self.u(0.2, 6)))
        if self.chance(0.4):
            parts.append("phong %s" % num(self.u(0, 1)))
            if self.chance(0.5):
                parts.append("phong_size %s" % num(self.r.choice([1, 5, 20, 40, 200, self.u(0.5, 300)])))
        if self.chance(0.3):
            parts.append("specular %s" % num(self.u(0, 1)))
            if self.chance(0.6):
                parts.append("roughness %s" % num(self.u(0.001, 0.2)))
        if self.chance(self.p_reflect):
            if self.chance(0.5):
                parts.append("reflection %s" % num(self.u(0.05, self.refl_max)))
            else:
                parts.append("reflection rgb " + vec([self.u(0, self.refl_max) for _ in range(3)]))
        return " ".join(parts)

    def pigment(self):
        if self.declared["pigment"] and self.chance(0.2):
            return "pigment { %s }" % self.r.choice(self.declared["pigment"])
        return "pigment { color %s }" % self.colour(0, 1, self.pig_bright)

    def finish(self):
        if self.declared["finish"] and self.chance(0.25):
            return "finish { %s }" % self.r.choice(self.declared["finish"])
        return "finish { %s }" % self.finish_body()

    def material(self):
        k = self.r.random()
        if k < 0.15 and self.declared["texture"]:
            return "texture { %s }" % self.r.choice(self.declared["texture"])
        if k < 0.35:
            return "texture { %s %s }" % (self.pigment(), self.finish())
        out = self.pigment()
        if self.chance(0.7):
            out += " " + self.finish()
        return out

    def declares(self):
        n = self.r.randint(0, 4)
        for i in range(n):
            kind = self.r.choice(["colour", "pigment", "finish", "texture", "number"])
            name = "%s_%d" % (kind.capitalize(), i)
            if kind == "colour":
                self.emit("#declare %s = %s;" % (name, self.colour(0, 1, self.pig_bright)))
            elif kind == "pigment":
                self.emit("#declare %s = pigment { color %s }" % (name, self.colour(0, 1, self.pig_bright)))
            elif kind == "finish":
                self.emit("#declare %s = finish { %s }" % (name, self.finish_body()))
            elif kind == "texture":
                self.emit("#declare %s = texture { %s %s }" % (name, self.pigment(), self.finish()))
            else:
                self.emit("#declare %s = %s;" % (name, num(self.u(0.5, 2))))
            self.declared[kind].append(name)

    def size(self, x):
        """A length in scene units, sometimes through a declared number."""
        if self.declared["number"] and self.chance(0.2):
            return "%s * %s" % (num(x / 1.25), self.r.choice(self.declared["number"])), x / 1.25 * 2
        return num(x), x

    def objects(self):
        S = self.S
        n = self.r.randint(1, 7)
        for _ in range(n):
            kind = self.r.choice(["sphere", "sphere", "box", "plane"])
            c = [self.u(-3, 3) * S, self.u(0, 3) * S, self.u(-3, 3) * S]
            mat = self.material()
            extra = " no_shadow" if self.chance(0.08) else ""
            if kind == "sphere":
                rad = self.u(0.2, 1.5) * S
                if self.chance(0.3):
                    # unit sphere moved into place
                    self.emit("sphere { 0, 1 %s scale %s translate %s%s }" % (mat, num(rad), vec(c), extra))
                else:
                    self.emit("sphere { %s, %s %s%s }" % (vec(c), num(rad), mat, extra))
            elif kind == "box":
                h = [self.u(0.1, 1.5) * S for _ in range(3)]
                lo = [c[i] - h[i] for i in range(3)]
                hi = [c[i] + h[i] for i in range(3)]
                if self.chance(0.3):
                    s = self.u(0.5, 2)
                    self.emit("box { %s, %s %s scale %s%s }" % (vec([x / s for x in lo]), vec([x / s for x in hi]), mat, num(s), extra))
                else:
                    self.emit("box { %s, %s %s%s }" % (vec(lo), vec(hi), mat, extra))
            else:
                nrm = self.r.choice([[0, 1, 0], [0, 1, 0], [1, 0, 0], [0, 0, -1],
                                     [self.u(-1, 1), self.u(0.2, 1), self.u(-1, 1)]])
                d = self.u(-1, 0.5) * S
                # no two planes in the same place (coincident surfaces have
                # no right answer: which one wins is a rounding coin toss)
                if any(n == nrm and abs(d - d2) < 0.05 * S for n, d2 in self.planes):
                    continue
                self.planes.append((nrm, d))
                self.plane_normals.append(nrm)
                if self.chance(0.3) and nrm == [0, 1, 0]:
                    self.emit("plane { %s, 0 %s translate %s%s }" % (vec(nrm), mat, vec([0, d, 0]), extra))
                else:
                    self.emit("plane { %s, %s %s%s }" % (vec(nrm), num(d), mat, extra))
        if self.chance(self.p_sky):
            # an enclosing sky sphere, a POV-Ray idiom
            # (radius <= 1000: from 3000 float itself shows shadow acne
            # inside the sphere - issue 9's "inside a large sphere", seeds
            # 1818 and 2055 of an earlier version - and is no reference. At most 400 scene units, 2000 object radii: the
            # sky sets fixed point's scale, and at ~5000 radii a small sphere
            # keeps ~200 steps, too few for its sharp highlights at 32x24)
            rad = min(1000.0, self.u(50, 400) * S)
            self.emit("sphere { 0, %s pigment { color %s } finish { ambient %s diffuse %s }%s }"
                      % (num(rad), self.colour(0.2, 1), num(self.u(0.2, 1)), num(self.u(0, 0.6)),
                         " no_shadow" if self.chance(0.5) else ""))

    def lights(self):
        S = self.S
        for _ in range(self.r.randint(1, 3)):
            pos = [self.u(-8, 8) * S, self.u(2, 10) * S, self.u(-8, 2) * S]
            bright = self.light_bright
            items = []
            area = self.chance(0.35)
            if area:
                # a penumbra sample that rounding moves across an occluder's
                # edge changes the light by 1/(n1 n2): fine at rgb 1, a
                # saturated speck at rgb 800 (sampling, not range): bright
                # lights are point lights
                bright = min(bright, 3.0)
            fades = self.chance(0.25)
            if fades:
                fd = self.u(0.3, 20) * S * self.r.choice([1, 1, 0.01, 100])
                fd = max(0.0005, min(LIMIT, fd))
                items.append("fade_distance %s" % num(fd))
                items.append("fade_power %s" % num(self.r.choice([1, 2, 2, 0.5, self.u(0.1, 8)])))
                bright *= self.r.choice([1, 2, 10])
            if area:
                a = min(LIMIT, self.u(0.2, 3) * S * self.axis_mult)
                b = min(LIMIT, self.u(0.2, 3) * S * self.axis_mult)
                n1, n2 = self.r.randint(1, 6), self.r.randint(1, 6)
                circ = self.chance(0.25)
                if circ:
                    # circular needs 2+ points per axis (POV-Ray refuses 1)
                    n1 = max(2, n1)
                    n2 = n1
                items.append("area_light %s, %s, %d, %d" % (vec([a, 0, 0]), vec([0, 0, b]), n1, n2))
                if self.chance(0.3):
                    items.append("adaptive %d" % self.r.randint(0, 3))
                elif self.chance(0.2):
                    items.append("area_illumination on")
                if self.chance(0.3):
                    items.append("jitter")
                if circ:
                    items.append("circular")
                    if self.chance(0.5):
                        items.append("orient")
            if self.chance(0.1):
                items.append("shadowless")
            trans = ""
            if self.chance(0.2):
                t = [self.u(-1, 1) * S for _ in range(3)]
                pos = [pos[i] - t[i] for i in range(3)]
                trans = " translate " + vec(t)
            self.emit("light_source { %s color %s %s%s }" % (vec(self.clampv(pos)), self.colour(0.2, 1.2, bright),
                                                             " ".join(items), trans))

    def camera(self):
        S = self.S
        for _ in range(100):
            loc = [self.u(-4, 4) * S, self.u(0.5, 4) * S, self.u(-12, -5) * S]
            look = [self.u(-1, 1) * S, self.u(0, 1.5) * S, self.u(-1, 1) * S]
            angle = self.u(25, 90) if self.chance(0.3) else None
            if not self.grazes_a_plane(loc, look, angle):
                break
        items = ["location %s" % vec(loc), "look_at %s" % vec(look)]
        if angle is not None:
            items.insert(0, "angle %s" % num(angle))
        if self.chance(self.p_blur):
            items.append("aperture %s" % num(self.u(0.05, 0.6) * S))
            items.append("blur_samples %d" % self.r.choice([2, 4, 8, 16, 32]))
            items.append("focal_point %s" % vec([self.u(-1, 1) * S, self.u(0, 1) * S, self.u(-1, 2) * S]))
        self.emit("camera { %s }" % " ".join(items))

    def grazes_a_plane(self, loc, look, angle, width=32, height=24):
        """Does a pixel centre's ray (at the runner's 32x24) run
        within 2e-4 of parallel to a plane? There the Q16.16 rounding of the
        direction (1.5e-5) decides between the plane at 10^6 units and the
        background: a precision coin toss, not a range question, so such
        cameras are drawn again. POV-Ray's camera: right 1.33, up 1."""
        def sub(a, b): return [a[i] - b[i] for i in range(3)]
        def dot(a, b): return sum(a[i] * b[i] for i in range(3))
        def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        def unit(a):
            l = math.sqrt(dot(a, a))
            return [x / l for x in a]
        d = unit(sub(look, loc))
        ld = 1.0 if angle is None else 1.33 / math.tan(math.radians(angle) / 2) / 2
        rh = unit(cross([0, 1, 0], d))
        uh = cross(d, rh)
        for n in self.plane_normals:
            n = unit(n)
            for py in range(height):
                y0 = 0.5 - (py + 0.5) / height
                for px in range(width):
                    x0 = (px + 0.5) / width - 0.5
                    ray = [d[i] * ld + rh[i] * 1.33 * x0 + uh[i] * y0 for i in range(3)]
                    if abs(dot(unit(ray), n)) < 2e-4:
                        return True
        return False

    def scene(self):
        extreme = self.chance(1.0 / 3)
        # scenes of 0.01 .. ~3000 units (coordinates to ~10^4; float is no
        # longer a faithful reference much past that)
        self.S = 10 ** self.u(-2, 2.5) if extreme else 10 ** self.u(-0.5, 1)
        self.p_sky = 0.35 if extreme else 0.1
        self.p_reflect = 0.3
        self.refl_max = 1.0 if not (extreme and self.chance(0.2)) else 1.5
        # bright lights (up to rgb ~300) without focal blur: a blur or
        # penumbra sample that rounding moves across an edge is amplified by
        # the brightness into a saturated speck (sampling, not range)
        self.light_bright = 1.0 if not (extreme and self.chance(0.3)) else 10 ** self.u(0.5, 2.5)
        self.pig_bright = 1.0 if not (extreme and self.chance(0.1)) else self.u(1, 20)
        self.axis_mult = 1.0 if not (extreme and self.chance(0.3)) else self.u(5, 400)
        self.p_blur = 0.2 if self.light_bright <= 3 else 0.0
        self.emit("// generated by tests/fixed/gen_scene.py (seed %s)" % self.seed_text)
        self.emit("#version 3.7;")
        if self.chance(0.5):
            self.emit('#include "colors.inc"')
        else:
            NAMED[:] = []
        gs = ["assumed_gamma 1.0"]
        if self.chance(0.3):
            gs.append("max_trace_level %d" % self.r.choice([1, 2, 3, 5, 10, 20, 64 if extreme else 8]))
        if self.chance(0.2):
            gs.append("adc_bailout %s" % num(self.r.choice([0.0039, 0.01, 0.1, 0.0001])))
        if self.chance(0.2):
            gs.append("ambient_light %s" % self.colour(0.2, 1.5))
        self.emit("global_settings { %s }" % " ".join(gs))
        if self.chance(0.6):
            self.emit("background { color %s }" % self.colour(0, 1))
        self.declares()
        head = self.lines
        self.lines = []
        self.plane_normals = []
        self.planes = []
        self.objects()
        objects = self.lines
        self.lines = []
        self.lights()
        lights = self.lines
        self.lines = head
        self.camera()
        return "\n".join(self.lines + lights + objects) + "\n"


def generate(seed):
    g = Gen(seed)
    g.seed_text = str(seed)
    global NAMED
    saved = list(NAMED)
    try:
        return g.scene()
    finally:
        NAMED[:] = saved


def main():
    if len(sys.argv) not in (2, 3):
        sys.stderr.write("usage: gen_scene.py SEED [OUT.pov]\n")
        return 2
    text = generate(int(sys.argv[1]))
    if len(sys.argv) == 3:
        with open(sys.argv[2], "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
