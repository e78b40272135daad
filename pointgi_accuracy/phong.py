"""PointGI's material as a Mitsuba 3 BSDF plugin: diffuse + normalized Phong (Lafortune).

    f(wi, wo) = kd / pi + ks (n + 2) / (2 pi) max(0, dot(R(wi), wo))^n,   R(wi) = mirror of wi

the lobe of Shaders/pointgi_formulas.glsl (pgiBRDF), one-sided (zero below the horizon
on either side). Mitsuba 3 ships no Phong BSDF (Mitsuba 0.6's `phong` is gone; its
`roughplastic`/`roughconductor` are microfacet models with Fresnel and Smith shadowing,
a different lobe), so references of glossy scenes use this plugin, registered as
"pointgi_phong" by register() (reference.py calls it). It is written with Dr.Jit
operations only, so the llvm variant traces it into its kernels like a built-in BSDF.

Sampling: the diffuse lobe (cosine-weighted) with probability lum(kd) / (lum(kd) + ks),
else the Phong lobe around R (pdf (n + 1)/(2 pi) cos^n); eval/pdf are the mixture's, so
the estimator is unbiased whatever the split.

Properties: kd (rgb, via "kd_r", "kd_g", "kd_b" floats), "ks" (float), "n" (float).
"""
import math

_registered = False


def register(mi):
    """Registers "pointgi_phong" with the Mitsuba module mi (once per process and variant)."""
    global _registered
    if _registered:
        return
    import drjit as dr

    class PointGIPhong(mi.BSDF):
        def __init__(self, props):
            mi.BSDF.__init__(self, props)
            self.kd = mi.Color3f(props.get("kd_r", 0.5), props.get("kd_g", 0.5), props.get("kd_b", 0.5))
            self.ks = float(props.get("ks", 0.0))
            self.n = float(props.get("n", 1.0))
            lum_kd = 0.2126 * props.get("kd_r", 0.5) + 0.7152 * props.get("kd_g", 0.5) + 0.0722 * props.get("kd_b", 0.5)
            total = lum_kd + self.ks
            self.p_spec = self.ks / total if total > 0 else 0.0
            flags = (mi.BSDFFlags.DiffuseReflection | mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide)
            self.m_components = [flags]
            self.m_flags = flags

        def _lobe(self, wi, wo):
            r = mi.Vector3f(-wi.x, -wi.y, wi.z)
            c = dr.maximum(dr.dot(r, wo), 0.0)
            return c, r

        def _eval_pdf(self, si, wo, active):
            cos_i = mi.Frame3f.cos_theta(si.wi)
            cos_o = mi.Frame3f.cos_theta(wo)
            ok = active & (cos_i > 0.0) & (cos_o > 0.0)
            c, _ = self._lobe(si.wi, wo)
            cn = dr.power(c, self.n)
            f_spec = self.ks * (self.n + 2.0) / (2.0 * math.pi) * cn
            value = (self.kd * (1.0 / math.pi) + f_spec) * cos_o
            pdf = (1.0 - self.p_spec) * cos_o * (1.0 / math.pi) + self.p_spec * (self.n + 1.0) / (2.0 * math.pi) * cn
            return dr.select(ok, value, 0.0), dr.select(ok, pdf, 0.0)

        def sample(self, ctx, si, sample1, sample2, active=True):
            cos_i = mi.Frame3f.cos_theta(si.wi)
            active = active & (cos_i > 0.0)
            spec = sample1 < self.p_spec
            wo_d = mi.warp.square_to_cosine_hemisphere(sample2)
            # Phong lobe around R: cos(alpha) = u^(1/(n+1))
            ca = dr.power(sample2.x, 1.0 / (self.n + 1.0))
            sa = dr.safe_sqrt(1.0 - ca * ca)
            phi = 2.0 * math.pi * sample2.y
            _, r = self._lobe(si.wi, mi.Vector3f(0, 0, 1))
            local = mi.Vector3f(sa * dr.cos(phi), sa * dr.sin(phi), ca)
            wo_s = mi.Frame3f(r).to_world(local)
            wo = dr.select(spec, wo_s, wo_d)
            value, pdf = self._eval_pdf(si, wo, active)
            bs = dr.zeros(mi.BSDFSample3f)
            bs.wo = wo
            bs.pdf = pdf
            bs.eta = 1.0
            bs.sampled_type = mi.UInt32(+mi.BSDFFlags.GlossyReflection)
            bs.sampled_component = mi.UInt32(0)
            ok = active & (pdf > 0.0)
            weight = dr.select(ok, value / dr.select(ok, pdf, 1.0), 0.0)
            return (bs, weight)

        def eval(self, ctx, si, wo, active=True):
            return self._eval_pdf(si, wo, active)[0]

        def pdf(self, ctx, si, wo, active=True):
            return self._eval_pdf(si, wo, active)[1]

        def eval_pdf(self, ctx, si, wo, active=True):
            return self._eval_pdf(si, wo, active)

        def eval_diffuse_reflectance(self, si, active=True):
            return self.kd

        def traverse(self, callback):
            pass

        def parameters_changed(self, keys):
            pass

        def to_string(self):
            return "PointGIPhong[ks=%g, n=%g]" % (self.ks, self.n)

    mi.register_bsdf("pointgi_phong", lambda props: PointGIPhong(props))
    _registered = True


def bsdf_dict(albedo, specular, shininess):
    """The Mitsuba dict of a PointGI material (diffuse albedo rgb, ks, n)."""
    a = [float(x) for x in albedo]
    return {"type": "pointgi_phong", "kd_r": a[0], "kd_g": a[1], "kd_b": a[2], "ks": float(specular),
            "n": float(shininess)}


def eval_numpy(kd, ks, n, normal, wi, wo):
    """f(wi, wo) (no cosine) of the same lobe for numpy arrays of unit directions (..., 3): the
    CPU twin used by scene.py's exact direct light and the tests."""
    import numpy as np
    normal = np.asarray(normal, float)
    cos_i = np.sum(wi * normal, axis=-1)
    cos_o = np.sum(wo * normal, axis=-1)
    r = 2.0 * cos_i[..., None] * normal - wi
    c = np.clip(np.sum(r * wo, axis=-1), 0.0, None)
    spec = ks * (n + 2.0) / (2.0 * math.pi) * c ** n
    f = np.asarray(kd, float) / math.pi + spec[..., None]
    return np.where(((cos_i > 0) & (cos_o > 0))[..., None], f, 0.0)
