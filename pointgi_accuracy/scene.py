"""The scene description (JSON from `pointgi-scene`), camera rays and analytic values.

The JSON is the one source of truth: pointgi-render samples the same rectangles and
sphere into points; reference.py builds the Mitsuba scene from it. Conventions:
VTK camera (position, focal point, view up, vertical view angle in degrees),
images top row first, image x to the right of the view direction.
"""
import json
import math
import os
import subprocess

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The built-in scenes (vtkPointGISceneSource::GetSceneName).
SCENES = ["cornell", "sphere", "plane", "cornell-glossy", "street"]


def find_tool(name):
    """A PointGI executable: $POINTGI_BUILD_DIR/bin, then build/bin, then build-*/bin."""
    dirs = []
    if os.environ.get("POINTGI_BUILD_DIR"):
        dirs.append(os.environ["POINTGI_BUILD_DIR"])
    dirs.append(os.path.join(ROOT, "build"))
    if os.path.isdir(ROOT):
        dirs += sorted(os.path.join(ROOT, d) for d in os.listdir(ROOT) if d.startswith("build-"))
    for d in dirs:
        p = os.path.join(d, "bin", name)
        if os.access(p, os.X_OK):
            return p
    raise FileNotFoundError("%s is not built (looked in %s); run ./pointgi setup" % (name, ", ".join(dirs)))


def render_hdr(out, args):
    """pointgi-render with `args` writing its HDR image to `out` (a stale one removed first);
    returns the image (HxWx3 float, top row first)."""
    from pointgi_accuracy import exr
    if os.path.exists(out):
        os.unlink(out)
    subprocess.run([find_tool("pointgi-render")] + list(args) + ["--hdr", out], check=True)
    return exr.read(out)


def load(scene="cornell", width=None, height=None, extra_args=()):
    """The scene description as a dict, from `pointgi-scene` (camera/light flags in extra_args)."""
    cmd = [find_tool("pointgi-scene"), "--scene", scene]
    if width and height:
        cmd += ["--width", str(width), "--height", str(height)]
    cmd += list(extra_args)
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def outdoor_lights(towards_sun, dni, dhi, up=(0.0, 1.0, 0.0), sun_color=(1, 1, 1), sky_color=(1, 1, 1)):
    """The sun (a directional light of direct normal irradiance dni W/m^2, shining from
    towards_sun) and a uniform sky (diffuse horizontal irradiance dhi W/m^2 over the hemisphere
    about up): desc["lights"] for reference.scene_dict, and the pointgi-render flags that give
    the same lights."""
    t = [float(x) for x in towards_sun]
    lights = [{"type": "sun", "towards": t, "dni": float(dni), "color": [float(c) for c in sun_color]},
              {"type": "sky", "model": "uniform", "dhi": float(dhi), "up": [float(u) for u in up],
               "color": [float(c) for c in sky_color]}]
    vec = lambda v: ",".join(repr(float(x)) for x in v)
    flags = ["--lights", "sun,sky", "--sun-direction", vec(t), "--sun-irradiance", repr(float(dni)),
             "--sun-color", vec(sun_color), "--sky-model", "uniform", "--sky-irradiance", repr(float(dhi)),
             "--sky-color", vec(sky_color), "--up", vec(up)]
    return lights, flags


def point_lights(lights):
    """Point lights [(position, intensity W/sr, colour), ...]: desc["lights"] for
    reference.scene_dict, and the pointgi-render flags that give the same lights."""
    out, flags = [], []
    vec = lambda v: ",".join(repr(float(x)) for x in v)
    for position, intensity, color in lights:
        out.append({"type": "point", "position": [float(x) for x in position],
                    "intensity": float(intensity), "color": [float(c) for c in color]})
        flags += ["--point-light-position", vec(position), "--point-light-intensity", repr(float(intensity)),
                  "--point-light-color", vec(color)]
    return out, ["--lights", "point"] + flags


def canonical(desc):
    """Canonical text of a description (for hashing)."""
    return json.dumps(desc, sort_keys=True, separators=(",", ":"))


# ---------------------------------------------------------------------------
# Spot profile (Mitsuba's `spot`: full inside beam, linear in angle to 0 at cutoff)

def spot_falloff(theta, beam_deg, cutoff_deg):
    theta = np.asarray(theta, dtype=np.float64)
    b, c = math.radians(beam_deg), math.radians(cutoff_deg)
    if c <= b:
        return np.where(theta <= c, 1.0, 0.0)
    return np.clip((c - theta) / (c - b), 0.0, 1.0) * (theta < c)


def spot_effective_solid_angle(beam_deg, cutoff_deg, n=200001):
    """2 pi * integral_0^cutoff falloff(theta) sin(theta) dtheta (numerically, trapezoid)."""
    t = np.linspace(0.0, math.radians(cutoff_deg), n)
    f = spot_falloff(t, beam_deg, cutoff_deg) * np.sin(t)
    return 2.0 * math.pi * float(np.trapz(f, t))


def spot_flux(light):
    return light["intensity"] * spot_effective_solid_angle(light["beam_angle"], light["cutoff_angle"])


# ---------------------------------------------------------------------------
# Camera rays (VTK convention; pixel (0, 0) is the top-left pixel)

def camera_frame(cam):
    pos = np.array(cam["position"], float)
    d = np.array(cam["focal_point"], float) - pos
    d /= np.linalg.norm(d)
    up = np.array(cam["view_up"], float)
    right = np.cross(d, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, d)
    return pos, d, right, up


def camera_rays(cam, width, height, sub=1):
    """Unit ray directions, shape (height, width, sub*sub, 3), over a sub x sub grid in each pixel."""
    pos, d, right, up = camera_frame(cam)
    th = math.tan(math.radians(cam["view_angle"]) / 2.0)
    tw = th * width / height
    o = (np.arange(sub) + 0.5) / sub
    px = (np.arange(width)[:, None] + o[None, :]).reshape(-1)   # width*sub
    py = (np.arange(height)[:, None] + o[None, :]).reshape(-1)
    sx = (2.0 * px / width - 1.0) * tw
    sy = (1.0 - 2.0 * py / height) * th
    X, Y = np.meshgrid(sx, sy)                                   # (H*sub, W*sub)
    dirs = d + X[..., None] * right + Y[..., None] * up
    dirs /= np.linalg.norm(dirs, axis=-1, keepdims=True)
    dirs = dirs.reshape(height, sub, width, sub, 3).transpose(0, 2, 1, 3, 4).reshape(height, width, sub * sub, 3)
    return pos, dirs


def _hit_rect(o, dirs, r):
    """Ray parameter t of the hits of dirs from o with rectangle r (inf where missed or from behind)."""
    org = np.array(r["origin"], float)
    u, v, n = (np.array(r[k], float) for k in ("u", "v", "normal"))
    dn = dirs @ n
    with np.errstate(divide="ignore", invalid="ignore"):
        t = ((org - o) @ n) / dn
    p = o + t[..., None] * dirs - org
    a = (p @ u) / (u @ u)
    b = (p @ v) / (v @ v)
    ok = (t > 1e-9) & (a >= 0) & (a <= 1) & (b >= 0) & (b <= 1) & np.isfinite(t)
    return np.where(ok, t, np.inf), dn


def analytic_direct_rectangles(desc, width, height, sub=4):
    """Exact direct radiance (box-filtered over sub x sub samples per pixel) of a scene made of
    rectangles (one-sided, lit from the normal side; diffuse, plus the normalized Phong lobe of
    phong.py where a rectangle has "specular"), with shadows by the other rectangles.
    Returns (HxWx3 image, HxW coverage)."""
    from . import phong
    cam = desc["camera"]
    o, dirs = camera_rays(cam, width, height, sub)
    rects = desc["rectangles"]
    light = desc["light"]
    lp = np.array(light["position"], float)
    ld = np.array(light["focal_point"], float) - lp
    ld /= np.linalg.norm(ld)
    col = np.array(light.get("color", [1, 1, 1]), float)
    ts = [_hit_rect(o, dirs, r) for r in rects]
    T = np.stack([t for t, _ in ts])            # (R, H, W, S)
    idx = np.argmin(T, axis=0)
    tmin = np.min(T, axis=0)
    hit = np.isfinite(tmin)
    L = np.zeros(dirs.shape[:3] + (3,))
    for k, r in enumerate(rects):
        sel = hit & (idx == k)
        if not sel.any():
            continue
        n = np.array(r["normal"], float)
        front = ts[k][1] < 0                     # seen from the normal side
        sel &= front
        p = o + tmin[sel][:, None] * dirs[sel]
        to_l = lp - p
        dist = np.linalg.norm(to_l, axis=-1)
        wl = to_l / dist[:, None]
        cos_i = np.clip(wl @ n, 0, None)
        theta = np.arccos(np.clip(-(wl @ ld), -1, 1))
        f = spot_falloff(theta, light["beam_angle"], light["cutoff_angle"])
        # shadow rays from p towards the light
        vis = np.ones(len(p), bool)
        for j, q in enumerate(rects):
            if j == k:
                continue
            tq, _ = _hit_rect(lp, -wl, q)
            vis &= ~(tq < dist - 1e-6)
        E = light["intensity"] * f * cos_i / dist ** 2 * vis
        ks = float(r.get("specular", 0.0))
        if ks > 0.0:
            f = phong.eval_numpy(r["albedo"], ks, float(r.get("shininess", 1.0)), n, -dirs[sel], wl)
        else:
            f = (np.array(r["albedo"], float) / math.pi)[None, :]
        L[sel] = f * E[:, None] * col[None, :]
    return L.mean(axis=2), hit.mean(axis=2)


def furnace_values(desc):
    """Sphere scene with the spot at the centre: direct radiance at full beam, and the (uniform)
    one-bounce and all-bounce indirect radiance: rho/pi I/R^2, rho^2 Phi/(4 pi^2 R^2), /(1-rho)."""
    s = desc["spheres"][0]
    rho = float(np.mean(s["albedo"]))
    R = float(s["radius"])
    light = desc["light"]
    phi = spot_flux(light)
    direct = rho / math.pi * light["intensity"] / R ** 2
    bounce1 = rho ** 2 * phi / (4 * math.pi ** 2 * R ** 2)
    return {"rho": rho, "R": R, "flux": phi, "direct_full_beam": direct,
            "indirect_1": bounce1, "indirect_all": bounce1 / (1 - rho)}


def analytic_sphere_direct(desc, width, height, sub=4):
    """Direct radiance of the furnace sphere (spot at the centre): rho/pi I f(theta)/R^2."""
    s = desc["spheres"][0]
    c = np.array(s["center"], float)
    R = float(s["radius"])
    light = desc["light"]
    lp = np.array(light["position"], float)
    assert np.allclose(lp, c), "analytic sphere direct needs the spot at the centre"
    o, dirs = camera_rays(desc["camera"], width, height, sub)
    oc = o - c
    b = dirs @ oc
    cc = oc @ oc - R * R
    t = -b + np.sqrt(np.maximum(b * b - cc, 0))   # inside: the far root
    p = o + t[..., None] * dirs
    wl = (p - lp) / np.linalg.norm(p - lp, axis=-1, keepdims=True)
    ld = np.array(light["focal_point"], float) - lp
    ld /= np.linalg.norm(ld)
    theta = np.arccos(np.clip(wl @ ld, -1, 1))
    f = spot_falloff(theta, light["beam_angle"], light["cutoff_angle"])
    rho = np.array(s["albedo"], float)
    L = f[..., None] * (rho / math.pi) * light["intensity"] / R ** 2
    return L.mean(axis=2), theta
