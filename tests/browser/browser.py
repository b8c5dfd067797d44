"""Helpers for browser tests of the isee pages (replay viewer, reports): headless Chromium through
Selenium, the page's automation elements, and screenshot checks.

Only the standard library and selenium (Debian: python3-selenium, chromium, chromium-driver; run
with /usr/bin/python3). The pages under test keep two automation elements:

  <script type="application/json" id="isee-state">  {"t": s, "tick": k, "bodies": [{"name", "pos", "quat"}]}
      for the tick on screen (isee/view/assets/replay.js);
  <pre id="isee-errors">  one line per script error, empty when there is none (errors.js);

and set document.body.dataset.iseeReady = "1" once the first frame is rendered.

Tests wait for conditions with generous deadlines (software WebGL on a busy 2-core machine can be
slow); they never sleep and hope.

    from browser import open_browser, load, state, errors, wait_for
    driver = open_browser()
    try:
        load(driver, "file:///tmp/replay.html?t=1")
        assert errors(driver) == ""
        assert state(driver)["t"] == 1.0
    finally:
        driver.quit()
"""
import json
import os
import struct
import time
import zlib

CHROMIUM = os.environ.get("ISEE_CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("ISEE_CHROMEDRIVER", "/usr/bin/chromedriver")


class BrowserTestError(AssertionError):
    """A condition a browser test waited for did not come true, or the page reported errors."""


# ------------------------------------------------------------------------------------------ driver

def open_browser(width=1280, height=800, extra_args=()):
    """A headless Chromium WebDriver with software WebGL (SwiftShader) and a width x height
    viewport. `extra_args` are more Chromium switches (e.g. "--disable-webgl").

    The caller quits it (driver.quit()), best in a finally block."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--enable-unsafe-swiftshader",
                "--use-angle=swiftshader", "--ignore-gpu-blocklist", "--disable-gpu-sandbox",
                "--disable-extensions", "--no-first-run", "--no-default-browser-check",
                "--hide-scrollbars", "--force-device-scale-factor=1", "--allow-file-access-from-files",
                "--window-size=%d,%d" % (width, height), "--screen-info={%dx%d}" % (max(width, 1920), max(height + 400, 1200))):
        options.add_argument(arg)
    for arg in extra_args:
        options.add_argument(arg)
    # Console messages are collected by errors.js; keep the driver's own log quiet.
    options.add_experimental_option("excludeSwitches", ["enable-logging"])
    service = Service(executable_path=CHROMEDRIVER)
    driver = webdriver.Chrome(service=service, options=options)
    driver.set_page_load_timeout(120)
    driver.set_script_timeout(60)
    # --window-size sets the outer window; headless Chromium may keep room for browser chrome, so
    # make the viewport (innerWidth x innerHeight) the asked size, by resizing the window or else
    # by emulating the viewport.
    try:
        inner = driver.execute_script("return [window.innerWidth, window.innerHeight];")
        if inner != [width, height]:
            outer = driver.get_window_size()
            driver.set_window_size(outer["width"] + width - inner[0], outer["height"] + height - inner[1])
            inner = driver.execute_script("return [window.innerWidth, window.innerHeight];")
        if inner != [width, height]:
            driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                                   {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})
    except Exception:  # noqa: BLE001 - best effort; tests can check window.innerWidth themselves
        pass
    return driver


# ------------------------------------------------------------------------------------------ waiting

def _describe(what, last_error):
    return what + (" (last error while checking: %s)" % last_error if last_error else "")


def wait_for(driver, predicate, timeout=60, what=None, interval=0.05):
    """Waits until `predicate` is true and returns its value.

    `predicate` is JavaScript (an expression, or a function body containing `return`) evaluated in
    the page, or a Python callable taking the driver. Raises BrowserTestError naming `what` (or the
    predicate) together with the page's #isee-errors text when `timeout` seconds pass first."""
    if callable(predicate):
        check = predicate
        label = what or getattr(predicate, "__name__", "condition")
    else:
        script = predicate if "return" in predicate else "return (%s);" % predicate
        check = lambda d: d.execute_script(script)  # noqa: E731
        label = what or predicate
    deadline = time.monotonic() + timeout
    last_error = None
    while True:
        try:
            value = check(driver)
            if value:
                return value
            last_error = None
        except Exception as e:  # noqa: BLE001 - the page may be navigating; report the last one
            last_error = "%s: %s" % (type(e).__name__, str(e).splitlines()[0] if str(e) else "")
        if time.monotonic() >= deadline:
            break
        time.sleep(interval)
    page_errors = ""
    try:
        page_errors = errors(driver)
    except Exception:  # noqa: BLE001
        pass
    message = "timed out after %gs waiting for %s" % (timeout, _describe(label, last_error))
    if page_errors:
        message += "\npage errors (#isee-errors):\n" + page_errors
    raise BrowserTestError(message)


def load(driver, url, timeout=60):
    """Opens `url` and waits until the page is ready (body data-isee-ready="1") or reports errors.

    Returns the #isee-errors text ("" when there is none), so a test can assert on it; raises
    BrowserTestError when neither happens within `timeout` seconds."""
    driver.get(url)
    wait_for(driver,
             "return (document.body && document.body.dataset.iseeReady === '1') || "
             "((document.getElementById('isee-errors') || {}).textContent || '').length > 0;",
             timeout, "the page %s to become ready (data-isee-ready) or report an error" % url)
    return errors(driver)


def errors(driver):
    """The text of #isee-errors (one script error per line; "" when none or the element is absent)."""
    text = driver.execute_script("var e = document.getElementById('isee-errors'); return e ? e.textContent : null;")
    return text or ""


def state(driver):
    """The parsed #isee-state JSON: {"t": seconds, "tick": k, "bodies": [{"name", "pos", "quat"}, ...]}."""
    text = driver.execute_script("var e = document.getElementById('isee-state'); return e ? e.textContent : null;")
    if not text:
        raise BrowserTestError("the page has no (or an empty) #isee-state element\npage errors:\n" + errors(driver))
    return json.loads(text)


def screenshot(driver, path, timeout=180):
    """Saves a PNG of the viewport to `path` and returns the path.

    chromedriver gives the renderer a fixed 10 s to paint a capture; software WebGL on a loaded
    machine can take longer (scripts/stress-test found it), so a timed-out capture is asked again
    until `timeout` seconds have passed. A capture changes nothing on the page."""
    from selenium.common.exceptions import TimeoutException
    deadline = time.monotonic() + timeout
    while True:
        try:
            saved = driver.save_screenshot(path)
            break
        except TimeoutException:
            if time.monotonic() > deadline:
                raise BrowserTestError("no screenshot within %gs: the renderer did not answer" % timeout)
    if not saved:
        raise BrowserTestError("could not save a screenshot to " + path)
    return path


# ------------------------------------------------------------------------------------------ PNG

def read_png(path):
    """(width, height, rows): rows[y] is a bytes object of width*3 RGB values. Reads 8-bit
    greyscale, grey+alpha, RGB, RGBA and palette PNGs (non-interlaced), as Chromium writes."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + " is not a PNG file")
    pos = 8
    idat = []
    palette = None
    width = height = depth = colour = interlace = None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = body
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if depth != 8 or interlace:
        raise ValueError("%s: only 8-bit non-interlaced PNGs are supported (depth %s, interlace %s)" % (path, depth, interlace))
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows = []
    previous = bytearray(stride)
    at = 0
    for _ in range(height):
        kind = raw[at]
        line = bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        if kind == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 0xFF
        elif kind == 2:
            for i in range(stride):
                line[i] = (line[i] + previous[i]) & 0xFF
        elif kind == 3:
            for i in range(stride):
                left = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((left + previous[i]) >> 1)) & 0xFF
        elif kind == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b = previous[i]
                c = previous[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        elif kind != 0:
            raise ValueError("%s: bad PNG filter type %d" % (path, kind))
        previous = line
        if colour == 2:
            rgb = bytes(line)
        elif colour == 6:
            rgb = bytes(b for i in range(0, stride, 4) for b in line[i:i + 3])
        elif colour == 0:
            rgb = bytes(v for v in line for _ in range(3))
        elif colour == 4:
            rgb = bytes(line[i] for i in range(0, stride, 2) for _ in range(3))
        else:
            rgb = b"".join(palette[3 * v:3 * v + 3] for v in line)
        rows.append(rgb)
    return width, height, rows


def _region(rows, width, height, box):
    if box is None:
        return 0, 0, width, height
    x0, y0, x1, y1 = (int(round(v)) for v in box)
    x0, y0 = max(0, x0), max(0, y0)
    x1, y1 = min(width, x1), min(height, y1)
    if x1 <= x0 or y1 <= y0:
        raise ValueError("empty region %r of a %dx%d image" % (box, width, height))
    return x0, y0, x1, y1


def colours(png_path, box=None, tolerance=8):
    """Fraction of the pixels of `box` (x0, y0, x1, y1; default the whole image) in each colour
    class, as a list of (fraction, (r, g, b)) with the most common first. Colours closer than
    `tolerance` per channel share a class (quantised)."""
    width, height, rows = read_png(png_path)
    x0, y0, x1, y1 = _region(rows, width, height, box)
    q = max(1, tolerance)
    counts = {}
    for y in range(y0, y1):
        row = rows[y]
        for x in range(x0, x1):
            i = 3 * x
            key = (row[i] // q, row[i + 1] // q, row[i + 2] // q)
            counts[key] = counts.get(key, 0) + 1
    total = float((x1 - x0) * (y1 - y0))
    return sorted(((n / total, tuple(min(255, c * q + q // 2) for c in k)) for k, n in counts.items()), reverse=True)


def is_blank(png_path, box=None, threshold=0.995, tolerance=8):
    """True when (almost) the whole image or `box` is one colour: the most common colour class
    covers at least `threshold` of the pixels (WebGL that drew nothing, an empty page)."""
    return colours(png_path, box, tolerance)[0][0] >= threshold


def differ(png_a, png_b, box=None, tolerance=8):
    """Fraction of the pixels (of `box`, default all) that differ by more than `tolerance` in some
    channel. Images of different sizes differ completely (1.0)."""
    wa, ha, ra = read_png(png_a)
    wb, hb, rb = read_png(png_b)
    if (wa, ha) != (wb, hb):
        return 1.0
    x0, y0, x1, y1 = _region(ra, wa, ha, box)
    changed = 0
    for y in range(y0, y1):
        a, b = ra[y], rb[y]
        if a == b:
            continue
        for i in range(3 * x0, 3 * x1, 3):
            if abs(a[i] - b[i]) > tolerance or abs(a[i + 1] - b[i + 1]) > tolerance or abs(a[i + 2] - b[i + 2]) > tolerance:
                changed += 1
    return changed / float((x1 - x0) * (y1 - y0))


def element_box(driver, css_selector):
    """The viewport rectangle (x0, y0, x1, y1) of the first element matching `css_selector`, for
    the `box` arguments above (screenshots are of the viewport at device scale factor 1)."""
    r = driver.execute_script(
        "var e = document.querySelector(arguments[0]); if (!e) return null;"
        "var r = e.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom];", css_selector)
    if not r:
        raise BrowserTestError("no element matches " + css_selector)
    return tuple(r)


def pixel(png_path, x, y):
    """The (r, g, b) of one pixel."""
    width, height, rows = read_png(png_path)
    return tuple(rows[y][3 * x:3 * x + 3])


if __name__ == "__main__":
    # Smoke use: /usr/bin/python3 tests/browser/browser.py URL [screenshot.png]
    import sys

    if len(sys.argv) < 2:
        sys.exit("usage: browser.py URL [screenshot.png]")
    drv = open_browser()
    try:
        problems = load(drv, sys.argv[1])
        try:
            shown = state(drv)
            print("t = %r s, %d bodies, trunk at %r" % (shown["t"], len(shown["bodies"]),
                                                       shown["bodies"][0]["pos"] if shown["bodies"] else None))
        except BrowserTestError as e:
            print(e)
        if len(sys.argv) > 2:
            print("screenshot:", screenshot(drv, sys.argv[2]))
        print("errors:", problems or "(none)")
        sys.exit(1 if problems else 0)
    finally:
        drv.quit()


def check(condition, message):
    """Fails the test with `message` (an AssertionError) unless `condition` holds."""
    if not condition:
        raise AssertionError(message)


def test_args(doc):
    """The command line every page test takes: --bin-dir (the built binaries), --source-dir (the
    tree), --shots DIR (also save the screenshots made for docs/viewing.md there)."""
    import argparse
    ap = argparse.ArgumentParser(description=doc)
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--shots", help="also save the screenshots for the docs here")
    return ap.parse_args()
