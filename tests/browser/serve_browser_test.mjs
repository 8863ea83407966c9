// explore --serve in a real browser (issue 16): headless Chromium, driven over its DevTools
// protocol with Node's own WebSocket (node --experimental-websocket; no npm package), opens the URL
// the server prints and
//  1. its screenshot of the page equals the script-mode frame of the same state (paused, restarted
//     world, same seed) within a tolerance (JPEG, and the threaded engine's rate in the header);
//  2. a click on the panel's "play" button reaches ImGui: /state.json says playing;
//  3. (bench) frames per second reaching the page and click-to-screen latency are printed.
// Usage: node --experimental-websocket serve_browser_test.mjs VIBROGAS RUNFILE OUTDIR [--bench SECONDS] [-- extra explore args]
// Exit 77 (CTest's skip) when Chromium is missing, unless VIBROGAS_REQUIRE_RENDER=1.
import { spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";

const [vibrogas, runFile, outDir, ...rest] = process.argv.slice(2);
const benchAt = rest.indexOf("--bench");
const benchSeconds = benchAt >= 0 ? Number(rest[benchAt + 1]) : 0;
const extra = rest.includes("--") ? rest.slice(rest.indexOf("--") + 1) : [];
const chromiumPath = process.env.CHROMIUM || "/usr/bin/chromium";
const W = 1280, H = 720;

function fail(message) { console.error("FAIL: " + message); cleanup(); process.exit(1); }
if (!fs.existsSync(chromiumPath)) {
  if (process.env.VIBROGAS_REQUIRE_RENDER === "1") fail(`no Chromium at ${chromiumPath} (apt-get install chromium)`);
  console.log(`SKIP: no Chromium at ${chromiumPath} (apt-get install chromium)`);
  process.exit(77);
}
fs.mkdirSync(outDir, { recursive: true });
let server = null, browser = null, serverErr = "";
function cleanup() {
  if (browser && browser.exitCode === null) { try { process.kill(-browser.pid, "SIGKILL"); } catch { browser.kill("SIGKILL"); } }
  if (server && server.exitCode === null) server.kill("SIGKILL");
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// --- PNG decoding (8-bit RGB/RGBA, not interlaced: what Chromium and vibrogas write).
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, type = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), name = buf.toString("ascii", pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (name === "IHDR") { width = data.readUInt32BE(0); height = data.readUInt32BE(4); type = data[9]; }
    if (name === "IDAT") idat.push(data);
    pos += 12 + len;
  }
  const channels = type === 6 ? 4 : 3;
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, out = Buffer.alloc(width * height * 4);
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)], line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? line[i - channels] : 0, b = prev[i], c = i >= channels ? prev[i - channels] : 0;
      let p = 0;
      if (f === 1) p = a; else if (f === 2) p = b; else if (f === 3) p = (a + b) >> 1;
      else if (f === 4) { const q = a + b - c, pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c); p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      line[i] = (line[i] + p) & 255;
    }
    for (let x = 0; x < width; ++x)
      for (let k = 0; k < 4; ++k) out[(y * width + x) * 4 + k] = k < channels ? line[x * channels + k] : 255;
    prev = line;
  }
  return { width, height, rgba: out };
}

// Mean absolute difference per channel, and the fraction of pixels off by more than 64 in a channel.
function compare(a, b) {
  if (a.width !== b.width || a.height !== b.height) fail(`sizes differ: ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  let sum = 0, off = 0;
  for (let i = 0; i < a.rgba.length; i += 4) {
    let worst = 0;
    for (let k = 0; k < 3; ++k) { const d = Math.abs(a.rgba[i + k] - b.rgba[i + k]); sum += d; worst = Math.max(worst, d); }
    if (worst > 64) ++off;
  }
  const n = a.width * a.height;
  return { mean: sum / (3 * n), off: off / n };
}

async function api(base, token, method, p, body) {
  let r;
  try {
    r = await fetch(base + p, { method, body, headers: { Authorization: "Bearer " + token } });
  } catch (e) {
    await sleep(500);
    fail(`${method} ${p}: ${e.message} (server exit ${server && server.exitCode}, signal ${server && server.signalCode}); its stderr: ${serverErr}`);
  }
  return { status: r.status, text: method === "GET" && p === "/frame.png" ? "" : await r.text() };
}

// --- 1. The script-mode frame of the state the test will show in the browser.
const script = path.join(outDir, "reference.explore");
fs.writeFileSync(script, "pause\nrestart\nscreenshot reference\n");
const ref = spawnSync(vibrogas, ["explore", runFile, "--script", script, "--out", outDir, "--size", `${W}x${H}`, ...extra], { encoding: "utf8" });
if (ref.status !== 0) fail("script mode failed: " + ref.stderr);

// --- 2. The server, and the one line it prints.
server = spawn(vibrogas, ["explore", runFile, "--serve", "127.0.0.1:0", "--out", path.join(outDir, "served"), "--size", `${W}x${H}`, ...extra], { stdio: ["ignore", "pipe", "pipe"] });
server.stderr.on("data", (d) => { serverErr += d; });
let printed = false;
const url = await new Promise((resolve) => {
  let out = "";
  server.stdout.on("data", (d) => { out += d; const m = out.match(/^explore: open (http:\/\/\S+)\n/); if (m) { printed = true; resolve(m[1]); } });
  server.on("exit", () => { if (!printed) fail("the server exited before printing its URL: " + serverErr); });
});
const base = url.slice(0, url.indexOf("/?token="));
const token = url.slice(url.indexOf("token=") + 6);
for (const line of ["pause", "restart"]) {
  const r = await api(base, token, "POST", "/action", line);
  if (r.status !== 200) fail(`POST /action ${line}: ${r.status} ${r.text}`);
}

// --- 3. Chromium, and a DevTools session on its page.
const profile = fs.mkdtempSync(path.join(os.tmpdir(), "vibrogas-chromium-"));
browser = spawn(chromiumPath, ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic", `--user-data-dir=${profile}`,
  "--remote-debugging-port=0", `--window-size=${W},${H}`, "about:blank"], { stdio: ["ignore", "ignore", "pipe"], detached: true });
const devtools = await new Promise((resolve) => {
  let err = "";
  const timer = setTimeout(() => fail("Chromium did not start: " + err), 30000);
  browser.stderr.on("data", (d) => { err += d; const m = err.match(/DevTools listening on (ws:\/\/\S+)/); if (m) { clearTimeout(timer); resolve(m[1]); } });
});
const targets = await (await fetch(devtools.replace("ws://", "http://").replace(/\/devtools\/browser\/.*/, "/json/list"))).json();
const page = targets.find((t) => t.type === "page");
const cdp = new WebSocket(page.webSocketDebuggerUrl);
await new Promise((r) => cdp.addEventListener("open", r));
let nextId = 1;
const waiting = new Map();
cdp.addEventListener("message", (e) => {
  const m = JSON.parse(e.data);
  if (m.id && waiting.has(m.id)) { waiting.get(m.id)(m); waiting.delete(m.id); }
});
function send(method, params = {}) {
  const id = nextId++;
  cdp.send(JSON.stringify({ id, method, params }));
  return new Promise((resolve) => waiting.set(id, (m) => { if (m.error) fail(method + ": " + m.error.message); resolve(m.result); }));
}
async function evaluate(expression) {
  return (await send("Runtime.evaluate", { expression, returnByValue: true })).result.value;
}
async function until(what, test, ms = 30000) {
  const start = Date.now();
  for (;;) { const v = await test(); if (v) return v; if (Date.now() - start > ms) fail("timed out waiting for " + what); await sleep(50); }
}
await send("Emulation.setDeviceMetricsOverride", { width: W, height: H, deviceScaleFactor: 1, mobile: false });
await send("Page.enable");
await send("Page.navigate", { url });
const state = async () => JSON.parse((await api(base, token, "GET", "/state.json")).text);
// Paused, the picture does not change, and the server sends a picture only when it changed: the
// first one is the state to compare (the pointer is not over the page yet, nothing hovers).
await until("a frame in the page", async () => (await evaluate("window.vibrogas ? window.vibrogas.frames : 0")) >= 1);
await until(`the frame to follow the window (${W}x${H})`, async () => (await state()).view.size === `${W}x${H}`);
await sleep(1000);

// --- Check 1: the screenshot equals the script-mode frame.
const shot = decodePng(Buffer.from((await send("Page.captureScreenshot", { format: "png" })).data, "base64"));
fs.writeFileSync(path.join(outDir, "browser.png"), Buffer.from((await send("Page.captureScreenshot", { format: "png" })).data, "base64"));
const reference = decodePng(fs.readFileSync(path.join(outDir, "reference.png")));
const d = compare(shot, reference);
console.log(`screenshot vs script-mode frame: mean |diff| ${d.mean.toFixed(2)} levels, ${(100 * d.off).toFixed(2)}% of pixels off by > 64`);
if (!(d.mean < 4 && d.off < 0.02)) fail("the page does not show the explorer's frame (browser.png vs reference.png in " + outDir + ")");

// --- Check 2: a click on "play" (panel, top right) goes through ImGui to the explorer.
if ((await state()).playing !== false) fail("expected the explorer paused before the click");
const [px, py] = [985, 53];
await evaluate("window.upAt = 0; window.upSeq = 0; addEventListener('pointerup', () => { window.upAt = performance.now(); setTimeout(() => { window.upSeq = window.vibrogas.sent; }, 0); }, true); 1");
await send("Input.dispatchMouseEvent", { type: "mouseMoved", x: px, y: py });
await sleep(200);
await send("Input.dispatchMouseEvent", { type: "mousePressed", x: px, y: py, button: "left", clickCount: 1 });
await sleep(100);
await send("Input.dispatchMouseEvent", { type: "mouseReleased", x: px, y: py, button: "left", clickCount: 1 });
await until("/state.json to say playing after the click", async () => (await state()).playing === true, 10000);
const latency = await until("the frame drawn after the click", async () => {
  const v = await evaluate("window.upSeq && window.vibrogas.inputSeq >= window.upSeq ? window.vibrogas.drawnAt - window.upAt : 0");
  return v;
});
console.log(`click-to-screen latency: ${latency.toFixed(0)} ms (release sent -> the frame drawn after ImGui had it, in the page)`);

// --- Check 3: text typed on the page reaches ImGui's number field. Ctrl+click on the panel's alpha
// slider makes it a text field; "0959", Backspace, Left, Left, "." and Enter make it 0.95 (a gas
// that stays a gas when the bench runs it on at N = 2000; 0.55 collapses it).
// Paused first: the typing is about the field, and a world that runs on at another alpha while a
// loaded machine delivers the keys slowly would only make the test slower.
if ((await api(base, token, "POST", "/action", "pause")).status !== 200) fail("POST /action pause");
const [ax, ay] = [1000, 122];
await send("Input.dispatchMouseEvent", { type: "mouseMoved", x: ax, y: ay });
await sleep(200);
await send("Input.dispatchMouseEvent", { type: "mousePressed", x: ax, y: ay, button: "left", buttons: 1, clickCount: 1, modifiers: 2 });
await sleep(100);
await send("Input.dispatchMouseEvent", { type: "mouseReleased", x: ax, y: ay, button: "left", clickCount: 1, modifiers: 2 });
await sleep(300);
const keys = { Backspace: 8, ArrowLeft: 37, Enter: 13 };
async function key(k) {
  const named = k in keys;
  const text = named ? (k === "Enter" ? "\r" : undefined) : k;
  await send("Input.dispatchKeyEvent", { type: named && k !== "Enter" ? "rawKeyDown" : "keyDown", key: k, text,
    code: named ? k : k === "." ? "Period" : "Digit" + k, windowsVirtualKeyCode: named ? keys[k] : k === "." ? 190 : k.charCodeAt(0) });
  await send("Input.dispatchKeyEvent", { type: "keyUp", key: k, windowsVirtualKeyCode: named ? keys[k] : k === "." ? 190 : k.charCodeAt(0) });
  await sleep(50);
}
for (const k of ["0", "9", "5", "9", "Backspace", "ArrowLeft", "ArrowLeft", ".", "Enter"]) await key(k);
await until("/state.json to show alpha typed as 0.95", async () => (await state()).parameters["restitution.alpha"] === 0.95, 20000);
console.log("typed into the alpha field: restitution.alpha = 0.95");

// --- Check 4: the right button reaches ImGui: zoom in with the wheel, then a right-drag on the box
// pans it (and the page keeps its context menu off the canvas).
const [bx, by] = [250, 250];
await send("Input.dispatchMouseEvent", { type: "mouseMoved", x: bx, y: by });
await send("Input.dispatchMouseEvent", { type: "mouseWheel", x: bx, y: by, deltaX: 0, deltaY: -300 });
await until("the wheel to zoom the box", async () => (await state()).view.zoom > 1, 20000);
const before = (await state()).view;
const menu = await evaluate("new Promise((r) => { const c = document.getElementById('view'); const e = new MouseEvent('contextmenu', { bubbles: true, cancelable: true }); r(!c.dispatchEvent(e)); })");
if (!menu) fail("the page lets the browser's context menu open over the canvas");
await send("Input.dispatchMouseEvent", { type: "mousePressed", x: bx, y: by, button: "right", buttons: 2, clickCount: 1 });
for (let k = 1; k <= 6; ++k) {
  await send("Input.dispatchMouseEvent", { type: "mouseMoved", x: bx + 10 * k, y: by, button: "right", buttons: 2 });
  await sleep(60);
}
await send("Input.dispatchMouseEvent", { type: "mouseReleased", x: bx + 60, y: by, button: "right", buttons: 0, clickCount: 1 });
await until("a right-drag to pan the zoomed box", async () => (await state()).view.x < before.x - 1e-6, 20000);
console.log(`right-drag panned the view: x ${before.x.toFixed(2)} -> ${(await state()).view.x.toFixed(2)}`);

// --- 3. Frames per second reaching the page (bench).
// CPU time (ms) of the processes in a process group (Chromium's), or of one process, from /proc.
function cpuMs(pid, group) {
  let ticks = 0;
  for (const name of group ? fs.readdirSync("/proc").filter((n) => /^\d+$/.test(n)) : [String(pid)]) {
    try {
      const f = fs.readFileSync(`/proc/${name}/stat`, "utf8").slice(fs.readFileSync(`/proc/${name}/stat`, "utf8").lastIndexOf(")") + 2).split(" ");
      if (!group || Number(f[2]) === pid) ticks += Number(f[11]) + Number(f[12]);  // utime, stime
    } catch { /* gone */ }
  }
  return ticks * 10;  // USER_HZ = 100
}
if (benchSeconds > 0) {
  // Check 3 paused the world, and a paused, unchanged frame is not sent again: play it first.
  if ((await api(base, token, "POST", "/action", "play")).status !== 200) fail("POST /action play");
  await sleep(500);
  const page0 = await evaluate("({ f: window.vibrogas.frames, d: window.vibrogas.decodeMs })"), t0 = Date.now();
  const chrome0 = cpuMs(browser.pid, true), server0 = cpuMs(server.pid, false);
  await sleep(benchSeconds * 1000);
  const page1 = await evaluate("({ f: window.vibrogas.frames, d: window.vibrogas.decodeMs })"), t1 = Date.now();
  const chrome1 = cpuMs(browser.pid, true), server1 = cpuMs(server.pid, false);
  const s = await state(), frames = page1.f - page0.f;
  console.log(`frames reaching the page: ${(frames / ((t1 - t0) / 1000)).toFixed(1)} per second at N = ${s.N}, ${s.view.size}`);
  if (frames > 0)
    console.log(`per frame: page decode + draw ${((page1.d - page0.d) / frames).toFixed(1)} ms (wall, in the page), ` +
                `Chromium's processes ${((chrome1 - chrome0) / frames).toFixed(1)} ms CPU, the server ${((server1 - server0) / frames).toFixed(1)} ms CPU ` +
                `(engine thread included); load average ${os.loadavg()[0].toFixed(1)}`);
  const lat = [];
  for (let k = 0; k < 5; ++k) {
    await evaluate("window.upSeq = 0; 1");
    await send("Input.dispatchMouseEvent", { type: "mousePressed", x: 600, y: 650, button: "left", clickCount: 1 });
    await send("Input.dispatchMouseEvent", { type: "mouseReleased", x: 600, y: 650, button: "left", clickCount: 1 });
    lat.push(await until("a frame after the click", async () => evaluate("window.upSeq && window.vibrogas.inputSeq >= window.upSeq ? window.vibrogas.drawnAt - window.upAt : 0")));
    await sleep(300);
  }
  console.log(`click-to-screen latency over 5 clicks: ${lat.map((x) => x.toFixed(0)).join(", ")} ms`);
}

// --- A clean stop: SIGTERM, exit 128 + 15.
cdp.close();
// Chromium's helper processes (renderer, GPU, utility) outlive a SIGKILL of the browser process
// for a moment and keep writing to the profile: kill the whole process group, wait for the
// browser to exit, and retry the removal (a leftover temporary profile is not a test failure).
const browserExit = browser.exitCode !== null ? Promise.resolve() : new Promise((r) => browser.on("exit", r));
try { process.kill(-browser.pid, "SIGKILL"); } catch { browser.kill("SIGKILL"); }
await browserExit;
server.kill("SIGTERM");
const code = await new Promise((r) => (server.exitCode !== null ? r(server.exitCode) : server.on("exit", (c) => r(c))));
if (code !== 143) fail(`the server exited with ${code} after SIGTERM (expected 143): ${serverErr}`);
try {
  fs.rmSync(profile, { recursive: true, force: true, maxRetries: 20, retryDelay: 100 });
} catch (e) {
  console.log(`note: could not remove the temporary Chromium profile ${profile}: ${e.code}`);
}
console.log("ok");
process.exit(0);
