"""The settings table (Rendering/vtkPointGISettings.h) against every other door:

- the ServerManager XML (Plugin/Representation/PointGI.xml): every setting with a
  ParaView property has it, with the table's default and range (or choices), and
  every GI property is either a table setting or one of NOT_TABLE below;
- pointgi-render: every flag is in --help; a render with no flag reports the
  table's default for every setting in its timings JSON (so the pass's defaults
  come from the table); a render with every flag set to another valid value
  reports exactly those values (parse, apply, report).

usage: check_settings.py POINTGI_RENDER PointGI.xml TEMP_DIR
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

render, xml_path, tmp = sys.argv[1:4]
os.makedirs(tmp, exist_ok=True)
failures = []


def check(ok, msg):
    print(("ok: " if ok else "FAILED: ") + msg)
    if not ok:
        failures.append(msg)


table = json.loads(subprocess.run([render, "--settings-json"], check=True, stdout=subprocess.PIPE,
                                  universal_newlines=True).stdout)
usage = subprocess.run([render, "--help"], check=True, stdout=subprocess.PIPE,
                       universal_newlines=True).stdout
check(len(table) >= 20, "the table lists %d settings" % len(table))

# GI properties of the representation that are not rendering settings of the
# table: the sun's date (a string), the point light (the pass keeps a list of them,
# vtkPointGIPass::AddPointLight), per-representation material and splat settings, the preset, and read-only
# diagnostics (GIDistributed, GIAccumulation; GIWriteHDR, GIWriteStats and GICollectTimings, the distributed
# tests' and benchmark's per-rank output). The three-component settings (type "vec3") are table
# rows too.
NOT_TABLE = {"GISunDate", "GIPointLightPosition", "GIPointLightIntensity", "GIPointLightColor",
             "GIAlbedoArray", "GIRadiusArray", "GISplatScale", "GIPreset", "GIAppliedSettings",
             "GIPassState", "GILastLight", "GILastFrame", "GILastUpSource", "GILastAutomaticLight",
             "GIDistributed", "GIAccumulation", "GIWriteHDR", "GIWriteStats", "GICollectTimings"}

props = {}
for p in ET.parse(xml_path).getroot().iter():
    if p.tag.endswith("VectorProperty") and p.get("name", "").startswith("GI"):
        props[p.get("name")] = p


def num(text):
    return float(text)


for row in table:
    name, prop = row["name"], row["property"]
    for flag in (row["flag"], row["off_flag"]):
        if flag:
            check(flag in usage, "%s: pointgi-render --help lists %s" % (name, flag))
    if not prop:
        continue
    p = props.get(prop)
    check(p is not None, "%s: the XML has the property %s" % (name, prop))
    if p is None:
        continue
    d = p.get("default_values")
    if row["type"] == "vec3":
        got = [num(x) for x in (d or "").split()]
        check(p.get("number_of_elements") == "3" and len(got) == 3 and
              all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(got, row["default"])),
              "%s: %s has 3 elements, default %s equals the table's %r" % (name, prop, d, row["default"]))
        continue
    check(d is not None and math.isclose(num(d), row["default"], rel_tol=1e-12, abs_tol=1e-12),
          "%s: %s default %s equals the table's %r" % (name, prop, d, row["default"]))
    # A default the documentation string states must be the table's too.
    doc = " ".join((p.findtext("Documentation") or "").split())
    for m in re.finditer(r"\bDefault (on|off|[-+]?[0-9][0-9.,e+]*)", doc):
        said = m.group(1).rstrip(".,")
        if said in ("on", "off"):
            ok = (said == "on") == bool(row["default"])
        else:
            try:
                ok = math.isclose(float(said.replace(",", "")), row["default"], rel_tol=1e-9)
            except ValueError:
                ok = False
        check(ok, "%s: %s documentation says 'Default %s' (table %r)" % (name, prop, said, row["default"]))
    domains = {c.tag: c for c in p if c.tag.endswith("Domain")}
    if row["type"] == "bool":
        check("BooleanDomain" in domains, "%s: %s has a BooleanDomain" % (name, prop))
    elif row["type"] == "enum" or row["choices"]:
        e = domains.get("EnumerationDomain")
        entries = [(x.get("value"), x.get("text")) for x in e] if e is not None else []
        if row["type"] == "enum":
            want = [(str(i), c) for i, c in enumerate(row["choices"])]
            got = [(v, t.lower()) for v, t in entries]
        else:
            want = [(c, c) for c in row["choices"]]
            got = [(v, t) for v, t in entries]
        check(got == want, "%s: %s enumerates %s (table: %s)" % (name, prop, got, want))
    else:
        r = domains.get("IntRangeDomain", domains.get("DoubleRangeDomain"))
        lo = num(r.get("min")) if r is not None and r.get("min") is not None else None
        hi = num(r.get("max")) if r is not None and r.get("max") is not None else None
        check(lo == row["min"] and hi == row["max"],
              "%s: %s range [%s, %s] equals the table's [%r, %r]" % (name, prop, lo, hi, row["min"], row["max"]))

in_table = {row["property"] for row in table if row["property"]}
for prop in sorted(props):
    check(prop in in_table or prop in NOT_TABLE,
          "%s is a table setting or a listed non-table property" % prop)


def json_value(row, v):
    if row["type"] == "bool":
        return bool(v)
    if row["type"] == "enum":
        return row["choices"][int(v)]
    return v


def compare(row, want, got):
    if row["type"] in ("bool", "enum"):
        return want == got
    if row["type"] == "vec3":
        return isinstance(got, list) and len(got) == 3 and all(
            math.isclose(float(g), float(w), rel_tol=1e-9, abs_tol=1e-12) for g, w in zip(got, want))
    return got is not None and math.isclose(float(got), float(want), rel_tol=1e-9, abs_tol=1e-12)


def run(args, out):
    subprocess.run([render, "--scene", "plane", "--points", "2000", "--width", "16", "--height", "16",
                    "--timings", out] + args, check=True, stdout=subprocess.DEVNULL)
    return json.load(open(out))


# Defaults. The CLI places the spot explicitly from the scene (the plane's spot,
# pointgi-scene --scene plane), so its light settings report the scene's values.
scene = json.loads(subprocess.run([os.path.join(os.path.dirname(render), "pointgi-scene"), "--scene", "plane"],
                                  check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout)
from_scene = {"LightMode": 0, "LightCutoffAngle": scene["light"]["cutoff_angle"],
              "LightBeamAngle": scene["light"]["beam_angle"], "LightIntensity": scene["light"]["intensity"],
              "LightPosition": scene["light"]["position"], "LightFocalPoint": scene["light"]["focal_point"],
              "LightColor": scene["light"]["color"]}
js = run([], os.path.join(tmp, "settings_defaults.json"))
for row in table:
    want = json_value(row, from_scene.get(row["name"], row["default"]))
    check(compare(row, want, js.get(row["json_key"])),
          "%s: default render reports %s = %r (table %r)" % (row["name"], row["json_key"], js.get(row["json_key"]), want))

# Every flag at another valid value, in one render.
args, expected = [], {}
for row in table:
    t = row["type"]
    if t == "bool":
        flag = row["off_flag"] if row["default"] else row["flag"]
        if not flag:
            continue
        args.append(flag)
        expected[row["json_key"]] = (row, not row["default"])
        continue
    if not row["flag"]:
        continue
    if t == "vec3":
        # Another valid value: colours stay in [0, 1], points and directions move.
        if row["kind"] == "color":
            v = [0.5, 0.25, 0.75]
        else:
            v = [row["default"][0] + 0.25, row["default"][1] + 0.5, row["default"][2] + 0.75]
        args += [row["flag"], ",".join(repr(x) for x in v)]
        expected[row["json_key"]] = (row, v)
        continue
    if t == "enum":
        v = (int(row["default"]) + 1) % len(row["choices"])
        args += [row["flag"], row["choices"][v]]
        expected[row["json_key"]] = (row, row["choices"][v])
        continue
    if row["choices"]:
        choices = [float(c) for c in row["choices"]]
        v = [c for c in choices if c != row["default"]][0]
    elif t == "double":
        v = 0.5 * (row["min"] + row["default"]) if row["default"] > row["min"] else 0.5 * (row["default"] + min(row["max"], 2 * row["default"] + 1))
    else:
        v = row["min"] if row["default"] != row["min"] else row["min"] + 16
    text = repr(v) if t == "double" else str(int(v))
    args += [row["flag"], text]
    expected[row["json_key"]] = (row, v)
print("pointgi-render " + " ".join(args))
js = run(args, os.path.join(tmp, "settings_flags.json"))
for key, (row, want) in expected.items():
    check(compare(row, want, js.get(key)),
          "%s: %s reaches the pass (%s = %r, expected %r)" % (row["name"], row["flag"] or row["off_flag"], key, js.get(key), want))

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
