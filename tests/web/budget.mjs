// The page's budgets, measured in one real run: not a test (no ctest, no
// timing assertion), a benchmark that prints a table and says plainly which budget is missed.
//   node budget.mjs SITE_DIR NATIVE_TOOL     (NATIVE_TOOL: the native build's shadestep_web_hashes)
// Measures:
//   1. the site's size, each file gzip -9 (budget: 3 MB, 3,000,000 bytes, for the whole site);
//   2. the first frame after navigation on localhost in headless Chromium (SwiftShader): the page's
//      performance.now() at the end of its first frame (budget 1.5 s), in 3 fresh browser contexts;
//   3. the core's render of the deck's 40x40 Gaussian (lessons/scenes/deck-gaussian-40.json):
//      the native tool and the wasm in the page taking turns in this run (3 rounds of 5 each,
//      after a warm-up), median of 15 each (budget: wasm at most 1.5x native);
//   4. lesson 01: the page's own CPU time per frame (events, the ImGui frame with the session's
//      poll and the texture uploads, measured inside the page, median; budget 8 ms) and beside it
//      the draw (ImGui's WebGL calls, which in SwiftShader wait for the software renderer), the
//      whole frame inside the page, and the whole frame time (the interval between
//      requestAnimationFrame callbacks over 5 s, median, the mouse moving so that the page draws),
//      in Chromium's software WebGL;
//   5. idle (lesson 01 after it settled, no input): the frames the page draws in 10 s (budget: at
//      most one a second) and the renderer's main-thread CPU time over them (DevTools'
//      Performance.getMetrics TaskDuration; budget 2% of one core);
//   6. served compressed: the bytes a first load transfers from the test's server (the build's
//      precompressed .gz files, as scripts/run web serves them) against the files' sizes;
//   7. lesson 10's switch from the 40x40 Gaussian (step 1, its render finished) to the 400x400 one
//      (Enter): from the key's press to the first image drawn (budget 1.5 s) and to the step's
//      numbers (its recording and the lesson's texts filled; budget 5 s), in 3 fresh contexts
//      (a page that has not shown the 400x400 yet), median; beside it where the time went: the
//      session's stages as the page's frames saw them, and the frames' events, ImGui frame (the
//      session's poll inside it) and draw, summed (window.shadestep.state().render_log).
// Times are wall-clock (a page has no CPU-time clock): on a loaded machine they include the time
// the page's thread waited for a core, so the load average is printed with them.
// Exit status 1 when a budget is missed, 2 when something could not be measured.
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import puppeteer from "puppeteer-core";
import { serve } from "./static_server.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../..");
const site = path.resolve(process.argv[2] || path.join(root, "build-web/site"));
const nativeTool = path.resolve(process.argv[3] || path.join(root, "build/tests/web/shadestep_web_hashes"));
const chromium = process.env.SHADESTEP_CHROMIUM || "/usr/bin/chromium-headless-shell";
const gaussian = "lessons/scenes/deck-gaussian-40.json";
const median = (v) => { const a = [...v].sort((x, y) => x - y); return a[Math.floor(a.length / 2)]; };

const loadBefore = os.loadavg().map((v) => v.toFixed(1)).join(" ");
const rows = [];  // [what, measured, budget, verdict]
let missed = 0;
function row(what, measured, budget, ok) {
  rows.push([what, measured, budget, ok === null ? "" : ok ? "met" : "MISSED"]);
  if (ok === false) missed++;
}

// --- 1. Size ---
let raw = 0, gz = 0;
const sizes = [];
for (const f of fs.readdirSync(site).filter((n) => fs.statSync(path.join(site, n)).isFile() && !n.endsWith(".gz")).sort()) {
  const data = fs.readFileSync(path.join(site, f));
  const z = zlib.gzipSync(data, { level: 9 }).length;
  raw += data.length;
  gz += z;
  sizes.push(`${f} ${(data.length / 1e6).toFixed(2)} MB (${(z / 1e6).toFixed(2)} gzip)`);
}
row("site size, gzip -9 per file, summed", `${(gz / 1e6).toFixed(2)} MB (${(raw / 1e6).toFixed(2)} MB raw: ${sizes.join(", ")})`, "3 MB", gz <= 3e6);

// --- The site on a static server (static_server.mjs) ---
const { server, url } = await serve(site);
const budgetOnly = process.env.SHADESTEP_BUDGET_ONLY || "";  // "switch": section 7 alone (while working on it)

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: "shell",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
});
const version = await browser.version();
let failed = false;
try {
  // A fresh context (no cache, no localStorage: lesson 01's first step) and the page at 1280x720.
  const open = async () => {
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    await page.setViewport({ width: 1280, height: 720 });
    await page.goto(url, { waitUntil: "load" });
    await page.waitForFunction(() => { try { const s = window.shadestep.state(); return s.frames > 3 && !s.busy; } catch (e) { return false; } },
                               { timeout: 120000, polling: 50 });
    return { context, page, state: () => page.evaluate(() => window.shadestep.state()) };
  };

  if (budgetOnly !== "switch") await pageBudgets(open);
  // --- 7. Lesson 10: 40x40 -> 400x400 ---
  // SHADESTEP_RENDER_SLICES="POLL_MS,FRAME_MS": the page's render-only callbacks set so (0,0: every
  // callback draws a frame with an 8 ms poll, the page before them).
  const slices = process.env.SHADESTEP_RENDER_SLICES ? process.env.SHADESTEP_RENDER_SLICES.split(",").map(Number) : null;
  const firstImages = [], numbers = [];
  for (let k = 0; k < 3; k++) {
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    await page.setViewport({ width: 1280, height: 720 });
    await page.goto(`${url}?lesson=10&step=1&lang=en`, { waitUntil: "load" });
    const st = () => page.evaluate(() => window.shadestep.state());
    await page.waitForFunction(() => { try { const s = window.shadestep.state(); return s.frames > 3 && !s.busy && s.complete && s.image && s.image[0] === 800; } catch (e) { return false; } },
                               { timeout: 120000, polling: 50 });
    const before = await st();
    if (before.lesson !== "10-gaussian-resolution.json" || before.lesson_step !== 0) throw new Error(`expected lesson 10 step 1, the page shows ${before.lesson} step ${before.lesson_step + 1}`);
    if (slices) await page.evaluate((a, b) => Module.ccall("shadestep_set_render_slices", null, ["number", "number"], [a, b]), ...slices);
    await new Promise((r) => setTimeout(r, 1500));  // settled, the main loop paused (idle), as a student reading
    const pressed = await page.evaluate(() => performance.now());
    await page.keyboard.press("Enter");
    await page.waitForFunction((g) => { const l = window.shadestep.state().render_log; return l.generation !== g && l.texts_ms >= 0 && l.recording_ms >= 0; },
                               { timeout: 180000, polling: 250 }, before.render_log.generation);
    const after = await st();
    const log = after.render_log;
    if (after.lesson_step !== 1 || !after.image || after.image[0] !== 800) throw new Error(`lesson 10 step 2 did not land: step ${after.lesson_step + 1}`);
    firstImages.push(log.first_image_ms - pressed);
    numbers.push(Math.max(log.recording_ms, log.texts_ms) - pressed);
    const stages = log.stages.map(([ms, name]) => `${(ms - pressed).toFixed(0)} ${name}`).join("; ");
    row(`lesson 10, 40x40 -> 400x400, run ${k + 1}: where the time went (ms from the press: the session's stage at the end of a frame)`,
        `press to the frame that asked ${(log.requested_ms - pressed).toFixed(0)}; ${stages}; first image ${(log.first_image_ms - pressed).toFixed(0)}, ` +
        `recording ${(log.recording_ms - pressed).toFixed(0)}, texts ${(log.texts_ms - pressed).toFixed(0)}; ${log.frames} frames: events ${log.events_ms.toFixed(0)}, ` +
        `ImGui frame with the poll ${log.workspace_ms.toFixed(0)}, draw ${log.draw_ms.toFixed(0)} ms, longest frame ${log.longest_frame_ms.toFixed(0)} ms; ` +
        `${log.render_only} render-only callbacks ${log.render_only_ms.toFixed(0)} ms; drawn frames (end: ImGui frame with the poll + draw) ` +
        log.drawn.filter(([t]) => t - pressed <= log.texts_ms - pressed + 1).map(([t, w, d]) => `${(t - pressed).toFixed(0)}: ${w.toFixed(0)}+${d.toFixed(0)}`).join(", "),
        "stated beside it", null);
    await context.close();
  }
  {
    // The switch's parts, each whole in the page (a fresh context; 2 runs each, into new memory).
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    await page.goto(`${url}?lesson=01&lang=en`, { waitUntil: "load" });
    await page.waitForFunction(() => { try { const s = window.shadestep.state(); return s.frames > 3 && !s.busy; } catch (e) { return false; } },
                               { timeout: 120000, polling: 100 });
    const parts = await page.evaluate(() => JSON.parse(Module.UTF8ToString(Module.ccall("shadestep_time_switch_parts", "number", ["string", "number"],
                                                                                            ["/lessons/scenes/deck-gaussian-400.json", 2]))));
    if (parts.error) throw new Error(parts.error);
    const f = (v) => v.map((x) => x.toFixed(0)).join(", ");
    row("the 400x400 Gaussian's parts, each whole in the page (ms, 2 runs into new memory)",
        `document read and checked ${f(parts.document)}; scene made (mesh, normals) ${f(parts.scene)}; first image ${f(parts.image)}; ` +
        `the same keeping its fragments ${f(parts.image_kept)}; recording ${f(parts.recording)} (${(parts.recording_bytes / 2 ** 20).toFixed(0)} MiB)`,
        "stated beside it", null);
    await context.close();
  }
  row("lesson 10, 40x40 -> 400x400 (Enter): the press to the first image drawn (3 fresh contexts, median)",
      `${median(firstImages).toFixed(0)} ms (${firstImages.map((v) => v.toFixed(0)).join(", ")})`, "1.5 s", median(firstImages) <= 1500);
  row("lesson 10, 40x40 -> 400x400: the press to the step's numbers (recording landed, texts filled; median)",
      `${median(numbers).toFixed(0)} ms (${numbers.map((v) => v.toFixed(0)).join(", ")})`, "5 s", median(numbers) <= 5000);
} catch (e) {
  console.error(`budget: could not measure: ${e.message}`);
  failed = true;
} finally {
  await browser.close();
  server.close();
}

async function pageBudgets(open) {
  // --- 2. First frame ---
  const firsts = [];
  for (let k = 0; k < 3; k++) {
    const p = await open();
    firsts.push((await p.state()).first_frame_ms);
    await p.context.close();
  }
  row("first frame after navigation (3 fresh contexts, median)", `${median(firsts).toFixed(0)} ms (${firsts.map((v) => v.toFixed(0)).join(", ")})`,
      "1.5 s", median(firsts) <= 1500);

  // --- 4. Lesson 01: the page's CPU per frame and the whole frame ---
  const p = await open();
  const s0 = await p.state();
  if (s0.lesson !== "01-illumination.json") throw new Error(`expected lesson 01, the page shows ${s0.lesson}`);
  // --- 5. Idle: the page after it settled, nobody touching it ---
  await p.page.mouse.move(640, 5);
  await new Promise((r) => setTimeout(r, 2000));
  const cdp = await p.page.target().createCDPSession();
  await cdp.send("Performance.enable");
  const task = async () => (await cdp.send("Performance.getMetrics")).metrics.find((m) => m.name === "TaskDuration").value;
  const idle0 = { frames: (await p.state()).frames, task: await task(), t: Date.now() };
  await new Promise((r) => setTimeout(r, 10000));
  const idle1 = { frames: (await p.state()).frames, task: await task(), t: Date.now() };
  const idleSeconds = (idle1.t - idle0.t) / 1000;
  const idleFrames = idle1.frames - idle0.frames;
  const idleCpu = (idle1.task - idle0.task) / idleSeconds;
  row("idle, lesson 01 settled: frames drawn (no input, no render, not playing)", `${idleFrames} in ${idleSeconds.toFixed(1)} s (${(idleFrames / idleSeconds).toFixed(2)} a second)`,
      "1 a second", idleFrames / idleSeconds <= 1.05);
  row("idle: the renderer's main-thread CPU (DevTools TaskDuration over the same time)", `${(idleCpu * 100).toFixed(2)}% of one core (${((idle1.task - idle0.task) * 1000).toFixed(0)} ms)`,
      "2%", idleCpu <= 0.02);

  // The mouse moves while the frames are measured: the page draws only when something changes.
  let moving = true;
  const jiggle = (async () => { for (let k = 0; moving; k++) { await p.page.mouse.move(640 + (k % 2) * 4, 5); await new Promise((r) => setTimeout(r, 20)); } })();
  const intervals = await p.page.evaluate(() => new Promise((resolve) => {
    const v = [];
    let last = 0;
    const end = performance.now() + 5000;
    const tick = (t) => {
      if (last) v.push(t - last);
      last = t;
      if (t < end) requestAnimationFrame(tick);
      else resolve(v);
    };
    requestAnimationFrame(tick);
  }));
  moving = false;
  await jiggle;
  const s1 = await p.state();
  const whole = median(intervals);
  const parts = s1.frame_parts_ms_median;
  row("lesson 01: the page's own CPU per frame: events + the ImGui frame with the session's poll and the uploads (inside the page, median)",
      `${s1.own_ms_median.toFixed(2)} ms (events ${parts.events.toFixed(2)}, ImGui frame ${parts.workspace.toFixed(2)}; ${s1.frame_samples} frames)`,
      "8 ms", s1.own_ms_median <= 8);
  row("lesson 01: beside it, the draw (glClear + ImGui's OpenGL3 backend: its WebGL calls, which wait for SwiftShader) and the whole measured frame (medians)",
      `draw ${parts.draw.toFixed(2)} ms, whole frame inside the page ${s1.frame_ms_median.toFixed(2)} ms`, "stated beside it", null);
  row("lesson 01: whole frame (requestAnimationFrame interval, median over 5 s)",
      `${whole.toFixed(1)} ms (${(1000 / whole).toFixed(1)} frames/s, ${intervals.length} frames)`, "stated beside it", null);

  // --- 6. Served compressed: a first load's bytes on the wire ---
  {
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    const net = await page.target().createCDPSession();
    await net.send("Network.enable");
    await net.send("Network.setCacheDisabled", { cacheDisabled: true });
    let wire = 0;
    const encodings = new Set();
    net.on("Network.responseReceived", (e) => encodings.add(`${e.response.url.split("/").pop() || "index.html"}: ${e.response.headers["Content-Encoding"] || e.response.headers["content-encoding"] || "none"}`));
    net.on("Network.loadingFinished", (e) => { wire += e.encodedDataLength; });
    await page.goto(url, { waitUntil: "load" });
    await page.waitForFunction(() => { try { return window.shadestep.state().frames > 3; } catch (e) { return false; } }, { timeout: 120000, polling: 50 });
    row("served compressed: a first load's bytes on the wire (the build's .gz files)", `${(wire / 1e6).toFixed(2)} MB for ${(raw / 1e6).toFixed(2)} MB of files (${[...encodings].sort().join(", ")})`,
        "gzip", wire < raw * 0.6);
    await context.close();
  }

  // --- 3. The 40x40 Gaussian: native and wasm in the page, taking turns (3 rounds of 5 renders
  // each) so that the machine's load falls on both alike ---
  // Warm-up first, not timed: 5 renders in the page (V8 compiles wasm with its baseline compiler
  // first and optimizes hot functions later) and 2 natively, as the --time tool renders in-process.
  await p.page.evaluate((f) => Module.ccall("shadestep_time_render", "number", ["string", "number"], [f, 5]), "/" + gaussian);
  const nativeMs = [], wasmMs = [];
  for (let round = 0; round < 3; round++) {
    const n = JSON.parse(execFileSync(nativeTool, ["--time", path.join(root, gaussian), "7"], { encoding: "utf8" }));
    n.ms = n.ms.slice(2);  // its first 2: the warm-up
    const w = await p.page.evaluate((f) => JSON.parse(Module.UTF8ToString(Module.ccall("shadestep_time_render", "number", ["string", "number"], [f, 5]))),
                                    "/" + gaussian);
    if (w.error) throw new Error(w.error);
    nativeMs.push(...n.ms);
    wasmMs.push(...w.ms);
  }
  const ratio = median(wasmMs) / median(nativeMs);
  row("40x40 Gaussian at 800x800, core render (median of 15, native and wasm taking turns)",
      `wasm in Chromium ${median(wasmMs).toFixed(1)} ms, native ${median(nativeMs).toFixed(1)} ms: ${ratio.toFixed(2)}x`, "1.5x", ratio <= 1.5);
  await p.context.close();
}

const load = os.loadavg().map((v) => v.toFixed(1)).join(" ");
console.log(`\n${new Date().toISOString().slice(0, 10)}, ${os.cpus().length} x ${os.cpus()[0].model}, load average ${loadBefore} before and ${load} after, ${version} (SwiftShader)\n`);
console.log("| what | measured | budget | |");
console.log("|---|---|---|---|");
for (const r of rows) console.log(`| ${r.join(" | ")} |`);
for (const r of rows) if (r[3] === "MISSED") console.log(`budget MISSED: ${r[0]}: ${r[1]} (budget ${r[2]})`);
process.exit(failed ? 2 : missed ? 1 : 0);
