#!/usr/bin/env python3
"""Third-party readers on the bundled samples' plot outputs (CI).

For every file of every manifest in the folders given: DXF through ezdxf (strict read + audit,
no errors; cutting DXF in mm with $INSUNITS = 4 and every point on the sheet; interchange DXF
R12, LINE only, a colour on every entity); PDF through qpdf --check, pdfinfo (page size = sheet)
and pdftoppm (renders); HPGL through hp2xx (parses) and a coordinate check against the sheet.
Prints 'N passed, N failed' and exits non-zero on any failure.
Second readers: every DXF through LibreCAD (`librecad dxf2pdf`, it must draw the entities),
every cutter SVG through vpype (page size and drawing bounds at 1:1 in mm), Inkscape (its
bounding box at 1:1) and rsvg-convert.
"""
import json, os, re, shutil, subprocess, sys, tempfile

import ezdxf
import ezdxf.colors

try:
    import vpype
except ImportError:  # CI installs it; a local run may go without
    vpype = None

passed, failed = 0, 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL:", what)


def dxf_points(doc):
    for e in doc.modelspace():
        if e.dxftype() == "LWPOLYLINE":
            for x, y, *_ in e.get_points():
                yield x, y
        elif e.dxftype() == "LINE":
            yield e.dxf.start.x, e.dxf.start.y
            yield e.dxf.end.x, e.dxf.end.y


for folder in sys.argv[1:]:
    manifest = json.load(open(os.path.join(folder, "manifest.json")))
    w, h = manifest["sheet_mm"]
    for entry in manifest["files"]:
        path = os.path.join(folder, entry["file"])
        check(os.path.getsize(path) == entry["bytes"], f"{path}: size matches the manifest")
        if entry["format"] == "dxf":
            try:
                doc = ezdxf.readfile(path)
            except Exception as e:  # strict read
                check(False, f"{path}: ezdxf strict read: {e}")
                continue
            auditor = doc.audit()
            check(len(auditor.errors) == 0, f"{path}: ezdxf audit errors {[x.message for x in auditor.errors][:3]}")
            check(len(auditor.fixes) == 0, f"{path}: ezdxf audit fixes {[x.message for x in auditor.fixes][:3]}")
            if shutil.which("librecad"):
                with tempfile.TemporaryDirectory() as d:
                    shutil.copy(path, d)
                    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
                    r = subprocess.run(["librecad", "dxf2pdf", os.path.basename(path)], cwd=d, env=env, capture_output=True, timeout=120)
                    pdf = os.path.join(d, os.path.basename(path)[:-4] + ".pdf")
                    q = os.path.join(d, "q.pdf")
                    drawn = 0
                    if os.path.exists(pdf):
                        subprocess.run(["qpdf", "--qdf", "--object-streams=disable", pdf, q], check=True)
                        drawn = len(re.findall(rb"\n[-\d.]+ [-\d.]+ l\n", open(q, "rb").read()))
                    check(r.returncode == 0 and drawn > 0, f"{path}: LibreCAD dxf2pdf draws it ({drawn} line ops)")
                    # Printed to its limits (-a), a job's page is its sheet ($LIMMIN/$LIMMAX).
                    if entry["side"] != "crease_pattern" and shutil.which("pdfinfo"):
                        os.remove(pdf)
                        subprocess.run(["librecad", "dxf2pdf", "-a", os.path.basename(path)], cwd=d, env=env, capture_output=True, timeout=120)
                        info = subprocess.run(["pdfinfo", pdf], capture_output=True, text=True).stdout if os.path.exists(pdf) else ""
                        size = re.search(r"Page size:\s+([\d.]+) x ([\d.]+) pts", info)
                        pts = (w * 72 / 25.4, h * 72 / 25.4)
                        ok = size is not None and all(abs(float(size.group(k + 1)) - pts[k]) <= 2.0 for k in range(2))
                        check(ok, f"{path}: LibreCAD prints it on a page of its sheet ({size.groups() if size else None} pt, the sheet {pts[0]:.0f} x {pts[1]:.0f} pt)")
            if entry["side"] == "crease_pattern":
                check(doc.dxfversion == "AC1009", f"{path}: interchange DXF is R12")
                types = {e.dxftype() for e in doc.modelspace()}
                check(types == {"LINE"}, f"{path}: LINE entities only, got {types}")
                check(all(e.dxf.hasattr("color") for e in doc.modelspace()), f"{path}: colour on every entity")
            else:
                check(doc.header.get("$INSUNITS") == 4, f"{path}: $INSUNITS = 4 (mm)")
                pts = list(dxf_points(doc))
                if pts:
                    lo, hi = doc.header.get("$EXTMIN"), doc.header.get("$EXTMAX")
                    ext = (min(x for x, _ in pts), min(y for _, y in pts), max(x for x, _ in pts), max(y for _, y in pts))
                    check(abs(lo[0] - ext[0]) < 1e-6 and abs(lo[1] - ext[1]) < 1e-6 and abs(hi[0] - ext[2]) < 1e-6 and abs(hi[1] - ext[3]) < 1e-6, f"{path}: $EXTMIN/$EXTMAX {lo} {hi} are the extents {ext}")
                check(pts and all(-1e-6 <= x <= w + 1e-6 and -1e-6 <= y <= h + 1e-6 for x, y in pts), f"{path}: every point on the {w} x {h} mm sheet")
                if entry["side"] != "cut":
                    check("REFERENCE" in {l.dxf.name for l in doc.layers}, f"{path}: has the reference layer")
                    check(all(l.dxf.plot == 0 for l in doc.layers if l.dxf.name == "REFERENCE"), f"{path}: the reference layer is not plotted")
                else:
                    closed = [e for e in doc.modelspace() if e.dxftype() == "LWPOLYLINE" and e.closed]
                    check(len(closed) >= 1, f"{path}: the outline (a tile's: its share, laps and seams included) is a closed LWPOLYLINE")
        elif entry["format"] == "pdf" and entry["side"] == "guide":
            r = subprocess.run(["qpdf", "--check", path], capture_output=True, text=True)
            check(r.returncode == 0, f"{path}: qpdf --check")
            info = subprocess.run(["pdfinfo", path], capture_output=True, text=True).stdout
            check("595.276 x 841.89 pts (A4)" in info, f"{path}: A4 pages")
            with tempfile.TemporaryDirectory() as d:
                q = os.path.join(d, "q.pdf")
                subprocess.run(["qpdf", "--qdf", "--object-streams=disable", path, q], check=True)
                data = open(q, "rb").read().decode("latin-1")
                segs = re.findall(r"([\d.]+) ([\d.]+) m\s+([\d.]+) ([\d.]+) l", data)
                bar = [s for s in segs if abs(float(s[1]) - float(s[3])) < 1e-3 and abs(abs(float(s[2]) - float(s[0])) - 100 * 72 / 25.4) < 0.01]
                check(len(bar) >= 1, f"{path}: a horizontal 100 mm (283.46 pt) scale bar in the content stream")
                check("NOT TO SCALE" in data and "print at 100 %" in data, f"{path}: print notes present")
                r = subprocess.run(["pdftoppm", "-r", "10", "-png", path, os.path.join(d, "p")], capture_output=True)
                check(r.returncode == 0 and len([f for f in os.listdir(d) if f.endswith(".png")]) >= 4, f"{path}: pdftoppm renders every page")
        elif entry["format"] == "pdf":
            r = subprocess.run(["qpdf", "--check", path], capture_output=True, text=True)
            check(r.returncode == 0, f"{path}: qpdf --check: {r.stdout[-200:]} {r.stderr[-200:]}")
            info = subprocess.run(["pdfinfo", path], capture_output=True, text=True).stdout
            m = re.search(r"Page size:\s+([\d.]+) x ([\d.]+) pts", info)
            ok = m is not None and abs(float(m.group(1)) - w * 72 / 25.4) < 0.5 and abs(float(m.group(2)) - h * 72 / 25.4) < 0.5
            check(ok, f"{path}: page size is the sheet {w} x {h} mm: {m.group(0) if m else info}")
            with tempfile.TemporaryDirectory() as d:
                r = subprocess.run(["pdftoppm", "-r", "10", "-png", path, os.path.join(d, "p")], capture_output=True)
                check(r.returncode == 0 and os.listdir(d), f"{path}: pdftoppm renders")
        elif entry["format"] == "svg":
            import xml.etree.ElementTree as ET
            try:
                root = ET.parse(path).getroot()
            except ET.ParseError as e:
                check(False, f"{path}: well-formed XML: {e}")
                continue
            check(root.get("width") == f"{w:g}mm" and root.get("height") == f"{h:g}mm" and root.get("viewBox") == f"0 0 {w:g} {h:g}", f"{path}: mm units with a matching viewBox")
            ns = "{http://www.w3.org/2000/svg}"
            groups = [g.get("id") for g in root.iter(ns + "g")]
            check(groups and len(groups) == len(set(groups)), f"{path}: one group per operation, unique ids {groups}")
            nums = [float(v) for p in root.iter(ns + "path") for v in re.findall(r"-?[\d.]+", p.get("d"))]
            check(nums and min(nums) >= -1e-6 and max(nums) <= max(w, h) + 1e-6, f"{path}: every point on the sheet")
            check("reference" not in " ".join(groups).lower(), f"{path}: no reference geometry")
            xs_all, ys_all = nums[0::2], nums[1::2]
            check(groups[-1:] == ["SHEET_FRAME"] and (min(xs_all), min(ys_all), max(xs_all), max(ys_all)) == (0, 0, w, h),
                  f"{path}: its content bounds are the sheet (the SHEET_FRAME group), as every job of the sheet")
            # The same layer names and colours as the job's DXF: each group's stroke is the RGB
            # of its DXF layer's AutoCAD colour, by ezdxf's palette.
            sibling = path[:-4] + ".dxf"
            if os.path.exists(sibling):
                dxf_layers = {l.dxf.name: l.dxf.color for l in ezdxf.readfile(sibling).layers}
                for g in root.iter(ns + "g"):
                    gid, stroke = g.get("id"), g.get("stroke")
                    if gid == "SHEET_FRAME":
                        continue
                    name = re.sub(r"-\d+$", "", gid)
                    aci = dxf_layers.get(name)
                    # ACI 7 is black on a white page (white on a dark screen).
                    rgb = None if aci is None else (0, 0, 0) if aci == 7 else tuple(ezdxf.colors.aci2rgb(aci))
                    check(rgb is not None and "#%02x%02x%02x" % tuple(rgb) == stroke,
                          f"{path}: group {gid} ({stroke}) has its DXF layer's colour ({rgb})")
            if vpype is not None:
                doc = vpype.read_multilayer_svg(path, quantization=0.05)
                px = 96 / 25.4
                pw, ph = doc.page_size
                check(abs(pw / px - w) < 0.01 and abs(ph / px - h) < 0.01, f"{path}: vpype page {pw / px:.3f} x {ph / px:.3f} mm")
                xs, ys = nums[0::2], nums[1::2]
                b = doc.bounds()
                ok = b is not None and all(abs(u - v) < 0.05 for u, v in zip([c / px for c in b], [min(xs), min(ys), max(xs), max(ys)]))
                check(ok, f"{path}: vpype reads the drawing at 1:1 ({b})")
            if shutil.which("inkscape"):
                # Inkscape's visual bounding box of the drawing (96 px per inch), stroke included.
                r = subprocess.run(["inkscape", "--query-all", path], capture_output=True, text=True, timeout=120)
                first = [l for l in r.stdout.splitlines() if l.count(",") == 4][:1]
                ok = False
                if first:
                    x, y, bw, bh = (float(v) * 25.4 / 96 for v in first[0].split(",")[1:])
                    xs, ys = nums[0::2], nums[1::2]
                    ext = (min(xs), min(ys), max(xs) - min(xs), max(ys) - min(ys))
                    ok = all(abs(u - v) <= 0.26 for u, v in zip((x, y, bw, bh), (ext[0] - 0.125, ext[1] - 0.125, ext[2] + 0.25, ext[3] + 0.25)))
                check(ok, f"{path}: Inkscape reads the drawing at 1:1 ({first})")
            if shutil.which("rsvg-convert"):
                with tempfile.TemporaryDirectory() as d:
                    r = subprocess.run(["rsvg-convert", "-o", os.path.join(d, "o.png"), path], capture_output=True)
                    check(r.returncode == 0, f"{path}: rsvg-convert renders it")
        elif entry["format"] == "hpgl":
            text = open(path).read()
            check(text.startswith("IN;") and text.rstrip().endswith("PU0,0;"), f"{path}: IN; ... PU;SP0; park")
            with tempfile.TemporaryDirectory() as d:
                r = subprocess.run(["hp2xx", "-q", "-m", "png", "-f", os.path.join(d, "o.png"), path], capture_output=True)
                check(r.returncode == 0, f"{path}: hp2xx parses ({r.stderr[-200:]!r})")
            if manifest["device"] in ("generic-hpgl", "graphtec-style"):
                nums = [int(v) for v in re.findall(r"-?\d+", " ".join(re.findall(r"P[UD]([-\d,]*);", text))) if v]
                check(nums and max(nums) <= max(w, h) * 40 and min(nums) >= 0, f"{path}: coordinates within the sheet at 40 units/mm")

def hpgl_travel(text, units=40.0):
    pos, travel = (0, 0), 0.0
    for cmd in text.split(";"):
        cmd = cmd.strip()
        if cmd.startswith("PU") and len(cmd) > 2:
            x, y = map(int, cmd[2:].split(",")[-2:])
            travel += ((x - pos[0]) ** 2 + (y - pos[1]) ** 2) ** 0.5
            pos = (x, y)
        elif cmd.startswith("PD"):
            n = list(map(int, cmd[2:].split(",")))
            pos = (n[-2], n[-1])
    return travel / units


# The cut job's pen-up travel against vpype's linemerge linesort on the same strokes (the cutter
# SVG's paths, once per pass, in the sheet frame): within 10 %.
if vpype is not None:
    for folder in sys.argv[1:]:
        manifest = json.load(open(os.path.join(folder, "manifest.json")))
        if manifest["tiles"] != [1, 1] or manifest["device"] != "generic-hpgl":
            continue
        for entry in manifest["files"]:
            if entry["side"] != "cut" or entry["format"] != "hpgl":
                continue
            stem = entry["file"][:-5]
            w, h = manifest["sheet_mm"]
            root = __import__("xml.etree.ElementTree").etree.ElementTree.parse(os.path.join(folder, stem + ".svg")).getroot()
            strokes = []
            cut = [g for g in root.iter("{http://www.w3.org/2000/svg}g") if g.get("id") != "SHEET_FRAME"]
            for p in (p for g in cut for p in g.iter("{http://www.w3.org/2000/svg}path")):
                nums = [float(v) for v in re.findall(r"-?[\d.]+", p.get("d"))]
                pts = [(nums[i], h - nums[i + 1]) for i in range(0, len(nums), 2)]
                if p.get("d").rstrip().endswith("Z"):
                    pts.append(pts[0])
                strokes.append(pts)
            passes = max(1, entry["strokes"] // max(1, len(strokes)))
            with tempfile.TemporaryDirectory() as d:
                src, out = os.path.join(d, "s.svg"), os.path.join(d, "o.svg")
                body = "".join('<path d="M' + " L".join(f"{x:.4f},{y:.4f}" for x, y in s) + '" fill="none" stroke="black"/>' for s in strokes * passes)
                open(src, "w").write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}mm" height="{h}mm" viewBox="0 0 {w} {h}">{body}</svg>')
                subprocess.run(["vpype", "read", src, "linemerge", "linesort", "write", out], check=True, capture_output=True)
                doc = vpype.read_multilayer_svg(out, quantization=0.05)
                pos, vp_travel = 0j, 0.0
                for lid in sorted(doc.layers):
                    for line in doc.layers[lid]:
                        vp_travel += abs(line[0] - pos)
                        pos = line[-1]
                vp_travel = (vp_travel + abs(pos)) / 96 * 25.4
            ours = hpgl_travel(open(os.path.join(folder, entry["file"])).read())
            check(ours <= 1.1 * vp_travel, f"{folder}/{entry['file']}: cut travel {ours:.1f} mm vs vpype {vp_travel:.1f}")
            print(f"cut travel {entry['file']}: ours {ours:.1f} mm, vpype linemerge linesort {vp_travel:.1f} mm")

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
