#!/usr/bin/env python3
"""explore --serve without a browser (issue 16): the HTTP API and the security model.

- POST /action runs every script verb (the same parse_action + Explorer::apply as script mode); a
  bad line gets 400 with its message; /frame.png is a PNG of the requested size; /state.json follows.
- 403 with an empty body on the page, the WebSocket upgrade and every API path for no token, a wrong
  token, a token of another length and a token in the wrong place.
- An oversized request is refused; the server answers only on the address it was given.
- 1000 malformed requests (request line, headers, body) and the explorer still answers.
- Two WebSocket clients at once get frames, and one that leaves in the middle of a frame does no harm.
- --token-file keeps the token across starts (0600); SIGTERM stops it with 143.
Usage: serve_api_test.py VIBROGAS RUNFILE OUTDIR
"""
import base64
import json
import os
import random
import socket
import stat
import struct
import subprocess
import sys
import time
import urllib.parse

VIBROGAS, RUNFILE, OUT = sys.argv[1:4]
os.makedirs(OUT, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def start(*extra):
    p = subprocess.Popen([VIBROGAS, "explore", RUNFILE, "--serve", "127.0.0.1:0", "--out", OUT, "--size", "640x400", *extra],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    assert line.startswith("explore: open http://127.0.0.1:"), f"unexpected first line: {line!r} {p.stderr.read() if p.poll() is not None else ''}"
    url = urllib.parse.urlparse(line.split()[2])
    return p, url.port, urllib.parse.parse_qs(url.query)["token"][0]


def raw(port, data, host="127.0.0.1", read=True, timeout=10.0, half_close=False):
    """Sends bytes, returns the whole reply (until the server closes)."""
    s = socket.create_connection((host, port), timeout=timeout)
    s.sendall(data)
    if half_close:  # no more bytes are coming: the server need not wait for the rest of a request
        s.shutdown(socket.SHUT_WR)
    out = b""
    if read:
        try:
            while True:
                chunk = s.recv(65536)
                if not chunk:
                    break
                out += chunk
        except socket.timeout:
            pass
    s.close()
    return out


def request(port, method, path, token=None, body=b"", headers=None):
    h = {"Host": f"127.0.0.1:{port}"}
    if token is not None:
        h["Authorization"] = "Bearer " + token
    h.update(headers or {})
    if body or method == "POST":
        h["Content-Length"] = str(len(body))
    head = f"{method} {path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in h.items()) + "\r\n"
    reply = raw(port, head.encode() + body)
    head, _, payload = reply.partition(b"\r\n\r\n")
    status = int(head.split(b" ")[1]) if head.startswith(b"HTTP/") else 0
    return status, payload


def ws_handshake(port, path, extra_headers=""):
    key = base64.b64encode(os.urandom(16)).decode()
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    s.sendall((f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n{extra_headers}\r\n").encode())
    head = b""
    while b"\r\n\r\n" not in head:
        chunk = s.recv(1)
        if not chunk:
            break
        head += chunk
    status = int(head.split(b" ")[1]) if head.startswith(b"HTTP/") else 0
    return s, status, head


def ws_send_text(s, text):
    data = text.encode()
    mask = os.urandom(4)
    header = bytes([0x81]) + (bytes([0x80 | len(data)]) if len(data) < 126 else bytes([0x80 | 126]) + struct.pack("!H", len(data)))
    s.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))


def ws_read_frame(s):
    def exact(n):
        b = b""
        while len(b) < n:
            c = s.recv(n - len(b))
            if not c:
                raise ConnectionError("closed")
            b += c
        return b
    b0, b1 = exact(2)
    n = b1 & 0x7F
    if n == 126:
        n = struct.unpack("!H", exact(2))[0]
    elif n == 127:
        n = struct.unpack("!Q", exact(8))[0]
    return b0 & 0x0F, exact(n)


server, port, token = start()
try:
    # --- The API with every verb.
    def action(line):
        return request(port, "POST", "/action", token, line.encode())

    def state():
        st, body = request(port, "GET", "/state.json", token)
        assert st == 200, st
        return json.loads(body)

    lines_ok = ["pause", "play", "pause", "step", "step event", "step 0.5", "speed 100", "speed max", "set restitution.alpha 0.7",
                "set gravity 0.01", "color speed", "arrows on", "arrows off", "plot eta off", "plot eta on", "reset-averages",
                "panel closed", "panel open", "size 800x500", "click 10 10", "click-pixel 5 5", "key c", "select 3",
                "select none", "screenshot api_shot", "record start api.mp4", "record stop", "save-runfile api.toml",
                "expect restitution.alpha == 0.7", "restart", "play", "run 1"]
    for line in lines_ok:
        st, body = action(line)
        check(st == 200 and body == b"ok\n", f"POST /action {line!r} -> 200 ok (got {st} {body[:100]!r})")
    s = state()
    check(s["parameters"]["restitution.alpha"] == 0.7 and s["view"]["size"] == "800x500" and s["view"]["color"] != "species",
          "state.json shows alpha 0.7, size 800x500 and the colour mode the key changed")
    check(os.path.exists(os.path.join(OUT, "api_shot.png")) and os.path.exists(os.path.join(OUT, "api.mp4"))
          and os.path.exists(os.path.join(OUT, "api.mp4.json")) and os.path.exists(os.path.join(OUT, "api.toml")),
          "screenshot, record and save-runfile wrote their files in --out")
    for line, wanted in [("fly 1", "unknown"), ("set restitution.alpha 2", "[0, 1]"), ("color nope", "colour mode"),
                         ("click-pixel 9999 5", "outside"), ("expect time < 0", "expected"), ("", "no action"),
                         ("screenshot /tmp/x", "without '/'"), ("record start /tmp/x.mp4", "only inside --out"), ("save-runfile ../x.toml", "only inside --out"),
                         ("pause\nplay", "one script line")]:
        st, body = action(line)
        check(st == 400 and wanted.encode() in body, f"POST /action {line!r} -> 400 naming the problem (got {st} {body[:120]!r})")
    st, png = request(port, "GET", "/frame.png", token)
    w, h = struct.unpack("!II", png[16:24]) if len(png) > 24 else (0, 0)
    check(st == 200 and png[:8] == b"\x89PNG\r\n\x1a\n" and (w, h) == (800, 500), f"/frame.png is an 800x500 PNG (got {st}, {w}x{h})")
    st, _ = action("size 640x400")
    st, png = request(port, "GET", "/frame.png?token=" + token)
    check(struct.unpack("!II", png[16:24]) == (640, 400), "/frame.png follows size 640x400 (token as query parameter)")

    # --- 403 for every path and every way of not having the token.
    wrong = "0" * 32 if token != "0" * 32 else "1" * 32
    bad = {"no token": ("", None, {}), "wrong token": ("?token=" + wrong, None, {}),
           "wrong Bearer": ("", wrong, {}), "shorter token": ("?token=" + token[:-1], None, {}),
           "longer token": ("?token=" + token + "0", None, {}), "token in a cookie": ("", None, {"Cookie": "token=" + token}),
           "token in another header": ("", None, {"X-Token": token}), "token in the path": ("/" + token, None, {}),
           "Basic instead of Bearer": ("", None, {"Authorization": "Basic " + token})}
    for name, (suffix, bearer, headers) in bad.items():
        for method, path in [("GET", "/"), ("GET", "/state.json"), ("GET", "/frame.png"), ("POST", "/action"), ("GET", "/nothing")]:
            p = path + suffix if not suffix.startswith("/") else suffix + path
            st, body = request(port, method, p, bearer, b"pause" if method == "POST" else b"", headers)
            check(st == 403 and body == b"", f"{name}: {method} {p[:40]} -> 403, empty body (got {st}, {len(body)} bytes)")
        ws_path = "/ws" + (suffix if not suffix.startswith("/") else "")
        extra = "".join(f"{k}: {v}\r\n" for k, v in headers.items()) + (f"Authorization: Bearer {bearer}\r\n" if bearer else "")
        sock, st, _ = ws_handshake(port, ws_path, extra)
        sock.close()
        check(st == 403, f"{name}: WebSocket upgrade -> 403 (got {st})")
    check(state()["playing"] is True, "no refused POST /action reached the explorer (still playing)")

    # --- Bounds, address.
    st, _ = request(port, "POST", "/action", token, b"x" * (64 * 1024 + 1))
    check(st in (400, 413), f"a 64 KiB + 1 body is refused (got {st})")
    reply = raw(port, b"GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + b"a" * 100000 + b"\r\n\r\n")
    check(not reply.startswith(b"HTTP/1.1 200"), f"a 100 kB header is refused (got {reply[:30]!r})")
    try:
        raw(port, b"GET / HTTP/1.1\r\n\r\n", host="127.0.0.2", timeout=2)
        check(False, "the server does not answer on 127.0.0.2 when bound to 127.0.0.1")
    except (ConnectionRefusedError, OSError):
        check(True, "the server does not answer on 127.0.0.2 when bound to 127.0.0.1")

    # --- 1000 malformed requests.
    rng = random.Random(16)
    junk_lines = [b"GET", b"GET /", b"\x00\x01\x02", b"GET / HTTP/9.9", b"POST /action HTTP/1.1", b"GARBAGE * HTTP/1.1",
                  b"GET /?token=" + token.encode() + b" HTTP/1.1", b"GET " + b"/" * 5000 + b" HTTP/1.1"]
    for i in range(1000):
        kind = i % 4
        if kind == 0:
            data = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 200)))
        elif kind == 1:
            data = rng.choice(junk_lines) + b"\r\n" + b"".join(rng.choice([b"Host: x", b"Content-Length: -5", b"Content-Length: 99999999999",
                                                                          b": novalue", b"Upgrade: websocket", b"Authorization: Bearer",
                                                                          b"Transfer-Encoding: chunked", b"\xff\xfe"]) + b"\r\n"
                                                               for _ in range(rng.randrange(1, 6))) + b"\r\n"
        elif kind == 2:
            body = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 300)))
            data = (f"POST /action?token={token} HTTP/1.1\r\nHost: x\r\nContent-Length: {len(body)}\r\n\r\n").encode() + body
        else:
            data = f"POST /action HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer {token}\r\nContent-Length: 10\r\n\r\nabc".encode()
        try:
            raw(port, data, read=(kind != 3), timeout=2, half_close=True)
        except OSError:
            pass
    check(server.poll() is None and state()["N"] > 0, "the explorer keeps running and answering after 1000 malformed requests")
    check(state()["playing"] is True, "no malformed request changed the explorer's state (random bodies are refused as bad lines)")

    # --- Two WebSocket clients, and one leaving in the middle of a frame.
    a, st_a, _ = ws_handshake(port, "/ws?token=" + token)
    b, st_b, _ = ws_handshake(port, "/ws", f"Authorization: Bearer {token}\r\n")
    check(st_a == 101 and st_b == 101, f"two WebSocket clients are accepted (got {st_a}, {st_b})")
    got = []
    for s_ in (a, b):
        op, data = ws_read_frame(s_)
        got.append(op == 2 and data[4:6] == b"\xff\xd8")
        ws_send_text(s_, "ack")
        op, data = ws_read_frame(s_)
        got.append(op == 2 and data[4:6] == b"\xff\xd8")
    check(all(got), "both clients get JPEG frames, a new one after each ack")
    ws_send_text(b, "ack")
    b.recv(100)  # part of the next frame's header and body, then gone
    b.close()
    ws_send_text(a, json.dumps({"type": "key", "name": "space", "seq": 1}))
    ws_send_text(a, "ack")
    op, _ = ws_read_frame(a)
    check(op == 2 and server.poll() is None, "after one client left mid-frame the other still gets frames")
    a.close()
    time.sleep(0.5)
    check(state()["playing"] is False, "the key sent over the WebSocket (space) reached ImGui: paused")
    st, _ = action("record start final.mp4")
    check(st == 200, "a recording runs when SIGTERM comes")
    time.sleep(1.0)
finally:
    server.terminate()
    try:
        code = server.wait(timeout=30)
    except subprocess.TimeoutExpired:
        server.kill()
        code = None
    check(code == 143, f"SIGTERM stops the server with 143 (got {code})")
movie = os.path.join(OUT, "final.mp4")
with open(movie, "rb") as f:
    head = f.read(12)
check(head[4:8] == b"ftyp" and os.path.getsize(movie) > 1000 and os.path.exists(movie + ".json"),
      "SIGTERM finished the running recording: a whole MP4 and its sidecar")
leftovers = [n for n in os.listdir(OUT) if ".tmp" in n or n.startswith(".")]
check(not leftovers, f"no half-written file is left in --out ({leftovers})")

# --- --token-file keeps one token across starts, 0600.
tf = os.path.join(OUT, "token")
if os.path.exists(tf):
    os.remove(tf)
tokens = []
for _ in range(2):
    p, _, t = start("--token-file", tf)
    tokens.append(t)
    p.terminate()
    p.wait(timeout=30)
check(tokens[0] == tokens[1] and len(tokens[0]) == 32, "--token-file keeps the token across starts")
check(stat.S_IMODE(os.stat(tf).st_mode) == 0o600, "the token file is 0600")
os.chmod(tf, 0o644)
r = subprocess.run([VIBROGAS, "explore", RUNFILE, "--serve", "0", "--token-file", tf], capture_output=True, text=True, timeout=60)
check(r.returncode == 2 and "chmod 600" in r.stderr, f"a token file others can read is refused (exit {r.returncode}: {r.stderr.strip()})")
p1, _, t1 = start()
p1.terminate(); p1.wait(timeout=30)
p2, _, t2 = start()
p2.terminate(); p2.wait(timeout=30)
check(t1 != t2, "without --token-file each start has a new token")
r = subprocess.run([VIBROGAS, "explore", RUNFILE, "--serve", "127.0.0.1:99999"], capture_output=True, text=True, timeout=60)
check(r.returncode == 2 and "PORT" in r.stderr, f"a bad port is bad input (exit {r.returncode}: {r.stderr.strip()})")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
