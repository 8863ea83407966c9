#!/usr/bin/env python3
"""explore --serve through an inelastic collapse (issue 16): a world that collapses stops, the server does not.

A dense, very inelastic gas (300 disks on a lattice, eta0 = 0.5, alpha = 0.3, periodic box, a fixed seed)
collapses within seconds. After that the server still answers every path; /state.json says "stopped" with
the engine's reason and time, and time stays there; a `run T` under way when the world stopped, `play` and
`run T` get 400 with the reason; `set restitution.alpha 0.9` restarts the world, and time runs again; a
second collapse, then `restart`, runs again too; SIGTERM still stops the server with 143.
Usage: serve_collapse_test.py VIBROGAS RUNFILE OUTDIR
"""
import json
import os
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request

VIBROGAS, RUNFILE, OUT = sys.argv[1:4]
os.makedirs(OUT, exist_ok=True)
COLLAPSING = ["particles.n=300", "box.eta0=0.5", "restitution.alpha=0.3", "walls.kind=periodic",
              "initial.placement=lattice", "seed=7"]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


args = [VIBROGAS, "explore", RUNFILE, "--serve", "127.0.0.1:0", "--out", OUT, "--size", "640x400"]
for s in COLLAPSING:
    args += ["--set", s]
server = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
line = server.stdout.readline()
assert line.startswith("explore: open http://127.0.0.1:"), f"unexpected first line: {line!r}"
url = urllib.parse.urlparse(line.split()[2])
base = f"http://127.0.0.1:{url.port}"
token = urllib.parse.parse_qs(url.query)["token"][0]


def call(method, path, body=None, timeout=60):
    req = urllib.request.Request(base + path, data=body.encode() if body is not None else None, method=method,
                                 headers={"Authorization": "Bearer " + token})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


def state():
    st, body = call("GET", "/state.json")
    assert st == 200, st
    return json.loads(body)


def until(what, ok, seconds=60):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        s = state()
        if ok(s):
            return s
        time.sleep(0.1)
    check(False, what + f" within {seconds} s")
    return state()


try:
    st, body = call("POST", "/action", "run 100000", timeout=120)  # playing from the start: the collapse ends it
    # (`play: ...` if the world stopped before the request came)
    check(st == 400 and b"the world stopped: " in body and b"inelastic collapse" in body,
          f"a `run` under way when the world collapses gets 400 with the reason (got {st} {body[:160]!r})")
    s = until("/state.json says stopped", lambda s: s["stopped"] is not None)
    stop = s["stopped"]
    check(stop is not None and "inelastic collapse" in stop["reason"] and "t = " in stop["reason"] and stop["time"] > 0,
          f"/state.json: stopped with the engine's reason and time ({str(stop)[:160]})")
    check(s["time"] == stop["time"], "the frame is at the time it stopped")
    time.sleep(1.0)
    s2 = state()
    check(s2["time"] == s["time"] and s2["stopped"] == stop, "a second later time has not moved and it still says why")
    st, png = call("GET", "/frame.png")
    check(st == 200 and png[:8] == b"\x89PNG\r\n\x1a\n", "the server still draws (/frame.png)")
    st, page = call("GET", "/")
    check(st == 200 and b"<html" in page.lower(), "the server still serves the page")
    for line in ["play", "run 1"]:
        st, body = call("POST", "/action", line)
        check(st == 400 and body.startswith(line.split()[0].encode() + b": the world stopped: ") and
              b"inelastic collapse" in body and b"restart" in body,
              f"POST /action {line!r} on a stopped world -> 400 with the reason (got {st} {body[:120]!r})")
    st, body = call("POST", "/action", "color speed")
    check(st == 200, "other verbs still work (color speed)")

    st, body = call("POST", "/action", "set restitution.alpha 0.9")
    check(st == 200, f"set restitution.alpha 0.9 -> 200 (got {st} {body!r})")
    st, body = call("POST", "/action", "run 5")
    check(st == 200, f"then run 5 -> 200: time runs again (got {st} {body[:120]!r})")
    s = state()
    check(s["stopped"] is None and s["time"] >= 5 and s["parameters"]["restitution.alpha"] == 0.9,
          f"restarted at alpha 0.9 and past t = 5 (time {s['time']}, stopped {s['stopped']})")
    check(s["log"] and s["log"][-1]["change"] == "restart: restitution.alpha = 0.9 (the world had stopped)",
          f"the log says the world restarted ({s['log'][-1:]})")

    # The first world again (alpha 0.3 from t = 0): it collapses at the same time; `restart` (paused,
    # a restart while playing collapses again within milliseconds) brings it back.
    for line in ["pause", "set restitution.alpha 0.3", "restart", "play"]:
        st, body = call("POST", "/action", line)
        check(st == 200, f"{line} -> 200 (got {st} {body[:120]!r})")
    s = until("the world collapses again at alpha 0.3", lambda s: s["stopped"] is not None)
    check(s["stopped"]["time"] == stop["time"], f"at the same time, {stop['time']} (a fixed seed): {s['stopped']['time']}")
    for line in ["pause", "restart", "run 0.5"]:
        st, body = call("POST", "/action", line)
        check(st == 200, f"after the collapse, {line} -> 200 (got {st} {body[:120]!r})")
    s = state()
    check(s["time"] >= 0.5 and s["log"][-1]["change"] == "restart", f"the restarted world ran 0.5 (t = {s['time']})")
finally:
    server.terminate()
    try:
        code = server.wait(timeout=30)
    except subprocess.TimeoutExpired:
        server.kill()
        code = None
    err = server.stderr.read()
check(code == 143, f"SIGTERM still stops the server with 143 (got {code})")
check("vibrogas: the world stopped: " in err and "inelastic collapse" in err, "the server's stderr says the world stopped")
print(err[-2000:])
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
