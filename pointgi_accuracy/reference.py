"""Path-traced references with Mitsuba 3, built from the scene description JSON.

    python -m pointgi_accuracy.reference --scene cornell --spp 1024 [--width W --height H]
                                         [--depths 2 3 4 5 -1] [--check]
(`./pointgi reference ...` runs this in the project's venv.)

For each max_depth d of --depths (Mitsuba's path tracer: 2 = direct only, 3 = +1
bounce, ..., -1 = unbounded) it renders the scene twice, with two seeds and the same
spp; the reference is their mean, its noise is estimated from their difference.
Per-bounce images come from subtracting consecutive depths rendered with equal seed
and spp (correlated, so the difference is far less noisy than either). Results are
cached under a hash of the scene JSON and the settings (default
Benchmarks/references/cache/, git-ignored; $POINTGI_REFERENCE_CACHE overrides), so a
rerun with the same scene and settings costs nothing.

Files per cached reference: depth_<d>.exr (d = 2, 3, ..., inf), bounce_<k>.exr
(k = 0 direct, 1, 2, 3: the light of exactly k indirect bounces), indirect.exr
(unbounded minus direct), sigma_<name>.exr (per-pixel standard error of each image),
mask.exr (geometry coverage), scene.json and meta.json (settings, timings, noise).
"""
import argparse
import hashlib
import json
import math
import os
import sys
import time

import numpy as np

from . import exr
from . import phong
from . import scene as scn

LLVM19 = "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1"
ROOT = scn.ROOT
DEFAULT_CACHE = os.path.join(ROOT, "Benchmarks", "references", "cache")
DEFAULT_DEPTHS = (2, 3, 4, 5, -1)
# Samples per pixel per Mitsuba pass (keeps the wavefront of the llvm variant small).
MAX_SAMPLES_PER_PASS = 1 << 22

_mi = None


def mitsuba(variant=None):
    """Imports Mitsuba with llvm_ad_rgb where Debian's libLLVM 19 is present, else scalar_rgb."""
    global _mi
    if _mi is not None:
        return _mi
    if os.path.exists(LLVM19):
        os.environ.setdefault("DRJIT_LIBLLVM_PATH", LLVM19)
    import mitsuba as mi
    want = variant or os.environ.get("POINTGI_MITSUBA_VARIANT")
    order = [want] if want else (["llvm_ad_rgb", "scalar_rgb"] if os.path.exists(LLVM19) else ["scalar_rgb"])
    err = None
    for v in order:
        try:
            mi.set_variant(v)
            mi.set_log_level(mi.LogLevel.Error)
            phong.register(mi)
            _mi = mi
            return mi
        except Exception as e:  # variant missing or LLVM not loadable
            err = e
    raise RuntimeError("no usable Mitsuba variant (%s): %s" % (order, err))


def _rect_matrix(r):
    """to_world of Mitsuba's rectangle ([-1, 1]^2 in z = 0, normal +z) for a JSON rectangle."""
    o = np.array(r["origin"], float)
    u = np.array(r["u"], float)
    v = np.array(r["v"], float)
    n = np.array(r["normal"], float)
    n /= np.linalg.norm(n)
    c = o + 0.5 * u + 0.5 * v
    if np.dot(np.cross(u, v), n) < 0:   # keep a right-handed frame so that +z maps to n
        u, v = v, u
    m = np.eye(4)
    m[:3, 0] = 0.5 * u
    m[:3, 1] = 0.5 * v
    m[:3, 2] = n
    m[:3, 3] = c
    return m


def _any_perpendicular(d):
    d = np.asarray(d, float)
    a = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.9 * np.linalg.norm(d) else np.array([1.0, 0.0, 0.0])
    return np.cross(d, np.cross(a, d))


def scene_dict(desc, width, height, spp=16, seed=0, max_depth=2, albedo_override=None, integrator=None):
    """The Mitsuba scene dict of a description (albedo_override: every BSDF that albedo, e.g. 1 for
    the coverage mask)."""
    mi = mitsuba()
    T = mi.ScalarTransform4f
    cam = desc["camera"]
    light = desc["light"]

    def bsdf(obj):
        """Diffuse, or PointGI's diffuse + normalized Phong lobe (phong.py) where the JSON gives a
        specular albedo (glossy scenes); albedo_override (the coverage mask) makes all diffuse."""
        if albedo_override is None and float(obj.get("specular", 0.0)) > 0.0:
            return phong.bsdf_dict(obj["albedo"], obj["specular"], obj.get("shininess", 1.0))
        a = obj["albedo"] if albedo_override is None else [albedo_override] * 3
        return {"type": "diffuse", "reflectance": {"type": "rgb", "value": [float(x) for x in a]}}

    d = {"type": "scene",
         "integrator": integrator or {"type": "path", "max_depth": int(max_depth), "hide_emitters": True},
         "sensor": {"type": "perspective", "fov": float(cam["view_angle"]), "fov_axis": "y",
                    "near_clip": 1e-3, "far_clip": 1e4,
                    "to_world": T().look_at(origin=cam["position"], target=cam["focal_point"], up=cam["view_up"]),
                    "film": {"type": "hdrfilm", "width": int(width), "height": int(height),
                             "rfilter": {"type": "box"}, "pixel_format": "rgb",
                             "component_format": "float32"},
                    "sampler": {"type": "multijitter", "sample_count": int(spp), "seed": int(seed)}}}
    for i, r in enumerate(desc["rectangles"]):
        d["rect_%03d" % i] = {"type": "rectangle", "to_world": T(_rect_matrix(r).tolist()),
                              "bsdf": bsdf(r)}
    for i, s in enumerate(desc["spheres"]):
        d["sphere_%03d" % i] = {"type": "sphere", "center": [float(x) for x in s["center"]],
                                "radius": float(s["radius"]), "flip_normals": bool(s.get("inward", False)),
                                "bsdf": bsdf(s)}
    if desc.get("lights") is not None:
        # The sun and the sky (scn.outdoor_lights) instead of the scene's spot.
        for i, l in enumerate(desc["lights"]):
            d["light_%02d" % i] = _emitter(l)
        return d
    lp = np.array(light["position"], float)
    lf = np.array(light["focal_point"], float)
    color = np.array(light.get("color", [1, 1, 1]), float) * light["intensity"]
    beam = min(float(light["beam_angle"]), float(light["cutoff_angle"]))
    d["spot"] = {"type": "spot", "to_world": T().look_at(origin=lp.tolist(), target=lf.tolist(),
                                                        up=_any_perpendicular(lf - lp).tolist()),
                 "intensity": {"type": "rgb", "value": color.tolist()},
                 "cutoff_angle": float(light["cutoff_angle"]), "beam_width": beam}
    return d


def _emitter(l):
    """A Mitsuba emitter of a light description (scn.outdoor_lights, scn.point_lights): a point
    light as `point` (intensity in W/sr x colour), the sun as `directional`
    (irradiance = DNI x colour, travelling along -towards), the uniform sky as an `envmap` of
    radiance DHI / pi x colour above the horizon and 0 below it, in a frame whose up is the
    light's "up" (Mitsuba's envmap is +Y up)."""
    mi = mitsuba()
    T = mi.ScalarTransform4f
    if l["type"] == "sun":
        t = np.asarray(l["towards"], float)
        t = t / np.linalg.norm(t)
        return {"type": "directional", "direction": (-t).tolist(),
                "irradiance": {"type": "rgb", "value": (float(l["dni"]) * np.asarray(l["color"], float)).tolist()}}
    if l["type"] == "sky":
        if l.get("model", "uniform") != "uniform":
            raise ValueError("the reference's sky is uniform")
        h, w = 256, 512
        img = np.zeros((h, w, 3), np.float32)
        img[: h // 2] = (float(l["dhi"]) / math.pi) * np.asarray(l["color"], np.float32)
        up = np.asarray(l.get("up", [0, 1, 0]), float)
        up = up / np.linalg.norm(up)
        # A frame taking +Y to up.
        a = np.array([1.0, 0.0, 0.0]) if abs(up[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
        x = np.cross(up, a)
        x /= np.linalg.norm(x)
        z = np.cross(x, up)
        m = np.eye(4)
        m[:3, 0], m[:3, 1], m[:3, 2] = x, up, z
        return {"type": "envmap", "bitmap": mi.Bitmap(img), "to_world": T(m.tolist())}
    if l["type"] == "point":
        return {"type": "point", "position": [float(x) for x in l["position"]],
                "intensity": {"type": "rgb", "value": (float(l["intensity"]) * np.asarray(l["color"], float)).tolist()}}
        raise ValueError("unknown light type %r" % l["type"])


def _render(desc, width, height, spp, seed, max_depth, return_spp=False):
    """Mean of passes of at most MAX_SAMPLES_PER_PASS samples; deterministic in (seed, spp).
    Samplers may round a pass's count up (multijitter): passes are weighted by the count used."""
    mi = mitsuba()
    per_pass = max(1, min(spp, MAX_SAMPLES_PER_PASS // (width * height)))
    scene = mi.load_dict(scene_dict(desc, width, height, per_pass, seed, max_depth))
    sampler = scene.sensors()[0].sampler()
    acc = np.zeros((height, width, 3))
    done, used, k = 0, 0, 0
    while done < spp:
        n = min(per_pass, spp - done)
        img = mi.render(scene, spp=n, seed=seed * 7919 + k)
        w = int(sampler.sample_count())
        acc += np.array(img, dtype=np.float64)[..., :3] * w
        done += n
        used += w
        k += 1
    return (acc / used, used) if return_spp else acc / used


def coverage_mask(desc, width, height, spp=64):
    """Fraction of each pixel covered by geometry (Mitsuba, every albedo 1, aov albedo)."""
    mi = mitsuba()
    d = scene_dict(desc, width, height, spp, 0, 2, albedo_override=1.0,
                   integrator={"type": "aov", "aovs": "a:albedo"})
    img = np.array(mi.render(mi.load_dict(d), spp=spp), dtype=np.float64)
    return img[..., -3:].mean(axis=-1)


def settings_key(desc, width, height, spp, seeds, depths, variant):
    s = {"scene": json.loads(scn.canonical(desc)), "width": width, "height": height, "spp": spp,
         "seeds": list(seeds), "depths": sorted(depths, key=lambda d: 1e9 if d < 0 else d),
         "variant": variant, "integrator": "path", "sampler": "multijitter", "rfilter": "box",
         "format": 1}
    if any(float(r.get("specular", 0.0)) > 0.0 for r in desc.get("rectangles", []) + desc.get("spheres", [])):
        s["bsdf_plugin"] = "pointgi_phong 1"   # bump when phong.py's lobe or sampling changes
    return hashlib.sha256(json.dumps(s, sort_keys=True).encode()).hexdigest()[:16]


def _depth_name(d):
    return "inf" if d < 0 else str(d)


def _noise(a, b, mask):
    """Noise of the mean of two independent estimates a, b: per-pixel sigma and summaries."""
    ref = 0.5 * (a + b)
    var = 0.25 * (a - b) ** 2                 # E[var] = variance of the mean of two
    m = mask
    denom = np.mean(ref[m] ** 2)
    return ref, np.sqrt(var), {
        "rel_rmse": float(math.sqrt(np.mean(var[m]) / denom)) if denom > 0 else None,
        "relmse": float(np.mean((var / (ref ** 2 + 1e-2))[m])),
        "rmse": float(math.sqrt(np.mean(var[m]))),
        "mean": float(np.mean(ref[m])),
        "mean_sigma": float(math.sqrt(np.mean(var[m]) / (m.sum() * 3))),  # sigma of the image mean (rough)
    }


class Reference:
    """A cached reference: .dir, .meta, .image(name), .sigma(name), .mask()."""

    def __init__(self, path):
        self.dir = path
        with open(os.path.join(path, "meta.json")) as f:
            self.meta = json.load(f)
        with open(os.path.join(path, "scene.json")) as f:
            self.scene = json.load(f)

    def image(self, name):
        return exr.read(os.path.join(self.dir, name + ".exr")).astype(np.float64)

    def sigma(self, name):
        return exr.read(os.path.join(self.dir, "sigma_" + name + ".exr")).astype(np.float64)

    def mask(self, threshold=0.999):
        return exr.read(os.path.join(self.dir, "mask.exr"))[..., 0] >= threshold

    def direct(self):
        return self.image("bounce_0")


def render_reference(desc, width, height, spp, depths=DEFAULT_DEPTHS, seeds=(1, 2), cache_dir=None,
                     force=False, log=print):
    """Renders (or finds in the cache) the references of desc; returns a Reference."""
    mi = mitsuba()
    depths = sorted(set(int(d) for d in depths), key=lambda d: 1e9 if d < 0 else d)
    if any(d == 1 or d == 0 or d < -1 for d in depths):
        raise ValueError("depths must be >= 2 or -1")
    cache_dir = cache_dir or os.environ.get("POINTGI_REFERENCE_CACHE") or DEFAULT_CACHE
    key = settings_key(desc, width, height, spp, seeds, depths, mi.variant())
    path = os.path.join(cache_dir, "%s-%dx%d-%dspp-%s" % (desc["scene"], width, height, spp, key))
    if not force and os.path.exists(os.path.join(path, "meta.json")):
        log("reference: cached %s" % path)
        return Reference(path)
    os.makedirs(path, exist_ok=True)
    t0 = time.time()
    cov = coverage_mask(desc, width, height)
    mask = cov >= 0.999
    if not mask.any():
        mask = np.ones_like(mask)
    exr.write(os.path.join(path, "mask.exr"), cov)
    renders, timings, spp_used = {}, {}, spp
    for d in depths:
        t = time.time()
        out = [_render(desc, width, height, spp, s, d, return_spp=True) for s in seeds]
        renders[d] = [img for img, _ in out]
        spp_used = out[0][1]
        timings[_depth_name(d)] = (time.time() - t) / len(seeds)
        log("reference: %s max_depth %s, %d spp x %d seeds: %.1f s per seed" % (
            desc["scene"], _depth_name(d), spp, len(seeds), timings[_depth_name(d)]))
    noise = {}

    def store(name, a, b):
        ref, sig, nz = _noise(a, b, mask)
        exr.write(os.path.join(path, name + ".exr"), ref)
        exr.write(os.path.join(path, "sigma_" + name + ".exr"), sig)
        noise[name] = nz

    for d in depths:
        store("depth_" + _depth_name(d), *renders[d])
    # bounce_k = depth (k+2) - depth (k+1); bounce_0 = depth 2 (direct)
    if 2 in renders:
        store("bounce_0", *renders[2])
    for d in depths:
        if d >= 3 and (d - 1) in renders:
            store("bounce_%d" % (d - 2), *[x - y for x, y in zip(renders[d], renders[d - 1])])
        if d == -1 and 2 in renders:
            store("indirect", *[x - y for x, y in zip(renders[-1], renders[2])])
    meta = {"scene_name": desc["scene"], "width": width, "height": height, "spp": spp, "spp_used": spp_used,
            "seeds": list(seeds), "depths": depths, "variant": mi.variant(), "mitsuba": mi.__version__, "integrator": "path",
            "sampler": "multijitter", "key": key, "seconds_per_seed": timings,
            "seconds_total": time.time() - t0, "noise": noise,
            "images": sorted(f[:-4] for f in os.listdir(path) if f.endswith(".exr") and not f.startswith("sigma_")),
            "mask_pixels": int(mask.sum())}
    with open(os.path.join(path, "scene.json"), "w") as f:
        json.dump(desc, f, indent=1)
    with open(os.path.join(path, "meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
    log("reference: wrote %s (%.1f s)" % (path, meta["seconds_total"]))
    return Reference(path)


def render_equal_time(desc, width, height, seconds, max_depth=2, seed=11, probe_spp=4):
    """A Mitsuba render given about `seconds` (the spp that fit, measured by a probe); returns (img, spp, s)."""
    mitsuba()
    _render(desc, width, height, probe_spp, seed, max_depth)      # JIT warm-up
    t = time.time()
    _render(desc, width, height, probe_spp, seed, max_depth)
    per_spp = (time.time() - t) / probe_spp
    spp = max(1, int(seconds / per_spp))
    t = time.time()
    img, used = _render(desc, width, height, spp, seed, max_depth, return_spp=True)
    return img, used, time.time() - t


# ---------------------------------------------------------------------------
# Checks of the reference against analytic values

def check_furnace(ref, log=print, sigmas=4.0, rel_floor=0.003):
    """The furnace sphere (spot at the centre): direct radiance in the full beam must equal
    rho/pi I/R^2; the one-bounce indirect radiance rho^2 Phi/(4 pi^2 R^2) everywhere
    (Phi = I 2 pi int falloff sin); unbounded indirect that / (1 - rho). Within `sigmas` times
    the reference's own noise (of the mean over the pixels compared) plus rel_floor."""
    desc = ref.scene
    v = scn.furnace_values(desc)
    W, H = ref.meta["width"], ref.meta["height"]
    results = []

    def compare(name, img, sig, sel, expected):
        got = float(img[sel].mean())
        # sigma of the mean: per-pixel sigmas are noisy single estimates; average their squares
        s_mean = float(math.sqrt(np.mean(sig[sel] ** 2) / sel.sum()))
        tol = sigmas * s_mean + rel_floor * abs(expected) + 1e-5 * v["direct_full_beam"]
        ok = abs(got - expected) <= tol
        results.append({"check": name, "expected": expected, "got": got, "tolerance": tol,
                        "noise_sigma_of_mean": s_mean, "pixels": int(sel.sum()), "ok": bool(ok)})
        log("furnace %-22s expected %.6g got %.6g (|diff| %.3g, tolerance %.3g = %g sigma + %g%%) %s" % (
            name, expected, got, abs(got - expected), tol, sigmas, 100 * rel_floor, "ok" if ok else "FAILED"))

    images = ref.meta["images"]
    if "bounce_0" in images:
        analytic, theta = scn.analytic_sphere_direct(desc, W, H, sub=4)
        full = (theta.max(axis=2) < math.radians(desc["light"]["beam_angle"]) - 1e-3)
        sel = np.repeat(full[..., None], 3, axis=-1)
        if full.any():
            compare("direct (full beam)", ref.image("bounce_0"), ref.sigma("bounce_0"), sel, v["direct_full_beam"])
        dark = theta.min(axis=2) > math.radians(desc["light"]["cutoff_angle"]) + 1e-3
        sel = np.repeat(dark[..., None], 3, axis=-1)
        if dark.any():
            compare("direct (outside cone)", ref.image("bounce_0"), ref.sigma("bounce_0"), sel, 0.0)
        allpx = np.ones((H, W, 3), bool)
        compare("direct (whole image)", ref.image("bounce_0"), ref.sigma("bounce_0"), allpx,
                float(analytic.mean()))
    allpx = np.ones((H, W, 3), bool)
    if "bounce_1" in images:
        compare("indirect, 1 bounce", ref.image("bounce_1"), ref.sigma("bounce_1"), allpx, v["indirect_1"])
    if "bounce_2" in images:
        compare("indirect, 2nd bounce", ref.image("bounce_2"), ref.sigma("bounce_2"), allpx,
                v["indirect_1"] * v["rho"])
    if "indirect" in images:
        compare("indirect, unbounded", ref.image("indirect"), ref.sigma("indirect"), allpx, v["indirect_all"])
    return results


def check_direct_analytic(ref, log=print, sub=4, tol_rel=0.02):
    """Rectangle scenes: the direct reference against the exact direct radiance (scene.py's own
    ray caster: same camera convention, top row first, x to the right). A check of the Mitsuba
    scene conversion and of image orientation. Compares relative L1 (mre) over the mask."""
    from . import metrics
    desc = ref.scene
    W, H = ref.meta["width"], ref.meta["height"]
    analytic, cov = scn.analytic_direct_rectangles(desc, W, H, sub=sub)
    got = ref.direct()
    mask = ref.mask() & (cov >= 0.999)
    e = metrics.mre(got, analytic, mask)
    flipped = metrics.mre(got[:, ::-1], analytic, mask[:, ::-1] & mask)
    vflipped = metrics.mre(got[::-1], analytic, mask[::-1] & mask)
    nz = ref.meta["noise"]["bounce_0"]["rel_rmse"]
    ok = e <= tol_rel
    log("direct vs analytic (%s %dx%d): mre %.4f (tolerance %.3f; reference noise rel RMSE %.4f); "
        "mirrored left-right %.3f, upside down %.3f %s" % (desc["scene"], W, H, e, tol_rel, nz, flipped, vflipped,
                                                         "ok" if ok else "FAILED"))
    return {"check": "direct_vs_analytic", "scene": desc["scene"], "mre": e, "mre_mirrored_lr": flipped,
            "mre_upside_down": vflipped, "tolerance": tol_rel, "ok": bool(ok)}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="pointgi reference", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="cornell", choices=scn.SCENES)
    ap.add_argument("--spp", type=int, default=256)
    ap.add_argument("--width", type=int, default=256)
    ap.add_argument("--height", type=int, default=192)
    ap.add_argument("--depths", type=int, nargs="+", default=list(DEFAULT_DEPTHS),
                    help="Mitsuba max_depth values: 2 direct, 3 +1 bounce, ..., -1 unbounded")
    ap.add_argument("--seeds", type=int, nargs=2, default=[1, 2])
    ap.add_argument("--cache", default=None, help="cache folder (default Benchmarks/references/cache)")
    ap.add_argument("--force", action="store_true", help="render even if cached")
    ap.add_argument("--check", action="store_true",
                    help="check against analytic values (sphere: furnace; plane, cornell, cornell-glossy: "
                         "direct light, glossy lobe included)")
    ap.add_argument("--variant", default=None, help="Mitsuba variant (default llvm_ad_rgb, else scalar_rgb)")
    ap.add_argument("--scene-args", default="", help="extra pointgi-scene flags (camera/light overrides)")
    o = ap.parse_args(argv)
    mitsuba(o.variant)
    desc = scn.load(o.scene, o.width, o.height, o.scene_args.split())
    ref = render_reference(desc, o.width, o.height, o.spp, o.depths, tuple(o.seeds), o.cache, o.force)
    print("reference: %s" % ref.dir)
    for name, nz in sorted(ref.meta["noise"].items()):
        print("  %-10s mean %.5g  noise: rel RMSE %s, relMSE %.3g" % (
            name, nz["mean"], "%.4f" % nz["rel_rmse"] if nz["rel_rmse"] is not None else "-", nz["relmse"]))
    ok = True
    if o.check:
        if o.scene == "sphere":
            ok = all(r["ok"] for r in check_furnace(ref))
        elif 2 in o.depths:
            ok = check_direct_analytic(ref)["ok"]
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
