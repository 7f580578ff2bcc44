#!/usr/bin/python3
"""The report's HTML in headless Chromium at 1400 px and 800 px wide: every
image loads, the page never scrolls sideways, and the screenshot is as wide as
the window and not blank. A control page 3000 px wide must be caught, so the
probe itself is tested.

usage: report_render_test.py DRUMSEG REPORT_JSON WORKDIR
Exit 77 (CTest: skipped) when no chromium is installed."""
import os, re, shutil, struct, subprocess, sys, zlib

PROBE = """<script>
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var broken = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); }).length;
  var over = document.documentElement.scrollWidth - window.innerWidth;
  var p = document.createElement('pre');
  p.textContent = 'PROBE images=' + imgs.length + ' broken=' + broken + ' overflow=' + over;
  document.body.appendChild(p);
});
</script>
"""


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def browser(exe, width, *args):
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--mute-audio",
           "--window-size=%d,1200" % width, "--virtual-time-budget=5000"] + list(args)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=180)


def probe(exe, html, width, workdir):
    page = os.path.join(workdir, "probe_%d.html" % width)
    with open(html, encoding="utf-8") as f:
        text = f.read()
    with open(page, "w", encoding="utf-8") as f:
        f.write(text.replace("</body>", PROBE + "</body>"))
    out = browser(exe, width, "--dump-dom", "file://" + page).stdout
    m = re.search(r"PROBE images=(\d+) broken=(\d+) overflow=(-?\d+)", out)
    if not m:
        sys.exit("probe at %d px: no result in chromium's DOM dump" % width)
    return tuple(int(g) for g in m.groups())


def png_size_and_colours(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(path + ": not a PNG")
    width, height = struct.unpack(">II", data[16:24])
    idat, pos = b"", 8
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"IDAT":
            idat += data[pos + 8:pos + 8 + n]
        pos += 12 + n
    raw = zlib.decompress(idat)
    return width, height, len(set(raw[i:i + 3] for i in range(1, min(len(raw), 400000), 997)))


def main():
    drumseg, report_json, workdir = sys.argv[1:4]
    exe = chromium()
    if not exe:
        print("no chromium: skipped")
        sys.exit(77)
    os.makedirs(workdir, exist_ok=True)
    out = os.path.join(workdir, "report")
    subprocess.run([drumseg, "report", report_json, "--out", out, "--force"], stdout=subprocess.DEVNULL, check=True)
    html = os.path.join(out, "report.html")
    images_in_html = open(html, encoding="utf-8").read().count("<img ")
    if images_in_html < 5:
        sys.exit("report.html has %d images; the test needs the figures and the panel's snapshots" % images_in_html)

    control = os.path.join(workdir, "control.html")
    with open(control, "w") as f:
        f.write("<!DOCTYPE html><html><body><div style='width:3000px'>wide</div></body></html>")
    if probe(exe, control, 800, workdir)[2] <= 0:
        sys.exit("the probe missed a page 3000 px wide at 800 px: it cannot see sideways scrolling")

    for width in (1400, 800):
        images, broken, overflow = probe(exe, html, width, workdir)
        print("%d px: %d images, %d broken, overflow %d px" % (width, images, broken, overflow))
        if images != images_in_html or broken:
            sys.exit("%d px: %d of %d images loaded" % (width, images - broken, images_in_html))
        if overflow > 0:
            sys.exit("%d px: the page scrolls sideways by %d px" % (width, overflow))
        shot = os.path.join(workdir, "shot_%d.png" % width)
        browser(exe, width, "--screenshot=" + shot, "file://" + os.path.abspath(html))
        w, h, colours = png_size_and_colours(shot)
        print("%d px: screenshot %dx%d, %d colours sampled" % (width, w, h, colours))
        if w != width or h != 1200:
            sys.exit("%d px: screenshot is %dx%d" % (width, w, h))
        if colours < 4:
            sys.exit("%d px: the screenshot is blank" % width)


if __name__ == "__main__":
    main()
