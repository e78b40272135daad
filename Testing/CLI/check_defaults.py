"""The ParaView representation's defaults (Plugin/Representation/PointGI.xml
default_values) match the pass's (read back by pointgi-render, whose GI defaults
come from a default vtkPointGIPass, into its timings JSON): a default documented
in one place and drifting in another fails here.

usage: check_defaults.py POINTGI_RENDER PointGI.xml TEMP_JSON
"""
import json
import subprocess
import sys
import xml.etree.ElementTree as ET

render, xml_path, out = sys.argv[1:4]
subprocess.run([render, "--scene", "plane", "--points", "2000", "--width", "16", "--height", "16",
                "--timings", out], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
js = json.load(open(out))
defaults = {}
for prop in ET.parse(xml_path).getroot().iter():
    if prop.get("name", "").startswith("GI") and prop.get("default_values") is not None:
        defaults[prop.get("name")] = prop.get("default_values")
# representation property -> (timings JSON key, conversion of the XML text)
pairs = {
    "GIBounces": ("bounces_requested", int),
    "GIBounceThreshold": ("bounce_threshold", float),
    "GIPreviousVPLOnly": ("previous_vpl_only", lambda v: v == "1"),
    "GICacheIndirectLight": ("cache_indirect_light", lambda v: v == "1"),
    "GICacheCameraGBuffer": ("cache_camera_gbuffer", lambda v: v == "1"),
    "GIClipSplatsAtEdges": ("clip_splats_at_edges", lambda v: v == "1"),
    "GIVPLs": ("vpls", int),
    "GIInterleave": ("interleave", int),
    "GIISMResolution": ("ism_resolution", int),
    "GIISMAtlasResolution": ("ism_atlas_resolution", int),
    "GIPullPush": ("pull_push", int),
    "GIShadowMapResolution": ("shadow_map_resolution", int),
    "GIISMBias": ("ism_bias", float),
    "GIGeometryClamp": ("geometry_clamp", float),
}
failures = 0
for name, (key, conv) in pairs.items():
    if name not in defaults or key not in js:
        print("FAILED: %s or %s missing" % (name, key))
        failures += 1
        continue
    want, got = conv(defaults[name]), js[key]
    ok = want == got if not isinstance(want, float) else abs(want - got) < 1e-12
    print("%s: %s default %r, pass %r" % ("ok" if ok else "FAILED", name, want, got))
    failures += 0 if ok else 1
sys.exit(1 if failures else 0)
