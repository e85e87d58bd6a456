"""A page in headless Chromium, driven over the DevTools protocol (Debian's chromium and
python3-websockets), for the viewer page's tests (viewer_browser_test.py).

    with Browser() as browser:
        page = browser.open("file:///.../view.html", ready="window.capkitView && capkitView.ready")
        page.evaluate("capkitView.setVisible('force_polytope', false)")
        image = page.screenshot()          # an Image: image.pixel(x, y) -> (r, g, b)
        page.console_errors                # console errors and uncaught exceptions, as text

Browser() raises Unavailable when /usr/bin/chromium (or $CAPKIT_CHROMIUM) or websockets is missing.
"""
import asyncio
import base64
import json
import os
import re
import shutil
import struct
import subprocess
import tempfile
import time
import urllib.request
import zlib


class Unavailable(Exception):
    """What the browser tests need is not installed (the message says what)."""


class Image:
    """An 8-bit RGB or RGBA PNG, decoded (non-interlaced, as Chromium writes them)."""

    def __init__(self, png):
        if png[:8] != b"\x89PNG\r\n\x1a\n":
            raise ValueError("not a PNG")
        at, idat = 8, b""
        while at < len(png):
            length, kind = struct.unpack(">I4s", png[at:at + 8])
            body = png[at + 8:at + 8 + length]
            if kind == b"IHDR":
                self.width, self.height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
                if depth != 8 or colour not in (2, 6) or interlace:
                    raise ValueError(f"PNG depth {depth} colour type {colour} interlace {interlace}: not decoded")
                self.channels = 3 if colour == 2 else 4
            elif kind == b"IDAT":
                idat += body
            at += 12 + length
        raw, stride = zlib.decompress(idat), self.width * self.channels
        rows, previous = [], bytearray(stride)
        for y in range(self.height):
            kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
            for i in range(stride):
                a = line[i - self.channels] if i >= self.channels else 0
                b = previous[i]
                c = previous[i - self.channels] if i >= self.channels else 0
                if kind == 1:
                    line[i] = (line[i] + a) & 255
                elif kind == 2:
                    line[i] = (line[i] + b) & 255
                elif kind == 3:
                    line[i] = (line[i] + (a + b) // 2) & 255
                elif kind == 4:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            rows.append(bytes(line))
            previous = line
        self.rows = rows

    def pixel(self, x, y):
        row, k = self.rows[y], x * self.channels
        return row[k], row[k + 1], row[k + 2]

    def count(self, test, box=None):
        """How many pixels in box (x0, y0, x1, y1; default all) pass test((r, g, b))."""
        x0, y0, x1, y1 = box or (0, 0, self.width, self.height)
        x0, y0, x1, y1 = max(0, int(x0)), max(0, int(y0)), min(self.width, int(x1)), min(self.height, int(y1))
        return sum(1 for y in range(y0, y1) for x in range(x0, x1) if test(self.pixel(x, y)))

    def difference(self, other, box=None):
        """The fraction of pixels in box that differ between two images of the same size."""
        x0, y0, x1, y1 = box or (0, 0, self.width, self.height)
        changed = sum(1 for y in range(y0, y1) for x in range(x0, x1) if self.pixel(x, y) != other.pixel(x, y))
        return changed / max(1, (x1 - x0) * (y1 - y0))


def near(colour, limit):
    """A pixel test: within `limit` (Euclidean, 0-255 per channel) of the colour '#rrggbb'."""
    target = tuple(int(colour[k:k + 2], 16) for k in (1, 3, 5))
    return lambda p: sum((a - b) ** 2 for a, b in zip(p, target)) <= limit * limit


class Page:
    def __init__(self, browser, socket):
        self._browser, self._socket, self._id = browser, socket, 0
        self.console_errors = []

    def _run(self, coroutine):
        return self._browser.loop.run_until_complete(coroutine)

    async def _call(self, method, params=None):
        self._id += 1
        ident = self._id
        await self._socket.send(json.dumps({"id": ident, "method": method, "params": params or {}}))
        while True:
            message = json.loads(await asyncio.wait_for(self._socket.recv(), 60))
            if message.get("id") == ident:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            self._event(message)

    def _event(self, message):
        method, params = message.get("method"), message.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            self.console_errors.append(" ".join(str(a.get("value", a.get("description", ""))) for a in params["args"]))
        elif method == "Runtime.exceptionThrown":
            details = params["exceptionDetails"]
            self.console_errors.append(details.get("exception", {}).get("description", details.get("text", "")))
        elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
            self.console_errors.append(params["entry"].get("text", ""))

    def call(self, method, params=None):
        return self._run(self._call(method, params))

    def evaluate(self, expression):
        """The value of a JavaScript expression (awaited when it is a promise); raises on an exception."""
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails'].get('exception', {}).get('description')}")
        return result["result"].get("value")

    def wait_for(self, expression, seconds=30):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            if self.evaluate(expression):
                return
            time.sleep(0.02)
        raise TimeoutError(f"{expression} was not true within {seconds} s; console errors: {self.console_errors}")

    def screenshot(self, path=None, scale=1.0):
        """The page as an Image (and, with path, its PNG written there, at scale)."""
        params = {"format": "png"}
        if scale != 1.0:
            size = self.evaluate("[document.documentElement.clientWidth, document.documentElement.clientHeight]")
            params["clip"] = {"x": 0, "y": 0, "width": size[0], "height": size[1], "scale": scale}
        png = base64.b64decode(self.call("Page.captureScreenshot", params)["data"])
        if path:
            with open(path, "wb") as out:
                out.write(png)
        return Image(png)

    def mouse(self, kind, x, y):
        """A real mouse event (kind: mouseMoved, mousePressed, mouseReleased) at CSS pixel (x, y)."""
        self.call("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left" if kind != "mouseMoved" else "none",
                                               "clickCount": 1 if kind != "mouseMoved" else 0})


class Browser:
    """Headless Chromium with a DevTools port on the loopback, in a temporary profile."""

    def __init__(self, width=1200, height=800):
        self.binary = os.environ.get("CAPKIT_CHROMIUM", "/usr/bin/chromium")
        if not os.path.exists(self.binary):
            raise Unavailable(f"{self.binary} is missing (Debian's chromium; scripts/setup.sh installs it)")
        try:
            import websockets  # noqa: F401  (Debian's python3-websockets)
        except ImportError:
            raise Unavailable("the Python module websockets is missing (Debian's python3-websockets)")
        self.width, self.height = width, height

    def __enter__(self):
        import websockets
        self.profile = tempfile.mkdtemp(prefix="capkit-chromium-")
        self.process = subprocess.Popen(
            [self.binary, "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", "--no-first-run", "--no-default-browser-check", "--disable-extensions",
             "--allow-file-access-from-files", f"--user-data-dir={self.profile}", "--remote-debugging-address=127.0.0.1",
             "--remote-debugging-port=0", f"--window-size={self.width},{self.height}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        port, end = None, time.monotonic() + 60
        while port is None and time.monotonic() < end:
            line = self.process.stderr.readline()
            if not line and self.process.poll() is not None:
                raise RuntimeError(f"{self.binary} exited with {self.process.returncode} before its DevTools port opened")
            match = re.search(r"DevTools listening on ws://127\.0\.0\.1:(\d+)/", line)
            if match:
                port = int(match.group(1))
        if port is None:
            raise RuntimeError(f"{self.binary} did not open its DevTools port within 60 s")
        self.port = port
        # Keep reading its stderr so that it never blocks on a full pipe.
        import threading
        threading.Thread(target=lambda: [None for _ in self.process.stderr], daemon=True).start()
        self.loop = asyncio.new_event_loop()
        asyncio.set_event_loop(self.loop)
        self.pages = []

        async def connect(url):
            return await websockets.connect(url, max_size=None)
        self._connect = connect
        return self

    def open(self, url, ready):
        """A new tab showing url, once the expression `ready` is true; console errors are collected from the start."""
        request = urllib.request.Request(f"http://127.0.0.1:{self.port}/json/new?about:blank", method="PUT")
        target = json.load(urllib.request.urlopen(request, timeout=30))
        socket = self.loop.run_until_complete(self._connect(target["webSocketDebuggerUrl"]))
        page = Page(self, socket)
        page.target = target["id"]
        self.pages.append(page)
        for domain in ("Runtime", "Page", "Log"):
            page.call(f"{domain}.enable")
        page.call("Emulation.setDeviceMetricsOverride",
                  {"width": self.width, "height": self.height, "deviceScaleFactor": 1, "mobile": False})
        page.call("Page.navigate", {"url": url})
        page.wait_for(ready)
        return page

    def close(self, page):
        """Closes the tab of a page."""
        self.loop.run_until_complete(page._socket.close())
        urllib.request.urlopen(f"http://127.0.0.1:{self.port}/json/close/{page.target}", timeout=30).read()
        self.pages.remove(page)

    def __exit__(self, *exc):
        for page in list(self.pages):
            self.close(page)
        self.process.terminate()
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        self.loop.close()
        shutil.rmtree(self.profile, ignore_errors=True)
